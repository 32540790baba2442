//! A closed loop built from the libraries: the thesis quarter car (Table 6.1) with the
//! Table 4.1 modified Bouc-Wen MR damper on the eq 6.23 random road at 20 m/s, controlled by
//! the sliding mode with a skyhook reference (Table 6.2) and the continuous-state damper
//! controller (eq 6.12), beside the same car with the damper's driver off (MR passive).
//!
//! `cargo run -p mrdamp-examples --example closed_loop [SEED]`

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{ConstantVoltage, DamperController, IdealSensors, NoController, SystemController};
use mrdamp_damper_control::{ContinuousState, ContinuousStateParams};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_road::{RandomRoad, RandomRoadConfig};
use mrdamp_signal::rms;
use mrdamp_sim::{ClosedLoop, Record, SimConfig, simulate};
use mrdamp_system_control::{SlidingMode, SlidingModeParams};

/// One run of the quarter car on `road` with the given system and damper controllers.
fn run(
    road: &RandomRoad,
    system: impl SystemController,
    controller: impl DamperController,
    cfg: &SimConfig,
) -> Result<Record, mrdamp_core::Error> {
    let mut closed_loop = ClosedLoop {
        plant: QuarterCar::new(QuarterCarParams::table_6_1())?,
        dampers: [ModifiedBoucWen::table_4_1()],
        road,
        sensors: [IdealSensors],
        system,
        controllers: [controller],
    };
    simulate(&mut closed_loop, cfg)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seed: u64 = std::env::args().nth(1).map(|s| s.parse()).transpose()?.unwrap_or(1);
    let cfg = SimConfig { duration: 10.0, ..SimConfig::default() };
    let road = RandomRoad::new(RandomRoadConfig::thesis(seed, cfg.duration), cfg.dt)?;

    let passive = run(&road, NoController, ConstantVoltage(0.0), &cfg)?;
    let smc = SlidingMode::new(SlidingModeParams::table_6_2())?;
    let cs = ContinuousState::new(ContinuousStateParams::section_6_3_2())?;
    let controlled = run(&road, smc, cs, &cfg)?;

    println!("random road (eq 6.23, seed {seed}), {} s, RMS (SI units)", cfg.duration);
    println!("{:<20} {:>12} {:>12}", "signal", "MR passive", "SMC + CS");
    for name in ["sws", "body_acceleration", "dynamic_tyre_load", "voltage"] {
        let of = |r: &Record| r.column(name).map_or(f64::NAN, rms);
        println!("{name:<20} {:>12.5} {:>12.5}", of(&passive), of(&controlled));
    }
    Ok(())
}
