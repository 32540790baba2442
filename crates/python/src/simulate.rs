//! `mrdamp.simulate` and `mrdamp.road`: `mrdamp simulate`'s settings as the keywords of a
//! `mrdamp_scenario::ScenarioPatch`, resolved by the same functions as the CLI's flags
//! (`mrdamp_scenario::resolve`, onto a base scenario with `Scenario::apply`), so that both
//! take the same settings and defaults and fail for the same reasons, each naming the setting
//! in its own words (`smc_m0` here, `--smc-m0` there).

use std::path::{Path, PathBuf};

use mrdamp_core::{Error, Road};
use mrdamp_road::RoadName;
use mrdamp_scenario::setting_names::{FrontEnd, in_words, parse};
use mrdamp_scenario::{
    PlantKind, Scenario, ScenarioPatch, SlidingModePatch, Suspension, read_scenario, resolve, resolve_road,
    scenario_from_toml,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{array, error, py_to_json_text, to_py};

/// The files a run reads, for telling a missing file (`OSError`) from bad content.
fn files_of(a: &ScenarioPatch, scenario: Option<&Path>) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = scenario.map(Path::to_path_buf).into_iter().collect();
    if let Some(RoadName::Csv(path)) = &a.road {
        files.push(path.clone());
    }
    files.extend(
        a.damper_params
            .iter()
            .chain(&a.vehicle_params)
            .chain(&a.controller_params)
            .chain(&a.network)
            .cloned(),
    );
    files
}

/// The keyword `path`'s text parsed into its type (a plant, road or suspension), a bad one
/// a `ValueError` naming the keyword.
fn setting<T: std::str::FromStr<Err = Error>>(path: &str, text: Option<String>) -> PyResult<Option<T>> {
    text.map(|t| parse(path, &t)).transpose().map_err(|e| error(in_words(e, FrontEnd::Python), &[]))
}

/// The base scenario of `scenario=`: a scenario file's path (TOML or JSON), or a dict (the
/// `scenario` of an earlier result).
fn base_of(scenario: Option<&Bound<'_, PyAny>>) -> PyResult<(Option<Scenario>, Option<PathBuf>)> {
    let Some(obj) = scenario.filter(|s| !s.is_none()) else { return Ok((None, None)) };
    if obj.cast::<PyDict>().is_ok() {
        let text = py_to_json_text(obj)?;
        let base = scenario_from_toml("scenario", &text).map_err(|e| error(e, &[]))?;
        return Ok((Some(base), None));
    }
    let path: PathBuf = obj.extract().map_err(|_| {
        pyo3::exceptions::PyValueError::new_err("scenario: must be None, a scenario file's path, or a dict")
    })?;
    let base = read_scenario(&path).map_err(|e| error(e, &[&path]))?;
    Ok((Some(base), Some(path)))
}

