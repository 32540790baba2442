//! The classical skyhook, groundhook and hybrid desired-force laws (thesis §2.4.2.2, after
//! Karnopp and Ahmadian; the thesis gives no gains for them, see the presets).

use crate::ParameterError;
use crate::maths::sqrt;

/// Damping ratio `ζ = 0.7` of the presets' gains.
pub const PRESET_ZETA: f64 = 0.7;

/// `σ_sky = ẋ_u` (m/s), gated to zero when the damper cannot deliver it (`ẋ_u·ẋ_rel < 0`
/// would need an active force, and when the product is NaN), or left ungated.
#[inline]
fn sky_velocity(upper_velocity: f64, relative_velocity: f64, clipped: bool) -> f64 {
    let sky = upper_velocity;
    if !clipped || sky * relative_velocity >= 0.0 { sky } else { 0.0 }
}

/// `σ_gnd = −ẋ_l` (m/s), gated as [`sky_velocity`].
#[inline]
fn ground_velocity(lower_velocity: f64, relative_velocity: f64, clipped: bool) -> f64 {
    let gnd = -lower_velocity;
    if !clipped || gnd * relative_velocity >= 0.0 { gnd } else { 0.0 }
}

/// Skyhook parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(deny_unknown_fields))]
pub struct SkyhookParams {
    /// Skyhook damping `c_sky` (N·s/m), ≥ 0.
    pub c_sky: f64,
    /// Semi-active (on-off) gating: `f_d = 0` when `ẋ_u·ẋ_rel < 0`.
    pub clipped: bool,
}

impl SkyhookParams {
    /// `c_sky = 2ζ√(k_s·m_b0) = 2·0.7·√(16 000·200) ≈ 2504 N·s/m` (Tables 6.1, 6.2 nominal
    /// mass): the gain that would give the body mode on the suspension spring a damping ratio
    /// of 0.7 if the skyhook force were ideal; clipped. Not a thesis value.
    pub fn quarter_car() -> Self {
        Self { c_sky: 2.0 * PRESET_ZETA * sqrt(16_000.0_f64 * 200.0), clipped: true }
    }
    /// Checks `c_sky` finite and ≥ 0.
    ///
    /// # Errors
    /// [`ParameterError`] naming `c_sky`.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::ensure_non_negative("c_sky", self.c_sky, "N·s/m")
    }
}

/// Skyhook: `f_d = c_sky·ẋ_u` — the force of a damper from the upper mass (body, seat) to a
/// fixed point in the sky — with `ẋ_u = obs.upper_velocity`; when `clipped`, `f_d = 0`
/// whenever `ẋ_u·ẋ_rel < 0` (Karnopp's semi-active on-off skyhook), `ẋ_rel = obs.damper.xdot`.
///
/// Sign: a sky damper pushes the body with `−c_sky·ẋ_u`; the damper force acts on the upper
/// mass as `−f` (eq 6.1), hence `f_d = +c_sky·ẋ_u`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Skyhook {
    p: SkyhookParams,
}

impl Skyhook {
    /// A validated controller.
    ///
    /// # Errors
    /// When `p` is invalid.
    pub fn new(p: SkyhookParams) -> Result<Self, ParameterError> {
        p.validate()?;
        Ok(Self { p })
    }
    /// Its parameters.
    pub fn params(&self) -> &SkyhookParams {
        &self.p
    }
    /// The desired force `f_d = c_sky·σ_sky` (N) for the upper mass's velocity `ẋ_u` (m/s)
    /// and the damper's relative velocity `ẋ_rel` (m/s).
    #[inline]
    pub fn force(&self, upper_velocity: f64, relative_velocity: f64) -> f64 {
        self.p.c_sky * sky_velocity(upper_velocity, relative_velocity, self.p.clipped)
    }
}

/// Groundhook parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(deny_unknown_fields))]
pub struct GroundhookParams {
    /// Groundhook damping `c_gnd` (N·s/m), ≥ 0.
    pub c_gnd: f64,
    /// Semi-active gating: `f_d = 0` when `−ẋ_l·ẋ_rel < 0`.
    pub clipped: bool,
}

impl GroundhookParams {
    /// `c_gnd = 2ζ√((k_s + k_t)·m_w) = 2·0.7·√(176 000·36) ≈ 3524 N·s/m` (Table 6.1): damping
    /// ratio 0.7 of the wheel-hop mode if the groundhook force were ideal; clipped. Not a
    /// thesis value.
    pub fn quarter_car() -> Self {
        Self { c_gnd: 2.0 * PRESET_ZETA * sqrt(176_000.0_f64 * 36.0), clipped: true }
    }
    /// Checks `c_gnd` finite and ≥ 0.
    ///
    /// # Errors
    /// [`ParameterError`] naming `c_gnd`.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::ensure_non_negative("c_gnd", self.c_gnd, "N·s/m")
    }
}

/// Groundhook: `f_d = −c_gnd·ẋ_l` — a damper from the lower mass (wheel) to the ground — with
/// `ẋ_l = obs.lower_velocity`; when `clipped`, `f_d = 0` whenever `−ẋ_l·ẋ_rel < 0`.
///
/// Sign: the damper force acts on the lower mass as `+f` (eq 6.1b), and a ground damper pushes
/// the wheel with `−c_gnd·ẋ_l`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Groundhook {
    p: GroundhookParams,
}

