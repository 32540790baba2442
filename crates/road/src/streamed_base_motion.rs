//! A base motion whose samples arrive as they are computed: the streaming form of
//! [`BaseMotion`](crate::BaseMotion), for a seat run in step with the quarter car beneath it.

use std::cell::RefCell;
use std::sync::mpsc::Receiver;

use mrdamp_core::{Error, Excitation, Result, Road, ensure_positive};

use crate::base_motion::{At, held, hermite, locate, not_finite};

/// Samples kept behind the earliest one a query needs: the queries of a closed loop come in
/// time order up to round-off (`k·dt` may fall a hair before the end of the sub-steps that
/// reached it), which moves the interval back by one at most.
const KEPT_BEHIND: usize = 2;

/// The motion of [`BaseMotion`](crate::BaseMotion) (the same samples give the same values,
/// bit for bit: one interpolation rule), with its `len` samples at `t_k = k·dt` received in
/// order, in chunks, from a channel as the query times reach them. Only a small window of
/// samples is kept, so the memory does not grow with `len`.
///
/// The queries must come in time order (a closed loop's: each sample, then the RK4 nodes of
/// its sub-steps). A query it cannot answer — the sender hung up before the sample it needs
/// ([`StreamedBaseMotion::starved`]), a sample not finite, or a time behind the window —
/// gives a non-finite excitation (so the loop driven by it stops, diverged) and is kept as
/// [`StreamedBaseMotion::error`].
#[derive(Debug)]
pub struct StreamedBaseMotion {
    dt: f64,
    len: usize,
    window: RefCell<Window>,
}

#[derive(Debug)]
struct Window {
    /// `None` once the sender has hung up.
    source: Option<Receiver<Vec<Excitation>>>,
    /// Whether a first chunk (possibly empty) has arrived.
    started: bool,
    /// The index of `samples[0]`.
    first: usize,
    samples: Vec<Excitation>,
    /// Sample 0 (held before `t = 0`).
    origin: Option<Excitation>,
    /// Samples received so far.
    received: usize,
    fault: Option<Fault>,
}

#[derive(Clone, Debug)]
enum Fault {
    /// The sender hung up with `received` samples, before sample `needed`.
    Starved { needed: usize, received: usize },
    /// A sample was not finite (its field and index named).
    NotFinite(Error),
    /// A query at `t` (s) needed sample `needed`, already dropped.
    Behind { t: f64, needed: usize },
}

impl StreamedBaseMotion {
    /// A motion of `len` samples at interval `dt` (s), received from `source` in chunks
    /// (each a run of consecutive samples, in order; an empty chunk is allowed).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `dt` is not finite and > 0 or `len` < 2.
    pub fn new(dt: f64, len: usize, source: Receiver<Vec<Excitation>>) -> Result<Self> {
        ensure_positive("dt", dt, "s")?;
        if len < 2 {
            return Err(Error::invalid("len", len, "must be >= 2 (samples)"));
        }
        let window = Window {
            source: Some(source),
            started: false,
            first: 0,
            samples: Vec::new(),
            origin: None,
            received: 0,
            fault: None,
        };
        Ok(Self { dt, len, window: RefCell::new(window) })
    }

    /// Blocks until the first chunk has arrived (true) or the sender hung up without one
    /// (false): a sender that sends an empty chunk when it starts tells whether it started.
    pub fn wait_for_start(&self) -> bool {
        let mut w = self.window.borrow_mut();
        w.started || w.receive()
    }

    /// True when a query needed a sample the sender never sent (it hung up first): the
    /// cause is the sender's, whose error explains it.
    pub fn starved(&self) -> bool {
        matches!(self.window.borrow().fault, Some(Fault::Starved { .. }))
    }

    /// Why a query could not be answered, if one could not (see the type's documentation).
    pub fn error(&self) -> Option<Error> {
        let source = "streamed base motion";
        self.window.borrow().fault.as_ref().map(|f| match f {
            Fault::Starved { needed, received } => Error::data(
                source,
                format!(
                    "the sender stopped after {received} of {} samples (sample {needed} needed)",
                    self.len
                ),
            ),
            Fault::NotFinite(e) => e.clone(),
            Fault::Behind { t, needed } => {
                Error::data(source, format!("queried at t = {t} s for sample {needed}, already dropped"))
            }
        })
    }
}

