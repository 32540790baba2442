//! The seat on the body of a separately solved quarter car (eqs 7.1–7.2), both loops run in
//! step: the quarter car in a second thread sends its body motion, in chunks, through a
//! bounded channel to the seat's base ([`StreamedBaseMotion`]), so neither loop keeps more
//! than a few chunks and the memory does not grow with the duration.
//!
//! Deterministic by construction: the seat reads the body's samples by index, whatever the
//! scheduling. Errors: a quarter car that fails before it starts, or before a sample the
//! seat needs, is the run's error (the seat, starved, stops); a seat that fails on its own
//! hangs up, which stops the quarter car, and is the run's error. So when both fail, the
//! first in simulated time is reported. A panic in either thread
//! is the run's panic; neither side can wait for ever on the other.

use std::sync::mpsc::{SyncSender, sync_channel};

use mrdamp_bouc_wen::ParametricDamper;
use mrdamp_comfort::WeightedSummary;
use mrdamp_core::{Error, Excitation, PlantOutputs};
use mrdamp_plants::{QuarterCar, Seat, SeatParams};
use mrdamp_road::{AnyRoad, BaseMotion, StreamedBaseMotion};
use mrdamp_sim::{Record, Sink};

use crate::summary::{Forward, Summarise};
use crate::{ControllerSpec, Hardware, RunSummary, Scenario, Sinks, Suspension, Target, summary_of};

/// The columns of the quarter car's rows that drive a seat: displacement, velocity and
/// acceleration of its body.
const BASE_COLUMNS: [&str; 3] = ["x_b", "xdot_b", "body_acceleration"];

/// Samples of body motion per message (24 B each, ≈ 98 kB a chunk).
const CHUNK: usize = 4096;

/// Chunks the quarter car may send ahead of the seat (the channel's bound).
const CHUNKS_IN_FLIGHT: usize = 4;

/// The quarter car's body motion as a seat base: `x_b`, `ẋ_b`, `ẍ_b` at every sample of a
/// record kept whole.
///
/// # Errors
/// [`Error::Data`] when the record lacks one of the columns; as [`BaseMotion::new`].
pub fn body_motion(record: &Record) -> Result<BaseMotion, Error> {
    let col = |name: &str| {
        record
            .column(name)
            .map(<[f64]>::to_vec)
            .ok_or_else(|| Error::data("quarter-car record", format!("no `{name}`")))
    };
    let [x, v, a] = BASE_COLUMNS;
    BaseMotion::new(record.dt, col(x)?, col(v)?, col(a)?)
}

/// The sink that sends the quarter car's body motion to the seat, [`CHUNK`] samples a
/// message, after an empty one when the run begins (the seat's sign that the quarter car
/// started).
struct BaseRows {
    to_seat: SyncSender<Vec<Excitation>>,
    columns: [usize; 3],
    chunk: Vec<Excitation>,
}

impl BaseRows {
    fn new(to_seat: SyncSender<Vec<Excitation>>) -> Self {
        Self { to_seat, columns: [0; 3], chunk: Vec::new() }
    }

    fn send(&mut self, chunk: Vec<Excitation>) -> Result<(), Error> {
        self.to_seat
            .send(chunk)
            .map_err(|_| Error::data("seat base", "the seat stopped before the quarter car beneath it"))
    }

    /// Sends the samples not sent yet.
    fn finish(mut self) -> Result<(), Error> {
        if self.chunk.is_empty() {
            return Ok(());
        }
        let chunk = std::mem::take(&mut self.chunk);
        self.send(chunk)
    }
}

impl Sink for BaseRows {
    fn begin(&mut self, _dt: f64, names: &[String], _samples: usize) -> Result<(), Error> {
        let position = |c: &str| names.iter().position(|n| n == c);
        let [x, v, a] = BASE_COLUMNS.map(position);
        self.columns = x
            .zip(v)
            .zip(a)
            .map(|((x, v), a)| [x, v, a])
            .ok_or_else(|| Error::data("quarter-car record", format!("no column of {BASE_COLUMNS:?}")))?;
        self.chunk = Vec::with_capacity(CHUNK);
        self.send(Vec::new())
    }

