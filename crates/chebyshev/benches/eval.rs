//! 3-D evaluation of a 20 × 20 × 10 series (the thesis's set-3 fit size, 4000 coefficients),
//! in evaluations per second. Run with `cargo bench -p mrdamp-chebyshev --bench eval`.
#![allow(clippy::panic)]

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mrdamp_chebyshev::{ChebyshevSeries, Range};
use std::hint::black_box;

fn series() -> ChebyshevSeries {
    let ranges = vec![
        Range { min: -0.01, max: 0.01 },
        Range { min: -0.126, max: 0.126 },
        Range { min: 0.5, max: 5.0 },
    ];
    // Deterministic coefficients decaying with order, like a fitted force surface.
    let c: Vec<f64> = (0..4000)
        .map(|i| {
            let (k, l, z) = (i / 200, (i / 10) % 20, i % 10);
            ((i * 7919 % 1000) as f64 - 500.0) / (1.0 + (k + l + z) as f64).powi(2)
        })
        .collect();
    ChebyshevSeries::new(ranges, vec![20, 20, 10], c).unwrap_or_else(|e| panic!("bench series: {e}"))
}

fn bench(c: &mut Criterion) {
    let s = series();
    let pts: Vec<[f64; 3]> = (0..1000)
        .map(|i| {
            let t = i as f64 * 1e-3;
            [0.008 * (12.566 * t).sin(), 0.1 * (12.566 * t).cos(), 2.75 + 2.0 * (3.0 * t).sin()]
        })
        .collect();
    let mut g = c.benchmark_group("chebyshev_3d_20x20x10");
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.bench_function("evaluator", |b| {
        let mut e = s.evaluator();
        b.iter(|| pts.iter().map(|p| e.eval3(black_box(p[0]), black_box(p[1]), black_box(p[2]))).sum::<f64>())
    });
    g.bench_function("nested_clenshaw", |b| {
        b.iter(|| pts.iter().map(|p| s.eval_clenshaw(black_box(p))).sum::<f64>())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
