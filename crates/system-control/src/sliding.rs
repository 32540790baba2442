//! Model-reference sliding-mode control with an ideal skyhook reference (thesis eqs 6.4–6.11,
//! Table 6.2; seat form eqs 7.10–7.15).

use mrdamp_core::{Error, Observation, SystemController, ensure_non_negative, ensure_positive};
use serde::{Deserialize, Serialize};

use crate::sgn0;

/// Parameters of the sliding-mode controller and its ideal skyhook reference model.
///
/// The symbols are the quarter car's (§6.3.1); for the seat (§7.3.1) read `m_b0 → m_s0`,
/// `μ → ψ`, and "body/wheel" as "seat/seat base".
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SlidingModeParams {
    /// Nominal upper mass `m_b0` (`m_s0` for the seat) (kg), > 0.
    pub m_0: f64,
    /// Reference-model mass `m_b,ref` (kg), > 0.
    pub m_ref: f64,
    /// Reference skyhook damping `c_s,ref` (N·s/m), > 0.
    pub c_ref: f64,
    /// Reference suspension stiffness `k_s,ref` (N/m), > 0.
    pub k_ref: f64,
    /// The real suspension's spring stiffness `k_s` (N/m) the controller compensates (eq 6.8), > 0.
    pub k_s: f64,
    /// Mass-uncertainty ratio bound `μ` (`ψ` for the seat; dimensionless), ≥ 1: the design
    /// holds for `1/μ ≤ m/m_0 ≤ μ` (eq 6.10).
    pub mu: f64,
    /// Sliding-surface slope `λ` (1/s), ≥ 0 (eq 6.5); `0` makes the surface `S = ė`.
    pub lambda: f64,
    /// Reaching-condition constant `φ` (m/s²), ≥ 0: `Ṡ ≤ −φ·sgn(S)`.
    pub phi: f64,
    /// Boundary-layer width `Φ` (m/s), ≥ 0 (eq 6.7); `0` gives the pure `sgn(S)` of eq 7.13.
    pub boundary: f64,
}

impl SlidingModeParams {
    /// Table 6.2 (with `k_s = 16 kN/m` of Table 6.1): `m_b,ref = m_b0 = 200 kg`,
    /// `c_s,ref = 128 625 N·s/m`, `k_s,ref = 50 kN/m`, `μ = 1.25`, `λ = 120`, `φ = 1`, `Φ = 1`.
    pub const fn table_6_2() -> Self {
        Self {
            m_0: 200.0,
            m_ref: 200.0,
            c_ref: 128_625.0,
            k_ref: 50_000.0,
            k_s: 16_000.0,
            mu: 1.25,
            lambda: 120.0,
            phi: 1.0,
            boundary: 1.0,
        }
    }

    /// The seat controller of §7.3.1 with **our** values — the thesis prints none; the
    /// reasoning is in the crate README: `m_s0 = m_ref = 72 kg` (so the true 86.4 kg is the
    /// `+20 %` of eq 7.12, as 240 kg is of 200 kg in the vehicle study), `ψ = 1.25`, the
    /// vehicle's reference scaled by mass (`k_ref = 250 s⁻²·m_ref = 18 000 N/m`,
    /// `c_ref = 643.125 s⁻¹·m_ref = 46 305 N·s/m`), `k_s = 7004 N/m` (§7.2), the vehicle's
    /// gains `λ = 120 1/s`, `φ = 1 m/s²`, and `Φ = 0`: the pure `sgn(S)` of eq 7.13.
    pub const fn seat_chosen() -> Self {
        let m = 72.0;
        let t = Self::table_6_2();
        Self {
            m_0: m,
            m_ref: m,
            c_ref: t.c_ref / t.m_ref * m,
            k_ref: t.k_ref / t.m_ref * m,
            k_s: 7004.0,
            mu: 1.25,
            lambda: t.lambda,
            phi: t.phi,
            boundary: 0.0,
        }
    }

