//! Conversions at the Python edge: JSON values to Python objects, library errors to Python
//! exceptions, numpy arrays to vectors, and the damper model of a `model`/`params` pair.

use std::path::{Path, PathBuf};

use mrdamp_bouc_wen::ParametricModel;
use mrdamp_core::Error;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;

/// A JSON value as the Python object `json.loads` would give (dicts, lists, floats, ints).
pub fn json_to_py<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let items = items.iter().map(|v| json_to_py(py, v)).collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, json_to_py(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

/// A serialisable value as a Python object (through its JSON form).
pub fn to_py<'py, T: serde::Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    let json = serde_json::to_value(value).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    json_to_py(py, &json)
}

/// A Python object (a dict of numbers, strings, lists) as JSON text, through `json.dumps`.
pub fn py_to_json_text(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    obj.py().import("json")?.call_method1("dumps", (obj,))?.extract()
}

/// The Python exception of a library error, with its message: `OSError` (errno and file
/// name set, so `FileNotFoundError` for a missing file) when a file of `files` (the files the
/// call was given) cannot be opened, else `ValueError` for bad input or data and for a run
/// its settings made diverge, `RuntimeError` for any other divergence.
pub fn error(e: Error, files: &[&Path]) -> PyErr {
    match &e {
        Error::Unstable { .. } => PyValueError::new_err(e.to_string()),
        Error::Data { .. } | Error::InvalidParameter { .. } => {
            for f in files {
                if let Err(io) = std::fs::File::open(f) {
                    let errno = io.raw_os_error().unwrap_or(0);
                    return PyOSError::new_err((errno, e.to_string(), f.display().to_string()));
                }
            }
            PyValueError::new_err(e.to_string())
        }
        Error::Io { .. } => PyOSError::new_err(e.to_string()),
        _ => PyRuntimeError::new_err(e.to_string()),
    }
}

/// A 1-D float array (any numpy float array, list or tuple converted by numpy) as a vector.
pub fn vector(name: &str, array: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if let Ok(a) = array.extract::<PyReadonlyArray1<'_, f64>>() {
        return Ok(a.as_array().to_vec());
    }
    let np = array.py().import("numpy")?;
    let converted = np
        .call_method1("asarray", (array, "float64"))
        .map_err(|_| PyValueError::new_err(format!("{name}: must be a 1-D array of numbers")))?;
    let a: PyReadonlyArray1<'_, f64> = converted
        .extract()
        .map_err(|_| PyValueError::new_err(format!("{name}: must be a 1-D array of numbers")))?;
    Ok(a.as_array().to_vec())
}

/// A 1-D array, or a number repeated `len` times.
pub fn vector_or_scalar(name: &str, value: &Bound<'_, PyAny>, len: usize) -> PyResult<Vec<f64>> {
    match value.extract::<f64>() {
        Ok(v) => Ok(vec![v; len]),
        Err(_) => vector(name, value),
    }
}

/// A vector handed to numpy without a copy (the array owns the buffer).
pub fn array<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// The damper model of `model` (a name, for its preset) and `params`: `None` for the
/// preset, a path of a parameter file (`{"model", "parameters"}`), a dict of parameter values
/// that replace the preset's, or a whole parameter file's dict (e.g. what `identify` returns).
pub fn damper_model(model: Option<&str>, params: Option<&Bound<'_, PyAny>>) -> PyResult<ParametricModel> {
    let preset = |name: &str| {
        mrdamp_experiments::damper_test::preset(name).map_err(|e| PyValueError::new_err(e.to_string()))
    };
    let checked = |m: ParametricModel| match model {
        Some(name) if name != m.name() => Err(PyValueError::new_err(format!(
            "model = {name}: the parameters are of the {} model",
            m.name()
        ))),
        _ => Ok(m),
    };
    let Some(params) = params.filter(|p| !p.is_none()) else {
        return preset(model.unwrap_or(""));
    };
    if let Ok(dict) = params.cast::<PyDict>() {
        if dict.contains("model")? {
            let text = py_to_json_text(params)?;
            let m = ParametricModel::from_json_str(&text, "params").map_err(|e| error(e, &[]))?;
            return checked(m);
        }
        let base = preset(model.unwrap_or(""))?;
        let mut values: serde_json::Map<String, Value> =
            base.named().into_iter().map(|(k, v)| (k.to_string(), Value::from(v))).collect();
        for (k, v) in dict.iter() {
            let k: String = k.extract()?;
            if !values.contains_key(&k) {
                let names: Vec<&str> = base.named().into_iter().map(|(n, _)| n).collect();
                return Err(PyValueError::new_err(format!(
                    "params.{k}: not a parameter of {} (one of {})",
                    base.name(),
                    names.join(", ")
                )));
            }
            values.insert(k, Value::from(v.extract::<f64>()?));
        }
        let text = serde_json::json!({ "model": base.name(), "parameters": values }).to_string();
        return ParametricModel::from_json_str(&text, "params").map_err(|e| error(e, &[]));
    }
    let path: PathBuf = params
        .extract()
        .map_err(|_| PyValueError::new_err("params: must be None, a path of a parameter file, or a dict"))?;
    let m = ParametricModel::load(&path).map_err(|e| error(e, &[&path]))?;
    checked(m)
}
