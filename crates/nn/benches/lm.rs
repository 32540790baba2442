//! LM iteration and free-run step benchmarks.
//!
//! `cargo bench -p mrdamp-nn --bench lm`. The record is a 50 s Table 5.1-like record of the
//! clean modified Bouc-Wen model (≈ 50 000 samples); the network is the thesis RNN (595
//! weights). "One LM iteration" is timed as a whole `train` call capped at one iteration:
//! it also includes the normalisation, the initialisation and the final one-step and
//! free-run error evaluations (≈ 30 ms), so it slightly over-states the iteration itself.
#![allow(clippy::unwrap_used, missing_docs)]

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_nn::{NarxSpec, NetworkKind, ParallelStage, TrainConfig, train};
use std::hint::black_box;

fn lm_iteration(c: &mut Criterion) {
    let rec = common::training(50.0, 7);
    let spec = NarxSpec::thesis(NetworkKind::DirectRnn);
    let mut g = c.benchmark_group("lm_iteration_50k_595");
    g.sample_size(10);
    let sp =
        TrainConfig { series_parallel_iterations: 1, parallel_stages: vec![], ..TrainConfig::standard(1) };
    g.bench_function("series_parallel", |b| {
        b.iter(|| black_box(train(spec.clone(), &rec, "bench", &sp).unwrap()))
    });
    let pl = TrainConfig {
        series_parallel_iterations: 0,
        parallel_stages: vec![ParallelStage { segment: 2000, iterations: 1 }],
        ..TrainConfig::standard(1)
    };
    g.bench_function("parallel_rtrl", |b| {
        b.iter(|| black_box(train(spec.clone(), &rec, "bench", &pl).unwrap()))
    });
    g.finish();
}

fn step(c: &mut Criterion) {
    let rec = common::training(6.0, 7);
    let spec = NarxSpec::thesis(NetworkKind::DirectRnn);
    let cfg =
        TrainConfig { series_parallel_iterations: 2, parallel_stages: vec![], ..TrainConfig::standard(1) };
    let net = train(spec, &rec, "bench", &cfg).unwrap();
    let mut st = net.state();
    let mut k = 0usize;
    c.bench_function("free_run_step_595", |b| {
        b.iter(|| {
            k = (k + 1) % rec.len();
            black_box(net.step(&mut st, [rec.voltage[k], rec.x[k]]))
        })
    });
}

criterion_group!(benches, lm_iteration, step);
criterion_main!(benches);
