//! The Dyke 1996 real MR-damper record (NEES-2012-1158, DOI 10.4231/D3V11VM6X): a direct
//! RNN trained and validated on a time split of it.
//!
//! The file (`ranran_50_converted.csv`) is sampled at ≈ 3005 Hz with `t` (s), `D` (cm),
//! `Y` (V, to the current driver), `F` (N). We convert to SI (D/100 → m), resample to the
//! network's Δ = 1 ms by linear interpolation (the inputs are band-limited to 50 Hz, far
//! below the 500 Hz Nyquist frequency of 1 kHz), train on the first
//! `dyke_train_fraction` of the time span and validate free-run on the rest.

use std::path::Path;

use mrdamp_core::{Error, Result};
use mrdamp_nn::{DamperRecord, Narx, NarxSpec, NetworkKind};
use mrdamp_records::{ColumnMap, Units, parse_csv_resampled, read_csv_resampled};

use super::{NetworksConfig, Validation, validate};

/// Reads the Dyke CSV ([`Units::Dyke`]: `t`, `D` in cm, `Y` in V, `F` in N; others
/// ignored) and resamples it to `dt` (s), in SI units ([`read_csv_resampled`]).
///
/// # Errors
/// [`Error::Data`] naming the line for an unreadable file, a missing column or a bad number.
pub fn read(path: &Path, dt: f64) -> Result<DamperRecord> {
    read_csv_resampled(path, &ColumnMap::of(Units::Dyke), dt)
}

/// [`read`] from text.
///
/// # Errors
/// As [`read`].
pub fn parse(text: &str, name: &str, dt: f64) -> Result<DamperRecord> {
    parse_csv_resampled(text, name, &ColumnMap::of(Units::Dyke), dt)
}

/// Trains the direct RNN on the first part of the record and stores the free-run and
/// one-step errors of the held-out rest in its provenance (`dyke_validation_*`).
///
/// # Errors
/// As [`read`] and [`mrdamp_nn::train`].
pub fn train(cfg: &NetworksConfig, path: &Path) -> Result<Narx> {
    let spec = NarxSpec::thesis(NetworkKind::DirectRnn);
    let (train_rec, val_rec) = split(&read(path, spec.dt)?, cfg.dyke_train_fraction)?;
    let tc = cfg.rnn.clone();
    let data = format!(
        "Dyke 1996 ranran_50 (NEES-2012-1158), resampled to 1 ms, first {:.0} % ({} samples)",
        100.0 * cfg.dyke_train_fraction,
        train_rec.len()
    );
    let mut net = super::train_reporting(cfg, "dyke-direct-rnn", spec, &train_rec, &data, &tc)?;
    let v = validate(&net, &val_rec)?;
    net.provenance.errors.insert("dyke_validation_free_run_nrmse".into(), v.nrmse);
    net.provenance.errors.insert("dyke_validation_one_step_nrmse".into(), v.one_step_nrmse);
    Ok(net)
}

/// The training and validation parts of the record.
///
/// # Errors
/// When the fraction leaves either part with fewer than 1000 samples.
pub fn split(rec: &DamperRecord, train_fraction: f64) -> Result<(DamperRecord, DamperRecord)> {
    let cut = (rec.len() as f64 * train_fraction).round() as usize;
    if cut < 1000 || rec.len().saturating_sub(cut) < 1000 {
        return Err(Error::invalid(
            "dyke_train_fraction",
            train_fraction,
            format!("must leave >= 1000 samples on each side of {}", rec.len()),
        ));
    }
    Ok(rec.split_at(cut))
}

/// Free-run and one-step errors of `net` on the held-out part of the Dyke record.
///
/// # Errors
/// As [`read`], [`split`], [`validate`].
pub fn validate_held_out(cfg: &NetworksConfig, net: &Narx, path: &Path) -> Result<Validation> {
    let (_, val) = split(&read(path, net.spec.dt)?, cfg.dyke_train_fraction)?;
    validate(net, &val)
}
