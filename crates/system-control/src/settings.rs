//! The sliding mode's user-facing settings: what a scenario (and `mrdamp simulate --smc-…`)
//! may change, defaulting to Table 6.2.

use mrdamp_core::{Error, PhysicalRange, ensure_positive};
use serde::{Deserialize, Serialize};

use crate::SlidingModeParams;

/// Settings of the model-reference sliding mode (eqs 6.4–6.11), as a scenario lists them.
///
/// Every default is the thesis's **Table 6.2** (`λ = 120 1/s`, `μ = 1.25`, `φ = 1 m/s²`,
/// `Φ = 1 m/s`, `c_s,ref = 128 625 N·s/m`, `k_s,ref = 50 kN/m`, `m_b,ref = m_b0 = 200 kg`).
/// SPEC §8: these stay the defaults; other values are sensitivities, reported as such.
///
/// **Vehicle** ([`SlidingModeSettings::vehicle`]): every field is used, with the compensated
/// spring `k_s = 16 kN/m` of Table 6.1.
///
/// **Seat** ([`SlidingModeSettings::seat`]): the gains `λ`, `μ` (ψ of eq 7.12) and `φ` carry
/// over — [`SlidingModeParams::seat_chosen`] takes the vehicle's by construction — while the
/// seat's reference model, nominal mass and boundary layer (`Φ = 0`, eq 7.13) stay the chosen
/// seat values (the thesis prints none for the seat).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SlidingModeSettings {
    /// Sliding-surface slope `λ` (1/s), finite and ≥ 0 (eq 6.5). Table 6.2: 120.
    pub lambda: f64,
    /// Mass-uncertainty bound `μ` (dimensionless), finite and ≥ 1 (eq 6.10). Table 6.2: 1.25.
    pub mu: f64,
    /// Reaching-condition constant `φ` (m/s²), finite and ≥ 0 (eq 6.9). Table 6.2: 1.
    pub phi: f64,
    /// Boundary-layer width `Φ` (m/s), finite and > 0 (eq 6.7). Table 6.2: 1.
    pub boundary: f64,
    /// Reference skyhook damping `c_s,ref` (N·s/m), finite and > 0 (eq 6.4). Table 6.2: 128 625.
    pub c_ref: f64,
    /// Reference stiffness `k_s,ref` (N/m), finite and > 0 (eq 6.4). Table 6.2: 50 000.
    pub k_ref: f64,
    /// Nominal body mass `m_b0` (kg), finite and > 0 (eq 6.8). Table 6.2: 200.
    pub m_0: f64,
    /// Reference-model mass `m_b,ref` (kg), finite and > 0 (eq 6.4). Table 6.2: 200.
    pub m_ref: f64,
}

impl Default for SlidingModeSettings {
    /// Table 6.2.
    fn default() -> Self {
        Self::table_6_2()
    }
}

impl SlidingModeSettings {
    /// Table 6.2 (the defaults).
    pub const fn table_6_2() -> Self {
        let p = SlidingModeParams::table_6_2();
        Self {
            lambda: p.lambda,
            mu: p.mu,
            phi: p.phi,
            boundary: p.boundary,
            c_ref: p.c_ref,
            k_ref: p.k_ref,
            m_0: p.m_0,
            m_ref: p.m_ref,
        }
    }

    /// Checks every field against the range in its doc comment.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field (`lambda`, `mu`, …) and
    /// its valid range.
    pub fn validate(&self) -> Result<(), Error> {
        PhysicalRange::RATE.of("lambda", self.lambda)?;
        mrdamp_core::ensure_range("mu", self.mu, 1.0, 1e3, "dimensionless")?;
        PhysicalRange::ACCELERATION.of("phi", self.phi)?;
        ensure_positive("boundary", self.boundary, "m/s")?;
        PhysicalRange::VELOCITY.of("boundary", self.boundary)?;
        ensure_positive("c_ref", self.c_ref, "N·s/m")?;
        PhysicalRange::DAMPING.of("c_ref", self.c_ref)?;
        ensure_positive("k_ref", self.k_ref, "N/m")?;
        PhysicalRange::STIFFNESS.of("k_ref", self.k_ref)?;
        PhysicalRange::MASS.of("m_0", self.m_0)?;
        PhysicalRange::MASS.of("m_ref", self.m_ref)
    }

    /// The quarter car's controller parameters: every setting, with Table 6.1's `k_s`.
    ///
    /// # Errors
    /// As [`SlidingModeSettings::validate`].
    pub fn vehicle(&self) -> Result<SlidingModeParams, Error> {
        self.validate()?;
        Ok(SlidingModeParams {
            m_0: self.m_0,
            m_ref: self.m_ref,
            c_ref: self.c_ref,
            k_ref: self.k_ref,
            mu: self.mu,
            lambda: self.lambda,
            phi: self.phi,
            boundary: self.boundary,
            ..SlidingModeParams::table_6_2()
        })
    }

    /// The seat's controller parameters: [`SlidingModeParams::seat_chosen`] with these gains
    /// `λ`, `μ`, `φ` (see the type's doc).
    ///
    /// # Errors
    /// As [`SlidingModeSettings::validate`].
    pub fn seat(&self) -> Result<SlidingModeParams, Error> {
        self.validate()?;
        Ok(SlidingModeParams {
            mu: self.mu,
            lambda: self.lambda,
            phi: self.phi,
            ..SlidingModeParams::seat_chosen()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_presets() {
        let s = SlidingModeSettings::default();
        assert_eq!(s.vehicle().unwrap(), SlidingModeParams::table_6_2());
        assert_eq!(s.seat().unwrap(), SlidingModeParams::seat_chosen());
        // A partial scenario entry keeps Table 6.2 for the rest.
        let p: SlidingModeSettings = serde_json::from_str(r#"{"lambda": 0}"#).unwrap();
        assert_eq!(p, SlidingModeSettings { lambda: 0.0, ..s });
        assert!(serde_json::from_str::<SlidingModeSettings>(r#"{"lamda": 0}"#).is_err());
    }

    #[test]
    fn ranges_are_checked_and_zero_slope_accepted() {
        let s = SlidingModeSettings::default();
        let zero = SlidingModeSettings { lambda: 0.0, phi: 0.0, mu: 1.0, ..s };
        assert_eq!(zero.vehicle().unwrap().lambda, 0.0);
        assert_eq!(zero.seat().unwrap().lambda, 0.0);
        for (bad, field) in [
            (SlidingModeSettings { lambda: -1.0, ..s }, "lambda"),
            (SlidingModeSettings { lambda: f64::NAN, ..s }, "lambda"),
            (SlidingModeSettings { mu: 0.99, ..s }, "mu"),
            (SlidingModeSettings { phi: -0.1, ..s }, "phi"),
            (SlidingModeSettings { boundary: 0.0, ..s }, "boundary"),
            (SlidingModeSettings { c_ref: 0.0, ..s }, "c_ref"),
            (SlidingModeSettings { k_ref: f64::INFINITY, ..s }, "k_ref"),
            (SlidingModeSettings { m_0: -200.0, ..s }, "m_0"),
            (SlidingModeSettings { m_ref: 0.0, ..s }, "m_ref"),
        ] {
            let e = bad.vehicle().unwrap_err();
            assert!(e.to_string().starts_with(&format!("{field} = ")), "{e}");
        }
    }
}