impl Window {
    /// Receives one chunk (checking its samples); false when the sender has hung up.
    #[cold]
    #[inline(never)]
    fn receive(&mut self) -> bool {
        let Some(chunk) = self.source.as_ref().and_then(|rx| rx.recv().ok()) else {
            self.source = None;
            return false;
        };
        self.started = true;
        for e in chunk {
            if self.fault.is_none() {
                let i = self.received;
                for (field, value) in [
                    ("displacement", e.displacement),
                    ("velocity", e.velocity),
                    ("acceleration", e.acceleration),
                ] {
                    if !value.is_finite() {
                        self.fault = Some(Fault::NotFinite(not_finite(field, i, value)));
                        break;
                    }
                }
            }
            if self.received == 0 {
                self.origin = Some(e);
            }
            self.samples.push(e);
            self.received += 1;
        }
        true
    }

    /// Samples `k` and `k + 1` (receiving up to `k + 1`, dropping those more than
    /// [`KEPT_BEHIND`] before `k` first), or `None` after a fault.
    #[inline]
    fn pair(&mut self, k: usize, t: f64) -> Option<(Excitation, Excitation)> {
        // Nearly every query of a loop falls inside the window.
        if self.fault.is_none() && k >= self.first && k + 1 < self.received {
            let i = k - self.first;
            return Some((self.samples[i], self.samples[i + 1]));
        }
        self.pair_beyond(k, t)
    }

    /// [`Window::pair`] outside the window: receiving, or a fault.
    #[inline(never)]
    fn pair_beyond(&mut self, k: usize, t: f64) -> Option<(Excitation, Excitation)> {
        if k < self.first {
            self.fault.get_or_insert(Fault::Behind { t, needed: k });
        }
        while self.fault.is_none() && self.received <= k + 1 {
            // Before a chunk comes in, the samples no query needs any more go (only then, so
            // that a query inside the window only reads it).
            let drop = k.saturating_sub(KEPT_BEHIND).saturating_sub(self.first).min(self.samples.len());
            self.samples.drain(..drop);
            self.first += drop;
            if !self.receive() {
                self.fault = Some(Fault::Starved { needed: self.received, received: self.received });
            }
        }
        if self.fault.is_some() {
            return None;
        }
        let i = k - self.first;
        Some((self.samples[i], self.samples[i + 1]))
    }
}

/// What a query that cannot be answered gives.
const NOT_A_MOTION: Excitation =
    Excitation { displacement: f64::NAN, velocity: f64::NAN, acceleration: f64::NAN };

impl Road for StreamedBaseMotion {
    #[inline]
    fn excitation(&self, t: f64) -> Excitation {
        let mut w = self.window.borrow_mut();
        if w.fault.is_some() {
            return NOT_A_MOTION;
        }
        match locate(self.dt, self.len, t) {
            At::Before => match w.origin.or_else(|| w.pair(0, t).map(|(first, _)| first)) {
                Some(first) => held(first.displacement),
                None => NOT_A_MOTION,
            },
            At::After => match w.pair(self.len - 2, t) {
                Some((_, last)) => held(last.displacement),
                None => NOT_A_MOTION,
            },
            At::Between(k, s) => match w.pair(k, t) {
                Some((e0, e1)) => hermite(self.dt, s, &e0, &e1),
                None => NOT_A_MOTION,
            },
        }
    }

    fn name(&self) -> &str {
        "prescribed"
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use std::sync::mpsc::sync_channel;

    use super::*;
    use crate::BaseMotion;

    /// A 3 Hz motion of `n` samples at `dt` (s).
    fn samples(n: usize, dt: f64) -> Vec<Excitation> {
        let w = 2.0 * std::f64::consts::PI * 3.0;
        (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                Excitation {
                    displacement: (w * t).sin(),
                    velocity: w * (w * t).cos(),
                    acceleration: -w * w * (w * t).sin(),
                }
            })
            .collect()
    }

