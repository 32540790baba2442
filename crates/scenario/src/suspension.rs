//! Suspensions by name (`passive`, `mr-passive`, `SYSTEM+DAMPER`): what produces the damper
//! force and how it is commanded. Parsed with [`FromStr`], serialised as their names.

use std::fmt;
use std::str::FromStr;

use mrdamp_core::Error;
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

/// The system-controller part of the `modal-skyhook+DAMPER` names.
const MODAL_SKYHOOK: &str = "modal-skyhook";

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
    /// `modal-skyhook+DAMPER`: an MR damper at every corner of a half or full car, the
    /// desired forces from the modal (heave, pitch, roll) skyhook
    /// (`mrdamp_system_control::ModalSkyhook`); no quarter-car or seat counterpart.
    ModalSkyhook(DamperKind),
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
        matches!(
            self,
            Self::Controlled(_, DamperKind::InverseRnn) | Self::ModalSkyhook(DamperKind::InverseRnn)
        )
    }

    /// Every `modal-skyhook+DAMPER` name (vehicles only, so not among [`Suspension::names`]).
    pub fn modal_names() -> Vec<String> {
        DamperKind::ALL.iter().map(|(_, d)| format!("{MODAL_SKYHOOK}+{d}")).collect()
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
            Self::ModalSkyhook(d) => {
                let d = DamperKind::ALL.iter().find(|(k, _)| k == d).map_or("?", |p| p.1);
                write!(f, "{MODAL_SKYHOOK}+{d}")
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
                 (or modal-skyhook, half and full car only) and DAMPER one of cs, hsf, sfm, inverse-rnn",
            )
        };
        match text {
            "passive" => return Ok(Self::Passive),
            "mr-passive" => return Ok(Self::MrPassive),
            _ => {}
        }
        let (s, d) = text.split_once('+').ok_or_else(bad)?;
        if s == MODAL_SKYHOOK {
            return Ok(Self::ModalSkyhook(DamperKind::ALL.iter().find(|p| p.1 == d).ok_or_else(bad)?.0));
        }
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
        for n in Suspension::modal_names() {
            let s: Suspension = n.parse().unwrap();
            assert!(matches!(s, Suspension::ModalSkyhook(_)) && s.to_string() == n && s.uses_mr_damper());
        }
        assert!("modal-skyhook+inverse-rnn".parse::<Suspension>().unwrap().uses_network());
        assert!("modal-skyhook+nope".parse::<Suspension>().is_err());
    }
}
