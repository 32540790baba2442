//! The three identifiable models: their parameter vectors, sign bounds and search boxes.

use mrdamp_bouc_wen::{
    Bingham, BinghamParams, BoucWen, BoucWenParams, ModifiedBoucWen, ModifiedBoucWenParams, ParametricModel,
};
use mrdamp_core::{Damper, Error};
use serde::{Deserialize, Serialize};

use crate::replay::{DIVERGENCE_LIMIT, replay_from, substeps_for};
use mrdamp_records::DamperRecord;
use mrdamp_sim::prescribed;

/// Which parametric model to fit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModelKind {
    /// The modified Bouc-Wen model, 14 parameters (thesis eqs 4.1–4.7).
    ModifiedBoucWen,
    /// The Bouc-Wen model, 11 parameters (thesis Fig 2.8).
    BoucWen,
    /// The Bingham model, 6 parameters (thesis Fig 2.7).
    Bingham,
}

impl std::str::FromStr for ModelKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "modified-bouc-wen" => Ok(Self::ModifiedBoucWen),
            "bouc-wen" => Ok(Self::BoucWen),
            "bingham" => Ok(Self::Bingham),
            other => Err(Error::invalid("model", other, "must be modified-bouc-wen, bouc-wen or bingham")),
        }
    }
}

impl ModelKind {
    /// The parameter-file name.
    pub fn name(self) -> &'static str {
        match self {
            Self::ModifiedBoucWen => "modified-bouc-wen",
            Self::BoucWen => "bouc-wen",
            Self::Bingham => "bingham",
        }
    }

    /// The kind of a model.
    pub fn of(m: &ParametricModel) -> Self {
        match m {
            ParametricModel::ModifiedBoucWen(_) => Self::ModifiedBoucWen,
            ParametricModel::BoucWen(_) => Self::BoucWen,
            ParametricModel::Bingham(_) => Self::Bingham,
        }
    }
}

/// The physical sign of a parameter, which fixes its internal coordinate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sign {
    /// `> 0` (or `≥ 0`, approached but never reached): optimised as `ln p`.
    Positive,
    /// Either sign: optimised as `p / scale`.
    Signed,
}

/// One parameter: its name, sign and the box the global stage searches (SI units).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParamSpec {
    /// Field name in the parameter file.
    pub name: &'static str,
    /// Physical sign.
    pub sign: Sign,
    /// Lower end of the global search box.
    pub lo: f64,
    /// Upper end of the global search box.
    pub hi: f64,
}

fn pos(name: &'static str, lo: f64, hi: f64) -> ParamSpec {
    ParamSpec { name, sign: Sign::Positive, lo, hi }
}

/// The parameters of `kind` in the order of the Params struct's `named()`, with search
/// boxes scaled to the record: `x_s`, `v_s`, `f_s` its displacement, speed and force scales
/// and `u_s = max(max voltage, 0.5 V)` ([`DamperRecord::scales`]); `a` is the hysteresis scale `A`
/// (the gauge, see [`crate::FitConfig::a_gauge`]) that sets the unit of `z`.
///
/// The boxes span 3–5 decades around the magnitudes a damper with these scales can have
/// (e.g. a viscous coefficient between 10⁻³ and 10 times `f_s/v_s`); the Table 4.1 values on
/// the Table 5.1 record sit inside every box, at least a decade from both ends.
pub fn specs(kind: ModelKind, rec: &DamperRecord, a: f64) -> Vec<ParamSpec> {
    let (xs, vs, fs, us) = rec.scales();
    let us = us.max(0.5);
    let c = fs / vs;
    let k = fs / xs;
    let shape = a / (xs * xs);
    match kind {
        ModelKind::ModifiedBoucWen => vec![
            pos("c0a", 1e-3 * c, 10.0 * c),
            pos("c0b", 1e-4 * c / us, 10.0 * c / us),
            pos("k0", 1e-4 * k, k),
            pos("c1a", 1e-2 * c, 1e3 * c),
            pos("c1b", 1e-2 * c / us, 1e3 * c / us),
            pos("k1", 1e-4 * k, k),
            ParamSpec { name: "x0", sign: Sign::Signed, lo: -20.0 * xs, hi: 20.0 * xs },
            pos("alpha_a", 1e-4 * k, 1e2 * k),
            pos("alpha_b", 1e-4 * k / us, 1e2 * k / us),
            pos("gamma", 1e-3 * shape, 1e3 * shape),
            pos("beta", 1e-3 * shape, 1e3 * shape),
            pos("a", 1.0, 1e3),
            pos("n", 1.0, 4.0),
            pos("eta", 5.0, 2000.0),
        ],
        ModelKind::BoucWen => vec![
            pos("c0a", 1e-3 * c, 10.0 * c),
            pos("c0b", 1e-4 * c / us, 10.0 * c / us),
            pos("k0", 1e-4 * k, k),
            ParamSpec { name: "x0", sign: Sign::Signed, lo: -20.0 * xs, hi: 20.0 * xs },
            pos("alpha_a", 1e-4 * k, 1e2 * k),
            pos("alpha_b", 1e-4 * k / us, 1e2 * k / us),
            pos("gamma", 1e-3 * shape, 1e3 * shape),
            pos("beta", 1e-3 * shape, 1e3 * shape),
            pos("a", 1.0, 1e3),
            pos("n", 1.0, 4.0),
            pos("eta", 5.0, 2000.0),
        ],
        ModelKind::Bingham => vec![
            pos("c0a", 1e-3 * c, 10.0 * c),
            pos("c0b", 1e-4 * c / us, 10.0 * c / us),
            pos("fca", 1e-4 * fs, fs),
            pos("fcb", 1e-4 * fs / us, fs / us),
            ParamSpec { name: "f0", sign: Sign::Signed, lo: -0.5 * fs, hi: 0.5 * fs },
            pos("eta", 5.0, 2000.0),
        ],
    }
}

