//! The in-process Rust side of the Python package's performance figure: one 10 s quarter car
//! on the random road with skyhook + continuous-state control, resolved from `mrdamp
//! simulate`'s settings and run, exactly what `mrdamp.simulate(plant="quarter-car",
//! road="random", suspension="skyhook+cs")` does before it converts the result to Python.
use criterion::{Criterion, criterion_group, criterion_main};
use mrdamp_scenario::{PlantKind, ScenarioPatch, resolve, run};

fn bench(c: &mut Criterion) {
    let Ok(suspension) = "skyhook+cs".parse() else { return };
    let args = ScenarioPatch::new(PlantKind::QuarterCar, mrdamp_road::RoadName::Random, suspension);
    let mut g = c.benchmark_group("scenario");
    g.sample_size(20);
    g.bench_function("quarter_car_random_skyhook_cs_10s", |b| {
        b.iter(|| resolve(&args).and_then(|s| run(&s)).map(|r| r.record.len()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
