//! The modified Bouc-Wen model of Spencer et al. (thesis eqs 4.1–4.7, 6.15–6.19).

use mrdamp_core::{Damper, DamperEval, DamperKinematics, Error, PhysicalRange, ensure_positive};
use serde::{Deserialize, Serialize};

use crate::{VOLTAGE_RANGE, hysteresis_powers, integer_exponent};

/// Parameters of the modified Bouc-Wen model (thesis eqs 4.1–4.7).
///
/// ```text
/// F  = c1·ẏ + k1·(x − x0)                                   (4.1)
/// ẏ  = (α·z + c0·ẋ + k0·(x − y)) / (c0 + c1)                (4.2)
/// ż  = −γ|ẋ−ẏ||z|^(n−1)z − β(ẋ−ẏ)|z|^n + A(ẋ−ẏ)             (4.3, δ = A)
/// α = αa + αb·u,  c1 = c1a + c1b·u,  c0 = c0a + c0b·u         (4.4–4.6)
/// u̇  = −η(u − v)                                            (4.7)
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModifiedBoucWenParams {
    /// Viscous damping at large velocities, at 0 V (N·s/m).
    pub c0a: f64,
    /// Its voltage coefficient (N·s/(m·V)).
    pub c0b: f64,
    /// Stiffness at large velocities (N/m).
    pub k0: f64,
    /// Viscous damping at low velocities, at 0 V (N·s/m).
    pub c1a: f64,
    /// Its voltage coefficient (N·s/(m·V)).
    pub c1b: f64,
    /// Accumulator stiffness (N/m).
    pub k1: f64,
    /// Accumulator initial displacement (m); `k1·x0` is the static preload.
    pub x0: f64,
    /// Hysteretic scale at 0 V (N/m).
    pub alpha_a: f64,
    /// Its voltage coefficient (N/(m·V)).
    pub alpha_b: f64,
    /// Hysteresis shape γ (m⁻²).
    pub gamma: f64,
    /// Hysteresis shape β (m⁻²).
    pub beta: f64,
    /// Hysteresis scale A (δ of eq 4.3), dimensionless.
    pub a: f64,
    /// Hysteresis exponent n, dimensionless.
    pub n: f64,
    /// Voltage filter rate η (s⁻¹).
    pub eta: f64,
}

impl ModifiedBoucWenParams {
    /// Table 4.1 of the thesis (= Tables 6.3 and 7.1), the Lord damper of ref [50].
    pub const fn table_4_1() -> Self {
        Self {
            c0a: 784.0,
            c0b: 1803.0,
            k0: 3610.0,
            c1a: 14649.0,
            c1b: 34622.0,
            k1: 840.0,
            x0: 0.0245,
            alpha_a: 12441.0,
            alpha_b: 38430.0,
            gamma: 136320.0,
            beta: 2059020.0,
            a: 58.0,
            n: 2.0,
            eta: 190.0,
        }
    }

