#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! One control step of the ECU's continuous-state and inverse-RNN controllers, and the
//! memory the inverse RNN takes (printed: weights read-only, state read-write). Run with
//! `cargo bench -p mrdamp-embedded-control --bench ecu_step`.

use std::hint::black_box;
use std::mem::size_of;

use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_embedded_control::{
    ContinuousState, ContinuousStateParams, Feedback, InverseNarx, InverseRnn, InverseRnnParams, NarxLayers,
    ThesisInverseNarx, ThesisNarxWeights,
};

/// A thesis-size inverse RNN (12 inputs, 2 × 18 tanh, 1 linear: 595 weights) with fixed
/// pseudo-random weights, as the desktop bench (`mrdamp-damper-control`'s `control_step`).
fn thesis_size_weights() -> ThesisNarxWeights {
    let n = NarxLayers::<12, 18, 18>::WEIGHT_COUNT;
    let w: Vec<f64> = (0..n).map(|i| 0.3 * ((i as f64) * 0.7).sin()).collect();
    ThesisNarxWeights::from_slices(&w, [0.0, 0.0, 2.5], [600.0, 0.008, 1.5], 3, Feedback::Parallel).unwrap()
}

fn bench_steps(c: &mut Criterion) {
    // A slowly varying desired/measured force pair and displacement, so that branches alternate.
    let samples: Vec<(f64, f64, f64)> = (0..1024)
        .map(|k| {
            let t = k as f64 * 1e-3;
            (800.0 * (6.0 * t).sin(), 700.0 * (6.0 * t + 0.3).sin(), 0.01 * (6.0 * t).cos())
        })
        .collect();
    let weights = thesis_size_weights();
    println!(
        "inverse RNN memory: weights {} B (read-only), model state {} B, controller {} B (read-write)",
        size_of::<ThesisNarxWeights>(),
        size_of::<ThesisInverseNarx<'_>>(),
        size_of::<InverseRnn<ThesisInverseNarx<'_>>>()
    );
    let mut g = c.benchmark_group("ecu_step");
    let cs = ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap();
    let mut i = 0usize;
    g.bench_function("cs", |b| {
        b.iter(|| {
            let (f_d, f_a, _) = samples[i & 1023];
            i = i.wrapping_add(1);
            black_box(cs.step(black_box(f_d), black_box(f_a)).voltage)
        })
    });
    let mut rnn = InverseRnn::new(InverseNarx::new(&weights), InverseRnnParams::vehicle()).unwrap();
    g.bench_function("inverse_rnn", |b| {
        b.iter(|| {
            let (f_d, _, x) = samples[i & 1023];
            i = i.wrapping_add(1);
            black_box(rnn.step(black_box(f_d), black_box(x)).voltage)
        })
    });
    g.finish();
}

criterion_group!(benches, bench_steps);
criterion_main!(benches);
