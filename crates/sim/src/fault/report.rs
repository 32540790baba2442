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
    /// The sensor that was found (absent for the power supply).
    pub sensor: Option<Sensor>,
    /// The check that found it.
    pub check: Option<Check>,
    /// The first sample at or after the detection commanded passive (0 V, flagged) (s).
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

/// What a run with faults reports.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct FaultReport {
    /// Each fault, in the order given.
    pub faults: Vec<FaultOutcome>,
    /// The first sample the supervisor commanded passive (s); `None`: never.
    pub fallback_at: Option<f64>,
    /// Detections on sensors no fault targeted, or before any of their faults began: false
    /// alarms of the monitor (or a fault's side effects on the controller).
    pub unattributed: Vec<(Sensor, f64, Check)>,
}

impl FaultReport {
    /// The report of `faults` from the supervisor's log `log` (`None` without a supervisor)
    /// and the power-loss times `losses` (each `power:loss` fault and its first sample in force).
    pub fn new<'a>(
        faults: &[Fault],
        log: Option<&SupervisorLog>,
        losses: impl IntoIterator<Item = (&'a Fault, Option<f64>)>,
    ) -> Self {
        let losses: Vec<(&Fault, Option<f64>)> = losses.into_iter().collect();
        let fallback = log.and_then(|l| l.fallback_at);
        let mut out = Vec::new();
        for f in faults {
            let (detected_at, sensor, check, fallback_at) = if f.target == FaultTarget::Power {
                let at = losses.iter().find(|(w, _)| *w == f).and_then(|(_, at)| *at);
                (at, None, at.map(|_| Check::PowerLoss), at)
            } else {
                let found = log.and_then(|l| {
                    f.target
                        .sensors()
                        .iter()
                        .filter_map(|s| l.first[s.index()].map(|d| (*s, d)))
                        .filter(|(_, d)| d.time >= f.start)
                        .min_by(|a, b| a.1.time.total_cmp(&b.1.time))
                });
                let at = found.map(|(_, d)| d.time);
                (
                    at,
                    found.map(|(s, _)| s),
                    found.map(|(_, d)| d.check),
                    at.and(fallback).zip(at).map(|(f, d)| f.max(d)),
                )
            };
            out.push(FaultOutcome {
                fault: *f,
                detected_at,
                sensor,
                check,
                fallback_at,
                detection_latency: detected_at.map(|d| time_difference(d, f.start)),
                fallback_latency: fallback_at.zip(detected_at).map(|(b, d)| time_difference(b, d)),
            });
        }
        let mut unattributed = Vec::new();
        if let Some(l) = log {
            for s in Sensor::ALL {
                if let Some(d) = l.first[s.index()] {
                    let explained =
                        faults.iter().any(|f| f.target.sensors().contains(&s) && d.time >= f.start);
                    if !explained {
                        unattributed.push((s, d.time, d.check));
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
