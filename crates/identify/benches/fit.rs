//! A full-size identification: the modified Bouc-Wen model (Table 4.1) fitted to a 20 s
//! record at 1 kHz, with `n` free (13 fitted parameters of 14; `A` is the gauge), and one
//! replay of that record. Run with `cargo bench -p mrdamp-identify --bench fit`.
use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_identify::replay::replay;
use mrdamp_identify::synthetic::{SyntheticConfig, synthetic_record};
use mrdamp_identify::{FitConfig, ModelKind, identify};
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let d = ModifiedBoucWen::table_4_1();
    let Ok(rec) = synthetic_record(&d, &SyntheticConfig { duration: 20.0, noise: 5.0, ..Default::default() })
    else {
        return;
    };
    c.bench_function("replay_modified_bouc_wen_20s_1khz_8substeps", |b| {
        b.iter(|| replay(black_box(&d), black_box(&rec), 8).map(|f| f.len()))
    });
    let mut cfg = FitConfig::new(ModelKind::ModifiedBoucWen);
    cfg.fit_n = true;
    let mut g = c.benchmark_group("identify");
    g.sample_size(10).measurement_time(Duration::from_secs(120)).warm_up_time(Duration::from_secs(1));
    g.bench_function("modified_bouc_wen_20s_1khz_n_free", |b| {
        b.iter(|| identify(black_box(&rec), black_box(&cfg)).map(|r| r.nrmse_fit))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
