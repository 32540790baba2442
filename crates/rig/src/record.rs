//! Records of rig runs.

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

/// A test record: every signal at `t_k = k·dt`. Row `k` holds the measured displacement and
/// force at `t_k` and the voltage commanded at `t_k` (held over `[t_k, t_{k+1}]`), as in
/// `mrdamp_sim` records.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RigRecord {
    /// Sample interval (s).
    pub dt: f64,
    /// Time (s).
    pub t: Vec<f64>,
    /// Measured displacement (m).
    pub x: Vec<f64>,
    /// Command voltage (V).
    pub v: Vec<f64>,
    /// Measured force (N), positive resisting extension.
    pub force: Vec<f64>,
    /// Surface temperature (°C).
    pub temperature: Vec<f64>,
    /// The true signals, when the record comes from a simulated run.
    pub truth: Option<RigTruth>,
}

impl RigRecord {
    /// An empty record reserving `capacity` samples.
    pub(crate) fn with_capacity(dt: f64, capacity: usize) -> Self {
        let c = || Vec::with_capacity(capacity);
        Self {
            dt,
            t: c(),
            x: c(),
            v: c(),
            force: c(),
            temperature: c(),
            truth: Some(RigTruth { x_command: c(), x: c(), velocity: c(), force: c() }),
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when the record holds no sample.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The samples `[start, end)` as a new record.
    pub fn slice(&self, start: usize, end: usize) -> Self {
        let end = end.min(self.len());
        let start = start.min(end);
        let s = |v: &Vec<f64>| v[start..end].to_vec();
        Self {
            dt: self.dt,
            t: s(&self.t),
            x: s(&self.x),
            v: s(&self.v),
            force: s(&self.force),
            temperature: s(&self.temperature),
            truth: self.truth.as_ref().map(|tr| RigTruth {
                x_command: s(&tr.x_command),
                x: s(&tr.x),
                velocity: s(&tr.velocity),
                force: s(&tr.force),
            }),
        }
    }
}
