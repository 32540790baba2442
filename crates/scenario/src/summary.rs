//! The online summary of a run: the sink every scenario run pushes its samples through, which
//! keeps the metrics of the reported signals ([`RunningMetrics`]) and the ride comfort
//! ([`RunningSummary`]) as running sums and hands the rows on. **The one place a run's metrics
//! and comfort are computed**, for a record kept whole ([`crate::run`]) and for a streamed run
//! ([`crate::run_streaming`]) alike.

use std::collections::BTreeMap;

use mrdamp_comfort::{RunningSummary, WeightedSummary, Weighting};
use mrdamp_core::Error;
use mrdamp_signal::{Metrics, RunningMetrics};
use mrdamp_sim::Sink;

/// The comfort of one acceleration column: absent (`Ok(None)`), its running summary, or the
/// weighting's refusal of the sample interval.
type ComfortOf = Result<Option<(usize, RunningSummary)>, Error>;

/// What the rows handed on hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Forward {
    /// Every column of the run.
    All,
    /// `t` and the reported signals, in their order (what `mrdamp simulate --out` writes).
    Reported,
}

/// The summarising sink in front of `rows`: metrics of `signals`, Wk comfort of the
/// acceleration columns asked for.
pub(crate) struct Summarise<'a> {
    signals: Vec<String>,
    comfort_columns: Vec<&'static str>,
    metrics: Vec<(usize, RunningMetrics)>,
    columns: Vec<usize>,
    comfort: Vec<ComfortOf>,
    forward: Forward,
    picked: Vec<f64>,
    rows: &'a mut dyn Sink,
}

impl<'a> Summarise<'a> {
    /// Metrics of the columns `signals` (those the run has), comfort of `comfort_columns`.
    pub(crate) fn new(
        signals: Vec<String>,
        comfort_columns: &[&'static str],
        forward: Forward,
        rows: &'a mut dyn Sink,
    ) -> Self {
        Self {
            signals,
            comfort_columns: comfort_columns.to_vec(),
            metrics: Vec::new(),
            columns: Vec::new(),
            comfort: Vec::new(),
            forward,
            picked: Vec::new(),
            rows,
        }
    }

    /// The metrics of the signals the run had, by name.
    pub(crate) fn metrics(&self) -> BTreeMap<String, Metrics> {
        self.metrics.iter().map(|(i, m)| (self.signals[*i].clone(), m.metrics())).collect()
    }

    /// The comfort of `column` (one of `comfort_columns`): `Ok(None)` when the run had no such
    /// column, an error when the sample interval is too coarse for the weighting.
    pub(crate) fn comfort(&self, column: &str) -> Result<Option<WeightedSummary>, Error> {
        match self.comfort_columns.iter().position(|c| *c == column).map(|i| &self.comfort[i]) {
            None | Some(Ok(None)) => Ok(None),
            Some(Ok(Some((_, running)))) => Ok(Some(running.summary())),
            Some(Err(e)) => Err(e.clone()),
        }
    }

    /// The reported signals, in order.
    pub(crate) fn into_signals(self) -> Vec<String> {
        self.signals
    }
}

/// The position of `name` among `names`.
fn position(names: &[String], name: &str) -> Option<usize> {
    names.iter().position(|n| n == name)
}

impl Sink for Summarise<'_> {
    fn begin(&mut self, dt: f64, names: &[String], samples: usize) -> Result<(), Error> {
        // `metrics` holds (index into `signals`, accumulator), `columns` the column of each.
        self.metrics.clear();
        self.columns.clear();
        for (i, signal) in self.signals.iter().enumerate() {
            if let Some(c) = position(names, signal) {
                self.metrics.push((i, RunningMetrics::default()));
                self.columns.push(c);
            }
        }
        self.comfort = self
            .comfort_columns
            .iter()
            .map(|c| {
                position(names, c).map(|i| RunningSummary::new(Weighting::Wk, dt).map(|r| (i, r))).transpose()
            })
            .collect();
        match self.forward {
            Forward::All => self.rows.begin(dt, names, samples),
            Forward::Reported => {
                let reported: Vec<String> = std::iter::once(0)
                    .chain(self.columns.iter().copied())
                    .map(|c| names[c].clone())
                    .collect();
                self.picked = Vec::with_capacity(reported.len());
                self.rows.begin(dt, &reported, samples)
            }
        }
    }

    #[inline]
    fn push(&mut self, row: &[f64]) -> Result<(), Error> {
        for ((_, m), &c) in self.metrics.iter_mut().zip(&self.columns) {
            m.push(row[c]);
        }
        for (c, running) in self.comfort.iter_mut().flatten().flatten() {
            running.push(row[*c]);
        }
        match self.forward {
            Forward::All => self.rows.push(row),
            Forward::Reported => {
                self.picked.clear();
                self.picked.push(row[0]);
                self.picked.extend(self.columns.iter().map(|&c| row[c]));
                self.rows.push(&self.picked)
            }
        }
    }
}