impl Groundhook {
    /// A validated controller.
    ///
    /// # Errors
    /// When `p` is invalid.
    pub fn new(p: GroundhookParams) -> Result<Self, ParameterError> {
        p.validate()?;
        Ok(Self { p })
    }
    /// Its parameters.
    pub fn params(&self) -> &GroundhookParams {
        &self.p
    }
    /// The desired force `f_d = c_gnd·σ_gnd` (N) for the lower mass's velocity `ẋ_l` (m/s)
    /// and the damper's relative velocity `ẋ_rel` (m/s).
    #[inline]
    pub fn force(&self, lower_velocity: f64, relative_velocity: f64) -> f64 {
        self.p.c_gnd * ground_velocity(lower_velocity, relative_velocity, self.p.clipped)
    }
}

/// Hybrid parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(deny_unknown_fields))]
pub struct HybridParams {
    /// Skyhook damping `c_sky` (N·s/m), ≥ 0.
    pub c_sky: f64,
    /// Groundhook damping `c_gnd` (N·s/m), ≥ 0.
    pub c_gnd: f64,
    /// Blend `α` (dimensionless) in `[0, 1]`: 1 is pure skyhook, 0 pure groundhook.
    pub alpha: f64,
    /// Semi-active gating of each part, as in [`Skyhook`] and [`Groundhook`].
    pub clipped: bool,
}

impl HybridParams {
    /// `α = 0.5` with the [`SkyhookParams::quarter_car`] and [`GroundhookParams::quarter_car`]
    /// gains; clipped. Not a thesis value.
    pub fn quarter_car() -> Self {
        Self {
            c_sky: SkyhookParams::quarter_car().c_sky,
            c_gnd: GroundhookParams::quarter_car().c_gnd,
            alpha: 0.5,
            clipped: true,
        }
    }
    /// Checks the gains finite and ≥ 0 and `alpha` within [0, 1].
    ///
    /// # Errors
    /// [`ParameterError`] naming the first offending field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::ensure_non_negative("c_sky", self.c_sky, "N·s/m")?;
        ParameterError::ensure_non_negative("c_gnd", self.c_gnd, "N·s/m")?;
        ParameterError::ensure_range("alpha", self.alpha, 0.0, 1.0, "dimensionless")
    }
}

/// Hybrid (Ahmadian): `f_d = α·c_sky·σ_sky + (1 − α)·c_gnd·σ_gnd` with `σ_sky = ẋ_u`,
/// `σ_gnd = −ẋ_l`, each gated as in [`Skyhook`] and [`Groundhook`] when `clipped`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hybrid {
    p: HybridParams,
}

impl Hybrid {
    /// A validated controller.
    ///
    /// # Errors
    /// When `p` is invalid.
    pub fn new(p: HybridParams) -> Result<Self, ParameterError> {
        p.validate()?;
        Ok(Self { p })
    }
    /// Its parameters.
    pub fn params(&self) -> &HybridParams {
        &self.p
    }
    /// The desired force (N) for the upper and lower masses' velocities `ẋ_u`, `ẋ_l` and the
    /// damper's relative velocity `ẋ_rel` (m/s).
    #[inline]
    pub fn force(&self, upper_velocity: f64, lower_velocity: f64, relative_velocity: f64) -> f64 {
        let p = &self.p;
        let sky = sky_velocity(upper_velocity, relative_velocity, p.clipped);
        let gnd = ground_velocity(lower_velocity, relative_velocity, p.clipped);
        p.alpha * p.c_sky * sky + (1.0 - p.alpha) * p.c_gnd * gnd
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::string::ToString;

    /// `(ẋ_u, ẋ_l, ẋ_rel = ẋ_u − ẋ_l)`.
    fn motion(v_u: f64, v_l: f64) -> (f64, f64, f64) {
        (v_u, v_l, v_u - v_l)
    }

    #[test]
    fn skyhook_gates_and_signs() {
        let c = Skyhook::new(SkyhookParams { c_sky: 1000.0, clipped: true }).unwrap();
        let sky = |(u, _, rel): (f64, f64, f64)| c.force(u, rel);
        // Body up, extending: the damper resists extension, pulling the body down: f > 0.
        assert_eq!(sky(motion(0.2, 0.1)), 200.0);
        // Body up but compressing: would need an active push: 0.
        assert_eq!(sky(motion(0.2, 0.3)), 0.0);
        let u = Skyhook::new(SkyhookParams { c_sky: 1000.0, clipped: false }).unwrap();
        let (v_u, _, rel) = motion(0.2, 0.3);
        assert_eq!(u.force(v_u, rel), 200.0);
        assert!((SkyhookParams::quarter_car().c_sky - 2504.4).abs() < 0.1);
    }

    #[test]
    fn groundhook_and_hybrid() {
        let g = Groundhook::new(GroundhookParams { c_gnd: 1000.0, clipped: true }).unwrap();
        let gnd = |(_, l, rel): (f64, f64, f64)| g.force(l, rel);
        // Wheel moving down, damper extending: resisting extension pulls the wheel up: f > 0.
        assert_eq!(gnd(motion(0.0, -0.1)), 100.0);
        // Wheel moving up, damper compressing: resisting compression pushes the wheel down.
        assert_eq!(gnd(motion(0.0, 0.1)), -100.0);
        // Wheel moving up while extending: would need an active pull-down: 0.
        assert_eq!(gnd(motion(0.3, 0.1)), 0.0);
        let p = HybridParams { c_sky: 1000.0, c_gnd: 2000.0, alpha: 0.25, clipped: true };
        let h = Hybrid::new(p).unwrap();
        let (u, l, rel) = motion(0.2, -0.1);
        assert!((h.force(u, l, rel) - (0.25 * 200.0 + 0.75 * 200.0)).abs() < 1e-12);
        let e = Hybrid::new(HybridParams { alpha: 1.5, ..p }).unwrap_err();
        assert!(e.to_string().starts_with("alpha = 1.5"), "{e}");
    }
}
