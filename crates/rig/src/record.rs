//! Records of rig runs: the measured [`DamperRecord`] and, for simulated runs, the truth.

use std::ops::{Deref, DerefMut};

use mrdamp_records::DamperRecord;
use serde::{Deserialize, Serialize};

/// What truly happened during a simulated run (absent from records read back from CSV).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RigTruth {
    /// Commanded displacement (m).
    pub x_command: Vec<f64>,
    /// True head displacement (m).
    pub x: Vec<f64>,
    /// True head velocity (m/s).
    pub velocity: Vec<f64>,
    /// The damper model's true force (N).
    pub force: Vec<f64>,
}

/// A rig test record: the measured signals at `t_k = k·dt` as a [`DamperRecord`] (row `k`
/// holds the measured displacement and force at `t_k`, the voltage commanded at `t_k` and
/// held over `[t_k, t_{k+1}]`, the surface temperature, and the velocity differentiated from
/// the measured displacement), plus the true signals when the record comes from a simulated
/// run. It dereferences to its [`DamperRecord`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RigRecord {
    /// The measured record.
    pub record: DamperRecord,
    /// The true signals, when the record comes from a simulated run.
    pub truth: Option<RigTruth>,
}

impl Deref for RigRecord {
    type Target = DamperRecord;
    fn deref(&self) -> &DamperRecord {
        &self.record
    }
}

impl DerefMut for RigRecord {
    fn deref_mut(&mut self) -> &mut DamperRecord {
        &mut self.record
    }
}

impl RigRecord {
    /// The samples `[start, end)` as a new record (the truth with them).
    pub fn slice(&self, start: usize, end: usize) -> Self {
        let end = end.min(self.len());
        let start = start.min(end);
        let s = |v: &Vec<f64>| v[start..end].to_vec();
        Self {
            record: self.record.slice(start..end),
            truth: self.truth.as_ref().map(|tr| RigTruth {
                x_command: s(&tr.x_command),
                x: s(&tr.x),
                velocity: s(&tr.velocity),
                force: s(&tr.force),
            }),
        }
    }

    /// The measured record, without the truth.
    pub fn into_record(self) -> DamperRecord {
        self.record
    }
}
