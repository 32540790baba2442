//! The networks' view of a damper test record ([`mrdamp_records::DamperRecord`]).

use mrdamp_records::DamperRecord;

use crate::narx::Direction;

impl Direction {
    /// The network channels `(exogenous 0, x, output)` of `record` for this direction:
    /// `(voltage, x, force)` for a direct network, `(force, x, voltage)` for an inverse one.
    pub fn channels(self, record: &DamperRecord) -> (&[f64], &[f64], &[f64]) {
        match self {
            Self::Direct => (&record.voltage, &record.x, &record.force),
            Self::Inverse => (&record.force, &record.x, &record.voltage),
        }
    }
}
