//! The (simple) Bouc-Wen damper model (thesis Fig 2.8, Spencer et al. 1997).

use mrdamp_core::{
    Damper, DamperEval, DamperKinematics, Error, PhysicalRange, ensure_non_negative, ensure_positive,
};
use serde::{Deserialize, Serialize};

use crate::{ModifiedBoucWenParams, VOLTAGE_RANGE, hysteresis_powers, integer_exponent};

/// Parameters of the Bouc-Wen model:
///
/// ```text
/// F = c0·ẋ + k0·(x − x0) + α·z
/// ż = −γ|ẋ||z|^(n−1)z − β·ẋ|z|^n + A·ẋ
/// α = αa + αb·u,  c0 = c0a + c0b·u,  u̇ = −η(u − v)
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoucWenParams {
    /// Viscous damping at 0 V (N·s/m).
    pub c0a: f64,
    /// Its voltage coefficient (N·s/(m·V)).
    pub c0b: f64,
    /// Stiffness (N/m).
    pub k0: f64,
    /// Spring initial displacement (m).
    pub x0: f64,
    /// Hysteretic scale at 0 V (N/m).
    pub alpha_a: f64,
    /// Its voltage coefficient (N/(m·V)).
    pub alpha_b: f64,
    /// Hysteresis shape γ (m⁻²).
    pub gamma: f64,
    /// Hysteresis shape β (m⁻²).
    pub beta: f64,
    /// Hysteresis scale A, dimensionless.
    pub a: f64,
    /// Hysteresis exponent n, dimensionless.
    pub n: f64,
    /// Voltage filter rate η (s⁻¹).
    pub eta: f64,
}

/// `(c0·c1/(c0+c1), α·c1/(c0+c1))` of the modified model at the filtered voltage `u` (V):
/// its high-velocity effective damping (N·s/m) and hysteretic scale (N/m).
pub(crate) fn high_velocity_limit(m: &ModifiedBoucWenParams, u: f64) -> (f64, f64) {
    let c0 = m.c0a + m.c0b * u;
    let c1 = m.c1a + m.c1b * u;
    let alpha = m.alpha_a + m.alpha_b * u;
    (c0 * c1 / (c0 + c1), alpha * c1 / (c0 + c1))
}

/// `(value at 0 V, slope)` of `f` linearised over [`VOLTAGE_RANGE`].
pub(crate) fn linearise(f: impl Fn(f64) -> f64) -> (f64, f64) {
    let (lo, hi) = VOLTAGE_RANGE;
    let a = f(lo);
    (a, (f(hi) - a) / (hi - lo))
}

impl BoucWenParams {
    /// Derived from Table 4.1 (not fitted): the modified model's high-velocity limit (see the
    /// crate docs), with its accumulator as the spring and its hysteresis shape unchanged.
    pub fn equivalent_to_table_4_1() -> Self {
        let m = ModifiedBoucWenParams::table_4_1();
        let (c0a, c0b) = linearise(|u| high_velocity_limit(&m, u).0);
        let (alpha_a, alpha_b) = linearise(|u| high_velocity_limit(&m, u).1);
        Self {
            c0a,
            c0b,
            k0: m.k1,
            x0: m.x0,
            alpha_a,
            alpha_b,
            gamma: m.gamma,
            beta: m.beta,
            a: m.a,
            n: m.n,
            eta: m.eta,
        }
    }

    /// The parameters as `(name, value)` pairs.
    pub fn named(&self) -> [(&'static str, f64); 11] {
        [
            ("c0a", self.c0a),
            ("c0b", self.c0b),
            ("k0", self.k0),
            ("x0", self.x0),
            ("alpha_a", self.alpha_a),
            ("alpha_b", self.alpha_b),
            ("gamma", self.gamma),
            ("beta", self.beta),
            ("a", self.a),
            ("n", self.n),
            ("eta", self.eta),
        ]
    }

    /// Checks every parameter's physical sign.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, v) in [("c0a", self.c0a), ("a", self.a), ("n", self.n), ("eta", self.eta)] {
            ensure_positive(name, v, "SI")?;
        }
        for (name, v) in [
            ("c0b", self.c0b),
            ("k0", self.k0),
            ("alpha_a", self.alpha_a),
            ("alpha_b", self.alpha_b),
            ("gamma", self.gamma),
            ("beta", self.beta),
        ] {
            ensure_non_negative(name, v, "SI")?;
        }
        PhysicalRange::STIFFNESS.of("k0", self.k0)?;
        PhysicalRange::DISPLACEMENT.of("x0", self.x0)?;
        mrdamp_core::ensure_range("n", self.n, 0.1, 20.0, "dimensionless")?;
        if self.beta + self.gamma <= 0.0 {
            return Err(Error::invalid("beta + gamma", self.beta + self.gamma, "must be > 0 (m^-2)"));
        }
        Ok(())
    }
}

/// The Bouc-Wen damper; states `[z (m), u (V)]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoucWen {
    p: BoucWenParams,
    n_int: Option<i32>,
}

impl BoucWen {
    /// A validated model.
    pub fn new(p: BoucWenParams) -> Result<Self, Error> {
        p.validate()?;
        Ok(Self { p, n_int: integer_exponent(p.n) })
    }
    /// Its parameters.
    pub fn params(&self) -> &BoucWenParams {
        &self.p
    }
}

impl Damper for BoucWen {
    type State = [f64; 2];
    fn state_names(&self) -> &'static [&'static str] {
        &["z", "u"]
    }
    fn rest_state(&self, _: f64, v: f64) -> [f64; 2] {
        [0.0, v]
    }
    #[inline]
    fn evaluate(&self, s: &[f64; 2], k: DamperKinematics, v: f64) -> DamperEval<[f64; 2]> {
        let p = &self.p;
        let (z, u) = (s[0], s[1]);
        let (zn1z, zn) = hysteresis_powers(z, p.n, self.n_int);
        let zdot = -p.gamma * k.xdot.abs() * zn1z - p.beta * k.xdot * zn + p.a * k.xdot;
        let force = (p.c0a + p.c0b * u) * k.xdot + p.k0 * (k.x - p.x0) + (p.alpha_a + p.alpha_b * u) * z;
        DamperEval { force, derivative: [zdot, -p.eta * (u - v)] }
    }
    fn max_rate(&self, max_speed: f64) -> f64 {
        let p = &self.p;
        let zb = (p.a / (p.beta + p.gamma)).powf(1.0 / p.n);
        p.eta.max((p.beta + p.gamma) * p.n * zb.powf(p.n - 1.0) * max_speed)
    }
}
