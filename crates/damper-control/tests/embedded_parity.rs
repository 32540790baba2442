#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]
//! The ECU's fixed-size inverse network (`mrdamp_embedded_control::InverseNarx`) built from a
//! shipped network file gives the same voltages as the desktop controller, bit for bit, on
//! a recorded sequence: the Dyke (1996) record's measured force as the desired force and its
//! displacement, at 1 kHz.

use std::path::{Path, PathBuf};

use mrdamp_core::{DamperController, DamperKinematics, Observation};
use mrdamp_damper_control::{InverseRnn, InverseRnnParams, NarxInverse};
use mrdamp_embedded_control::InverseNarx;
use mrdamp_records::{ColumnMap, Units, read_csv};

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `(f_d, x)` pairs: the record's force (N) and displacement (m), every third row (≈ 1 kHz).
fn recorded_sequence() -> Vec<(f64, f64)> {
    let path = repository().join("fixtures/data/dyke-1996/ranran_50_converted.csv");
    let r = read_csv(&path, &ColumnMap::of(Units::Dyke)).unwrap().subsample(3);
    assert!(r.len() > 20_000, "{}", r.len());
    r.force.iter().copied().zip(r.x.iter().copied()).collect()
}

/// Runs the desktop controller and the embedded one side by side; returns how many samples
/// were compared and how many commands were strictly inside (0, V_max).
fn compare<const IN: usize>(network: &str, sequence: &[(f64, f64)]) -> (usize, usize) {
    let path = repository().join("fixtures/networks").join(network);
    let model = NarxInverse::load(&path).unwrap();
    let weights = model.fixed_weights::<IN, 18, 18>().unwrap();
    let mut desktop = model.into_controller(InverseRnnParams::vehicle()).unwrap();
    let mut ecu = InverseRnn::new(InverseNarx::new(&weights), InverseRnnParams::vehicle()).unwrap();
    let mut inside = 0;
    for (k, &(f_d, x)) in sequence.iter().enumerate() {
        let obs = Observation { damper: DamperKinematics { x, xdot: 0.0 }, ..Default::default() };
        let a = desktop.command(f_d, &obs);
        let b = ecu.step(f_d, x);
        assert_eq!(a.voltage.to_bits(), b.voltage.to_bits(), "{network}, sample {k}: {a:?} vs {b:?}");
        assert_eq!(a.fail_safe, b.fail_safe, "{network}, sample {k}");
        if a.voltage > 0.0 && a.voltage < 2.0 {
            inside += 1;
        }
    }
    (sequence.len(), inside)
}

#[test]
fn shipped_inverse_networks_give_the_same_voltages_on_the_ecu() {
    let sequence = recorded_sequence();
    for network in ["inverse-rnn.json", "inverse-rnn-cold.json", "inverse-rnn-hot.json"] {
        let (n, inside) = compare::<12>(network, &sequence);
        // Not a trivially saturated comparison: most commands are proportional.
        assert!(inside > n / 10, "{network}: only {inside} of {n} commands inside (0, 2) V");
    }
    // The series-parallel (FNN) network, fed the applied voltage: 3 + 3 + 3 inputs.
    let (n, inside) = compare::<9>("inverse-fnn.json", &sequence);
    assert!(inside > n / 10, "inverse-fnn: only {inside} of {n}");
}

#[test]
fn a_network_of_another_size_is_refused_by_name() {
    let path = repository().join("fixtures/networks/inverse-rnn.json");
    let model = NarxInverse::load(&path).unwrap();
    let e = model.fixed_weights::<12, 10, 18>().unwrap_err();
    assert_eq!(
        e.to_string(),
        "mlp.sizes = [12, 18, 18, 1]: must be [12, 10, 18, 1] for this fixed-size network"
    );
    assert_eq!(model.thesis_weights().unwrap().exogenous_taps(), 3);
}
