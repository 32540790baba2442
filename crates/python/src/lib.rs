#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod convert;
mod damper;
mod narx;
mod simulate;

use pyo3::prelude::*;

/// The native part of the `mrdamp` Python package (`mrdamp._mrdamp`); `mrdamp/__init__.py`
/// re-exports it and adds the sweeps.
#[pymodule]
#[pyo3(name = "_mrdamp")]
fn mrdamp(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::road, m)?)?;
    m.add_function(wrap_pyfunction!(damper::damper_force, m)?)?;
    m.add_function(wrap_pyfunction!(damper::identify, m)?)?;
    m.add_function(wrap_pyfunction!(damper::evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(narx::load_network, m)?)?;
    m.add_class::<narx::NarxNetwork>()?;
    m.add("SHIPPED_NETWORK", simulate::shipped_network())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
