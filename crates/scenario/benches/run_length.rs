//! The cost of a control step against the length of the run: the sliding mode +
//! continuous-state controller over the bump, 5 s and 200 s, in control steps (elements) per
//! second; after the car settles its states decay towards subnormal numbers, which the
//! integrator flushes (`StateVector::flush_subnormal`), so both rates should agree within 20 %.
//! Run with `cargo bench -p mrdamp-scenario --bench run_length`.
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mrdamp_road::{BumpParams, RoadSpec};
use mrdamp_scenario::{PlantKind, Scenario, Suspension, run};
use mrdamp_sim::SimConfig;

fn bench(c: &mut Criterion) {
    let road = RoadSpec::Bump { speed: BumpParams::THESIS_SPEED };
    let Ok(suspension) = "smc+cs".parse::<Suspension>() else { return };
    let mut g = c.benchmark_group("run_length");
    for duration in [5.0, 200.0] {
        let sim = SimConfig { duration, ..SimConfig::default() };
        let scenario = Scenario::new(PlantKind::QuarterCar, road.clone(), suspension, None, sim);
        g.throughput(Throughput::Elements(scenario.sim.samples() as u64));
        g.sample_size(10);
        g.bench_function(format!("smc_cs_quarter_car_bump_{duration}s"), |b| {
            b.iter(|| run(&scenario).map(|r| r.metrics.len()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