    /// The published parameters of the prototype damper of Dyke's white-noise tests:
    /// Spencer, Dyke, Sain & Carlson, "Phenomenological model for magnetorheological
    /// dampers", J. Eng. Mech. 123(3) (1997) 230–238, Table 1 (the "generalized" model,
    /// also printed in Dyke, Spencer, Sain & Carlson 1996, Smart Mater. Struct. 5:565–575),
    /// converted from the paper's cm-based units to SI:
    ///
    /// | | paper | SI |
    /// |---|---|---|
    /// | `c0a`, `c0b` | 21.0 N·s/cm, 3.50 N·s/(cm·V) | 2100 N·s/m, 350 N·s/(m·V) |
    /// | `k0` | 46.9 N/cm | 4690 N/m |
    /// | `c1a`, `c1b` | 283 N·s/cm, 2.95 N·s/(cm·V) | 28 300 N·s/m, 295 N·s/(m·V) |
    /// | `k1`, `x0` | 5.00 N/cm, 14.3 cm | 500 N/m, 0.143 m |
    /// | `alpha_a`, `alpha_b` | 140 N/cm, 695 N/(cm·V) | 14 000 N/m, 69 500 N/(m·V) |
    /// | `gamma`, `beta` | 363 cm⁻², 363 cm⁻² | 3.63·10⁶ m⁻², 3.63·10⁶ m⁻² |
    /// | `a`, `n`, `eta` | 301, 2, 190 s⁻¹ | 301, 2, 190 s⁻¹ |
    ///
    /// `A` is dimensionless, so it is unchanged when `z` goes from cm to m, and `α`, `β`,
    /// `γ` take the factors of their units; the model's force is unit-for-unit the same.
    /// `u` is the voltage at the current driver's input (0–2.25 V in Dyke's tests).
    ///
    /// Provenance and verification: the values were written down from memory of the paper,
    /// then checked (a) against two public MATLAB scripts that set exactly these fourteen
    /// numbers (one labels `c0a` in N·s/cm and `k0` in N/cm); a stored copy of the paper's
    /// preprint was found, but its table could not be read, so the table itself is not
    /// verified; and (b) by replaying them on Dyke's measured white-noise record of this
    /// damper (NEES-2012-1158; `mrdamp_experiments::identification::dyke_published`): NRMSE
    /// 0.23, against 0.38 for the Table 4.1 damper and 0.34 / 0.71 with `α` halved / doubled,
    /// so the set is at the right scale for this damper (a fit reaches 0.15).
    pub const fn spencer_1997() -> Self {
        Self {
            c0a: 2100.0,
            c0b: 350.0,
            k0: 4690.0,
            c1a: 28300.0,
            c1b: 295.0,
            k1: 500.0,
            x0: 0.143,
            alpha_a: 14000.0,
            alpha_b: 69500.0,
            gamma: 3.63e6,
            beta: 3.63e6,
            a: 301.0,
            n: 2.0,
            eta: 190.0,
        }
    }

    /// The parameters as `(name, value)` pairs, in declaration order.
    pub fn named(&self) -> [(&'static str, f64); 14] {
        [
            ("c0a", self.c0a),
            ("c0b", self.c0b),
            ("k0", self.k0),
            ("c1a", self.c1a),
            ("c1b", self.c1b),
            ("k1", self.k1),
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

    /// Checks every parameter's physical sign: damping, stiffness, α, A, n, η positive
    /// (voltage coefficients, k0, k1, γ ≥ 0), β + γ > 0, x0 finite.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, v) in
            [("c0a", self.c0a), ("c1a", self.c1a), ("a", self.a), ("n", self.n), ("eta", self.eta)]
        {
            ensure_positive(name, v, "see Table 4.1 for units")?;
        }
        for (name, v) in [
            ("c0b", self.c0b),
            ("c1b", self.c1b),
            ("k0", self.k0),
            ("k1", self.k1),
            ("alpha_a", self.alpha_a),
            ("alpha_b", self.alpha_b),
            ("gamma", self.gamma),
            ("beta", self.beta),
        ] {
            mrdamp_core::ensure_non_negative(name, v, "see Table 4.1 for units")?;
        }
        PhysicalRange::STIFFNESS.of("k0", self.k0)?;
        PhysicalRange::STIFFNESS.of("k1", self.k1)?;
        PhysicalRange::DISPLACEMENT.of("x0", self.x0)?;
        mrdamp_core::ensure_range("n", self.n, 0.1, 20.0, "dimensionless")?;
        if self.beta + self.gamma <= 0.0 {
            return Err(Error::invalid("beta + gamma", self.beta + self.gamma, "must be > 0 (m^-2)"));
        }
        Ok(())
    }

    /// The analytic bound of the hysteretic variable, `(A/(β+γ))^(1/n)` (m): `|z|` never
    /// leaves it when started inside it.
    pub fn z_bound(&self) -> f64 {
        (self.a / (self.beta + self.gamma)).powf(1.0 / self.n)
    }
}

/// The modified Bouc-Wen damper; states `[y (m), z (m), u (V)]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModifiedBoucWen {
    p: ModifiedBoucWenParams,
    n_int: Option<i32>,
    rate: RateBound,
}

/// The parts of [`Damper::max_rate`] that do not depend on the speed, computed once from the
/// parameters: the engines ask for the bound at every corner at every sample, and the
/// `powf` calls in it cost more than the rest of the sample's damper bookkeeping. The bound is
/// `max(η, max over u ∈ VOLTAGE_RANGE of (A·α/c_s + slope·speed + k0/c_s))`, its terms
/// evaluated in that order, so it is bit for bit the number the formula gives.
#[derive(Clone, Copy, Debug, PartialEq)]
struct RateBound {
    /// `(A·α/c_s, k0/c_s)` (s⁻¹) at the two ends of [`VOLTAGE_RANGE`].
    per_voltage: [(f64, f64); 2],
    /// `(β + γ)·n·z_b^(n−1)` (s⁻¹ per m/s).
    slope: f64,
}

impl RateBound {
    fn new(p: &ModifiedBoucWenParams) -> Self {
        let zb = p.z_bound();
        let per_voltage = [VOLTAGE_RANGE.0, VOLTAGE_RANGE.1].map(|u| {
            let alpha = p.alpha_a + p.alpha_b * u;
            let cs = p.c0a + p.c0b * u + p.c1a + p.c1b * u;
            (p.a * alpha / cs, p.k0 / cs)
        });
        Self { per_voltage, slope: (p.beta + p.gamma) * p.n * zb.powf(p.n - 1.0) }
    }
}

impl ModifiedBoucWen {
    /// A validated model.
    pub fn new(p: ModifiedBoucWenParams) -> Result<Self, Error> {
        p.validate()?;
        Ok(Self { p, n_int: integer_exponent(p.n), rate: RateBound::new(&p) })
    }