    #[inline]
    fn push(&mut self, row: &[f64]) -> Result<(), Error> {
        let [x, v, a] = self.columns;
        self.chunk.push(Excitation { displacement: row[x], velocity: row[v], acceleration: row[a] });
        if self.chunk.len() == CHUNK {
            let chunk = std::mem::replace(&mut self.chunk, Vec::with_capacity(CHUNK));
            self.send(chunk)?;
        }
        Ok(())
    }
}

/// The comfort of the body beneath the seat: absent, its summary, or the weighting's refusal.
type BodyComfort = Result<Option<WeightedSummary>, Error>;

/// The quarter car beneath a seat, run with the base suspension: every row into `vehicle`,
/// its body motion to the seat through `to_seat`; returns the comfort of its body.
fn quarter_car_below(
    scenario: &Scenario,
    (quarter, road): (QuarterCar, AnyRoad),
    mr: ParametricDamper,
    vehicle: &mut (dyn Sink + Send),
    to_seat: SyncSender<Vec<Excitation>>,
) -> Result<BodyComfort, Error> {
    let mut base = BaseRows::new(to_seat);
    let mut tee = (&mut base, vehicle);
    let mut below = Summarise::new(Vec::new(), &["body_acceleration"], Forward::All, &mut tee);
    // The quarter car beneath the seat runs fault-free: the faults are the seat's own.
    let spec = ControllerSpec {
        suspension: scenario.base.unwrap_or(Suspension::Passive),
        faults: Vec::new(),
        ..ControllerSpec::of(scenario, Target::Vehicle)
    };
    let hardware = Hardware::one_damper(quarter, road, mr, scenario.controllers.passive_damper(false));
    let run = spec.run(hardware, &scenario.sim, &mut below);
    let body = run.map(|_| below.comfort("body_acceleration"));
    drop(below);
    // Every sample computed goes to the seat, also of a run that failed: the seat then stops
    // exactly where the quarter car did (unless it failed before, on its own).
    let sent = base.finish();
    let body = body?;
    sent?;
    Ok(body)
}

