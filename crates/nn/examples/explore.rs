//! Development probe: trains one thesis-size network on a simulated 50 s Table 5.1-like
//! record (clean modified Bouc-Wen, no rig imperfections) and prints its errors.
//! `cargo run --release -p mrdamp-nn --example explore -- direct-rnn [sp_iters] [seed]`
#![allow(clippy::unwrap_used, missing_docs)]

#[path = "../tests/common/mod.rs"]
mod common;

use mrdamp_nn::{NarxSpec, NetworkKind, TrainConfig, prediction_nrmse, train_with_observer};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kind: NetworkKind = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(NetworkKind::DirectRnn);
    let sp: usize = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(60);
    let seed: u64 = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(1);
    let rec = common::training(50.0, 7);
    let mut cfg = TrainConfig::standard(seed);
    cfg.series_parallel_iterations = sp;
    let t0 = std::time::Instant::now();
    let net = train_with_observer(NarxSpec::thesis(kind), &rec, "explore", &cfg, &mut |p| {
        eprintln!("{} it {:4} mse {:.4e} mu {:.0e}", p.stage, p.log.iteration, p.log.train_mse, p.log.mu)
    })
    .unwrap();
    println!("trained in {:.1} s: {:?}", t0.elapsed().as_secs_f64(), net.provenance.errors);
    for (name, val) in [("set1", common::sinusoid(0.008, 3.0)), ("set1b", common::sinusoid(0.003, 1.0))] {
        let (e0, x, y) = net.spec.direction.channels(&val);
        let one = net.one_step(e0, x, y).unwrap();
        let free = net.free_run(e0, x).unwrap();
        println!(
            "{name}: one-step {:.4} free-run {:.4}",
            prediction_nrmse(&one, y).unwrap(),
            prediction_nrmse(&free, y).unwrap()
        );
    }
}
