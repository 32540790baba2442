//! With the pitch inertia `m·a·b` (dynamic index 1) and no seat, the half car is two
//! independent quarter cars of masses `m·b/(a+b)` (front) and `m·a/(a+b)` (rear): the
//! multi-corner engine must reproduce the quarter-car engine on both corners.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use mrdamp_bouc_wen::{LinearViscous, ModifiedBoucWen};
use mrdamp_core::{ConstantVoltage, Damper, IdealSensors, NoController, Road};
use mrdamp_plants::{HalfCar, HalfCarParams, QuarterCar, QuarterCarParams, VehicleParams};
use mrdamp_road::{Bump, Delayed, SingleTrack};
use mrdamp_sim::{ClosedLoop, Record, SimConfig, simulate};
use mrdamp_system_control::PerCorner;

fn quarter<D: Damper, R: Road>(
    m_b: f64,
    axle: mrdamp_plants::AxleParams,
    damper: D,
    road: R,
    cfg: &SimConfig,
) -> Record {
    let plant =
        QuarterCar::new(QuarterCarParams { m_b, m_w: axle.m_w, k_s: axle.k_s, k_t: axle.k_t }).unwrap();
    let mut lp = ClosedLoop {
        plant,
        dampers: [damper],
        road,
        sensors: [IdealSensors],
        system: NoController,
        controllers: [ConstantVoltage(0.0)],
    };
    simulate(&mut lp, cfg).unwrap()
}

/// The largest difference between two columns relative to the quarter car's largest |value|.
fn relative_error(half: &Record, half_col: &str, quarter: &Record, quarter_col: &str) -> f64 {
    let (h, q) = (half.column(half_col).unwrap(), quarter.column(quarter_col).unwrap());
    let peak = q.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    h.iter().zip(q).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs())) / peak
}

fn check<D: Damper + Copy>(damper: impl Fn(usize) -> D, tolerance: f64) -> f64 {
    let v = VehicleParams::SEDAN.half_car();
    let p = HalfCarParams { i_pitch: v.m * v.a * v.b, seat: None, ..v };
    let car = HalfCar::new(&p).unwrap();
    let bump = Bump::thesis(2.0 * 0.856).unwrap();
    let delay = (p.a + p.b) / bump.params().speed;
    let cfg = SimConfig { duration: 4.0, ..SimConfig::default() };
    let mut lp = ClosedLoop {
        plant: car,
        dampers: [damper(0), damper(1)],
        road: SingleTrack::new(bump, delay).unwrap(),
        sensors: [IdealSensors; 2],
        system: PerCorner::new([NoController; 2]),
        controllers: [ConstantVoltage(0.0); 2],
    };
    let half = simulate(&mut lp, &cfg).unwrap();
    let (l, m) = (p.a + p.b, p.m);
    let front = quarter(m * p.b / l, p.front, damper(0), bump, &cfg);
    let rear = quarter(m * p.a / l, p.rear, damper(1), Delayed::new(bump, delay).unwrap(), &cfg);
    let mut worst = 0.0_f64;
    for (corner, q) in [("f", &front), ("r", &rear)] {
        for (h, qc) in
            [("sws", "sws"), ("dynamic_tyre_load", "dynamic_tyre_load"), ("damper_force", "damper_force")]
        {
            let e = relative_error(&half, &format!("{h}_{corner}"), q, qc);
            assert!(e < tolerance, "{h}_{corner}: {e:e}");
            worst = worst.max(e);
        }
    }
    // The body above each axle moves as the quarter car's body: z + a·θ, z − b·θ.
    let (z, th) = (half.column("z").unwrap(), half.column("theta").unwrap());
    let body_f: Vec<f64> = z.iter().zip(th).map(|(z, t)| z + p.a * t).collect();
    let x_b = front.column("x_b").unwrap();
    let peak = x_b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let e = body_f.iter().zip(x_b).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs())) / peak;
    assert!(e < tolerance, "body above the front axle: {e:e}");
    worst.max(e)
}

#[test]
fn dynamic_index_one_decouples_the_passive_half_car() {
    let c = VehicleParams::SEDAN.half_car();
    let worst = check(|i| LinearViscous::new(if i == 0 { c.front.c_s } else { c.rear.c_s }).unwrap(), 1e-12);
    println!("passive decoupling: worst relative error {worst:e}");
}

#[test]
fn dynamic_index_one_decouples_the_mr_passive_half_car() {
    let worst = check(|_| ModifiedBoucWen::table_4_1(), 1e-10);
    println!("MR-passive decoupling: worst relative error {worst:e}");
}