    /// Checks every field (see the field docs for the ranges).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<(), Error> {
        ensure_positive("m_0", self.m_0, "kg")?;
        ensure_positive("m_ref", self.m_ref, "kg")?;
        ensure_positive("c_ref", self.c_ref, "N·s/m")?;
        ensure_positive("k_ref", self.k_ref, "N/m")?;
        ensure_positive("k_s", self.k_s, "N/m")?;
        if !(self.mu.is_finite() && self.mu >= 1.0) {
            return Err(Error::invalid("mu", self.mu, "must be finite and >= 1"));
        }
        ensure_non_negative("lambda", self.lambda, "1/s")?;
        ensure_non_negative("phi", self.phi, "m/s^2")?;
        ensure_non_negative("boundary", self.boundary, "m/s")
    }

    /// Whether a true mass `m` (kg) is within the design's uncertainty bound
    /// `1/μ ≤ m/m_0 ≤ μ` (eq 6.10).
    pub fn covers_mass(&self, m: f64) -> bool {
        let r = m / self.m_0;
        r.is_finite() && r * self.mu >= 1.0 && r <= self.mu
    }
}

/// The quantities of one evaluation of the control law, for tests and reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlidingTerms {
    /// Tracking error `e = x_b − x_b,ref` (m), eq 6.6.
    pub e: f64,
    /// Its rate `ė` (m/s).
    pub e_dot: f64,
    /// Sliding variable `S = ė + λe` (m/s), eq 6.5.
    pub s: f64,
    /// Reference acceleration `ẍ_b,ref` (m/s²), eq 6.4.
    pub x_ref_ddot: f64,
    /// Equivalent force `f_d0` (N), eq 6.8.
    pub f_d0: f64,
    /// Switching gain `K` (N), eq 6.9.
    pub gain: f64,
    /// Desired force `f_d` (N), eq 6.7.
    pub f_d: f64,
}

/// Model-reference sliding-mode control with the ideal skyhook reference (Fig 6.3).
///
/// **Reference model** (eq 6.4), states `[x_b,ref (m), ẋ_b,ref (m/s)]`, integrated by the
/// engine: `m_ref·ẍ_ref = −c_ref·ẋ_ref − k_ref·(x_ref − x_w)`, whose lower end moves with the
/// lower mass `x_w = obs.lower_displacement` (the wheel; the seat base for the seat).
/// It starts at the plant's state (`x_ref = x_b`, `ẋ_ref = ẋ_b`), so `e = ė = 0` at `t = 0`.
///
/// **Control law** (eqs 6.5–6.9), with `x_b = obs.upper_displacement`, `ẋ_b = obs.upper_velocity`:
/// `e = x_b − x_ref`, `S = ė + λe`,
/// `f_d0 = −k_s(x_b − x_w) − m_0·ẍ_ref + m_0·λ·ė`,
/// `K = (μ − 1)(|f_d0| + k_s|x_b| + k_s|x_w|) + m_0·μ·φ`,
/// `f_d = f_d0 + K·val(S)` for `|S| ≤ Φ`, else `f_d0 + K·sgn(S)`,
/// where `val(S)` is the signed number S (in m/s). The printed law is kept as printed: with
/// `Φ = 1` it is the usual saturation `K·sat(S/Φ)`; for other `Φ` it jumps at `|S| = Φ`.
///
/// **Sign.** The thesis's `f_d` is the force `f` of eq 6.1, `m_b ẍ_b + k_s(x_b − x_w) + f = 0`,
/// i.e. positive when it resists extension — mrdamp's damper-force convention — so `f_d` is
/// passed to the damper controller unchanged. (Check: with `m_b = m_0` and `f = f_d`,
/// `Ṡ = −K·val(S)/m_0`, which drives `S` to 0.)
///
/// **Seat form** (eqs 7.10–7.15) is the same law: `F_d = −m_s0(u'_0 − K'·sgn S)` expands to
/// `f_d0 + K·sgn S` with `f_d0 = −m_s0·u'_0` and `K = m_s0·K'` (ψ for μ); use
/// [`SlidingModeParams::seat_chosen`] (`Φ = 0`).
///
/// Non-finite sensor values give a non-finite `f_d`, which the damper controllers turn into
/// the fail-safe command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlidingMode {
    p: SlidingModeParams,
}

