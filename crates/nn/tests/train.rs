//! Small networks trained quickly on clean simulated records (see `common`): the trainer
//! learns, the closed-loop stages fix free-run divergence, training is deterministic, and
//! networks survive JSON.
#![allow(clippy::unwrap_used)]

mod common;

use common::{quick, small};

use mrdamp_nn::{Narx, NetworkKind, ParallelStage, prediction_nrmse, train};

fn errors(net: &Narx, rec: &mrdamp_nn::DamperRecord) -> (f64, f64) {
    let (e0, x, y) = net.spec.direction.channels(rec);
    let one = prediction_nrmse(&net.one_step(e0, x, y).unwrap(), y).unwrap();
    let free = prediction_nrmse(&net.free_run(e0, x).unwrap(), y).unwrap();
    (one, free)
}

#[test]
fn direct_fnn_learns_one_step() {
    let rec = common::training(6.0, 11);
    let net = train(small(NetworkKind::DirectFnn), &rec, "test", &quick(1, 25, vec![])).unwrap();
    let (one, _) = errors(&net, &common::sinusoid(0.008, 3.0));
    eprintln!("fnn one-step {one}");
    assert!(one < 0.05, "{one}");
}

#[test]
fn closed_loop_training_fixes_free_run() {
    let rec = common::training(6.0, 12);
    let val = common::sinusoid(0.008, 3.0);
    let sp_only = train(small(NetworkKind::DirectRnn), &rec, "test", &quick(2, 20, vec![])).unwrap();
    let stages =
        vec![ParallelStage { segment: 20, iterations: 8 }, ParallelStage { segment: 200, iterations: 12 }];
    let cl = train(small(NetworkKind::DirectRnn), &rec, "test", &quick(2, 20, stages)).unwrap();
    let (sp_one, sp_free) = errors(&sp_only, &val);
    let (cl_one, cl_free) = errors(&cl, &val);
    eprintln!("sp-only one {sp_one} free {sp_free}; closed-loop one {cl_one} free {cl_free}");
    assert!(cl_free < 0.15, "{cl_free}");
    assert!(cl_free < sp_free, "{cl_free} vs {sp_free}");
}

#[test]
fn deterministic_and_json_round_trip() {
    let rec = common::training(5.0, 13);
    let stages = vec![ParallelStage { segment: 50, iterations: 3 }];
    let a = train(small(NetworkKind::InverseRnn), &rec, "test", &quick(5, 4, stages.clone())).unwrap();
    let b = train(small(NetworkKind::InverseRnn), &rec, "test", &quick(5, 4, stages.clone())).unwrap();
    let c = train(small(NetworkKind::InverseRnn), &rec, "test", &quick(6, 4, stages)).unwrap();
    assert_eq!(a.mlp.weights, b.mlp.weights);
    // The same data and seed write the same bytes (no wall-clock times in the file).
    assert_eq!(a.to_json().unwrap(), b.to_json().unwrap());
    assert_ne!(a.mlp.weights, c.mlp.weights);
    let back = Narx::from_json("a.json", &a.to_json().unwrap()).unwrap();
    assert_eq!(back.mlp, a.mlp);
    assert_eq!(back.normalisation, a.normalisation);
    assert_eq!(back.provenance.seed, 5);
    assert_eq!(back.provenance.iterations, a.provenance.stages.iter().map(|s| s.iterations).sum::<usize>());
    // The step API reproduces free_run sample for sample.
    let (e0, x, _) = a.spec.direction.channels(&rec);
    let free = a.free_run(e0, x).unwrap();
    let mut st = a.state();
    for k in 0..50 {
        assert_eq!(a.step(&mut st, [e0[k], x[k]]), free[k + 1]);
    }
}

#[test]
fn bad_input_is_an_error_naming_the_field() {
    let rec = common::training(5.0, 14);
    let mut short = rec.slice(0..20);
    let e = train(small(NetworkKind::DirectFnn), &short, "t", &quick(1, 1, vec![])).unwrap_err();
    assert!(e.to_string().contains("record.len"), "{e}");
    short = rec.clone();
    short.dt = 2e-3;
    assert!(
        train(small(NetworkKind::DirectFnn), &short, "t", &quick(1, 1, vec![]))
            .unwrap_err()
            .to_string()
            .contains("dt")
    );
    let mut bad = rec.clone();
    bad.force[7] = f64::NAN;
    assert!(
        train(small(NetworkKind::DirectFnn), &bad, "t", &quick(1, 1, vec![]))
            .unwrap_err()
            .to_string()
            .contains("force[7]")
    );
    assert!(Narx::from_json("x.json", "{").is_err());
    assert!("direct-lstm".parse::<NetworkKind>().unwrap_err().to_string().contains("direct-lstm"));
}
