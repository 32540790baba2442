#![allow(clippy::unwrap_used, missing_docs)]
mod common;

use common::{TestBump, ptp};
use mrdamp_bouc_wen::{LinearViscous, ModifiedBoucWen};
use mrdamp_core::{ConstantVoltage, NoController};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_sim::{ClosedLoop, SimConfig, simulate};

#[test]
fn print_passive() {
    let plant = QuarterCar::new(QuarterCarParams::table_6_1()).unwrap();
    let cfg = SimConfig { duration: 5.0, ..Default::default() };
    for speed in [0.856, 2.0 * 0.856, 4.0 * 0.856] {
        let mut a = ClosedLoop {
            plant,
            damper: LinearViscous::table_6_1(),
            road: TestBump(speed),
            system: NoController,
            controller: ConstantVoltage(0.0),
        };
        let r = simulate(&mut a, &cfg).unwrap();
        let mut b = ClosedLoop {
            plant,
            damper: ModifiedBoucWen::table_4_1(),
            road: TestBump(speed),
            system: NoController,
            controller: ConstantVoltage(0.0),
        };
        let q = simulate(&mut b, &cfg).unwrap();
        for (name, rec) in [("conv", &r), ("mr", &q)] {
            println!(
                "{speed} {name}: sws {:.5} ba {:.4} dtl {:.2}",
                ptp(rec.column("sws").unwrap()),
                ptp(rec.column("body_acceleration").unwrap()),
                ptp(rec.column("dynamic_tyre_load").unwrap())
            );
        }
    }
}
