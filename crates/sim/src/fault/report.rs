//! What a faulty run reports: each fault's detection and fallback times.

use serde::Serialize;

use super::monitor::Check;
use super::spec::{Fault, FaultTarget, Sensor};
use super::supervise::SupervisorLog;

/// The outcome of one fault.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FaultOutcome {
    /// The fault, in its canonical form.
    pub fault: Fault,
    /// The first sample at or after its start at which the supervisor found one of its
    /// sensors faulty, or the supply monitor the power lost (s); `None`: never found.
    pub detected_at: Option<f64>,
    /// The corner at which it was found first (absent on a one-damper plant).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub corner: Option<&'static str>,
    /// The sensor that was found (absent for the power supply).
    pub sensor: Option<Sensor>,
    /// The check that found it.
    pub check: Option<Check>,
    /// The first sample at or after the detection at which that corner's supervisor commanded
    /// passive (0 V, flagged) (s).
    pub fallback_at: Option<f64>,
    /// `detected_at − start` (s), rounded to the nanosecond (the
    /// floating-point noise of the subtraction removed).
    pub detection_latency: Option<f64>,
    /// `fallback_at − detected_at` (s), to the nanosecond: 0 when the fallback came on the
    /// sample of detection.
    pub fallback_latency: Option<f64>,
}

/// `later − earlier` (s) rounded to the nanosecond. Both are times of a run (sample times
/// `k·dt`, or a fault's start as the user wrote it), so their difference carries the
/// floating-point noise of each (1.02 − 1 = 0.020000000000000018); the sample interval is at
/// least 1 µs, so a nanosecond keeps every meaningful digit.
fn time_difference(later: f64, earlier: f64) -> f64 {
    ((later - earlier) * 1e9).round() / 1e9
}

/// A detection on a sensor no fault targeted at its corner, or before any of its faults began:
/// a false alarm of the monitor (or a fault's side effect on the controller).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FalseAlarm {
    /// The corner (absent on a one-damper plant).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub corner: Option<&'static str>,
    /// The sensor found faulty.
    pub sensor: Sensor,
    /// When (s).
    pub time: f64,
    /// The check that found it.
    pub check: Check,
}

/// What one corner's supervised damper controller saw: its corner's name (`""` on a
/// one-damper plant), its supervisor's log (`None` without a supervisor) and the power-loss
/// faults at the corner with the first sample each was in force.
#[derive(Clone, Debug)]
pub struct CornerLog<'a> {
    /// The corner's name.
    pub corner: &'static str,
    /// Its supervisor's log.
    pub log: Option<&'a SupervisorLog>,
    /// Its `power:loss` faults and the first sample each was in force (s).
    pub losses: Vec<(&'a Fault, Option<f64>)>,
}

impl CornerLog<'_> {
    fn name(&self) -> Option<&'static str> {
        (!self.corner.is_empty()).then_some(self.corner)
    }
}

/// What a run with faults reports.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct FaultReport {
    /// Each fault, in the order given.
    pub faults: Vec<FaultOutcome>,
    /// The first sample at which a supervisor commanded passive (s); `None`: never.
    pub fallback_at: Option<f64>,
    /// Detections that no fault explains.
    pub unattributed: Vec<FalseAlarm>,
}

/// The earliest of `found`'s times, the first of equal ones kept.
fn earliest<T>(found: impl Iterator<Item = (f64, T)>) -> Option<(f64, T)> {
    found.fold(None, |best, (t, x)| match best {
        Some((b, _)) if b <= t => best,
        _ => Some((t, x)),
    })
}

impl FaultReport {
    /// The report of `faults` from what each corner's supervised controller saw (`corners`,
    /// in the plant's corner order): a fault's outcome is its earliest detection over the
    /// corners it acts at.
    pub fn new(faults: &[Fault], corners: &[CornerLog<'_>]) -> Self {
        let fallback = corners.iter().filter_map(|c| c.log.and_then(|l| l.fallback_at)).reduce(f64::min);
        let mut out = Vec::new();
        for f in faults {
            let at_corners = corners.iter().filter(|c| f.at(c.corner));
            let (found, sensor, check, fallback_at) = if f.target == FaultTarget::Power {
                let found = earliest(at_corners.filter_map(|c| {
                    c.losses.iter().find(|(w, _)| *w == f).and_then(|(_, at)| *at).map(|at| (at, c))
                }));
                let at = found.map(|(t, _)| t);
                (found, None, at.map(|_| Check::PowerLoss), at)
            } else {
                let found = earliest(at_corners.flat_map(|c| {
                    let log = c.log;
                    f.target.sensors().iter().filter_map(move |s| {
                        log.and_then(|l| l.first[s.index()])
                            .filter(|d| d.time >= f.start)
                            .map(|d| (d.time, (c, *s, d)))
                    })
                }));
                let fallback_at =
                    found.and_then(|(at, (c, _, _))| c.log.and_then(|l| l.fallback_at).map(|fb| fb.max(at)));
                (
                    found.map(|(t, (c, _, _))| (t, c)),
                    found.map(|(_, (_, s, _))| s),
                    found.map(|(_, (_, _, d))| d.check),
                    fallback_at,
                )
            };
            let detected_at = found.map(|(t, _)| t);
            out.push(FaultOutcome {
                fault: *f,
                detected_at,
                corner: found.and_then(|(_, c)| c.name()),
                sensor,
                check,
                fallback_at,
                detection_latency: detected_at.map(|d| time_difference(d, f.start)),
                fallback_latency: fallback_at.zip(detected_at).map(|(b, d)| time_difference(b, d)),
            });
        }
        let mut unattributed = Vec::new();
        for c in corners {
            let Some(l) = c.log else { continue };
            for s in Sensor::ALL {
                if let Some(d) = l.first[s.index()] {
                    let explained = faults
                        .iter()
                        .any(|f| f.at(c.corner) && f.target.sensors().contains(&s) && d.time >= f.start);
                    if !explained {
                        unattributed.push(FalseAlarm {
                            corner: c.name(),
                            sensor: s,
                            time: d.time,
                            check: d.check,
                        });
                    }
                }
            }
        }
        Self { faults: out, fallback_at: fallback, unattributed }
    }
}

#[cfg(test)]
mod tests {
    use super::time_difference;

    #[test]
    fn a_latency_carries_no_subtraction_noise() {
        assert_eq!(1.02 - 1.0, 0.020000000000000018);
        assert_eq!(time_difference(1.02, 1.0), 0.02);
        assert_eq!(time_difference(0.6, 0.6), 0.0);
        // Sub-microsecond differences survive (the finest sample interval is 1 µs).
        assert_eq!(time_difference(1.000_001, 1.0), 1e-6);
    }
}
