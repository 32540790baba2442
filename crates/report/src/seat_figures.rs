//! The seat study's figures as SVG (Fig 7.9 bump, Fig 7.10 random road), drawn with the
//! helpers of [`crate::vehicle_figures`].

use mrdamp_core::Error;
use mrdamp_experiments::seat::{COMBINATIONS, SeatConfig};
use mrdamp_road::{BumpParams, RoadSpec};
use mrdamp_scenario::{PlantKind, Scenario, run};
use mrdamp_sim::{Record, SimConfig};

use crate::vehicle_figures::{
    Panel, Run, SPECTRUM_BAND, colour, column, is_controlled, label, span, spectrum, stack,
};

/// The random road's speed of the seat study (m/s), as `mrdamp_experiments::seat::random_rows`.
const SEAT_RANDOM_SPEED: f64 = 20.0;

/// The four seat combinations on `road` for `duration` s, as `mrdamp_experiments::seat` runs them.
fn seat_runs(cfg: &SeatConfig, road: RoadSpec, duration: f64) -> Result<Vec<Run<'static>>, Error> {
    let sim = SimConfig { duration, ..cfg.sim };
    COMBINATIONS
        .iter()
        .enumerate()
        .map(|(i, (key, vehicle, seat))| {
            let scenario = Scenario::new(PlantKind::Seat, road.clone(), *seat, Some(*vehicle), sim)
                .with_network(cfg.network.clone());
            Ok(Run { label: label(key), colour: colour(i), record: run(&scenario)?.record })
        })
        .collect()
}

/// The seat's base (body) displacement of a seat run: `seat_displacement − seat_travel` (m).
fn body_displacement(r: &Record) -> Result<Vec<f64>, Error> {
    let (x_s, travel) = (column(r, "seat_displacement")?, column(r, "seat_travel")?);
    Ok(x_s.iter().zip(travel).map(|(s, d)| s - d).collect())
}

/// One run per distinct vehicle suspension of [`COMBINATIONS`]: `(index, legend label)`.
fn base_runs() -> Vec<(usize, &'static str)> {
    let mut out: Vec<(usize, &'static str)> = Vec::new();
    for (i, (_, v, _)) in COMBINATIONS.iter().enumerate() {
        if !out.iter().any(|(j, _)| COMBINATIONS[*j].1 == *v) {
            out.push((i, if is_controlled(*v) { "controlled vehicle" } else { "passive vehicle" }));
        }
    }
    out
}

const SEAT_SIGNALS: [(&str, &str, &str); 2] =
    [("seat_travel", "seat travel", "travel (m)"), ("seat_acceleration", "seat acceleration", "a_s (m/s²)")];

/// Fig 7.9: the seat on the bump at V₀ (`cfg.bump_duration` s).
///
/// # Errors
/// As [`crate::figures::figures`].
pub fn fig_7_9_svg(cfg: &SeatConfig) -> Result<String, Error> {
    let runs = seat_runs(cfg, RoadSpec::Bump { speed: BumpParams::THESIS_SPEED }, cfg.bump_duration)?;
    let window = span(&runs[0].record)?;
    let mut body = Vec::new();
    for (i, name) in base_runs() {
        let r = &runs[i];
        body.push((r.history(&body_displacement(&r.record)?, &window)?, r.colour, name));
    }
    let mut panels = vec![Panel {
        caption: "Fig 7.9 (a) body displacement (seat base), bump at V0".to_string(),
        axes: ("t (s)", "x_b (m)"),
        x: window.clone(),
        lines: body,
    }];
    for ((name, caption, unit), letter) in SEAT_SIGNALS.iter().zip('b'..) {
        let lines = runs.iter().map(|r| r.line(name, &window)).collect::<Result<Vec<_>, Error>>()?;
        panels.push(Panel {
            caption: format!("Fig 7.9 ({letter}) {caption}"),
            axes: ("t (s)", unit),
            x: window.clone(),
            lines,
        });
    }
    stack("fig-7.9", panels)
}

/// Fig 7.10: the seat on the random road (first seed of `cfg.random_seeds`, 20 m/s,
/// `cfg.random_duration` s), FFT magnitudes over [`SPECTRUM_BAND`].
///
/// # Errors
/// As [`crate::vehicle_figures::fig_6_9_svg`].
pub fn fig_7_10_svg(cfg: &SeatConfig) -> Result<String, Error> {
    let seed = *cfg
        .random_seeds
        .first()
        .ok_or_else(|| Error::invalid("random_seeds", "[]", "must hold at least one seed"))?;
    let road = RoadSpec::Random { seed, speed: SEAT_RANDOM_SPEED, duration: cfg.random_duration };
    let runs = seat_runs(cfg, road, cfg.random_duration)?;
    let mut body = Vec::new();
    for (i, name) in base_runs() {
        let r = &runs[i];
        body.push((spectrum(&body_displacement(&r.record)?, r.record.dt)?, r.colour, name));
    }
    let band = SPECTRUM_BAND.0..SPECTRUM_BAND.1;
    let mut panels = vec![Panel {
        caption: format!("Fig 7.10 (a) FFT magnitude of body displacement, random road (seed {seed})"),
        axes: ("f (Hz)", "x_b (m)"),
        x: band.clone(),
        lines: body,
    }];
    for ((name, caption, unit), letter) in SEAT_SIGNALS.iter().zip('b'..) {
        let lines = runs.iter().map(|r| r.spectrum_line(name)).collect::<Result<Vec<_>, Error>>()?;
        panels.push(Panel {
            caption: format!("Fig 7.10 ({letter}) FFT magnitude of {caption}"),
            axes: ("f (Hz)", unit),
            x: band.clone(),
            lines,
        });
    }
    stack("fig-7.10", panels)
}
