//! Damper models over arrays: `damper_force`, and identification (`identify`, `evaluate`)
//! from arrays, with the settings of `mrdamp identify` and `mrdamp evaluate`.

use mrdamp_identify::{FitConfig, ModelKind, Substeps, replay_model};
use mrdamp_records::{DamperRecord, Motion};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{array, damper_model, error, to_py, vector, vector_or_scalar};

/// A record from arrays, as `mrdamp identify --data` reads one (`motion` hermite or linear).
#[allow(clippy::too_many_arguments)]
fn record(
    x: &Bound<'_, PyAny>,
    xdot: Option<&Bound<'_, PyAny>>,
    voltage: &Bound<'_, PyAny>,
    force: Option<&Bound<'_, PyAny>>,
    dt: f64,
    t0: f64,
    motion: &str,
) -> PyResult<DamperRecord> {
    let motion: Motion = motion.parse().map_err(|e| error(e, &[]))?;
    let x = vector("x", x)?;
    let n = x.len();
    let xdot = xdot.filter(|v| !v.is_none()).map(|v| vector("xdot", v)).transpose()?;
    let voltage = vector_or_scalar("voltage", voltage, n)?;
    let force = match force {
        Some(f) => vector("force", f)?,
        None => vec![0.0; n],
    };
    let rec = match motion {
        Motion::Hermite => DamperRecord::new(dt, t0, x, xdot, voltage, force),
        Motion::Linear => DamperRecord::from_ramps(dt, t0, x, voltage, force),
    };
    rec.map_err(|e| error(e, &[]))
}

/// The force (N) of a damper model driven along the displacement `x` (m) and velocity `xdot`
/// (m/s) sampled every `dt` s, with the command `voltage` (V, an array or a number) held
/// over each interval, from rest, integrated with `substeps` RK4 steps per sample. `model`
/// names the model (`modified-bouc-wen`, `bouc-wen`, `bingham`) and its preset; `params`
/// replaces the preset (a parameter file's path, a dict of some parameter values, or a whole
/// parameter file's dict).
#[pyfunction]
#[pyo3(signature = (model, x, xdot, voltage, dt, params=None, *, substeps=10))]
#[allow(clippy::too_many_arguments)]
pub fn damper_force<'py>(
    py: Python<'py>,
    model: Option<&str>,
    x: &Bound<'py, PyAny>,
    xdot: &Bound<'py, PyAny>,
    voltage: &Bound<'py, PyAny>,
    dt: f64,
    params: Option<&Bound<'py, PyAny>>,
    substeps: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let m = damper_model(model, params)?;
    let rec = record(x, Some(xdot), voltage, None, dt, 0.0, "hermite")?;
    if substeps == 0 {
        return Err(PyValueError::new_err("--substeps = 0: must be >= 1"));
    }
    let force = py.detach(|| replay_model(&m, &rec, Substeps::Fixed(substeps)));
    Ok(array(py, force.map_err(|e| error(e, &[]))?.0))
}

/// The settings of `mrdamp identify` whose errors name their flag.
/// Fits `model` to the record `(x, voltage, force)` sampled every `dt` s, as `mrdamp
/// identify` does (same settings, same defaults), and returns the fit as the dict of its
/// `--out` file (a parameter file: pass it as `params=` to `evaluate` or `damper_force`).
/// Without `xdot` the velocity is differentiated from `x`. The GIL is released while it runs.
#[pyfunction]
#[pyo3(signature = (
    model, x, voltage, force, dt, *, xdot=None, t0=0.0, holdout=0.2, seed=1, warmup=0.0,
    motion="hermite", a_gauge=58.0, fit_n=false, generations=100, population=48
))]
#[allow(clippy::too_many_arguments)]
pub fn identify<'py>(
    py: Python<'py>,
    model: &str,
    x: &Bound<'py, PyAny>,
    voltage: &Bound<'py, PyAny>,
    force: &Bound<'py, PyAny>,
    dt: f64,
    xdot: Option<&Bound<'py, PyAny>>,
    t0: f64,
    holdout: f64,
    seed: u64,
    warmup: f64,
    motion: &str,
    a_gauge: f64,
    fit_n: bool,
    generations: usize,
    population: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let kind: ModelKind = model.parse().map_err(|e| error(e, &[]))?;
    let rec = record(x, xdot, voltage, Some(force), dt, t0, motion)?;
    let mut cfg = FitConfig::new(kind);
    cfg.holdout = holdout;
    cfg.seed = seed;
    cfg.warmup = warmup;
    cfg.a_gauge = a_gauge;
    cfg.fit_n = fit_n;
    cfg.de.generations = generations;
    cfg.de.population = population;
    let fit = py.detach(|| mrdamp_identify::identify(&rec, &cfg)).map_err(|e| {
        let e = match e {
            mrdamp_core::Error::InvalidParameter { field, value, expected } if field == "de.population" => {
                mrdamp_core::Error::InvalidParameter { field: "population".into(), value, expected }
            }
            other => other,
        };
        error(e, &[])
    })?;
    to_py(py, &fit)
}

/// The NRMSE of a model's force against the record's over the samples after `warmup` s, as
/// `mrdamp evaluate`: `{"nrmse": float, "samples": int, "data_quality": {…}}`, saturated
/// samples left out unless `keep_saturated`. `model`/`params` as in `damper_force` (e.g.
/// `params=identify(…)`).
#[pyfunction]
#[pyo3(signature = (model, x, voltage, force, dt, params=None, *, xdot=None, t0=0.0, warmup=0.0, motion="hermite", keep_saturated=false))]
#[allow(clippy::too_many_arguments)]
pub fn evaluate<'py>(
    py: Python<'py>,
    model: Option<&str>,
    x: &Bound<'py, PyAny>,
    voltage: &Bound<'py, PyAny>,
    force: &Bound<'py, PyAny>,
    dt: f64,
    params: Option<&Bound<'py, PyAny>>,
    xdot: Option<&Bound<'py, PyAny>>,
    t0: f64,
    warmup: f64,
    motion: &str,
    keep_saturated: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let m = damper_model(model, params)?;
    let rec = record(x, xdot, voltage, Some(force), dt, t0, motion)?;
    let score = py
        .detach(|| mrdamp_identify::evaluate_scored(&m, &rec, warmup, keep_saturated))
        .map_err(|e| error(e, &[]))?;
    let out = PyDict::new(py);
    out.set_item("nrmse", score.nrmse)?;
    out.set_item("samples", score.samples)?;
    out.set_item("data_quality", to_py(py, &score.data_quality)?)?;
    Ok(out)
}
