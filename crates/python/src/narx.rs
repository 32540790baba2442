//! NARX networks (thesis sections 5.4–5.5) from network files, run over arrays.

use std::path::PathBuf;

use mrdamp_nn::{Feedback, Narx};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::convert::{array, error, to_py, vector};

/// A NARX network read from a network file (`fixtures/networks/*.json`, or one written by
/// `mrdamp train`). Inputs and outputs are in physical units: a direct network maps voltage
/// (V) and displacement (m) to force (N), an inverse one force (N) and displacement (m) to
/// voltage (V).
#[pyclass(name = "NarxNetwork", module = "mrdamp", frozen)]
pub struct NarxNetwork {
    narx: Narx,
}

fn check(e0: &[f64], x: &[f64]) -> PyResult<()> {
    if e0.len() != x.len() {
        return Err(PyValueError::new_err(format!(
            "record lengths = {}, {}: must be equal (samples)",
            e0.len(),
            x.len()
        )));
    }
    Ok(())
}

#[pymethods]
impl NarxNetwork {
    /// Reads and validates the network file at `path` (OSError when it cannot be read).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        let narx = Narx::load(&path).map_err(|e| error(e, &[&path]))?;
        narx.validate().map_err(|e| error(e, &[]))?;
        Ok(Self { narx })
    }

    /// The network `name` shipped inside the package (one of `SHIPPED_NETWORKS`, e.g.
    /// `inverse-rnn`, the default network of `simulate`).
    #[staticmethod]
    fn shipped(name: &str) -> PyResult<Self> {
        let net = mrdamp_scenario::ShippedNetwork::named(name).ok_or_else(|| {
            let names: Vec<&str> = mrdamp_scenario::shipped::NETWORKS.iter().map(|n| n.name).collect();
            PyValueError::new_err(format!("name = {name}: must be one of {}", names.join(", ")))
        })?;
        let narx = Narx::from_json(&net.label(), net.json).map_err(|e| error(e, &[]))?;
        Ok(Self { narx })
    }

    /// The structure: direction, feedback, taps, hidden layers, sample interval.
    #[getter]
    fn spec<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.narx.spec)
    }

    /// The sample interval (s) it was trained at.
    #[getter]
    fn dt(&self) -> f64 {
        self.narx.spec.dt
    }

    /// True for a recurrent (parallel, free-running) network, false for a series-parallel one.
    #[getter]
    fn recurrent(&self) -> bool {
        self.narx.spec.feedback == Feedback::Parallel
    }

    /// Free-run prediction: `out[0]` is the initial condition (the training mean) and
    /// `out[k+1]` the prediction from `(e0[k], x[k])` and the network's own past outputs.
    fn free_run<'py>(
        &self,
        py: Python<'py>,
        e0: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (e0, x) = (vector("e0", e0)?, vector("x", x)?);
        check(&e0, &x)?;
        let out = py.detach(|| self.narx.free_run(&e0, &x)).map_err(|e| error(e, &[]))?;
        Ok(array(py, out))
    }

    /// One-step-ahead prediction with the measured outputs `y` in the output taps.
    fn one_step<'py>(
        &self,
        py: Python<'py>,
        e0: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
        y: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (e0, x, y) = (vector("e0", e0)?, vector("x", x)?, vector("y", y)?);
        check(&e0, &x)?;
        let out = py.detach(|| self.narx.one_step(&e0, &x, &y)).map_err(|e| error(e, &[]))?;
        Ok(array(py, out))
    }

    /// The network's own mode of use: one-step (needs `y`) for a series-parallel network,
    /// free-run for a recurrent one.
    #[pyo3(signature = (e0, x, y=None))]
    fn predict<'py>(
        &self,
        py: Python<'py>,
        e0: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
        y: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        match (self.narx.spec.feedback, y) {
            (Feedback::Parallel, _) => self.free_run(py, e0, x),
            (Feedback::SeriesParallel, Some(y)) => self.one_step(py, e0, x, y),
            (Feedback::SeriesParallel, None) => {
                Err(PyValueError::new_err("y: a series-parallel network needs the measured outputs"))
            }
        }
    }

    /// The network file's JSON text.
    fn to_json(&self) -> PyResult<String> {
        self.narx.to_json().map_err(|e| error(e, &[]))
    }

    fn __repr__(&self) -> String {
        let s = &self.narx.spec;
        format!(
            "NarxNetwork({:?}, {:?}, taps {}/{}, hidden {:?}, dt {} s)",
            s.direction, s.feedback, s.exogenous_taps, s.output_taps, s.hidden, s.dt
        )
    }
}

/// Reads the network file at `path` (see `NarxNetwork`).
#[pyfunction]
pub fn load_network(path: PathBuf) -> PyResult<NarxNetwork> {
    NarxNetwork::load(path)
}

/// The network `name` shipped inside the package (see `NarxNetwork.shipped`).
#[pyfunction]
pub fn shipped_network(name: &str) -> PyResult<NarxNetwork> {
    NarxNetwork::shipped(name)
}
