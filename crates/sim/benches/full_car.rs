//! Issue 13 target: the full car with four MR dampers (modified Bouc-Wen, Table 4.1) and a
//! damper controller at every corner, ≥ 150 000 control steps per second on one core with
//! inverse-RNN controllers. A 2 s run on two independent random-road tracks (rear wheels
//! delayed by the wheelbase at 20 m/s), 10 RK4 sub-steps per 1 ms sample, per-corner clipped
//! skyhook; measured with CS damper controllers and, when the shipped network loads, with
//! inverse-RNN ones. Criterion reports control steps (elements) per second.
//!
//! Measured on the shared 2-core machine (release profile). Method: instructions per control
//! step from `valgrind --tool=callgrind --toggle-collect='*simulate_vehicle*'` on one 2 s run
//! of this loop (2000 control steps; deterministic, unlike wall-clock under a load of 5–17),
//! and this bench's criterion figure once with `uptime`'s load average beside it.
//!
//! | | instructions / step (inverse RNN) | criterion (RNN, CS) | load |
//! |---|---|---|---|
//! | before (main 56d6599) | 107.5 k (CS 93.7 k) | 70.9 k, 56.8 k steps/s | ≈ 5 |
//! | after (branch `fullcar`) | 100.1 k (CS 84.8 k) | 7.9 k, 10.4 k steps/s | ≈ 21 |
//! | after, idle machine (main 99efc79) | — | **169.9 k, 187.3 k steps/s** | 1.7 |
//!
//! The criterion figure after was taken at a load average of 21 on the 2 cores (each process
//! gets about a tenth of a core), so it measures the contention, not the loop; compare the
//! instruction counts, which fell 7 % (RNN) and 9 % (CS).
//!
//! The record is bit-identical before and after (every column of both runs hashed). What
//! changed: the Bouc-Wen rate bound's three `powf` per corner per sample computed once at
//! construction; subnormal flushing as a vectorisable compare; the roads under the wheels
//! inlined into the RK4 step (−7 % together). Tried and dropped: always inlining the car's
//! derivative into the stage (+7 %, register spills) and a fused RK4 closing update (−0.5 %,
//! not worth a new `StateVector` method).
//!
//! On the idle machine the target is met (169.9 k ≥ 150 k). The paragraph below was written
//! from the loaded figures and its ≈ 7 G instructions/s assumption is wrong (the idle figure
//! implies ≈ 17 G/s for the counted instructions, so callgrind's count likely includes work
//! outside the control steps); it still says where the time goes.
//!
//! Where the instructions go: the stability rule cuts a sample into 18.6 sub-steps on average
//! (the stiffest of the four Bouc-Wen dampers at twice its stroke speed sets it; 10 is the
//! floor), and a sub-step costs ≈ 3.7 k instructions (four RK4 stages of four dampers and the
//! car, the road under four wheels at two times, the state sums); the rest, ≈ 32 k per step,
//! is per sample, of which the four inverse RNNs take ≈ 17.7 k (36 `exp` each). At the
//! ≈ 7 G instructions/s this loop runs at, 150 k steps/s needs ≤ ≈ 48 k instructions per step.
//! Even at the floor of 10 sub-steps (which diverges on this road: the rule is needed) the
//! loop would cost ≈ 69 k. A study of the rule (not adopted; docs/architecture.md) ran it
//! with the stroke speed counted once instead of twice: 11.2 sub-steps, ≈ 73 k instructions
//! per step, every output within 0.001 % (RMS of the difference) of a 200-sub-step reference.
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
