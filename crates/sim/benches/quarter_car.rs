//! A 5 s MR-passive quarter car over the bump with the default `SimConfig`, in control steps
//! (criterion's elements) per second. Run with `cargo bench -p mrdamp-sim --bench quarter_car`.
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{ConstantVoltage, IdealSensors, NoController};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_road::Bump;
use mrdamp_sim::{ClosedLoop, SimConfig, simulate};

fn bench(c: &mut Criterion) {
    let Ok(plant) = QuarterCar::new(QuarterCarParams::table_6_1()) else { return };
    let Ok(road) = Bump::thesis(0.856) else { return };
    let cfg = SimConfig { duration: 5.0, ..SimConfig::default() };
    let mut g = c.benchmark_group("closed_loop");
    g.throughput(Throughput::Elements(cfg.samples() as u64));
    g.bench_function("mr_passive_quarter_car_bump_5s", |b| {
        b.iter(|| {
            let mut lp = ClosedLoop {
                plant,
                dampers: [ModifiedBoucWen::table_4_1()],
                road,
                sensors: [IdealSensors],
                system: NoController,
                controllers: [ConstantVoltage(0.0)],
            };
            simulate(&mut lp, &cfg).map(|r| r.len())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