    /// The streamed form of `all`, sent from a thread in chunks of `chunk` samples.
    fn streamed(
        dt: f64,
        all: &[Excitation],
        chunk: usize,
    ) -> (StreamedBaseMotion, std::thread::JoinHandle<()>) {
        let (tx, rx) = sync_channel(2);
        let chunks: Vec<Vec<Excitation>> = all.chunks(chunk).map(<[Excitation]>::to_vec).collect();
        let sender = std::thread::spawn(move || {
            let _ = tx.send(Vec::new());
            for c in chunks {
                if tx.send(c).is_err() {
                    return;
                }
            }
        });
        (StreamedBaseMotion::new(dt, all.len(), rx).unwrap(), sender)
    }

    #[test]
    fn gives_the_recorded_motions_bits_at_a_closed_loops_query_times() {
        let (dt, n) = (1e-3, 2001);
        let all = samples(n, dt);
        let whole = BaseMotion::from_excitations(dt, &all).unwrap();
        let (stream, sender) = streamed(dt, &all, 7);
        assert!(stream.wait_for_start());
        // A loop's queries: each sample k·dt, then the RK4 nodes of 3 sub-steps, past the end.
        let h = dt / 3.0;
        let mut times = vec![-0.5];
        for k in 0..n + 2 {
            let t = k as f64 * dt;
            times.push(t);
            for j in 0..3 {
                let ts = t + j as f64 * h;
                times.extend([ts, ts + 0.5 * h, ts + h]);
            }
        }
        for t in times {
            let (a, b) = (whole.excitation(t), stream.excitation(t));
            let bits = |e: Excitation| [e.displacement, e.velocity, e.acceleration].map(f64::to_bits);
            assert_eq!(bits(a), bits(b), "t = {t}");
        }
        assert!(stream.error().is_none(), "{:?}", stream.error());
        let kept = stream.window.borrow().samples.len();
        assert!(kept <= 7 + KEPT_BEHIND + 2, "{kept} samples kept");
        sender.join().unwrap();
    }

    #[test]
    fn a_sender_that_stops_early_starves_the_query_that_needs_more() {
        let dt = 0.01;
        let all = samples(10, dt);
        let (tx, rx) = sync_channel(4);
        tx.send(Vec::new()).unwrap();
        tx.send(all[..5].to_vec()).unwrap();
        drop(tx);
        let stream = StreamedBaseMotion::new(dt, 10, rx).unwrap();
        assert!(stream.wait_for_start());
        assert!(stream.excitation(0.035).displacement.is_finite(), "samples 3 and 4 arrived");
        assert!(!stream.starved());
        assert!(stream.excitation(0.045).displacement.is_nan());
        assert!(stream.starved());
        let e = stream.error().unwrap().to_string();
        assert!(e.contains("stopped after 5 of 10 samples (sample 5 needed)"), "{e}");
        // Once faulted, every later query gives a non-finite excitation.
        assert!(stream.excitation(0.0).velocity.is_nan());
    }

    #[test]
    fn a_sender_that_never_starts_is_seen_and_bad_samples_are_named() {
        let (tx, rx) = sync_channel::<Vec<Excitation>>(1);
        drop(tx);
        let stream = StreamedBaseMotion::new(0.01, 3, rx).unwrap();
        assert!(!stream.wait_for_start());

        let (tx, rx) = sync_channel(2);
        let mut bad = samples(4, 0.01);
        bad[2].velocity = f64::INFINITY;
        tx.send(bad).unwrap();
        drop(tx);
        let stream = StreamedBaseMotion::new(0.01, 4, rx).unwrap();
        assert!(stream.excitation(0.005).velocity.is_nan());
        assert!(!stream.starved());
        assert!(stream.error().unwrap().to_string().starts_with("velocity[2] = inf"), "{:?}", stream.error());

        let (tx, rx) = sync_channel(2);
        let all = samples(40, 0.01);
        tx.send(all[..20].to_vec()).unwrap();
        tx.send(all[20..].to_vec()).unwrap();
        let stream = StreamedBaseMotion::new(0.01, 40, rx).unwrap();
        assert!(stream.excitation(0.3).velocity.is_finite());
        assert!(stream.excitation(0.1).velocity.is_nan(), "samples 0–19 were dropped");
        assert!(stream.error().unwrap().to_string().contains("already dropped"));

        let (_tx, rx) = sync_channel::<Vec<Excitation>>(1);
        assert!(StreamedBaseMotion::new(0.01, 1, rx).is_err());
    }
}
