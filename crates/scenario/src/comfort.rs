//! The ride comfort of a run (ISO 2631-1 through `mrdamp-comfort`): the `comfort` object of
//! `mrdamp simulate --format json` and of the Python package's `simulate`.

use mrdamp_comfort::WeightedSummary;
use mrdamp_core::Error;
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

/// The comfort of a run from the summaries of its body and seat accelerations (`Ok(None)`
/// for a column the run has not); `None` when the sample interval is too coarse for the
/// weighting (`dt` > 2.5 ms).
pub(crate) fn run_comfort(
    body: Result<Option<WeightedSummary>, Error>,
    seat: Result<Option<WeightedSummary>, Error>,
) -> Option<RunComfort> {
    match (body, seat) {
        (Ok(body), Ok(seat)) => Some(RunComfort { body, seat, weighting: "wk" }),
        _ => None,
    }
}

impl ScenarioResult {
    /// The run's comfort; `None` when the sample interval is too coarse for the weighting
    /// (`dt` > 2.5 ms).
    pub fn comfort(&self) -> Option<RunComfort> {
        self.ride_comfort
    }
}