impl SlidingMode {
    /// A validated controller.
    ///
    /// # Errors
    /// When `p` is invalid ([`SlidingModeParams::validate`]).
    pub fn new(p: SlidingModeParams) -> Result<Self, Error> {
        p.validate()?;
        Ok(Self { p })
    }
    /// Its parameters.
    pub fn params(&self) -> &SlidingModeParams {
        &self.p
    }
    /// The reference acceleration `ẍ_ref` (m/s²) of eq 6.4.
    #[inline]
    fn reference_acceleration(&self, s: &[f64; 2], x_w: f64) -> f64 {
        let p = &self.p;
        (-p.c_ref * s[1] - p.k_ref * (s[0] - x_w)) / p.m_ref
    }
    /// Every term of the control law for the reference state `s` and the observation `obs`.
    #[inline]
    pub fn terms(&self, s: &[f64; 2], obs: &Observation) -> SlidingTerms {
        let p = &self.p;
        let (x_b, x_w) = (obs.upper_displacement, obs.lower_displacement);
        let e = x_b - s[0];
        let e_dot = obs.upper_velocity - s[1];
        let sv = e_dot + p.lambda * e;
        let x_ref_ddot = self.reference_acceleration(s, x_w);
        let f_d0 = -p.k_s * (x_b - x_w) - p.m_0 * x_ref_ddot + p.m_0 * p.lambda * e_dot;
        let gain = (p.mu - 1.0) * (f_d0.abs() + p.k_s * x_b.abs() + p.k_s * x_w.abs()) + p.m_0 * p.mu * p.phi;
        let switching = if sv.abs() <= p.boundary { sv } else { sgn0(sv) };
        SlidingTerms { e, e_dot, s: sv, x_ref_ddot, f_d0, gain, f_d: f_d0 + gain * switching }
    }
}

