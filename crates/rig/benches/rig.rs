//! Timing of the rig: the whole Table 5.1 record, and one online step. Run with
//! `cargo bench -p mrdamp-rig --bench rig`.
#![allow(clippy::unwrap_used, missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_rig::{Program, Rig, RigConfig};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let rig = Rig::new(RigConfig::default()).unwrap();
    let program = Program::table_5_1(0).unwrap();
    c.bench_function("table_5_1_record_50000_samples", |b| b.iter(|| rig.run(black_box(&program)).unwrap()));
    let mut s = rig.session(0.0, 0.0).unwrap();
    let mut k = 0u64;
    c.bench_function("session_step", |b| {
        b.iter(|| {
            k += 1;
            let x = 0.01 * (k as f64 * 0.01).sin();
            s.step(black_box(x), black_box(2.0)).unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