/// Runs one closed loop with `mrdamp simulate`'s settings (same names, same defaults) and
/// returns `{"scenario", "metrics", "comfort", "signals": {"t": ndarray, …}}`; `scenario`,
/// `metrics` and `comfort` equal `mrdamp simulate --format json`'s. The GIL is released
/// while it runs.
#[pyfunction]
#[pyo3(signature = (
    *, plant=None, road=None, suspension=None, speed=None, seed=None, duration=None, dt=None,
    substeps=None, base=None, damper_params=None, network=None, vehicle_params=None,
    controller_params=None,
    smc_lambda=None, smc_mu=None, smc_phi=None, smc_boundary=None, smc_c_ref=None,
    smc_k_ref=None, smc_m0=None, smc_m_ref=None, scenario=None, signals=true
))]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    plant: Option<String>,
    road: Option<String>,
    suspension: Option<String>,
    speed: Option<f64>,
    seed: Option<u64>,
    duration: Option<f64>,
    dt: Option<f64>,
    substeps: Option<usize>,
    base: Option<String>,
    damper_params: Option<PathBuf>,
    network: Option<PathBuf>,
    vehicle_params: Option<PathBuf>,
    controller_params: Option<PathBuf>,
    smc_lambda: Option<f64>,
    smc_mu: Option<f64>,
    smc_phi: Option<f64>,
    smc_boundary: Option<f64>,
    smc_c_ref: Option<f64>,
    smc_k_ref: Option<f64>,
    smc_m0: Option<f64>,
    smc_m_ref: Option<f64>,
    scenario: Option<&Bound<'py, PyAny>>,
    signals: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let sliding_mode = SlidingModePatch {
        lambda: smc_lambda,
        mu: smc_mu,
        phi: smc_phi,
        boundary: smc_boundary,
        c_ref: smc_c_ref,
        k_ref: smc_k_ref,
        m_0: smc_m0,
        m_ref: smc_m_ref,
    };
    let args = ScenarioPatch {
        plant: setting::<PlantKind>("plant", plant)?,
        road: setting::<RoadName>("road", road)?,
        speed,
        seed,
        suspension: setting::<Suspension>("suspension", suspension)?,
        base: setting::<Suspension>("base", base)?,
        network,
        duration,
        dt,
        substeps,
        damper_params,
        sliding_mode,
        vehicle_params,
        controller_params,
    };
    let (base_scenario, base_file) = base_of(scenario)?;
    let outcome = py.detach(|| {
        let resolved = match &base_scenario {
            Some(b) => b.apply(&args),
            None => resolve(&args),
        }
        .and_then(Scenario::validate)
        .map_err(|e| in_words(e, FrontEnd::Python))?;
        let result = mrdamp_scenario::run(&resolved).map_err(|e| in_words(e, FrontEnd::Python))?;
        let comfort = result.comfort();
        Ok::<_, Error>((result, comfort))
    });
    let files = files_of(&args, base_file.as_deref());
    let (result, comfort) =
        outcome.map_err(|e| error(e, &files.iter().map(PathBuf::as_path).collect::<Vec<_>>()))?;
    let out = PyDict::new(py);
    out.set_item("scenario", to_py(py, &result.scenario)?)?;
    out.set_item("metrics", to_py(py, &result.metrics)?)?;
    out.set_item("comfort", to_py(py, &comfort)?)?;
    if signals {
        let wanted = |name: &str| name == "t" || result.signals.iter().any(|s| s == name);
        let columns = PyDict::new(py);
        let mut named: Vec<(String, Vec<f64>)> =
            result.record.into_columns().filter(|(n, _)| wanted(n)).collect();
        // `t` first, then the reported signals in their order.
        named.sort_by_key(|(n, _)| result.signals.iter().position(|s| s == n).map_or(0, |i| i + 1));
        for (name, values) in named {
            columns.set_item(name, array(py, values))?;
        }
        out.set_item("signals", columns)?;
    }
    Ok(out)
}

/// The TOML text of a scenario (the `scenario` dict of a result), as `mrdamp simulate
/// --save-scenario` writes it; `simulate(scenario=PATH)` and `mrdamp simulate --scenario`
/// rerun it.
#[pyfunction]
pub fn scenario_toml(scenario: &Bound<'_, PyAny>) -> PyResult<String> {
    let text = py_to_json_text(scenario)?;
    let s = scenario_from_toml("scenario", &text).map_err(|e| error(e, &[]))?;
    mrdamp_scenario::scenario_to_toml(&s).map_err(|e| error(e, &[]))
}

/// A road of `mrdamp simulate --road` (with `speed`, `seed`, `duration` as there; ISO 8608
/// roads as `iso8608:CLASS` or `iso8608:gd=G,w=W[,…]`) sampled every `dt` s: `{"spec": …,
/// "t", "displacement", "velocity", "acceleration": ndarray}` in s, m, m/s, m/s².
#[pyfunction]
#[pyo3(signature = (road, *, speed=None, seed=None, duration=None, dt=1e-3))]
pub fn road<'py>(
    py: Python<'py>,
    road: String,
    speed: Option<f64>,
    seed: Option<u64>,
    duration: Option<f64>,
    dt: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let args = ScenarioPatch {
        plant: Some(PlantKind::QuarterCar),
        road: setting::<RoadName>("road", Some(road))?,
        suspension: Some(Suspension::Passive),
        speed,
        seed,
        duration,
        dt: Some(dt),
        ..ScenarioPatch::default()
    };
    let files = files_of(&args, None);
    let files: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    let sampled = py.detach(|| -> Result<_, Error> {
        mrdamp_core::ensure_positive("dt", dt, "s")?;
        let (spec, duration) = resolve_road(&args).map_err(|e| in_words(e, FrontEnd::Python))?;
        let built = spec.build(dt)?;
        let samples = (duration / dt).round() as usize + 1;
        let mut columns = [(); 4].map(|_| Vec::with_capacity(samples));
        for k in 0..samples {
            let t = k as f64 * dt;
            let e = built.excitation(t);
            for (c, v) in columns.iter_mut().zip([t, e.displacement, e.velocity, e.acceleration]) {
                c.push(v);
            }
        }
        Ok((spec, columns))
    });
    let (spec, columns) = sampled.map_err(|e| error(e, &files))?;
    let out = PyDict::new(py);
    out.set_item("spec", to_py(py, &spec)?)?;
    for (name, values) in ["t", "displacement", "velocity", "acceleration"].into_iter().zip(columns) {
        out.set_item(name, array(py, values))?;
    }
    Ok(out)
}
