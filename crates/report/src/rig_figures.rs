//! The rig's figures: Fig 5.4 (the Table 5.1 training record) and Fig 5.17 (validation
//! set 1 at 0, 20, 40 and 60 °C), computed on the virtual rig and drawn as SVG.
//!
//! The thesis's figures are measurements on a real RD-1005-3; ours are the Table 4.1
//! modified Bouc-Wen model on the virtual rig of `mrdamp_rig`, with its assumed temperature
//! law (see that crate). They show the same kind of data, not the same numbers.

use mrdamp_core::{Error, Result};
use mrdamp_rig::{Program, Rig, RigConfig, RigRecord, RigTruth};
use mrdamp_signal::{max_abs, rms};
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use crate::svg::envelope;

/// Settings of the rig figures.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigFiguresConfig {
    /// The rig (its temperature is overridden for Fig 5.17). Default: the default rig.
    pub rig: RigConfig,
    /// Seed of the Table 5.1 program (the rig's own seed drives the load-cell noise).
    pub seed: u64,
    /// Surface temperatures (°C) of Fig 5.17. Default 0, 20, 40, 60 °C (§5.6).
    pub temperatures: Vec<f64>,
}

impl Default for RigFiguresConfig {
    fn default() -> Self {
        Self { rig: RigConfig::default(), seed: 0, temperatures: vec![0.0, 20.0, 40.0, 60.0] }
    }
}

/// Range of one signal (signal unit).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SignalSummary {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Root mean square.
    pub rms: f64,
}

impl SignalSummary {
    fn of(x: &[f64]) -> Self {
        let (min, max) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        Self { min, max, rms: rms(x) }
    }
}

/// Fig 5.4: the Table 5.1 training record.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fig54 {
    /// Number of samples.
    pub samples: usize,
    /// Measured displacement (m).
    pub x: SignalSummary,
    /// Command voltage (V).
    pub v: SignalSummary,
    /// Measured force (N).
    pub force: SignalSummary,
    /// The figure.
    #[serde(skip)]
    pub svg: String,
}

/// One temperature of Fig 5.17.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigForceAtTemperature {
    /// Surface temperature (°C).
    pub temperature: f64,
    /// The temperature law's scale factor s(T).
    pub factor: f64,
    /// RMS measured force over the 2 s (N).
    pub force_rms: f64,
    /// Largest |measured force| (N).
    pub force_max_abs: f64,
    /// `force_rms` over its value at the reference temperature (a fraction), when the
    /// reference temperature is among the rows.
    pub relative_to_reference: Option<f64>,
}

/// Fig 5.17: validation set 1 (A = 0.008 m, 3 V) at several surface temperatures.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fig517 {
    /// One row per temperature.
    pub rows: Vec<RigForceAtTemperature>,
    /// The figure: (a) force history, (b) zoom, (c) force–displacement and (d)
    /// force–velocity loops over the last cycle.
    #[serde(skip)]
    pub svg: String,
}

/// A drawing error as text.
fn e<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

fn plot_err(figure: &str) -> impl Fn(String) -> Error + '_ {
    move |e| Error::data(figure, format!("drawing failed: {e}"))
}

fn padded(s: &SignalSummary, unit_scale: f64) -> std::ops::Range<f64> {
    let (lo, hi) = (s.min * unit_scale, s.max * unit_scale);
    let pad = 0.05 * (hi - lo).max(1e-9);
    (lo - pad)..(hi + pad)
}

/// Fig 5.4: runs the Table 5.1 program on the rig and draws x (mm), v (V) and F (N) over
/// the 50 s.
///
/// # Errors
/// An invalid rig config; [`Error::Data`] if drawing fails.
pub fn fig_5_4(cfg: &RigFiguresConfig) -> Result<Fig54> {
    let program = Program::table_5_1(cfg.seed)?;
    let rec = Rig::new(cfg.rig)?.run(&program)?;
    let (x, v, force) =
        (SignalSummary::of(&rec.x), SignalSummary::of(&rec.voltage), SignalSummary::of(&rec.force));
    let mut svg = String::new();
    draw_5_4(&mut svg, &rec, &x, &v, &force).map_err(plot_err("fig-5.4"))?;
    Ok(Fig54 { samples: rec.len(), x, v, force, svg })
}

