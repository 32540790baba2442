//! Stationary RMS of the linear passive full car on four independent first-order random
//! roads (`ẋ_r + a·x_r = w`, the exact AR(1) of `RandomRoad`): the Lyapunov equation
//! `A·P + P·Aᵀ + B·Q·Bᵀ = 0` (solved as a Kronecker system with faer) against long seeded
//! simulations.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use faer::Mat;
use faer::linalg::solvers::Solve;
use mrdamp_bouc_wen::LinearViscous;
use mrdamp_core::{
    ConstantVoltage, Excitation, IdealSensors, NoController, Road, VehicleDynamics, VehicleOutputs, WheelRoad,
};
use mrdamp_plants::{FullCar, VehicleParams};
use mrdamp_road::{RandomRoad, RandomRoadConfig};
use mrdamp_sim::{ClosedLoop, SimConfig, simulate};
use mrdamp_system_control::PerCorner;

/// Four independent tracks, one per wheel (no wheelbase delay, so the road is four states).
#[derive(Clone)]
struct FourRoads([RandomRoad; 4]);

impl WheelRoad<4> for FourRoads {
    fn excitations(&self, t: f64) -> [Excitation; 4] {
        std::array::from_fn(|i| self.0[i].excitation(t))
    }
    fn name(&self) -> &str {
        "four random roads"
    }
}

const SIGNALS: [&str; 7] = [
    "sws_fl",
    "sws_rr",
    "dynamic_tyre_load_fl",
    "body_acceleration",
    "pitch_acceleration",
    "roll_acceleration",
    "seat_acceleration",
];

type State = ([f64; 8], [f64; 8]);

fn unflatten(x: &[f64]) -> (State, [Excitation; 4]) {
    let s = (std::array::from_fn(|i| x[i]), std::array::from_fn(|i| x[8 + i]));
    (s, std::array::from_fn(|i| Excitation { displacement: x[16 + i], ..Default::default() }))
}

#[test]
fn stationary_rms_matches_the_lyapunov_equation() {
    let p = VehicleParams::SEDAN;
    let car = FullCar::new(&p).unwrap();
    let c = car.passive_damping();
    let config = RandomRoadConfig::thesis(0, 1.0);
    let a = config.rho * config.speed;
    let q = 2.0 * config.sigma2 * a; // white-noise intensity (m²/s)

    // The linear system x = [vehicle (16), road (4)]: A and the outputs C by central
    // differences of the plant (exact for a linear plant up to rounding).
    let n = 20;
    let rates = |x: &[f64]| -> Vec<f64> {
        let (s, road) = unflatten(x);
        let kin = car.damper_kinematics(&s, &road);
        let forces: [f64; 4] = std::array::from_fn(|i| c[i] * kin[i].xdot);
        let d = car.derivative(&s, &road, &forces);
        let mut v: Vec<f64> = d.0.iter().chain(&d.1).copied().collect();
        v.extend((0..4).map(|i| -a * x[16 + i]));
        v
    };
    let names = car.output_names();
    let outputs = |x: &[f64]| -> Vec<f64> {
        let (s, road) = unflatten(x);
        let kin = car.damper_kinematics(&s, &road);
        let forces: [f64; 4] = std::array::from_fn(|i| c[i] * kin[i].xdot);
        let mut out = vec![0.0; FullCar::OUTPUTS];
        car.outputs(&s, &road, &forces, &mut out);
        SIGNALS.iter().map(|name| out[names.iter().position(|n| n == name).unwrap()]).collect()
    };
    let mut big_a = Mat::<f64>::zeros(n, n);
    let mut big_c = Mat::<f64>::zeros(SIGNALS.len(), n);
    for j in 0..n {
        let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
        plus[j] = 1e-6;
        minus[j] = -1e-6;
        let (rp, rm) = (rates(&plus), rates(&minus));
        let (op, om) = (outputs(&plus), outputs(&minus));
        for i in 0..n {
            big_a[(i, j)] = (rp[i] - rm[i]) / 2e-6;
        }
        for i in 0..SIGNALS.len() {
            big_c[(i, j)] = (op[i] - om[i]) / 2e-6;
        }
    }
    // (I ⊗ A + A ⊗ I) vec(P) = −vec(B Q Bᵀ), column-major vec.
    let mut kron = Mat::<f64>::zeros(n * n, n * n);
    for col in 0..n {
        for row in 0..n {
            let r = col * n + row;
            for k in 0..n {
                kron[(r, col * n + k)] += big_a[(row, k)];
                kron[(r, k * n + row)] += big_a[(col, k)];
            }
        }
    }
    let mut rhs = Mat::<f64>::zeros(n * n, 1);
    for i in 16..20 {
        rhs[(i * n + i, 0)] = -q;
    }
    let vec_p = kron.partial_piv_lu().solve(&rhs);
    let p_mat = Mat::<f64>::from_fn(n, n, |r, c| vec_p[(c * n + r, 0)]);
    let cov = &big_c * &p_mat * big_c.transpose();
    let analytic: Vec<f64> = (0..SIGNALS.len()).map(|i| cov[(i, i)].sqrt()).collect();

    // Long seeded simulations: 5 runs × 420 s, each past a 20 s transient (the roads start at 0).
    let cfg = SimConfig { dt: 2e-3, substeps: 2, duration: 420.0, ..SimConfig::default() };
    let skip = (20.0 / cfg.dt) as usize;
    let mut sums = vec![0.0; SIGNALS.len()];
    let mut count = 0usize;
    for run in 0..5u64 {
        let roads = std::array::from_fn(|i| {
            RandomRoad::new(RandomRoadConfig::thesis(100 + 4 * run + i as u64, cfg.duration), cfg.dt).unwrap()
        });
        let mut lp = ClosedLoop {
            plant: car,
            dampers: c.map(|ci| LinearViscous::new(ci).unwrap()),
            road: FourRoads(roads),
            sensors: [IdealSensors; 4],
            system: PerCorner::new([NoController; 4]),
            controllers: [ConstantVoltage(0.0); 4],
        };
        let rec = simulate(&mut lp, &cfg).unwrap();
        for (sum, name) in sums.iter_mut().zip(SIGNALS) {
            *sum += rec.column(name).unwrap()[skip..].iter().map(|v| v * v).sum::<f64>();
        }
        count += rec.len() - skip;
    }
    for ((name, sum), expected) in SIGNALS.iter().zip(&sums).zip(&analytic) {
        let rms = (sum / count as f64).sqrt();
        let error = (rms - expected) / expected;
        println!("{name}: simulated {rms:.6e}, Lyapunov {expected:.6e}, error {:+.2} %", 100.0 * error);
        assert!(error.abs() < 0.02, "{name}: {rms} vs {expected}");
    }
}
