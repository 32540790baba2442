//! ISO 2631-1 ride comfort over arrays (`mrdamp-comfort`), as `mrdamp comfort` computes it.

use mrdamp_comfort::{ComfortMetrics, Weighting, WeightingFilter};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{array, error, to_py, vector};

fn weighting_of(name: &str) -> PyResult<Weighting> {
    name.parse().map_err(|e: mrdamp_core::Error| match e {
        mrdamp_core::Error::InvalidParameter { value, expected, .. } => {
            error(mrdamp_core::Error::invalid("weighting", value, expected), &[])
        }
        other => error(other, &[]),
    })
}

/// ISO 2631-1 evaluation values of `acceleration` (m/s²) sampled every `dt` s under the
/// frequency `weighting` (`wk` vertical, `wd` horizontal, `wf` motion sickness): `{"a_w",
/// "vdv", "mtvv", "crest_factor", "rms"}` in m/s², m/s^1.75, m/s², -, m/s², as `mrdamp comfort
/// --format json`.
#[pyfunction]
#[pyo3(signature = (acceleration, dt, weighting="wk"))]
pub fn comfort<'py>(
    py: Python<'py>,
    acceleration: &Bound<'py, PyAny>,
    dt: f64,
    weighting: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let w = weighting_of(weighting)?;
    let a = vector("acceleration", acceleration)?;
    let m = py.detach(|| ComfortMetrics::of(&a, dt, w)).map_err(|e| error(e, &[]))?;
    to_py(py, &m)?.cast_into::<PyDict>().map_err(Into::into)
}

/// `acceleration` (m/s², sampled every `dt` s) through the ISO 2631-1 frequency weighting
/// `weighting` (the filter starts from rest at the first sample).
#[pyfunction]
#[pyo3(signature = (acceleration, dt, weighting="wk"))]
pub fn weighted<'py>(
    py: Python<'py>,
    acceleration: &Bound<'py, PyAny>,
    dt: f64,
    weighting: &str,
) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
    let w = weighting_of(weighting)?;
    let a = vector("acceleration", acceleration)?;
    let out = py.detach(|| WeightingFilter::new(w, dt).map(|f| f.apply(&a))).map_err(|e| error(e, &[]))?;
    Ok(array(py, out))
}
