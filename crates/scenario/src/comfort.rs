//! The ride comfort of a run (ISO 2631-1 through `mrdamp-comfort`): the `comfort` object of
//! `mrdamp simulate --format json` and of the Python package's `simulate`.

use mrdamp_comfort::{WeightedSummary, Weighting};
use mrdamp_core::Error;
use mrdamp_sim::Record;
use serde::Serialize;

use crate::ScenarioResult;

/// Wk-weighted `a_w` (m/s²) and VDV (m/s^1.75) of a run's body acceleration (of the quarter
/// car beneath a seat, for the seat) and of the seat acceleration where there is a seat.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RunComfort {
    /// Of `body_acceleration`, when the record has it.
    pub body: Option<WeightedSummary>,
    /// Of `seat_acceleration`, where there is a seat.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seat: Option<WeightedSummary>,
    /// The weighting, always `wk` (vertical).
    pub weighting: &'static str,
}

/// Wk `a_w` and VDV of `column` of `record`, or `None` when it has no such column.
fn summary(record: &Record, column: &str) -> Result<Option<WeightedSummary>, Error> {
    record.column(column).map(|c| WeightedSummary::of(c, record.dt, Weighting::Wk)).transpose()
}

impl ScenarioResult {
    /// The run's comfort; `None` when the sample interval is too coarse for the weighting
    /// (`dt` > 2.5 ms).
    pub fn comfort(&self) -> Option<RunComfort> {
        let body = summary(self.vehicle_record.as_ref().unwrap_or(&self.record), "body_acceleration");
        let seat = summary(&self.record, "seat_acceleration");
        match (body, seat) {
            (Ok(body), Ok(seat)) => Some(RunComfort { body, seat, weighting: "wk" }),
            _ => None,
        }
    }
}