/// Below this voltage span (V) of its fitted part a record counts as constant-voltage: the
/// fit holds the [`voltage_parameters`] fixed, and [`crate::identifiability`] says so.
pub const CONSTANT_VOLTAGE_SPAN: f64 = 0.05;

/// The names of the voltage-dependent parameters of `kind` (their `b` coefficients and
/// the filter rate `eta`), which a record at constant voltage cannot identify.
pub fn voltage_parameters(kind: ModelKind) -> &'static [&'static str] {
    match kind {
        ModelKind::ModifiedBoucWen => &["c0b", "c1b", "alpha_b", "eta"],
        ModelKind::BoucWen => &["c0b", "alpha_b", "eta"],
        ModelKind::Bingham => &["c0b", "fcb", "eta"],
    }
}

/// The model with the parameter values `p`, in [`specs`] order (not validated).
pub fn from_values(kind: ModelKind, p: &[f64]) -> ParametricModel {
    let g = |i: usize| p.get(i).copied().unwrap_or(f64::NAN);
    match kind {
        ModelKind::ModifiedBoucWen => ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams {
            c0a: g(0),
            c0b: g(1),
            k0: g(2),
            c1a: g(3),
            c1b: g(4),
            k1: g(5),
            x0: g(6),
            alpha_a: g(7),
            alpha_b: g(8),
            gamma: g(9),
            beta: g(10),
            a: g(11),
            n: g(12),
            eta: g(13),
        }),
        ModelKind::BoucWen => ParametricModel::BoucWen(BoucWenParams {
            c0a: g(0),
            c0b: g(1),
            k0: g(2),
            x0: g(3),
            alpha_a: g(4),
            alpha_b: g(5),
            gamma: g(6),
            beta: g(7),
            a: g(8),
            n: g(9),
            eta: g(10),
        }),
        ModelKind::Bingham => ParametricModel::Bingham(BinghamParams {
            c0a: g(0),
            c0b: g(1),
            fca: g(2),
            fcb: g(3),
            f0: g(4),
            eta: g(5),
        }),
    }
}

/// How a replay is integrated: a fixed number of sub-steps, or one chosen per model from
/// its rate bound ([`substeps_for`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Substeps {
    /// Exactly this many RK4 steps per sample.
    Fixed(usize),
    /// `h·λ ≤ h_lambda` at each interval's own speed, within `[min, max]` sub-steps
    /// ([`model_substeps`]); [`replay_model`] returns the most of any interval.
    Local {
        /// Target `h·λ`.
        h_lambda: f64,
        /// Fewest sub-steps.
        min: usize,
        /// Most sub-steps.
        max: usize,
    },
    /// `h·λ ≤ h_lambda` with the model's rate bound at 1.2 × the record's peak speed, within
    /// `[min, max]` sub-steps.
    Auto {
        /// Target `h·λ` (RK4 is stable up to ≈ 2.8).
        h_lambda: f64,
        /// Fewest sub-steps.
        min: usize,
        /// Most sub-steps.
        max: usize,
    },
}

