//! Train and validate a NARX network: a direct FNN (voltage and displacement in, force out,
//! thesis eq 5.4) trained by Levenberg–Marquardt on the first 10 s of the Table 5.1 programme
//! run on the virtual test rig, then validated one step ahead (the FNN is fed the measured
//! force, eq 5.4; free run is what the RNNs are for) on Table 5.2 set 3, a random voltage the
//! network has not seen. The network is smaller and trained for fewer iterations than the
//! shipped ones (`cargo xtask train-networks`), so that the program runs in seconds.
//!
//! `cargo run -p mrdamp-examples --example train_narx [SEED]`

use mrdamp_nn::{NarxSpec, NetworkKind, TrainConfig, prediction_nrmse, train};
use mrdamp_rig::{Program, Rig, RigConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seed: u64 = std::env::args().nth(1).map(|s| s.parse()).transpose()?.unwrap_or(1);
    let rig = Rig::new(RigConfig::default().with_seed(seed))?;

    // Training data: the first 10 s of the Table 5.1 programme (noisy load cell, lag).
    let table_5_1 = Program::table_5_1(seed)?;
    let n = 10_000;
    let short = Program::new(table_5_1.dt(), table_5_1.x()[..n].to_vec(), table_5_1.voltage()[..n].to_vec())?;
    let training = rig.run(&short)?;

    let spec = NarxSpec { hidden: vec![10, 10], ..NarxSpec::thesis(NetworkKind::DirectFnn) };
    let cfg = TrainConfig { series_parallel_iterations: 30, ..TrainConfig::standard(seed) };
    let network = train(spec, &training, "Table 5.1, first 10 s, virtual rig", &cfg)?;

    // Validation: a record the network has not seen.
    let validation = rig.run(&Program::validation(3, seed)?)?;
    let (voltage, x, force) = network.spec.direction.channels(&validation);
    let one_step = prediction_nrmse(&network.one_step(voltage, x, force)?, force)?;
    println!("direct FNN on Table 5.2 set 3: one-step NRMSE {one_step:.4}");
    println!("network file: {} bytes of JSON", network.to_json()?.len());
    Ok(())
}
