//! The whole identification pipeline (global stage, polishing, local fit, standard errors)
//! of the modified Bouc-Wen model on the first 3 s of the Dyke (1996) record (≈ 9 000
//! samples at 3 kHz, 30 % held out, the global stage on its first second): a short stand-in
//! for `mrdamp identify --model modified-bouc-wen --data fixtures/data/dyke-1996/… --units
//! dyke --holdout 0.3 --seed 1`. Run with `cargo bench -p mrdamp-identify --bench dyke_short`.
#![allow(clippy::unwrap_used, missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_identify::{FitConfig, ModelKind, identify};
use mrdamp_records::{ColumnMap, Units, read_csv};
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/data/dyke-1996/ranran_50_converted.csv");
    let whole = read_csv(std::path::Path::new(path), &ColumnMap::of(Units::Dyke)).unwrap();
    let n = (3.0 / whole.dt).round() as usize;
    let rec = whole.slice(0..n);
    let mut cfg = FitConfig::new(ModelKind::ModifiedBoucWen);
    cfg.holdout = 0.3;
    cfg.de_duration = 1.0;
    let mut g = c.benchmark_group("identify_dyke");
    g.sample_size(10).measurement_time(Duration::from_secs(60)).warm_up_time(Duration::from_secs(1));
    g.bench_function("modified_bouc_wen_first_3s", |b| {
        b.iter(|| identify(black_box(&rec), black_box(&cfg)).map(|r| r.nrmse_holdout))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
