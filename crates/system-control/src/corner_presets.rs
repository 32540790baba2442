//! Presets for one corner of a vehicle: the quarter-car presets' rules applied to the
//! corner's share of the body mass, its spring and its wheel, so that every system
//! controller can run per corner ([`crate::PerCorner`]) on a half or full car.

use crate::hooks::PRESET_ZETA;
use crate::{GroundhookParams, HybridParams, SkyhookParams, SlidingModeParams};

/// One corner of a vehicle as its controllers see it: a quarter car whose upper mass is the
/// body's static share at that corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CornerProperties {
    /// The body mass the corner carries statically (kg).
    pub mass: f64,
    /// The corner's suspension stiffness `k_s` (N/m).
    pub stiffness: f64,
    /// The corner's wheel (unsprung) mass `m_w` (kg).
    pub wheel_mass: f64,
    /// The corner's tyre stiffness `k_t` (N/m).
    pub tyre_stiffness: f64,
}

impl SkyhookParams {
    /// [`SkyhookParams::quarter_car`]'s rule at a corner: `c_sky = 2ζ√(k_s·m)`, ζ = 0.7,
    /// clipped. Not from a source.
    pub fn corner(c: &CornerProperties) -> Self {
        Self { c_sky: 2.0 * PRESET_ZETA * (c.stiffness * c.mass).sqrt(), clipped: true }
    }
}

impl GroundhookParams {
    /// [`GroundhookParams::quarter_car`]'s rule at a corner: `c_gnd = 2ζ√((k_s + k_t)·m_w)`,
    /// ζ = 0.7, clipped. Not from a source.
    pub fn corner(c: &CornerProperties) -> Self {
        Self {
            c_gnd: 2.0 * PRESET_ZETA * ((c.stiffness + c.tyre_stiffness) * c.wheel_mass).sqrt(),
            clipped: true,
        }
    }
}

impl HybridParams {
    /// [`HybridParams::quarter_car`]'s rule at a corner: α = 0.5 with the corner's
    /// [`SkyhookParams::corner`] and [`GroundhookParams::corner`] gains; clipped.
    pub fn corner(c: &CornerProperties) -> Self {
        Self {
            c_sky: SkyhookParams::corner(c).c_sky,
            c_gnd: GroundhookParams::corner(c).c_gnd,
            alpha: 0.5,
            clipped: true,
        }
    }
}

impl SlidingModeParams {
    /// Table 6.2 scaled to a corner, as [`SlidingModeParams::seat_chosen`] scales it to the
    /// seat: `m_0 = m_ref = m` (the corner's static share, so no mass uncertainty is
    /// designed in beyond `μ = 1.25`), the reference per unit mass of Table 6.2
    /// (`k_ref = 250 s⁻²·m`, `c_ref = 643.125 s⁻¹·m`), the corner's `k_s`, and Table 6.2's
    /// `λ = 120 1/s`, `φ = 1 m/s²`, `Φ = 1 m/s`. Not from a source.
    pub fn corner(c: &CornerProperties) -> Self {
        let t = Self::table_6_2();
        Self {
            m_0: c.mass,
            m_ref: c.mass,
            c_ref: t.c_ref / t.m_ref * c.mass,
            k_ref: t.k_ref / t.m_ref * c.mass,
            k_s: c.stiffness,
            ..t
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_6_1_corner_gives_the_quarter_car_presets() {
        // Table 6.1 with the presets' nominal body mass 200 kg (Table 6.2's m_b0; the true
        // m_b is 240 kg), k_s = 16 kN/m, m_w = 36 kg, k_t = 160 kN/m.
        let qc = CornerProperties {
            mass: 200.0,
            stiffness: 16_000.0,
            wheel_mass: 36.0,
            tyre_stiffness: 160_000.0,
        };
        assert!((SkyhookParams::corner(&qc).c_sky - SkyhookParams::quarter_car().c_sky).abs() < 1e-9);
        assert!((GroundhookParams::corner(&qc).c_gnd - GroundhookParams::quarter_car().c_gnd).abs() < 1e-9);
        assert_eq!(HybridParams::corner(&qc), HybridParams::quarter_car());
        assert_eq!(SlidingModeParams::corner(&qc), SlidingModeParams::table_6_2());
        // A corner with four times the mass: √4 = 2 × the sky gain, 4 × the reference.
        let heavy = CornerProperties { mass: 800.0, ..qc };
        assert!((SkyhookParams::corner(&heavy).c_sky - 2.0 * SkyhookParams::corner(&qc).c_sky).abs() < 1e-9);
        let s = SlidingModeParams::corner(&heavy);
        assert!((s.k_ref - 4.0 * 50_000.0).abs() < 1e-9 && s.validate().is_ok());
    }
}
