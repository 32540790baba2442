//! Suspensions by name (`passive`, `mr-passive`, `SYSTEM+DAMPER`) and the enum-dispatched
//! controllers they build, for the edge (CLI, scenarios). Hot benchmarks use the concrete types.

use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use mrdamp_core::{
    ConstantVoltage, DamperController, Error, NoController, Observation, SystemController, VoltageCommand,
};
use mrdamp_damper_control::{
    ContinuousState, ContinuousStateParams, Heaviside, HeavisideParams, InverseRnnController,
    InverseRnnParams, NarxInverse, Signum, SignumParams,
};
use mrdamp_system_control::{
    Groundhook, GroundhookParams, Hybrid, HybridParams, Skyhook, SkyhookParams, SlidingMode,
    SlidingModeParams,
};
use serde::{Deserialize, Serialize};

/// A system controller by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SystemKind {
    /// Model-reference sliding mode with the ideal skyhook reference (eqs 6.4–6.11; 7.10–7.15).
    Smc,
    /// Clipped skyhook.
    Skyhook,
    /// Clipped groundhook.
    Groundhook,
    /// Hybrid skyhook/groundhook.
    Hybrid,
}

/// A damper controller by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DamperKind {
    /// Continuous state (eq 6.12).
    Cs,
    /// Heaviside step function (eq 5.8).
    Hsf,
    /// Signum function method (eq 5.9).
    Sfm,
    /// Inverse RNN (eqs 6.13–6.14).
    InverseRnn,
}

impl SystemKind {
    /// Every system controller with its command-line name.
    pub const ALL: [(Self, &'static str); 4] = [
        (Self::Smc, "smc"),
        (Self::Skyhook, "skyhook"),
        (Self::Groundhook, "groundhook"),
        (Self::Hybrid, "hybrid"),
    ];
}

impl DamperKind {
    /// Every damper controller with its command-line name.
    pub const ALL: [(Self, &'static str); 4] =
        [(Self::Cs, "cs"), (Self::Hsf, "hsf"), (Self::Sfm, "sfm"), (Self::InverseRnn, "inverse-rnn")];
}

/// A suspension: what produces the damper force and how it is commanded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub enum Suspension {
    /// Conventional passive: the linear viscous damper (980 N·s/m for the quarter car,
    /// Table 6.1; 830 N·s/m for the seat, section 7.2).
    Passive,
    /// MR passive: the MR damper with its current driver off (0 V).
    MrPassive,
    /// An MR damper commanded by a damper controller following a system controller.
    Controlled(SystemKind, DamperKind),
}

impl Suspension {
    /// The thesis's controlled suspension: sliding mode with the inverse RNN.
    pub const SMC_RNN: Self = Self::Controlled(SystemKind::Smc, DamperKind::InverseRnn);
    /// Sliding mode with continuous-state damper control.
    pub const SMC_CS: Self = Self::Controlled(SystemKind::Smc, DamperKind::Cs);

    /// Every suspension name (`passive`, `mr-passive`, then every `SYSTEM+DAMPER`).
    pub fn names() -> Vec<String> {
        let mut v = vec!["passive".to_string(), "mr-passive".to_string()];
        for (_, s) in SystemKind::ALL {
            for (_, d) in DamperKind::ALL {
                v.push(format!("{s}+{d}"));
            }
        }
        v
    }

    /// True when an MR damper is fitted.
    pub fn uses_mr_damper(&self) -> bool {
        *self != Self::Passive
    }

    /// True when it needs the inverse network.
    pub fn uses_network(&self) -> bool {
        matches!(self, Self::Controlled(_, DamperKind::InverseRnn))
    }
}

impl fmt::Display for Suspension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Passive => f.write_str("passive"),
            Self::MrPassive => f.write_str("mr-passive"),
            Self::Controlled(s, d) => {
                let s = SystemKind::ALL.iter().find(|(k, _)| k == s).map_or("?", |p| p.1);
                let d = DamperKind::ALL.iter().find(|(k, _)| k == d).map_or("?", |p| p.1);
                write!(f, "{s}+{d}")
            }
        }
    }
}

