//! Training with a scored-sample mask (`train_scored`): a record whose force is clipped, as a
//! saturated load cell records it. With the clipped samples left out the fit serves the
//! measured samples; with them in, the fit spends itself on the clipped plateaus.
#![allow(clippy::unwrap_used)]

mod common;

use common::{quick, small};

use mrdamp_nn::{NetworkKind, ParallelStage, prediction_nrmse_scored, train, train_scored};
use mrdamp_records::{QualityConfig, assess};

/// The training record with its force clipped at 60 % of its peak, and the mask of the
/// unclipped samples (from `assess`, as `mrdamp train` makes it).
fn clipped(seed: u64) -> (mrdamp_nn::DamperRecord, Vec<bool>) {
    let mut rec = common::training(6.0, seed);
    let limit = 0.6 * rec.force.iter().fold(0.0_f64, |m, f| m.max(*f));
    rec.force.iter_mut().for_each(|f| *f = f.min(limit));
    let mut q = assess(&rec, &QualityConfig::default());
    let clipped = rec.force.iter().filter(|&&f| f == limit).count();
    assert!(clipped > 200, "{clipped}");
    assert_eq!(q.saturated_samples, clipped);
    let scored = q.scored(true);
    (rec, scored)
}

#[test]
fn the_mask_makes_the_fit_serve_the_unclipped_samples() {
    let (rec, scored) = clipped(21);
    let spec = small(NetworkKind::DirectFnn);
    let cfg = quick(1, 25, vec![]);
    let masked = train_scored(spec.clone(), &rec, Some(&scored), "test", &cfg, &mut |_| {}).unwrap();
    let plain = train(spec, &rec, "test", &cfg).unwrap();
    let (e0, x, y) = masked.spec.direction.channels(&rec);
    let one = |net: &mrdamp_nn::Narx| {
        prediction_nrmse_scored(&net.one_step(e0, x, y).unwrap(), y, Some(&scored)).unwrap()
    };
    let (m, p) = (one(&masked), one(&plain));
    eprintln!("one-step NRMSE on the unclipped samples: masked {m}, unmasked {p}");
    assert!(m < p, "masked {m} should beat unmasked {p} on the samples it was fitted to");
    // The provenance's training NRMSE is the masked one.
    assert_eq!(masked.provenance.errors["train_one_step_nrmse"], m);
}

#[test]
fn closed_loop_stages_use_the_mask_and_all_true_changes_nothing() {
    let (rec, scored) = clipped(22);
    let spec = small(NetworkKind::DirectRnn);
    let cfg = quick(2, 3, vec![ParallelStage { segment: 50, iterations: 3 }]);
    let plain = train(spec.clone(), &rec, "test", &cfg).unwrap();
    let all = vec![true; rec.len()];
    let same = train_scored(spec.clone(), &rec, Some(&all), "test", &cfg, &mut |_| {}).unwrap();
    assert_eq!(plain.mlp.weights, same.mlp.weights);
    let masked = train_scored(spec, &rec, Some(&scored), "test", &cfg, &mut |_| {}).unwrap();
    assert_ne!(plain.mlp.weights, masked.mlp.weights);
    // Fewer residuals in every stage: the stage MSE is over the scored ones.
    let (a, b) = (&plain.provenance.stages, &masked.provenance.stages);
    assert_eq!(a.len(), 2);
    assert!(a.iter().zip(b).all(|(a, b)| a.train_mse != b.train_mse));
    let short = vec![true; 10];
    let e =
        train_scored(small(NetworkKind::DirectRnn), &rec, Some(&short), "t", &cfg, &mut |_| {}).unwrap_err();
    assert!(e.to_string().contains("scored.len"), "{e}");
}