    /// The Table 4.1 model.
    pub fn table_4_1() -> Self {
        let p = ModifiedBoucWenParams::table_4_1();
        Self { p, n_int: integer_exponent(p.n), rate: RateBound::new(&p) }
    }

    /// Its parameters.
    pub fn params(&self) -> &ModifiedBoucWenParams {
        &self.p
    }

    /// The internal velocity ẏ (m/s), eq 4.2, and the voltage-dependent `(α, c0, c1)`.
    #[inline]
    fn ydot(&self, s: &[f64; 3], k: DamperKinematics) -> (f64, f64) {
        let p = &self.p;
        let (y, z, u) = (s[0], s[1], s[2]);
        let alpha = p.alpha_a + p.alpha_b * u;
        let c0 = p.c0a + p.c0b * u;
        let c1 = p.c1a + p.c1b * u;
        ((alpha * z + c0 * k.xdot + p.k0 * (k.x - y)) / (c0 + c1), c1)
    }
}

impl Damper for ModifiedBoucWen {
    type State = [f64; 3];

    fn state_names(&self) -> &'static [&'static str] {
        &["y", "z", "u"]
    }

    fn rest_state(&self, x: f64, v: f64) -> [f64; 3] {
        [x, 0.0, v]
    }

    #[inline]
    fn evaluate(&self, s: &[f64; 3], k: DamperKinematics, v: f64) -> DamperEval<[f64; 3]> {
        let p = &self.p;
        let (ydot, c1) = self.ydot(s, k);
        let r = k.xdot - ydot;
        let (zn1z, zn) = hysteresis_powers(s[1], p.n, self.n_int);
        let zdot = -p.gamma * r.abs() * zn1z - p.beta * r * zn + p.a * r;
        let udot = -p.eta * (s[2] - v);
        DamperEval { force: c1 * ydot + p.k1 * (k.x - p.x0), derivative: [ydot, zdot, udot] }
    }

