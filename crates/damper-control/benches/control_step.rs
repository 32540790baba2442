#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! One control step of each damper controller. Run with
//! `cargo bench -p mrdamp-damper-control --bench control_step`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_core::{DamperController, DamperKinematics, Observation};
use mrdamp_damper_control::{
    ContinuousState, ContinuousStateParams, Heaviside, HeavisideParams, InverseRnnParams, NarxInverse,
    Signum, SignumParams,
};
use mrdamp_nn::{Narx, NarxSpec, NetworkKind, Normalisation};

/// A thesis-size inverse RNN (12 inputs, 2 × 18 tanh, 1 linear: 595 weights) with fixed
/// pseudo-random weights: the cost of a step does not depend on the weights' values.
fn thesis_size_network() -> Narx {
    let norm = Normalisation { mean: [0.0, 0.0, 2.5], std: [600.0, 0.008, 1.5] };
    let mut n = Narx::zeros(NarxSpec::thesis(NetworkKind::InverseRnn), norm).unwrap();
    for (i, w) in n.mlp.weights.iter_mut().enumerate() {
        *w = 0.3 * ((i as f64) * 0.7).sin();
    }
    n
}

fn bench_controllers(c: &mut Criterion) {
    // A slowly varying desired/measured force pair, so that the branches alternate.
    let obs: Vec<(f64, Observation)> = (0..1024)
        .map(|k| {
            let t = k as f64 * 1e-3;
            let f_d = 800.0 * (6.0 * t).sin();
            let f_a = 700.0 * (6.0 * t + 0.3).sin();
            let o = Observation {
                damper_force: f_a,
                damper: DamperKinematics { x: 0.01 * (6.0 * t).cos(), xdot: 0.0 },
                ..Default::default()
            };
            (f_d, o)
        })
        .collect();
    let mut g = c.benchmark_group("damper_control_step");
    let mut run = |name: &str, ctl: &mut dyn FnMut(f64, &Observation) -> f64| {
        let mut i = 0usize;
        g.bench_function(name, |b| {
            b.iter(|| {
                let (f_d, o) = &obs[i & 1023];
                i = i.wrapping_add(1);
                black_box(ctl(black_box(*f_d), black_box(o)))
            })
        });
    };
    let mut hsf = Heaviside::new(HeavisideParams::vehicle()).unwrap();
    run("hsf", &mut |f, o| hsf.command(f, o).voltage);
    let mut sfm = Signum::new(SignumParams::section_5_7_2()).unwrap();
    run("sfm", &mut |f, o| sfm.command(f, o).voltage);
    let mut cs = ContinuousState::new(ContinuousStateParams::section_6_3_2()).unwrap();
    run("cs", &mut |f, o| cs.command(f, o).voltage);
    let mut rnn = NarxInverse::new(thesis_size_network())
        .unwrap()
        .into_controller(InverseRnnParams::vehicle())
        .unwrap();
    run("inverse_rnn", &mut |f, o| rnn.command(f, o).voltage);
    g.finish();
}

criterion_group!(benches, bench_controllers);
criterion_main!(benches);