fn run<D: Damper>(d: &D, rec: &DamperRecord, sub: Substeps) -> Result<(Vec<f64>, usize), Error> {
    let n = match sub {
        Substeps::Fixed(n) => n,
        Substeps::Auto { h_lambda, min, max } => substeps_for(d, rec, h_lambda, min, max),
        Substeps::Local { h_lambda, min, max } => {
            let schedule = prescribed::record_substeps(d, rec, h_lambda, min, max);
            let most = schedule.iter().copied().max().unwrap_or(min);
            return Ok((run_scheduled(d, rec, &schedule)?, most));
        }
    };
    let s0 = d.rest_state(rec.x[0], rec.voltage[0]);
    Ok((replay_from(d, rec, n, s0)?.0, n))
}

fn run_scheduled<D: Damper>(d: &D, rec: &DamperRecord, schedule: &[usize]) -> Result<Vec<f64>, Error> {
    let s0 = d.rest_state(rec.x[0], rec.voltage[0]);
    Ok(prescribed::drive_record_scheduled(d, rec, schedule, DIVERGENCE_LIMIT, s0)?.force)
}

/// The model's sub-steps of each interval of `rec` at its local speed
/// ([`prescribed::record_substeps`]).
///
/// # Errors
/// The model's validation error.
pub fn model_substeps(
    model: &ParametricModel,
    rec: &DamperRecord,
    h_lambda: f64,
    min: usize,
    max: usize,
) -> Result<Vec<usize>, Error> {
    Ok(match model {
        ParametricModel::ModifiedBoucWen(p) => {
            prescribed::record_substeps(&ModifiedBoucWen::new(*p)?, rec, h_lambda, min, max)
        }
        ParametricModel::BoucWen(p) => {
            prescribed::record_substeps(&BoucWen::new(*p)?, rec, h_lambda, min, max)
        }
        ParametricModel::Bingham(p) => {
            prescribed::record_substeps(&Bingham::new(*p)?, rec, h_lambda, min, max)
        }
    })
}

/// The force of `model` replayed over `rec` from rest with `schedule[k]` RK4 sub-steps over
/// interval `k` ([`model_substeps`]).
///
/// # Errors
/// The model's validation error, [`Error::Diverged`], or [`Error::InvalidParameter`] for a
/// schedule shorter than `rec.len() − 1` or with a zero.
pub fn replay_model_scheduled(
    model: &ParametricModel,
    rec: &DamperRecord,
    schedule: &[usize],
) -> Result<Vec<f64>, Error> {
    match model {
        ParametricModel::ModifiedBoucWen(p) => run_scheduled(&ModifiedBoucWen::new(*p)?, rec, schedule),
        ParametricModel::BoucWen(p) => run_scheduled(&BoucWen::new(*p)?, rec, schedule),
        ParametricModel::Bingham(p) => run_scheduled(&Bingham::new(*p)?, rec, schedule),
    }
}

/// The force of `model` replayed over `rec` from rest, monomorphised per model; returns the
/// forces and the number of sub-steps used.
///
/// # Errors
/// The model's validation error, or [`Error::Diverged`].
pub fn replay_model(
    model: &ParametricModel,
    rec: &DamperRecord,
    sub: Substeps,
) -> Result<(Vec<f64>, usize), Error> {
    match model {
        ParametricModel::ModifiedBoucWen(p) => run(&ModifiedBoucWen::new(*p)?, rec, sub),
        ParametricModel::BoucWen(p) => run(&BoucWen::new(*p)?, rec, sub),
        ParametricModel::Bingham(p) => run(&Bingham::new(*p)?, rec, sub),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_values_matches_named_order() {
        let rec =
            DamperRecord::new(1e-3, 0.0, vec![0.0, 0.01, 0.0], None, vec![1.0; 3], vec![1.0; 3]).unwrap();
        for m in [
            ParametricModel::ModifiedBoucWen(ModifiedBoucWenParams::table_4_1()),
            ParametricModel::BoucWen(BoucWenParams::equivalent_to_table_4_1()),
            ParametricModel::Bingham(BinghamParams::equivalent_to_table_4_1()),
        ] {
            let kind = ModelKind::of(&m);
            let named = m.named();
            let values: Vec<f64> = named.iter().map(|(_, v)| *v).collect();
            assert_eq!(from_values(kind, &values), m);
            let sp = specs(kind, &rec, 58.0);
            assert_eq!(sp.len(), named.len());
            assert!(sp.iter().zip(&named).all(|(s, (n, _))| s.name == *n));
            assert_eq!(kind.name().parse::<ModelKind>().unwrap(), kind);
        }
    }
}
