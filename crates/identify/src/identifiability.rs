//! What a fit cannot tell: the parameters the record does not identify, as warnings for the
//! user (the fit itself holds them fixed or reports them; see [`FitResult`]).

use mrdamp_records::DamperRecord;

use crate::fit::{FitConfig, FitResult};
pub use crate::model::CONSTANT_VOLTAGE_SPAN;
use crate::model::voltage_parameters;

/// The standard error, relative to the value, above which a parameter is reported as poorly
/// identified (a fraction: 1 = the standard error is as large as the value).
pub const POOR_RELATIVE_ERROR: f64 = 1.0;

/// One sentence per parameter (or group) that `rec` does not identify in `fit`: the
/// voltage-dependent terms of a constant-voltage record, the parameters driven to zero, and
/// those whose standard error exceeds [`POOR_RELATIVE_ERROR`] of their value or has none.
pub fn warnings(rec: &DamperRecord, cfg: &FitConfig, fit: &FitResult) -> Vec<String> {
    let mut out = Vec::new();
    let span = rec.voltage_span();
    let voltage_terms = voltage_parameters(cfg.model);
    let held = |name: &&str| fit.fixed.iter().any(|f| f == name);
    let held_by_user = |name: &&str| cfg.fixed.iter().any(|(f, _)| f == name);
    if voltage_terms.iter().all(held) && !voltage_terms.iter().all(held_by_user) {
        out.push(format!(
            "the record's voltage spans {span:.3} V (constant voltage in the fitted part): {} cannot be identified from it and were held \
             fixed (the b terms at 0, eta at 190 1/s), so the fitted model's force does not depend on the voltage; \
             fit a record whose voltage varies before using the model at other voltages",
            voltage_terms.join(", ")
        ));
    }
    if !fit.at_zero.is_empty() {
        out.push(format!(
            "{} driven to ~0 by the fit: the record does not support {}",
            fit.at_zero.join(", "),
            if fit.at_zero.len() == 1 { "it" } else { "them" }
        ));
    }
    let named = fit.model.named();
    for (name, se) in &fit.standard_errors {
        if fit.fixed.contains(name) || fit.at_zero.contains(name) {
            continue;
        }
        let value = named.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
        match (se, value) {
            (None, _) => out.push(format!("{name}: no standard error (the fit's JᵀJ is singular in it): not identifiable from this record")),
            (Some(se), Some(value)) if *se > POOR_RELATIVE_ERROR * value.abs() => out.push(format!(
                "{name} = {value:.4e} with standard error {se:.2e}: poorly identified by this record"
            )),
            _ => {}
        }
    }
    out
}
