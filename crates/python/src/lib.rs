#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod comfort;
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
    m.add_function(wrap_pyfunction!(simulate::scenario_toml, m)?)?;
    m.add_function(wrap_pyfunction!(comfort::comfort, m)?)?;
    m.add_function(wrap_pyfunction!(comfort::weighted, m)?)?;
    m.add_function(wrap_pyfunction!(damper::damper_force, m)?)?;
    m.add_function(wrap_pyfunction!(damper::identify, m)?)?;
    m.add_function(wrap_pyfunction!(damper::evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(narx::load_network, m)?)?;
    m.add_function(wrap_pyfunction!(narx::shipped_network, m)?)?;
    m.add_class::<narx::NarxNetwork>()?;
    let shipped: Vec<&str> = mrdamp_scenario::shipped::NETWORKS.iter().map(|n| n.name).collect();
    m.add("SHIPPED_NETWORKS", shipped)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