    #[inline]
    fn max_rate(&self, max_speed: f64) -> f64 {
        let mut rate = self.p.eta;
        for (through_ydot, through_y) in self.rate.per_voltage {
            // Linearisation of eqs 4.2–4.3: ∂ż/∂z through ẏ and through |z|^n, ∂ẏ/∂y.
            let r = through_ydot + self.rate.slope * max_speed + through_y;
            rate = rate.max(r);
        }
        rate
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_precomputed_rate_bound_is_the_formula_bit_for_bit() {
        for p in [ModifiedBoucWenParams::table_4_1(), ModifiedBoucWenParams::spencer_1997()] {
            let d = ModifiedBoucWen::new(p).unwrap();
            let zb = p.z_bound();
            for speed in [0.0, 0.1, 1.0, 2.3, 7.7] {
                let mut want = p.eta;
                for u in [VOLTAGE_RANGE.0, VOLTAGE_RANGE.1] {
                    let alpha = p.alpha_a + p.alpha_b * u;
                    let cs = p.c0a + p.c0b * u + p.c1a + p.c1b * u;
                    let r =
                        p.a * alpha / cs + (p.beta + p.gamma) * p.n * zb.powf(p.n - 1.0) * speed + p.k0 / cs;
                    want = want.max(r);
                }
                assert_eq!(d.max_rate(speed).to_bits(), want.to_bits(), "{speed}");
            }
        }
    }

    #[test]
    fn preload_is_k1_x0() {
        let d = ModifiedBoucWen::table_4_1();
        let f = d.static_force(0.0, 0.0);
        assert!((f + 840.0 * 0.0245).abs() < 1e-12, "{f}");
    }

    #[test]
    fn spencer_1997_is_the_paper_table_in_si() {
        // (name, value in the paper's units, factor to SI): N·s/cm → N·s/m and N/cm → N/m
        // are ×100, cm → m is ×0.01, cm⁻² → m⁻² is ×10⁴; A, n and η have no length unit.
        let table = [
            ("c0a", 21.0, 1e2),
            ("c0b", 3.50, 1e2),
            ("k0", 46.9, 1e2),
            ("c1a", 283.0, 1e2),
            ("c1b", 2.95, 1e2),
            ("k1", 5.00, 1e2),
            ("x0", 14.3, 1e-2),
            ("alpha_a", 140.0, 1e2),
            ("alpha_b", 695.0, 1e2),
            ("gamma", 363.0, 1e4),
            ("beta", 363.0, 1e4),
            ("a", 301.0, 1.0),
            ("n", 2.0, 1.0),
            ("eta", 190.0, 1.0),
        ];
        let p = ModifiedBoucWenParams::spencer_1997();
        p.validate().unwrap();
        for ((name, si), (tname, paper, factor)) in p.named().into_iter().zip(table) {
            assert_eq!(name, tname);
            let want: f64 = paper * factor;
            assert!((si - want).abs() <= 1e-12 * want.abs(), "{name}: {si} vs {paper}·{factor}");
        }
        // The same force in either unit system: F in N from x in cm with the paper's numbers
        // equals F from x in m with the SI ones (one explicit evaluation of eqs 4.1–4.3).
        let (x_cm, xd_cm, y_cm, z_cm, u) = (0.3, 12.0, 0.1, 0.05, 1.5);
        let ydot_cm = ((140.0 + 695.0 * u) * z_cm + (21.0 + 3.5 * u) * xd_cm + 46.9 * (x_cm - y_cm))
            / (21.0 + 3.5 * u + 283.0 + 2.95 * u);
        let f_cm = (283.0 + 2.95 * u) * ydot_cm + 5.0 * (x_cm - 14.3);
        let d = ModifiedBoucWen::new(p).unwrap();
        let k = DamperKinematics { x: x_cm * 1e-2, xdot: xd_cm * 1e-2 };
        let f_si = d.force(&[y_cm * 1e-2, z_cm * 1e-2, u], k, u);
        assert!((f_si - f_cm).abs() < 1e-9 * f_cm.abs(), "{f_si} vs {f_cm}");
    }

    #[test]
    fn validation_names_the_field() {
        let mut p = ModifiedBoucWenParams::table_4_1();
        p.eta = -1.0;
        let e = ModifiedBoucWen::new(p).unwrap_err();
        assert!(e.to_string().starts_with("eta = -1"), "{e}");
    }

    #[test]
    fn force_rises_with_voltage_at_speed() {
        let d = ModifiedBoucWen::table_4_1();
        let k = DamperKinematics { x: 0.0, xdot: 0.2 };
        // Saturated z, settled internal state: compare 0 V and 2 V.
        let f0 = d.force(&[0.0, d.params().z_bound(), 0.0], k, 0.0);
        let f2 = d.force(&[0.0, d.params().z_bound(), 2.0], k, 2.0);
        assert!(f2 > 2.0 * f0 && f0 > 0.0, "{f0} {f2}");
    }
}