fn draw_5_4(
    svg: &mut String,
    rec: &RigRecord,
    x: &SignalSummary,
    v: &SignalSummary,
    f: &SignalSummary,
) -> std::result::Result<(), String> {
    let root = SVGBackend::with_string(svg, (1000, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let panels = root.split_evenly((3, 1));
    let t_end = rec.time(rec.len().saturating_sub(1));
    let mm: Vec<f64> = rec.x.iter().map(|x| 1e3 * x).collect();
    type RigSeries<'a> = (&'a str, &'a str, Vec<(f64, f64)>, std::ops::Range<f64>);
    let series: [RigSeries; 3] = [
        ("(a) Displacement", "x (mm)", envelope(&rec.times(), &mm, 1000), padded(x, 1e3)),
        ("(b) Input voltage", "v (V)", envelope(&rec.times(), &rec.voltage, 1000), padded(v, 1.0)),
        ("(c) Damping force", "F (N)", envelope(&rec.times(), &rec.force, 1000), padded(f, 1.0)),
    ];
    for (area, (title, label, pts, yr)) in panels.iter().zip(series) {
        let mut chart = ChartBuilder::on(area)
            .caption(format!("Fig 5.4 {title} (virtual rig, Table 5.1)"), ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, yr)
            .map_err(e)?;
        chart.configure_mesh().x_desc("t (s)").y_desc(label).draw().map_err(e)?;
        chart.draw_series(LineSeries::new(pts, &BLUE)).map_err(e)?;
    }
    root.present().map_err(e)
}

/// The line colour of the `i`-th temperature (blue for the coldest … red for the hottest).
fn colour(i: usize) -> RGBColor {
    [RGBColor(0, 90, 200), BLACK, RGBColor(230, 140, 0), RGBColor(200, 0, 0), RGBColor(0, 150, 0)][i % 5]
}

/// Fig 5.17: validation set 1 on the rig at each temperature; the force history, a zoom on
/// one peak, and the force–displacement and force–velocity loops of the last cycle
/// (1.5–2 s; the velocity is the rig's true head velocity).
///
/// # Errors
/// An invalid rig config or temperature; [`Error::Data`] if drawing fails.
pub fn fig_5_17(cfg: &RigFiguresConfig) -> Result<Fig517> {
    let program = Program::validation(1, cfg.seed)?;
    let mut records = Vec::with_capacity(cfg.temperatures.len());
    for &t in &cfg.temperatures {
        records.push((t, Rig::new(cfg.rig.at_temperature(t))?.run(&program)?));
    }
    let law = cfg.rig.temperature_law;
    let reference = records.iter().find(|(t, _)| *t == law.reference).map(|(_, r)| rms(&r.force));
    let rows = records
        .iter()
        .map(|(t, r)| RigForceAtTemperature {
            temperature: *t,
            factor: law.factor(*t),
            force_rms: rms(&r.force),
            force_max_abs: max_abs(&r.force),
            relative_to_reference: reference.map(|f0| rms(&r.force) / f0),
        })
        .collect();
    let mut svg = String::new();
    draw_5_17(&mut svg, &records).map_err(plot_err("fig-5.17"))?;
    Ok(Fig517 { rows, svg })
}

fn draw_5_17(svg: &mut String, records: &[(f64, RigRecord)]) -> std::result::Result<(), String> {
    let root = SVGBackend::with_string(svg, (1100, 850)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let panels = root.split_evenly((2, 2));
    let fmax = records.iter().map(|(_, r)| max_abs(&r.force)).fold(1.0, f64::max) * 1.08;
    let empty = RigTruth::default();
    let last_cycle = |r: &RigRecord| r.times().iter().position(|&t| t >= 1.5).unwrap_or(0);
    let xmax = records.iter().map(|(_, r)| max_abs(&r.x)).fold(1e-6, f64::max) * 1e3 * 1.1;
    let vmax = records
        .iter()
        .map(|(_, r)| max_abs(&r.truth.as_ref().unwrap_or(&empty).velocity))
        .fold(1e-6, f64::max)
        * 1.1;
    // Zoom: 60 ms around the largest |force| at the first temperature.
    let tz = records
        .first()
        .map(|(_, r)| {
            let k = (0..r.len()).max_by(|&a, &b| r.force[a].abs().total_cmp(&r.force[b].abs())).unwrap_or(0);
            r.time(k)
        })
        .unwrap_or(0.0);
    let (z0, z1) = ((tz - 0.03).max(0.0), tz + 0.03);
    let zoom_f: Vec<f64> = records
        .iter()
        .flat_map(|(_, r)| (0..r.len()).filter(|&k| (z0..=z1).contains(&r.time(k))).map(|k| r.force[k]))
        .collect();
    let zs = SignalSummary::of(&zoom_f);

    type LoopPanel<'a> = (&'a str, &'a str, &'a str, std::ops::Range<f64>, std::ops::Range<f64>);
    let specs: [LoopPanel; 4] = [
        ("(a) Force history, validation set 1", "t (s)", "F (N)", 0.0..2.0, -fmax..fmax),
        ("(b) Zoomed area", "t (s)", "F (N)", z0..z1, padded(&zs, 1.0)),
        ("(c) Force-displacement, last cycle", "x (mm)", "F (N)", -xmax..xmax, -fmax..fmax),
        ("(d) Force-velocity, last cycle", "velocity (m/s)", "F (N)", -vmax..vmax, -fmax..fmax),
    ];
    for (p, (area, (title, xl, yl, xr, yr))) in panels.iter().zip(specs).enumerate() {
        let mut chart = ChartBuilder::on(area)
            .caption(format!("Fig 5.17 {title}"), ("sans-serif", 15))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(60)
            .build_cartesian_2d(xr, yr)
            .map_err(e)?;
        chart.configure_mesh().x_desc(xl).y_desc(yl).draw().map_err(e)?;
        for (i, (temp, r)) in records.iter().enumerate() {
            let truth = r.truth.as_ref().unwrap_or(&empty);
            let k0 = last_cycle(r);
            let pts: Vec<(f64, f64)> = match p {
                0 => r.times().iter().zip(&r.force).map(|(a, b)| (*a, *b)).collect(),
                1 => r
                    .times()
                    .iter()
                    .zip(&r.force)
                    .filter(|(t, _)| **t >= z0 && **t <= z1)
                    .map(|(a, b)| (*a, *b))
                    .collect(),
                2 => r.x[k0..].iter().zip(&r.force[k0..]).map(|(x, f)| (1e3 * x, *f)).collect(),
                _ => truth
                    .velocity
                    .get(k0..)
                    .unwrap_or(&[])
                    .iter()
                    .zip(&r.force[k0..])
                    .map(|(v, f)| (*v, *f))
                    .collect(),
            };
            let c = colour(i);
            let s = chart.draw_series(LineSeries::new(pts, &c)).map_err(e)?;
            if p == 0 {
                s.label(format!("{temp} °C"))
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
            }
        }
        if p == 0 {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(e)?;
        }
    }
    root.present().map_err(e)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn fig_5_17_force_falls_with_temperature_and_draws() {
        let f = fig_5_17(&RigFiguresConfig::default()).unwrap();
        assert_eq!(f.rows.len(), 4);
        assert!(f.rows.windows(2).all(|w| w[1].force_rms < w[0].force_rms), "{:?}", f.rows);
        assert_eq!(f.rows[1].relative_to_reference, Some(1.0));
        assert!(f.svg.starts_with("<svg") && f.svg.contains("polyline") && f.svg.contains("60 °C"));
    }

    #[test]
    fn fig_5_4_summarises_the_training_record() {
        let f = fig_5_4(&RigFiguresConfig::default()).unwrap();
        assert_eq!(f.samples, 50_000);
        assert!(f.x.max <= 0.02 + 1e-5 && f.x.min >= -0.02 - 1e-5);
        assert!(f.v.min >= 0.0 && f.v.max <= 5.0);
        assert!(f.svg.starts_with("<svg") && f.svg.len() < 1_000_000, "{} bytes", f.svg.len());
    }
}
