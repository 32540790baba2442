//! Prescribed excitations.

use crate::Excitation;

/// A prescribed vertical excitation: a road profile under the tyre, or the base motion of a
/// seat. Displacement in m, velocity in m/s, acceleration in m/s², time in s.
pub trait Road {
    /// The excitation at time `t` (s).
    fn excitation(&self, t: f64) -> Excitation;
    /// A short name for reports (e.g. `bump`).
    fn name(&self) -> &str;
}

impl<R: Road + ?Sized> Road for &R {
    fn excitation(&self, t: f64) -> Excitation {
        (**self).excitation(t)
    }
    fn name(&self) -> &str {
        (**self).name()
    }
}
