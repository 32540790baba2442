//! One force-and-derivative evaluation of each damper model. Run with
//! `cargo bench -p mrdamp-bouc-wen --bench models`.
use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_bouc_wen::{ModifiedBoucWen, ModifiedBoucWenParams};
use mrdamp_core::{Damper, DamperKinematics};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let d = ModifiedBoucWen::table_4_1();
    assert!(ModifiedBoucWen::new(ModifiedBoucWenParams::table_4_1()).is_ok());
    let s = [0.001, 0.002, 1.0];
    c.bench_function("modified_bouc_wen_evaluate", |b| {
        b.iter(|| d.evaluate(black_box(&s), black_box(DamperKinematics { x: 0.01, xdot: 0.1 }), 1.0))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
