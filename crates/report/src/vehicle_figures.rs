//! The figures of the vehicle and seat studies as SVG, computed from the studies of
//! `mrdamp_experiments::vehicle` and `mrdamp_experiments::seat` (the seat's figures are drawn
//! in [`crate::seat_figures`] with the helpers here):
//!
//! - Fig 6.8, bump at V₀ (§6.5.1): (a) road displacement, (b) SWS, (c) BA, (d) DTL for the four
//!   systems, (e) the input voltage of the two controlled ones;
//! - Fig 6.9, random road (§6.5.1): FFT magnitude of (a) SWS, (b) BA, (c) DTL over 0.5–20 Hz,
//!   (d) the input voltage and (e) a zoom on it (6–8 s);
//! - Fig 6.10, the rig in the loop on the band-limited road (§6.5.2): (a) SWS, (b) BA, (c) DTL,
//!   (d) the input voltage;
//! - Fig 6.11 (§6.5.3): (a) body displacement with the rig in the loop and with the direct RNN
//!   as the damper (inverse-RNN control on both), (b) their difference;
//! - Fig 7.9, seat on the bump (§7.4): (a) body displacement (the seat's base) under the passive
//!   and the controlled vehicle, (b) seat travel, (c) seat acceleration for the four
//!   combinations;
//! - Fig 7.10, its random-road version in the frequency domain (FFT magnitudes, 0.5–20 Hz).
//!
//! Choices the thesis leaves open, fixed here: the random-road figures use the first seed of
//! the study's config; a spectrum is the single-sided FFT magnitude
//! ([`mrdamp_signal::fft_magnitude`]) of the record with its mean removed, smoothed by a
//! centred moving average [`SMOOTHING_HZ`] wide (the thesis "smoothed by curve fitting", without
//! saying how); long records are drawn as min/max envelopes of [`ENVELOPE_BINS`] bins per line,
//! which keeps every extreme. Units are SI (m, m/s², N, V; magnitudes in the signal's unit).
//! The output is deterministic: the same configs give the same bytes.

use std::ops::Range;

use mrdamp_core::{Error, Road};
use mrdamp_road::{Bump, BumpParams, RandomRoad, RandomRoadConfig};
use mrdamp_signal::{fft_magnitude, mean};
use mrdamp_sim::{Record, SimConfig};
use plotters::coord::Shift;
use plotters::prelude::*;

use mrdamp_experiments::vehicle::{SIGNALS, SYSTEMS, VehicleConfig, fig_6_11, hils_run, run_quarter_car};
use mrdamp_scenario::Suspension;

use crate::svg::{Line, envelope, line_panel};

/// The frequency band of the spectra (Hz), as Figs 6.9 and 7.10.
pub const SPECTRUM_BAND: (f64, f64) = (0.5, 20.0);

/// Width (Hz) of the centred moving average applied to the FFT magnitudes (5 bins of a 10 s
/// record): wide enough to tame the scatter of a single realisation's periodogram, narrow
/// enough to keep the body (≈1.3 Hz) and wheel (≈10 Hz) resonances apart.
pub const SMOOTHING_HZ: f64 = 0.5;

/// The voltage zoom of Fig 6.9(e) (s). When the record ends before it, the last 2 s are shown.
pub const VOLTAGE_ZOOM: (f64, f64) = (6.0, 8.0);

/// Envelope bins per line of a time history (about one per pixel column).
pub const ENVELOPE_BINS: usize = 1000;

/// Width of every figure (px) and height of one panel (px).
const WIDTH: u32 = 1000;
const PANEL_HEIGHT: u32 = 250;