impl FromStr for Suspension {
    type Err = Error;
    fn from_str(text: &str) -> Result<Self, Error> {
        let bad = || {
            Error::invalid(
                "suspension",
                text,
                "must be passive, mr-passive, or SYSTEM+DAMPER with SYSTEM one of smc, skyhook, groundhook, hybrid \
                 and DAMPER one of cs, hsf, sfm, inverse-rnn",
            )
        };
        match text {
            "passive" => return Ok(Self::Passive),
            "mr-passive" => return Ok(Self::MrPassive),
            _ => {}
        }
        let (s, d) = text.split_once('+').ok_or_else(bad)?;
        let s = SystemKind::ALL.iter().find(|p| p.1 == s).ok_or_else(bad)?.0;
        let d = DamperKind::ALL.iter().find(|p| p.1 == d).ok_or_else(bad)?.0;
        Ok(Self::Controlled(s, d))
    }
}

impl From<Suspension> for String {
    fn from(s: Suspension) -> Self {
        s.to_string()
    }
}

impl TryFrom<String> for Suspension {
    type Error = Error;
    fn try_from(s: String) -> Result<Self, Error> {
        s.parse()
    }
}

/// Serialises a path as written under the workspace root (`fixtures/networks/x.json`), or as
/// its file name elsewhere, so that generated fixtures do not depend on where the repository
/// is checked out.
pub fn portable_path<S: serde::Serializer>(p: &Path, s: S) -> Result<S::Ok, S::Error> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let clean = |q: &Path| {
        q.components().fold(PathBuf::new(), |mut acc, c| {
            match c {
                std::path::Component::ParentDir => {
                    acc.pop();
                }
                std::path::Component::CurDir => {}
                other => acc.push(other),
            }
            acc
        })
    };
    let (p, root) = (clean(p), clean(&root));
    let shown = match p.strip_prefix(&root) {
        Ok(rel) => rel.to_string_lossy().replace('\\', "/"),
        Err(_) => p.file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default(),
    };
    s.serialize_str(&shown)
}

/// The shipped networks' folder, `fixtures/networks/` of this workspace.
pub fn networks_dir() -> PathBuf {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    crate_dir.parent().and_then(Path::parent).unwrap_or(crate_dir).join("fixtures/networks")
}

/// The shipped inverse RNN (room temperature), `fixtures/networks/inverse-rnn.json`.
pub fn default_inverse_network() -> PathBuf {
    networks_dir().join("inverse-rnn.json")
}

/// Which plant a controller serves (the sliding mode's presets differ).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The quarter car: Table 6.2.
    Vehicle,
    /// The seat: the values chosen in `mrdamp-system-control` (the thesis prints none).
    Seat,
}

/// Any system controller (its state padded to the sliding mode's two).
#[derive(Clone, Debug)]
pub enum AnySystem {
    /// None (passive suspensions).
    None,
    /// See [`SlidingMode`].
    Smc(SlidingMode),
    /// See [`Skyhook`].
    Skyhook(Skyhook),
    /// See [`Groundhook`].
    Groundhook(Groundhook),
    /// See [`Hybrid`].
    Hybrid(Hybrid),
}

impl AnySystem {
    /// The preset controller of a kind for a target.
    pub fn build(kind: SystemKind, target: Target) -> Result<Self, Error> {
        Ok(match kind {
            SystemKind::Smc => Self::Smc(SlidingMode::new(match target {
                Target::Vehicle => SlidingModeParams::table_6_2(),
                Target::Seat => SlidingModeParams::seat_chosen(),
            })?),
            SystemKind::Skyhook => Self::Skyhook(Skyhook::new(SkyhookParams::quarter_car())?),
            SystemKind::Groundhook => Self::Groundhook(Groundhook::new(GroundhookParams::quarter_car())?),
            SystemKind::Hybrid => Self::Hybrid(Hybrid::new(HybridParams::quarter_car())?),
        })
    }
}

