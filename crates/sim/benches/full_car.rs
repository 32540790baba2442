//! Issue 13 target: the full car with four MR dampers (modified Bouc-Wen, Table 4.1) and a
//! damper controller at every corner, ≥ 150 000 control steps per second on one core with
//! inverse-RNN controllers. A 2 s run on two independent random-road tracks (rear wheels
//! delayed by the wheelbase at 20 m/s), 10 RK4 sub-steps per 1 ms sample, per-corner clipped
//! skyhook; measured with CS damper controllers and, when the shipped network loads, with
//! inverse-RNN ones. Criterion reports control steps (elements) per second.
//!
//! Measured (release profile, 2 cores shared, load average ≈ 5): ≈ 57 k (CS) and ≈ 71 k
//! (inverse RNN) control steps/s, short of the target. Callgrind on this run (≈ 100 k
//! instructions per control step): the stability rule cuts a sample into 18.6 sub-steps on
//! average (the stiffest of the four Bouc-Wen dampers at its stroke speed sets it; 10 is the
//! floor), so each step makes ≈ 74 RK4 stage evaluations of four dampers and the car:
//! Bouc-Wen ≈ 24 %, car equations ≈ 15 %, the road under four wheels ≈ 11 %, the four
//! inverse RNNs (once per sample each) ≈ 20 %, state sums, recording and checks the rest.
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::DamperController;
use mrdamp_damper_control::{ContinuousState, ContinuousStateParams, InverseRnnParams, NarxInverse};
use mrdamp_plants::{FullCar, VehicleParams};
use mrdamp_road::{RandomRoad, RandomRoadConfig, TwoTracks};
use mrdamp_sim::{SimConfig, VehicleLoop, simulate_vehicle};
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
            let mut lp = VehicleLoop {
                plant: car,
                dampers: [ModifiedBoucWen::table_4_1(); 4],
                road: road.clone(),
                system: PerCorner::new(sky),
                controllers: std::array::from_fn(|_| controller.clone()),
            };
            simulate_vehicle(&mut lp, cfg).map(|r| r.len())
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
