//! The structural parameters that choose the controllers (`system`, `damper_controller`),
//! their enumeration types built from the library's own names, and the controllers they
//! build (`mrdamp_scenario::ControllerSpec`, the presets `mrdamp simulate` uses).

use std::path::Path;

use mrdamp_core::Error;
use mrdamp_scenario::{ControllerSpec, DamperKind, NetworkSource, Suspension, SystemKind, Target};
use mrdamp_sim::fault::Fault;

use crate::io::Io;
use crate::variables::{Causality, EnumType, Kind, Variable};

/// The enumeration type of `system`.
pub const SYSTEM_TYPE: &str = "SystemController";
/// The enumeration type of `damper_controller`.
pub const DAMPER_TYPE: &str = "DamperController";
/// The inverse network's file in the FMU's `resources/` (the shipped `fixtures/networks/inverse-rnn.json`).
pub const NETWORK_RESOURCE: &str = "inverse-rnn.json";

fn value_of(i: usize) -> i64 {
    i64::try_from(i).map_or(i64::MAX, |i| i + 1)
}

/// The two enumeration types: items numbered from 1 in the order of `SystemKind::ALL` and
/// `DamperKind::ALL`.
pub fn enum_types() -> Vec<EnumType> {
    vec![
        EnumType {
            name: SYSTEM_TYPE,
            description: "system controller: the desired force",
            items: SystemKind::ALL
                .iter()
                .enumerate()
                .map(|(i, (_, n))| (n.to_string(), value_of(i)))
                .collect(),
        },
        EnumType {
            name: DAMPER_TYPE,
            description: "damper controller: the voltage for the desired force",
            items: DamperKind::ALL
                .iter()
                .enumerate()
                .map(|(i, (_, n))| (n.to_string(), value_of(i)))
                .collect(),
        },
    ]
}

fn position<T: PartialEq>(all: &[(T, &str)], kind: &T) -> f64 {
    all.iter().position(|(k, _)| k == kind).map_or(1.0, |i| value_of(i) as f64)
}

/// The two structural parameters, defaulting to `default` (the thesis's sliding mode with the
/// inverse RNN).
pub fn variables(default: (SystemKind, DamperKind)) -> [Variable; 2] {
    [
        Variable::float(
            "system",
            "",
            Causality::StructuralParameter,
            "system controller (Table 6.2 presets)",
        )
        .kind(Kind::Enumeration(SYSTEM_TYPE))
        .start(position(&SystemKind::ALL, &default.0)),
        Variable::float("damper_controller", "", Causality::StructuralParameter, "damper controller")
            .kind(Kind::Enumeration(DAMPER_TYPE))
            .start(position(&DamperKind::ALL, &default.1)),
    ]
}

fn pick<T: Copy>(all: &[(T, &str)], field: &str, value: f64) -> Result<T, Error> {
    let i = value as i64 - 1;
    usize::try_from(i).ok().and_then(|i| all.get(i)).map(|(k, _)| *k).ok_or_else(|| {
        Error::invalid(field, value, format!("must be one of 1..={} ({})", all.len(), names(all)))
    })
}

fn names<T>(all: &[(T, &str)]) -> String {
    all.iter().enumerate().map(|(i, (_, n))| format!("{}={n}", i + 1)).collect::<Vec<_>>().join(", ")
}

/// The suspension the two parameters at `vr_system`, `vr_damper` choose.
pub fn suspension(io: &Io, vr_system: usize, vr_damper: usize) -> Result<Suspension, Error> {
    Ok(Suspension::Controlled(
        pick(&SystemKind::ALL, "system", io.get(vr_system))?,
        pick(&DamperKind::ALL, "damper_controller", io.get(vr_damper))?,
    ))
}

/// The quarter car's controllers of `suspension` with `faults` at the sample interval `dt`
/// (s); the inverse network is read from `resources/` and must have been trained at `dt`.
pub fn spec(
    suspension: Suspension,
    faults: Vec<Fault>,
    resources: Option<&Path>,
    dt: f64,
) -> Result<ControllerSpec, Error> {
    let network = match (suspension.uses_network(), resources) {
        (false, _) => None,
        (true, None) => return Err(Error::invalid("resourcePath", "none", "the FMU's resources/ folder")),
        (true, Some(dir)) => {
            let source = NetworkSource::File(dir.join(NETWORK_RESOURCE));
            source.load_at(dt)?;
            Some(source)
        }
    };
    Ok(ControllerSpec { network, faults, ..ControllerSpec::new(suspension, Target::Vehicle) })
}
