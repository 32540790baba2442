#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! One desired-force evaluation (and one reference-model derivative) of each system controller.
//! Run with `cargo bench -p mrdamp-system-control --bench system_step`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_core::{DamperKinematics, Observation, SystemController};
use mrdamp_system_control::{
    Groundhook, GroundhookParams, Hybrid, HybridParams, Skyhook, SkyhookParams, SlidingMode,
    SlidingModeParams,
};

fn observations() -> Vec<Observation> {
    (0..1024)
        .map(|k| {
            let t = k as f64 * 1e-3;
            let (x_b, v_b) = (0.01 * (7.0 * t).sin(), 0.07 * (7.0 * t).cos());
            let (x_w, v_w) = (0.004 * (60.0 * t).sin(), 0.24 * (60.0 * t).cos());
            Observation {
                time: t,
                upper_displacement: x_b,
                upper_velocity: v_b,
                lower_displacement: x_w,
                lower_velocity: v_w,
                damper: DamperKinematics { x: x_b - x_w, xdot: v_b - v_w },
                ..Default::default()
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let obs = observations();
    let mut g = c.benchmark_group("system_control_step");
    let mut smc = SlidingMode::new(SlidingModeParams::table_6_2()).unwrap();
    let s = [0.001, 0.01];
    let mut i = 0usize;
    g.bench_function("smc_desired_force", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            black_box(smc.desired_force(black_box(&s), black_box(&obs[i & 1023])))
        })
    });
    g.bench_function("smc_reference_derivative", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            black_box(smc.derivative(black_box(&s), black_box(&obs[i & 1023])))
        })
    });
    let mut sky = Skyhook::new(SkyhookParams::quarter_car()).unwrap();
    g.bench_function("skyhook", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            black_box(sky.desired_force(&[], black_box(&obs[i & 1023])))
        })
    });
    let mut gnd = Groundhook::new(GroundhookParams::quarter_car()).unwrap();
    g.bench_function("groundhook", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            black_box(gnd.desired_force(&[], black_box(&obs[i & 1023])))
        })
    });
    let mut hyb = Hybrid::new(HybridParams::quarter_car()).unwrap();
    g.bench_function("hybrid", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            black_box(hyb.desired_force(&[], black_box(&obs[i & 1023])))
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