/// Runs the seat of `scenario` on the quarter car `below` (the body's rows into
/// `sinks.vehicle`, the seat's into `sinks.rows`); `reported` names the signals of the seat's
/// outputs it reports.
pub(crate) fn run_seat(
    scenario: &Scenario,
    below: (QuarterCar, AnyRoad),
    mr: ParametricDamper,
    sinks: Sinks<'_>,
    reported: &dyn Fn(&[&str]) -> Vec<String>,
) -> Result<RunSummary, Error> {
    let sim = &scenario.sim;
    let Sinks { rows, forward, vehicle } = sinks;
    std::thread::scope(|scope| {
        let (to_seat, from_below) = sync_channel(CHUNKS_IN_FLIGHT);
        let quarter_car = scope.spawn(move || quarter_car_below(scenario, below, mr, vehicle, to_seat));
        let base = StreamedBaseMotion::new(sim.dt, sim.samples() + 1, from_below)?;
        // The seat starts once the quarter car has (its set-up errors come first, as when it
        // ran whole before the seat).
        let started = base.wait_for_start();
        let seat = started.then(|| {
            let seat = Seat::new(scenario.seat.unwrap_or(SeatParams::section_7_2()))?;
            let mut sum =
                Summarise::new(reported(seat.output_names()), &["seat_acceleration"], forward, rows);
            let passive = scenario.controllers.passive_damper(true);
            let hardware = Hardware::one_damper(seat, &base, mr, passive);
            let report = ControllerSpec::of(scenario, Target::Seat).run(hardware, sim, &mut sum)?;
            Ok::<_, Error>((sum, report))
        });
        let (starved, base_error) = (!started || base.starved(), base.error());
        drop(base); // hangs up: a quarter car still running stops
        let below = quarter_car.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        // The quarter car's failure starved the seat: it is the cause.
        let body = match below {
            Err(e) if starved => return Err(e),
            below => below,
        };
        if let Some(e) = base_error {
            return Err(e);
        }
        let (sum, report) =
            seat.unwrap_or_else(|| Err(Error::data("seat base", "the quarter car never started")))?;
        Ok(summary_of(scenario, sum, Some(body?), report))
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use mrdamp_road::RoadSpec;
    use mrdamp_sim::{Discard, SimConfig};

    use super::*;
    use crate::{PlantKind, run, run_into};

    /// A sink that counts its rows and fails at row `fail_at`.
    struct FailAt {
        fail_at: usize,
        rows: usize,
    }

    impl Sink for FailAt {
        fn begin(&mut self, _: f64, _: &[String], _: usize) -> Result<(), Error> {
            Ok(())
        }
        fn push(&mut self, _: &[f64]) -> Result<(), Error> {
            self.rows += 1;
            if self.rows == self.fail_at {
                return Err(Error::data("test sink", format!("failed at row {}", self.fail_at)));
            }
            Ok(())
        }
    }

    fn seat(suspension: &str, duration: f64) -> Scenario {
        let sim = SimConfig { duration, ..SimConfig::default() };
        Scenario::new(
            PlantKind::Seat,
            RoadSpec::Bump { speed: 0.856 },
            suspension.parse().unwrap(),
            None,
            sim,
        )
    }

    #[test]
    fn the_streamed_base_gives_the_seat_the_recorded_body_motions_run() {
        // The seat on the base motion of the kept quarter-car record, run whole, is the run.
        let s = seat("smc+cs", 2.0);
        let r = run(&s).unwrap();
        let base = body_motion(r.vehicle_record.as_ref().unwrap()).unwrap();
        let mut whole = Record::default();
        let seat = Seat::new(SeatParams::section_7_2()).unwrap();
        let passive = s.controllers.passive_damper(true);
        let mr = mrdamp_bouc_wen::ModifiedBoucWen::table_4_1();
        let hardware = Hardware::one_damper(seat, base, mr, passive);
        ControllerSpec::of(&s, Target::Seat).run(hardware, &s.sim, &mut whole).unwrap();
        for name in ["seat_acceleration", "seat_travel", "voltage"] {
            let (a, b) = (r.record.column(name).unwrap(), whole.column(name).unwrap());
            assert!(a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()) && a.len() == b.len(), "{name}");
        }
    }

    #[test]
    fn a_quarter_car_that_fails_midway_is_the_runs_error() {
        let s = seat("skyhook+cs", 20.0);
        let (mut rows, mut vehicle) = (Record::default(), FailAt { fail_at: 10_000, rows: 0 });
        let sinks = Sinks { rows: &mut rows, forward: Forward::All, vehicle: &mut vehicle };
        let e = run_into(&s.validate().unwrap(), sinks).unwrap_err().to_string();
        assert_eq!(e, "test sink: failed at row 10000");
        // The seat ran up to where the quarter car stopped, no further.
        assert!((9_990..=10_000).contains(&rows.len()), "{} seat rows", rows.len());
    }

    #[test]
    fn a_seat_that_fails_stops_the_quarter_car_beneath_it() {
        // 10⁶ samples; the seat's sink fails at its 100th row, and the quarter car stops
        // within the chunks in flight instead of running to the end.
        let s = seat("passive", 1000.0);
        let (mut rows, mut vehicle) = (FailAt { fail_at: 100, rows: 0 }, FailAt { fail_at: 0, rows: 0 });
        let sinks = Sinks { rows: &mut rows, forward: Forward::Reported, vehicle: &mut vehicle };
        let e = run_into(&s.validate().unwrap(), sinks).unwrap_err().to_string();
        assert_eq!(e, "test sink: failed at row 100");
        assert!(vehicle.rows <= (CHUNKS_IN_FLIGHT + 3) * CHUNK, "{} quarter-car rows", vehicle.rows);
    }

    #[test]
    fn a_quarter_car_that_cannot_start_is_the_runs_error() {
        // Its inverse network is missing: the quarter car's error, before the seat's own (a
        // negative mass), as when the quarter car ran whole before the seat. The engine's own
        // checks, which `Scenario::validate` spares a validated scenario.
        use crate::ValidScenario;
        let mut s = seat("passive", 1.0);
        s.base = Some("smc+inverse-rnn".parse().unwrap());
        s.seat = Some(SeatParams { m_s: -1.0, ..SeatParams::section_7_2() });
        let run = |s: &Scenario| {
            let sinks = Sinks { rows: &mut Discard, forward: Forward::Reported, vehicle: &mut Discard };
            run_into(&ValidScenario::unchecked(s.clone()), sinks).unwrap_err().to_string()
        };
        let e = run(&s);
        assert!(e.starts_with("network = none"), "{e}");
        s.base = Some(Suspension::Passive);
        let e = run(&s);
        assert!(e.starts_with("m_s = -1"), "then the seat's: {e}");
    }
}
