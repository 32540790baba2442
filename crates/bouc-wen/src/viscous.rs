//! The linear viscous damper of the conventional passive suspension (eq 6.2a).

use mrdamp_core::{Damper, DamperEval, DamperKinematics, Error, ensure_non_negative};
use serde::{Deserialize, Serialize};

/// `F = c·ẋ`; `c` in N·s/m. No internal states; the voltage is ignored.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearViscous {
    /// Damping coefficient (N·s/m).
    pub c: f64,
}

impl LinearViscous {
    /// Table 6.1: the quarter car's conventional damper, 980 N·s/m.
    pub const fn table_6_1() -> Self {
        Self { c: 980.0 }
    }
    /// Section 7.2: the passive seat's damper, 830 N·s/m.
    pub const fn seat_section_7_2() -> Self {
        Self { c: 830.0 }
    }
    /// A validated damper.
    pub fn new(c: f64) -> Result<Self, Error> {
        ensure_non_negative("c", c, "N·s/m")?;
        Ok(Self { c })
    }
}

impl Damper for LinearViscous {
    type State = [f64; 0];
    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }
    fn rest_state(&self, _: f64, _: f64) -> [f64; 0] {
        []
    }
    #[inline]
    fn evaluate(&self, _: &[f64; 0], k: DamperKinematics, _: f64) -> DamperEval<[f64; 0]> {
        DamperEval { force: self.c * k.xdot, derivative: [] }
    }
}
