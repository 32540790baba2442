//! Peak-memory probe for the LM iteration benchmark: one series-parallel and one
//! closed-loop LM iteration of the thesis RNN (595 weights) on a 50 s, 50 000-sample record.
//! `cargo build --release -p mrdamp-nn --example lm_once &&
//!  /usr/bin/time -v target/release/examples/lm_once`
#![allow(clippy::unwrap_used, missing_docs)]

#[path = "../tests/common/mod.rs"]
mod common;

use mrdamp_nn::{NarxSpec, NetworkKind, ParallelStage, TrainConfig, train};

fn main() {
    let rec = common::training(50.0, 7);
    let cfg = TrainConfig {
        series_parallel_iterations: 1,
        parallel_stages: vec![ParallelStage { segment: 2000, iterations: 1 }],
        ..TrainConfig::standard(1)
    };
    let t0 = std::time::Instant::now();
    let net = train(NarxSpec::thesis(NetworkKind::DirectRnn), &rec, "lm_once", &cfg).unwrap();
    let secs: Vec<f64> = net.provenance.stages.iter().flat_map(|s| s.log.iter().map(|l| l.seconds)).collect();
    println!(
        "samples {} weights {} iteration seconds {secs:?} total {:.2} s",
        rec.len(),
        net.mlp.len(),
        t0.elapsed().as_secs_f64()
    );
}
