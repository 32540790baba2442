//! The passive rows of Tables 6.4, 6.5 and 7.2: deterministic, and comparable to print.

use mrdamp_core::Error;
use mrdamp_road::{BumpParams, RoadSpec};
use mrdamp_scenario::{PlantKind, Scenario, ScenarioResult, Suspension, run};
use mrdamp_sim::SimConfig;
use serde::{Deserialize, Serialize};

/// Duration (s) of every bump run, the bump's default run length: the bump ends by 1.43 s at
/// V₀; 5 s lets the body settle (the PTP values are reached in the first two seconds).
pub const BUMP_DURATION: f64 = mrdamp_road::RoadSpec::BUMP_DURATION;

/// Peak-to-peak values of one quarter-car bump run (Tables 6.4, 6.5).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct QuarterCarPtp {
    /// Suspension working space, PTP (m).
    pub sws: f64,
    /// Body acceleration, PTP (m/s²).
    pub body_acceleration: f64,
    /// Dynamic tyre load, PTP (N).
    pub dynamic_tyre_load: f64,
}

/// Peak-to-peak values of one seat bump run (Table 7.2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatPtp {
    /// Seat travel, PTP (m).
    pub seat_travel: f64,
    /// Seat acceleration, PTP (m/s²).
    pub seat_acceleration: f64,
}

fn bump_scenario(
    plant: PlantKind,
    suspension: Suspension,
    base: Option<Suspension>,
    speed: f64,
    sim: SimConfig,
) -> Scenario {
    Scenario::new(
        plant,
        RoadSpec::Bump { speed },
        suspension,
        base,
        SimConfig { duration: BUMP_DURATION, ..sim },
    )
}

fn metric(r: &ScenarioResult, name: &str) -> Result<f64, Error> {
    r.metrics.get(name).map(|m| m.ptp).ok_or_else(|| Error::data("scenario", format!("no signal `{name}`")))
}

/// The quarter car on the bump at `speed` (m/s) with a suspension: PTP of SWS, BA, DTL.
pub fn quarter_car_bump(suspension: Suspension, speed: f64, sim: SimConfig) -> Result<QuarterCarPtp, Error> {
    let r = run(&bump_scenario(PlantKind::QuarterCar, suspension, None, speed, sim))?;
    Ok(QuarterCarPtp {
        sws: metric(&r, "sws")?,
        body_acceleration: metric(&r, "body_acceleration")?,
        dynamic_tyre_load: metric(&r, "dynamic_tyre_load")?,
    })
}

/// The seat on the bump at `speed`: PTP of seat travel and acceleration.
pub fn seat_bump(seat: Suspension, base: Suspension, speed: f64, sim: SimConfig) -> Result<SeatPtp, Error> {
    let r = run(&bump_scenario(PlantKind::Seat, seat, Some(base), speed, sim))?;
    Ok(SeatPtp {
        seat_travel: metric(&r, "seat_travel")?,
        seat_acceleration: metric(&r, "seat_acceleration")?,
    })
}

/// One passive row of Table 6.5: a suspension at V₀, 2V₀, 4V₀.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeedRow {
    /// `conventional-passive` or `mr-passive`.
    pub system: String,
    /// Speeds (m/s): V₀, 2V₀, 4V₀.
    pub speeds: [f64; 3],
    /// PTP values at each speed.
    pub values: [QuarterCarPtp; 3],
}

/// The passive results: Table 6.4 rows (V₀), Table 6.5 rows (V₀, 2V₀, 4V₀), Table 7.2 Pas/Pas.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PassiveTables {
    /// Table 6.5's passive rows; their V₀ column is Table 6.4's.
    pub table_6_5: Vec<SpeedRow>,
    /// Table 7.2's Pas/Pas row.
    pub table_7_2_pas_pas: SeatPtp,
    /// The engine settings used.
    pub sim: SimConfig,
}

/// Runs every passive row on the default engine settings `sim` (duration is overridden).
pub fn passive_tables(sim: SimConfig) -> Result<PassiveTables, Error> {
    let v0 = BumpParams::THESIS_SPEED;
    let speeds = [v0, 2.0 * v0, 4.0 * v0];
    let mut table_6_5 = Vec::new();
    for (system, susp) in
        [("conventional-passive", Suspension::Passive), ("mr-passive", Suspension::MrPassive)]
    {
        let mut values = [QuarterCarPtp { sws: 0.0, body_acceleration: 0.0, dynamic_tyre_load: 0.0 }; 3];
        for (v, s) in values.iter_mut().zip(speeds) {
            *v = quarter_car_bump(susp, s, sim)?;
        }
        table_6_5.push(SpeedRow { system: system.to_string(), speeds, values });
    }
    let table_7_2_pas_pas = seat_bump(Suspension::Passive, Suspension::Passive, v0, sim)?;
    Ok(PassiveTables { table_6_5, table_7_2_pas_pas, sim: SimConfig { duration: BUMP_DURATION, ..sim } })
}