impl SystemController for SlidingMode {
    type State = [f64; 2];
    fn state_names(&self) -> &'static [&'static str] {
        &["x_ref", "xdot_ref"]
    }
    fn initial_state(&self, obs: &Observation) -> [f64; 2] {
        [obs.upper_displacement, obs.upper_velocity]
    }
    #[inline]
    fn derivative(&self, s: &[f64; 2], obs: &Observation) -> [f64; 2] {
        [s[1], self.reference_acceleration(s, obs.lower_displacement)]
    }
    #[inline]
    fn desired_force(&mut self, s: &[f64; 2], obs: &Observation) -> f64 {
        self.terms(s, obs).f_d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn obs(x_b: f64, v_b: f64, x_w: f64) -> Observation {
        Observation {
            upper_displacement: x_b,
            upper_velocity: v_b,
            lower_displacement: x_w,
            ..Default::default()
        }
    }

    #[test]
    fn table_6_2_covers_the_loaded_body() {
        let p = SlidingModeParams::table_6_2();
        assert!(p.covers_mass(240.0) && p.covers_mass(160.0) && !p.covers_mass(251.0));
        let seat = SlidingModeParams::seat_chosen();
        assert!(seat.covers_mass(86.4) && seat.covers_mass(0.8 * 72.0) && seat.validate().is_ok());
        assert!((seat.k_ref - 18_000.0).abs() < 1e-9 && (seat.c_ref - 46_305.0).abs() < 1e-9);
    }

    #[test]
    fn hand_computed_terms() {
        let c = SlidingMode::new(SlidingModeParams::table_6_2()).unwrap();
        // x_b = 0.01, ẋ_b = 0.1, x_w = 0.002, reference at rest at 0.
        let t = c.terms(&[0.0, 0.0], &obs(0.01, 0.1, 0.002));
        let x_ref_ddot: f64 = -50_000.0 * (0.0 - 0.002) / 200.0; // 0.5 m/s²
        let f_d0: f64 = -16_000.0 * 0.008 - 200.0 * x_ref_ddot + 200.0 * 120.0 * 0.1; // 2172 N
        let k = 0.25 * (f_d0.abs() + 160.0 + 32.0) + 250.0;
        let s = 0.1 + 120.0 * 0.01; // 1.3 > Φ → sgn
        assert!((t.x_ref_ddot - x_ref_ddot).abs() < 1e-12);
        assert!((t.f_d0 - f_d0).abs() < 1e-9);
        assert!((t.gain - k).abs() < 1e-9);
        assert!((t.s - s).abs() < 1e-12);
        assert!((t.f_d - (f_d0 + k)).abs() < 1e-9);
        // Inside the boundary layer: K·val(S).
        let t = c.terms(&[0.0, 0.0], &obs(0.001, 0.05, 0.0));
        assert!((t.f_d - (t.f_d0 + t.gain * 0.17)).abs() < 1e-9, "{t:?}");
    }

    /// Eqs 7.13–7.15 written out literally give the same force as the shared law.
    #[test]
    fn seat_form_matches_eqs_7_13_to_7_15() {
        let p = SlidingModeParams::seat_chosen();
        let c = SlidingMode::new(p).unwrap();
        for &(x_s, v_s, x_b, r0, r1) in
            &[(0.01, 0.2, 0.003, 0.001, -0.05), (-0.02, 0.1, 0.01, 0.0, 0.3), (0.0, -0.3, -0.01, 0.004, 0.0)]
        {
            let s = [r0, r1];
            let e = x_s - r0;
            let e_dot = v_s - r1;
            let sv = e_dot + p.lambda * e;
            let x_ref_ddot = (-p.c_ref * r1 - p.k_ref * (r0 - x_b)) / p.m_ref;
            let u0 = p.k_s / p.m_0 * (x_s - x_b) - p.lambda * e_dot + x_ref_ddot;
            let kp = (p.mu - 1.0) * (u0.abs() + p.k_s / p.m_0 * x_b.abs() + p.k_s / p.m_0 * x_s.abs())
                + p.mu * p.phi;
            let f = -p.m_0 * (u0 - kp * sv.signum());
            let got = c.terms(&s, &obs(x_s, v_s, x_b)).f_d;
            assert!((got - f).abs() < 1e-9 * f.abs().max(1.0), "{got} vs {f}");
        }
    }

    /// With the nominal mass and `f = f_d`, `Ṡ = −K·val(S)/m_0`: the sliding variable decays.
    #[test]
    fn the_law_drives_s_to_zero_on_the_nominal_plant() {
        let p = SlidingModeParams::table_6_2();
        let c = SlidingMode::new(p).unwrap();
        let (x_b, v_b, x_w, s) = (0.004, 0.03, 0.001, [0.001, -0.01]);
        let t = c.terms(&s, &obs(x_b, v_b, x_w));
        let a_b = (-p.k_s * (x_b - x_w) - t.f_d) / p.m_0;
        let s_dot = a_b - t.x_ref_ddot + p.lambda * t.e_dot;
        assert!((s_dot + t.gain * t.s / p.m_0).abs() < 1e-9, "{s_dot}");
    }

    #[test]
    fn validation_names_fields() {
        let p = SlidingModeParams::table_6_2();
        let e = SlidingMode::new(SlidingModeParams { mu: 0.9, ..p }).unwrap_err();
        assert!(e.to_string().starts_with("mu = 0.9"), "{e}");
        let e = SlidingMode::new(SlidingModeParams { boundary: -1.0, ..p }).unwrap_err();
        assert!(e.to_string().starts_with("boundary = -1"), "{e}");
    }
}
