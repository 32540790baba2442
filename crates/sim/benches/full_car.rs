//! The full car with four modified Bouc-Wen dampers (Table 4.1) and a damper controller at
//! every corner: 2 s on two independent random-road tracks (rear wheels delayed by the
//! wheelbase at 20 m/s), per-corner clipped skyhook, with CS damper controllers and, when the
//! shipped network loads, inverse-RNN ones; criterion reports control steps (elements) per
//! second. Run with `cargo bench -p mrdamp-sim --bench full_car`.
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{DamperController, IdealSensors};
use mrdamp_damper_control::{ContinuousState, ContinuousStateParams, InverseRnnParams, NarxInverse};
use mrdamp_plants::{FullCar, VehicleParams};
use mrdamp_road::{RandomRoad, RandomRoadConfig, TwoTracks};
use mrdamp_sim::{ClosedLoop, SimConfig, simulate};
use mrdamp_system_control::{PerCorner, Skyhook, SkyhookParams};

fn run<C: DamperController + Clone>(
    c: &mut Criterion,
    name: &str,
    controller: C,
    car: FullCar,
    road: &TwoTracks<RandomRoad, RandomRoad>,
    cfg: &SimConfig,
) {
    let masses = car.corner_mass();
    let stiffness = car.corner_stiffness();
    let sky: Vec<Skyhook> = (0..4)
        .filter_map(|i| {
            Skyhook::new(SkyhookParams { c_sky: 1.4 * (stiffness[i] * masses[i]).sqrt(), clipped: true }).ok()
        })
        .collect();
    let Ok(sky) = <[Skyhook; 4]>::try_from(sky) else { return };
    let mut g = c.benchmark_group("vehicle_loop");
    g.throughput(Throughput::Elements(cfg.samples() as u64));
    g.bench_function(name, |b| {
        b.iter(|| {
            let mut lp = ClosedLoop {
                plant: car,
                dampers: [ModifiedBoucWen::table_4_1(); 4],
                road: road.clone(),
                sensors: [IdealSensors; 4],
                system: PerCorner::new(sky),
                controllers: std::array::from_fn(|_| controller.clone()),
            };
            simulate(&mut lp, cfg).map(|r| r.len())
        })
    });
    g.finish();
}

fn bench(c: &mut Criterion) {
    let Ok(car) = FullCar::new(&VehicleParams::SEDAN) else { return };
    let cfg = SimConfig { duration: 2.0, ..SimConfig::default() };
    let track = |seed| RandomRoad::new(RandomRoadConfig::thesis(seed, cfg.duration), cfg.dt);
    let (Ok(left), Ok(right)) = (track(1), track(2)) else { return };
    let Ok(road) = TwoTracks::new(left, right, VehicleParams::SEDAN.wheelbase() / 20.0) else { return };
    if let Ok(cs) = ContinuousState::new(ContinuousStateParams::section_6_3_2()) {
        run(c, "full_car_skyhook_cs_random_2s", cs, car, &road, &cfg);
    }
    let network = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/networks/inverse-rnn.json");
    match NarxInverse::load(std::path::Path::new(network))
        .and_then(|n| n.into_controller(InverseRnnParams::vehicle()))
    {
        Ok(rnn) => run(c, "full_car_skyhook_inverse_rnn_random_2s", rnn, car, &road, &cfg),
        Err(e) => eprintln!("inverse RNN not measured: {e}"),
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