/// Legend label of a row key of [`SYSTEMS`] or of `mrdamp_experiments::seat::COMBINATIONS`.
pub(crate) fn label(key: &str) -> &str {
    match key {
        "conventional-passive" => "conventional passive",
        "mr-passive" => "MR passive",
        "cs" => "SMC + CS",
        "inverse-rnn" => "SMC + inverse RNN",
        "pas-pas" => "Pas/Pas",
        "pas-con" => "Pas/Con",
        "con-pas" => "Con/Pas",
        "con-con" => "Con/Con",
        other => other,
    }
}

/// Line colour of the `i`-th system or combination (black, green, blue, red).
pub(crate) fn colour(i: usize) -> RGBColor {
    [BLACK, RGBColor(0, 150, 0), RGBColor(0, 90, 200), RGBColor(200, 0, 0)][i % 4]
}

pub(crate) fn column<'a>(r: &'a Record, name: &str) -> Result<&'a [f64], Error> {
    r.column(name).ok_or_else(|| Error::data("record", format!("no `{name}` column")))
}

/// A run's record with its legend label and colour.
pub(crate) struct Run<'a> {
    pub(crate) label: &'a str,
    pub(crate) colour: RGBColor,
    pub(crate) record: Record,
}

impl Run<'_> {
    /// The envelope of `signal` (see [`envelope`]) within `window` (s).
    pub(crate) fn history(&self, signal: &[f64], window: &Range<f64>) -> Result<Vec<(f64, f64)>, Error> {
        let t = column(&self.record, "t")?;
        let k0 = t.partition_point(|&x| x < window.start);
        let k1 = t.partition_point(|&x| x <= window.end).min(signal.len());
        Ok(envelope(&t[k0..k1.max(k0)], &signal[k0.min(k1)..k1], ENVELOPE_BINS))
    }

    /// The time history of a recorded column as a labelled line.
    pub(crate) fn line(&self, name: &str, window: &Range<f64>) -> Result<Line<'_>, Error> {
        Ok((self.history(column(&self.record, name)?, window)?, self.colour, self.label))
    }

    /// The smoothed spectrum of a recorded column as a labelled line.
    pub(crate) fn spectrum_line(&self, name: &str) -> Result<Line<'_>, Error> {
        Ok((spectrum(column(&self.record, name)?, self.record.dt)?, self.colour, self.label))
    }
}

/// Single-sided FFT magnitude of `x` (mean removed) over [`SPECTRUM_BAND`], smoothed by a
/// centred moving average of `2h + 1` bins, `2h` = round([`SMOOTHING_HZ`]/Δf) (none when a bin
/// is wider than half of it): points `(f (Hz), |X| (signal unit))`.
///
/// # Errors
/// An empty record or a bad `dt`; a record too short to have two bins in the band.
pub fn spectrum(x: &[f64], dt: f64) -> Result<Vec<(f64, f64)>, Error> {
    let m = mean(x);
    let centred: Vec<f64> = x.iter().map(|v| v - m).collect();
    let (f, a) = fft_magnitude(&centred, dt)?;
    let df = f.get(1).copied().unwrap_or(f64::INFINITY);
    let half = (SMOOTHING_HZ / df).round() as usize / 2;
    let points: Vec<(f64, f64)> = (0..f.len())
        .filter(|&k| f[k] >= SPECTRUM_BAND.0 && f[k] <= SPECTRUM_BAND.1)
        .map(|k| {
            let (lo, hi) = (k.saturating_sub(half), (k + half).min(a.len() - 1));
            (f[k], a[lo..=hi].iter().sum::<f64>() / (hi - lo + 1) as f64)
        })
        .collect();
    if points.len() < 2 {
        return Err(Error::invalid(
            "duration",
            x.len() as f64 * dt,
            format!(
                "must be long enough for two FFT bins in {}-{} Hz (>= {} s)",
                SPECTRUM_BAND.0,
                SPECTRUM_BAND.1,
                2.0 / (SPECTRUM_BAND.1 - SPECTRUM_BAND.0)
            ),
        ));
    }
    Ok(points)
}