impl SystemController for AnySystem {
    type State = [f64; 2];
    fn state_names(&self) -> &'static [&'static str] {
        match self {
            Self::Smc(c) => c.state_names(),
            _ => &["unused_0", "unused_1"],
        }
    }
    fn initial_state(&self, obs: &Observation) -> [f64; 2] {
        match self {
            Self::Smc(c) => c.initial_state(obs),
            _ => [0.0; 2],
        }
    }
    #[inline]
    fn derivative(&self, s: &[f64; 2], obs: &Observation) -> [f64; 2] {
        match self {
            Self::Smc(c) => c.derivative(s, obs),
            _ => [0.0; 2],
        }
    }
    #[inline]
    fn desired_force(&mut self, s: &[f64; 2], obs: &Observation) -> f64 {
        match self {
            Self::None => NoController.desired_force(&[], obs),
            Self::Smc(c) => c.desired_force(s, obs),
            Self::Skyhook(c) => c.desired_force(&[], obs),
            Self::Groundhook(c) => c.desired_force(&[], obs),
            Self::Hybrid(c) => c.desired_force(&[], obs),
        }
    }
}

/// Any damper controller.
#[derive(Clone, Debug)]
pub enum AnyDamperController {
    /// A constant voltage (MR passive at 0 V).
    Constant(ConstantVoltage),
    /// See [`ContinuousState`].
    Cs(ContinuousState),
    /// See [`Heaviside`].
    Hsf(Heaviside),
    /// See [`Signum`].
    Sfm(Signum),
    /// See [`InverseRnnController`].
    InverseRnn(Box<InverseRnnController>),
}

impl AnyDamperController {
    /// The preset controller of a kind; the inverse RNN is loaded from `network`.
    pub fn build(kind: DamperKind, network: &Path) -> Result<Self, Error> {
        Ok(match kind {
            DamperKind::Cs => Self::Cs(ContinuousState::new(ContinuousStateParams::section_6_3_2())?),
            DamperKind::Hsf => Self::Hsf(Heaviside::new(HeavisideParams::vehicle())?),
            DamperKind::Sfm => Self::Sfm(Signum::new(SignumParams::section_5_7_2())?),
            DamperKind::InverseRnn => {
                let net = NarxInverse::load(network).map_err(|e| match e {
                    Error::Data { source_name, message } => Error::data(
                        source_name,
                        format!("{message} (the inverse network; `cargo xtask train-networks` makes it)"),
                    ),
                    other => other,
                })?;
                Self::InverseRnn(Box::new(net.into_controller(InverseRnnParams::vehicle())?))
            }
        })
    }
}

impl DamperController for AnyDamperController {
    #[inline]
    fn command(&mut self, desired: f64, obs: &Observation) -> VoltageCommand {
        match self {
            Self::Constant(c) => c.command(desired, obs),
            Self::Cs(c) => c.command(desired, obs),
            Self::Hsf(c) => c.command(desired, obs),
            Self::Sfm(c) => c.command(desired, obs),
            Self::InverseRnn(c) => c.command(desired, obs),
        }
    }
    fn v_max(&self) -> f64 {
        match self {
            Self::Constant(c) => c.v_max(),
            Self::Cs(c) => c.v_max(),
            Self::Hsf(c) => c.v_max(),
            Self::Sfm(c) => c.v_max(),
            Self::InverseRnn(c) => c.v_max(),
        }
    }
}

/// The controllers of a suspension for a target: `(system, damper controller)`.
pub fn controllers(
    s: Suspension,
    target: Target,
    network: &Path,
) -> Result<(AnySystem, AnyDamperController), Error> {
    Ok(match s {
        Suspension::Passive | Suspension::MrPassive => {
            (AnySystem::None, AnyDamperController::Constant(ConstantVoltage(0.0)))
        }
        Suspension::Controlled(sys, d) => {
            (AnySystem::build(sys, target)?, AnyDamperController::build(d, network)?)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for n in Suspension::names() {
            let s: Suspension = n.parse().unwrap();
            assert_eq!(s.to_string(), n);
            let j = serde_json::to_string(&s).unwrap();
            assert_eq!(serde_json::from_str::<Suspension>(&j).unwrap(), s);
        }
        assert_eq!(Suspension::names().len(), 18);
        assert!("smc+nope".parse::<Suspension>().unwrap_err().to_string().contains("inverse-rnn"));
        assert!("smc".parse::<Suspension>().is_err());
    }
}
