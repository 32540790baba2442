//! `mrdamp.simulate` and `mrdamp.road`: `mrdamp simulate`'s settings, resolved by the same
//! function as the CLI's flags (`mrdamp_scenario::resolve`).

use std::path::{Path, PathBuf};

use mrdamp_core::Road;
use mrdamp_scenario::{SimulateArgs, resolve, resolve_road};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{array, error, to_py};

/// The shipped inverse network of the repository this module was built from: the default of
/// `network`, as of `mrdamp simulate --network`.
pub fn shipped_network() -> PathBuf {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = crate_dir.parent().and_then(Path::parent).unwrap_or(crate_dir);
    root.join("fixtures/networks/inverse-rnn.json")
}

/// The files a run reads, for telling a missing file (`OSError`) from bad content.
fn files_of(a: &SimulateArgs) -> Vec<PathBuf> {
    let mut files = Vec::new();
    if let Some(path) = a.road.strip_prefix("csv:") {
        files.push(PathBuf::from(path));
    }
    if let Some(p) = &a.damper_params {
        files.push(p.clone());
    }
    let uses_network = |s: &str| s.ends_with("+inverse-rnn");
    if uses_network(&a.suspension) || a.base.as_deref().is_some_and(uses_network) {
        files.push(a.network.clone().unwrap_or_else(shipped_network));
    }
    files
}

/// Runs one closed loop with `mrdamp simulate`'s settings (same names, same defaults) and
/// returns `{"scenario": …, "metrics": …, "signals": {"t": ndarray, …}}`; `scenario` and
/// `metrics` equal `mrdamp simulate --format json`'s. The GIL is released while it runs.
#[pyfunction]
#[pyo3(signature = (
    *, plant, road, suspension, speed=None, seed=1, duration=None, dt=1e-3, substeps=10,
    base=None, damper_params=None, network=None, signals=true
))]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    plant: String,
    road: String,
    suspension: String,
    speed: Option<f64>,
    seed: u64,
    duration: Option<f64>,
    dt: f64,
    substeps: usize,
    base: Option<String>,
    damper_params: Option<PathBuf>,
    network: Option<PathBuf>,
    signals: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let args = SimulateArgs {
        plant,
        road,
        speed,
        seed,
        suspension,
        base,
        network,
        duration,
        dt,
        substeps,
        damper_params,
    };
    let outcome = py.detach(|| {
        let scenario = resolve(&args, &shipped_network())?;
        mrdamp_scenario::run(&scenario)
    });
    let files = files_of(&args);
    let result = outcome.map_err(|e| error(e, &files.iter().map(PathBuf::as_path).collect::<Vec<_>>()))?;
    let out = PyDict::new(py);
    out.set_item("scenario", to_py(py, &result.scenario)?)?;
    out.set_item("metrics", to_py(py, &result.metrics)?)?;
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

/// A road of `mrdamp simulate --road` (with `speed`, `seed`, `duration` as there) sampled
/// every `dt` s: `{"spec": …, "t", "displacement", "velocity", "acceleration": ndarray}` in
/// s, m, m/s, m/s².
#[pyfunction]
#[pyo3(signature = (road, *, speed=None, seed=1, duration=None, dt=1e-3))]
pub fn road<'py>(
    py: Python<'py>,
    road: String,
    speed: Option<f64>,
    seed: u64,
    duration: Option<f64>,
    dt: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let args =
        SimulateArgs { road, speed, seed, duration, dt, ..SimulateArgs::new("quarter-car", "", "passive") };
    let files = files_of(&args);
    let files: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    let sampled = py.detach(|| -> Result<_, mrdamp_core::Error> {
        mrdamp_core::ensure_positive("--dt", dt, "s")?;
        let (spec, duration) = resolve_road(&args)?;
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