/// One panel to draw: caption, axis labels, x range and lines.
pub(crate) struct Panel<'a> {
    pub(crate) caption: String,
    pub(crate) axes: (&'a str, &'a str),
    pub(crate) x: Range<f64>,
    pub(crate) lines: Vec<Line<'a>>,
}

/// Draws the panels stacked vertically, as one SVG document.
pub(crate) fn stack(figure: &str, panels: Vec<Panel<'_>>) -> Result<String, Error> {
    let err = |e: String| Error::data(figure, format!("drawing failed: {e}"));
    let mut svg = String::new();
    {
        let height = PANEL_HEIGHT * panels.len().max(1) as u32;
        let root: DrawingArea<SVGBackend<'_>, Shift> =
            SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let areas = root.split_evenly((panels.len().max(1), 1));
        for (area, p) in areas.iter().zip(panels) {
            line_panel(area, p.caption, p.axes, p.x, p.lines, SeriesLabelPosition::UpperRight)
                .map_err(err)?;
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

/// The record's time span `[0, t_end]` (s).
pub(crate) fn span(r: &Record) -> Result<Range<f64>, Error> {
    let t = column(r, "t")?;
    Ok(0.0..t.last().copied().filter(|&e| e > 0.0).unwrap_or(1.0))
}

/// Time-history panels of `signals` (column, caption, y label) for every run, then one of the
/// voltage of the controlled runs.
fn history_panels<'a>(
    title: &str,
    runs: &'a [Run<'a>],
    controlled: &[bool],
    signals: &[(&str, &str, &'a str)],
    letters: &mut impl Iterator<Item = char>,
) -> Result<Vec<Panel<'a>>, Error> {
    let first = runs.first().ok_or_else(|| Error::data(title, "no runs"))?;
    let window = span(&first.record)?;
    let mut panels = Vec::new();
    for (name, caption, unit) in signals {
        let lines = runs.iter().map(|r| r.line(name, &window)).collect::<Result<Vec<_>, Error>>()?;
        let letter = letters.next().unwrap_or('?');
        panels.push(Panel {
            caption: format!("{title} ({letter}) {caption}"),
            axes: ("t (s)", unit),
            x: window.clone(),
            lines,
        });
    }
    let volts = runs
        .iter()
        .zip(controlled)
        .filter(|(_, c)| **c)
        .map(|(r, _)| r.line("voltage", &window))
        .collect::<Result<Vec<_>, Error>>()?;
    let letter = letters.next().unwrap_or('?');
    panels.push(Panel {
        caption: format!("{title} ({letter}) input voltage"),
        axes: ("t (s)", "v (V)"),
        x: window,
        lines: volts,
    });
    Ok(panels)
}

/// The vehicle criteria: column, caption, y label.
const VEHICLE_SIGNALS: [(&str, &str, &str); 3] = [
    (SIGNALS[0], "suspension working space", "SWS (m)"),
    (SIGNALS[1], "body acceleration", "BA (m/s²)"),
    (SIGNALS[2], "dynamic tyre load", "DTL (N)"),
];

pub(crate) fn is_controlled(s: Suspension) -> bool {
    matches!(s, Suspension::Controlled(..))
}

fn vehicle_runs(
    mut run: impl FnMut(Suspension) -> Result<Record, Error>,
) -> Result<(Vec<Run<'static>>, Vec<bool>), Error> {
    let mut runs = Vec::with_capacity(SYSTEMS.len());
    for (i, (key, s)) in SYSTEMS.iter().enumerate() {
        runs.push(Run { label: label(key), colour: colour(i), record: run(*s)? });
    }
    Ok((runs, SYSTEMS.iter().map(|(_, s)| is_controlled(*s)).collect()))
}

/// Fig 6.8: the bump at V₀ for the four systems of Table 6.4 (`cfg.bump_duration` s).
///
/// # Errors
/// As [`crate::figures::figures`].
pub fn fig_6_8_svg(cfg: &VehicleConfig) -> Result<String, Error> {
    let sim = SimConfig { duration: cfg.bump_duration, ..cfg.sim };
    let speed = BumpParams::THESIS_SPEED;
    let (runs, controlled) =
        vehicle_runs(|s| run_quarter_car(Bump::thesis(speed)?, s, &cfg.inverse_network, &sim))?;
    let road = Bump::thesis(speed)?;
    let first = &runs[0].record;
    let window = span(first)?;
    let t = column(first, "t")?;
    let x_r: Vec<(f64, f64)> = t.iter().map(|&t| (t, road.excitation(t).displacement)).collect();
    let mut panels = vec![Panel {
        caption: format!("Fig 6.8 (a) road displacement, bump at V0 = {speed} m/s"),
        axes: ("t (s)", "x_r (m)"),
        x: window,
        lines: vec![(envelope_points(&x_r), BLACK, "")],
    }];
    panels.extend(history_panels("Fig 6.8", &runs, &controlled, &VEHICLE_SIGNALS, &mut ('b'..='z'))?);
    stack("fig-6.8", panels)
}

fn envelope_points(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let (t, y): (Vec<f64>, Vec<f64>) = p.iter().copied().unzip();
    envelope(&t, &y, ENVELOPE_BINS)
}

/// The zoom window of Fig 6.9(e) within a record ending at `t_end` (s).
fn zoom_window(t_end: f64) -> Range<f64> {
    if t_end >= VOLTAGE_ZOOM.1 { VOLTAGE_ZOOM.0..VOLTAGE_ZOOM.1 } else { (t_end - 2.0).max(0.0)..t_end }
}

/// Fig 6.9: the random road (first seed of `cfg.random_seeds`, `cfg.random_duration` s).
///
/// # Errors
/// As [`crate::figures::figures`]; [`Error::InvalidParameter`] when there is no seed or the run is too short
/// for the spectrum.
pub fn fig_6_9_svg(cfg: &VehicleConfig) -> Result<String, Error> {
    let seed = *cfg
        .random_seeds
        .first()
        .ok_or_else(|| Error::invalid("random_seeds", "[]", "must hold at least one seed"))?;
    let sim = SimConfig { duration: cfg.random_duration, ..cfg.sim };
    let (runs, controlled) = vehicle_runs(|s| {
        let road = RandomRoad::new(RandomRoadConfig::thesis(seed, cfg.random_duration), cfg.sim.dt)?;
        run_quarter_car(road, s, &cfg.inverse_network, &sim)
    })?;
    let mut panels = Vec::new();
    for ((name, caption, unit), letter) in VEHICLE_SIGNALS.iter().zip('a'..) {
        let lines = runs.iter().map(|r| r.spectrum_line(name)).collect::<Result<Vec<_>, Error>>()?;
        panels.push(Panel {
            caption: format!("Fig 6.9 ({letter}) FFT magnitude of {caption}, random road (seed {seed})"),
            axes: ("f (Hz)", unit),
            x: SPECTRUM_BAND.0..SPECTRUM_BAND.1,
            lines,
        });
    }
    let window = span(&runs[0].record)?;
    let zoom = zoom_window(window.end);
    let zoom_caption = format!("(e) input voltage, {}-{} s", zoom.start, zoom.end);
    for (caption, w) in [("(d) input voltage".to_string(), window), (zoom_caption, zoom)] {
        let lines = runs
            .iter()
            .zip(&controlled)
            .filter(|(_, c)| **c)
            .map(|(r, _)| r.line("voltage", &w))
            .collect::<Result<Vec<_>, Error>>()?;
        panels.push(Panel { caption: format!("Fig 6.9 {caption}"), axes: ("t (s)", "v (V)"), x: w, lines });
    }
    stack("fig-6.9", panels)
}

/// Fig 6.10: the rig in the loop on the band-limited road (`mrdamp_experiments::vehicle::hils_road`),
/// `cfg.hils_duration` s.
///
/// # Errors
/// As [`crate::figures::figures`].
pub fn fig_6_10_svg(cfg: &VehicleConfig) -> Result<String, Error> {
    let (runs, controlled) = vehicle_runs(|s| hils_run(cfg, s))?;
    let panels = history_panels("Fig 6.10 HILS", &runs, &controlled, &VEHICLE_SIGNALS, &mut ('a'..='z'))?;
    stack("fig-6.10", panels)
}

/// Fig 6.11: body displacement with the rig in the loop and with the direct RNN
/// (`cfg.direct_network`) as the damper, and their difference ([`fig_6_11`]).
///
/// # Errors
/// As [`crate::figures::figures`].
pub fn fig_6_11_svg(cfg: &VehicleConfig) -> Result<String, Error> {
    let (fig, hils, neural) = fig_6_11(cfg)?;
    let window = span(&hils)?;
    let runs = [
        Run { label: "HILS (rig in the loop)", colour: BLACK, record: hils },
        Run { label: "direct RNN damper", colour: RGBColor(200, 0, 0), record: neural },
    ];
    let a = column(&runs[0].record, "body_displacement")?;
    let b = column(&runs[1].record, "body_displacement")?;
    let diff: Vec<f64> = a.iter().zip(b).map(|(x, y)| y - x).collect();
    let lines =
        runs.iter().map(|r| r.line("body_displacement", &window)).collect::<Result<Vec<_>, Error>>()?;
    let panels = vec![
        Panel {
            caption: "Fig 6.11 (a) body displacement, SMC + inverse RNN on the HILS road".to_string(),
            axes: ("t (s)", "x_b (m)"),
            x: window.clone(),
            lines,
        },
        Panel {
            caption: format!(
                "Fig 6.11 (b) difference (RNN - HILS): RMS {:.2} %, peak {:.2} % of HILS",
                100.0 * fig.nrmse,
                100.0 * fig.peak_error
            ),
            axes: ("t (s)", "error (m)"),
            x: window.clone(),
            lines: vec![(runs[0].history(&diff, &window)?, BLACK, "")],
        },
    ];
    stack("fig-6.11", panels)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn spectrum_finds_a_sine_in_the_band() {
        // 3 V at 5 Hz over 10 s (on a bin, Δf = 0.1 Hz) on a 7 V offset: the 5-bin moving
        // average spreads the line over 4.8-5.2 Hz at 3/5 of its amplitude; the mean is removed
        // and a bin-centred sine leaks nothing, so every other bin is ~0 (1e-9 V: rounding).
        let dt = 1e-3;
        let x: Vec<f64> = (0..10_000)
            .map(|k| 3.0 * (2.0 * std::f64::consts::PI * 5.0 * k as f64 * dt).sin() + 7.0)
            .collect();
        let s = spectrum(&x, dt).unwrap();
        assert!((s[0].0 - SPECTRUM_BAND.0).abs() < 1e-9 && (s[s.len() - 1].0 - SPECTRUM_BAND.1).abs() < 1e-9);
        for (f, a) in s {
            let expected = if (f - 5.0).abs() < 0.25 { 0.6 } else { 0.0 };
            assert!((a - expected).abs() < 1e-9, "{f} Hz: {a}");
        }
    }

    #[test]
    fn spectrum_of_a_too_short_record_names_the_duration() {
        let e = spectrum(&[0.0, 1.0, 0.0], 1e-3).unwrap_err();
        assert!(e.to_string().contains("duration"), "{e}");
    }

    #[test]
    fn zoom_falls_back_to_the_last_two_seconds() {
        assert_eq!(zoom_window(10.0), 6.0..8.0);
        assert_eq!(zoom_window(3.0), 1.0..3.0);
        assert_eq!(zoom_window(1.0), 0.0..1.0);
    }
}
