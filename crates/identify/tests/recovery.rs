#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions
//! The fit recovers known parameters from records simulated with them (an exact analytic
//! motion integrated with 40 RK4 steps per sample; the fit replays sampled data with Hermite
//! interpolation and fewer steps, so this is not an inverse crime). Short records and a
//! small global stage keep these fast; full-size runs are in `mrdamp-experiments`.

use mrdamp_bouc_wen::{
    Bingham, BinghamParams, BoucWen, BoucWenParams, ModifiedBoucWen, ModifiedBoucWenParams, ParametricModel,
};
use mrdamp_core::Damper;
use mrdamp_identify::synthetic::{SyntheticConfig, synthetic_record};
use mrdamp_identify::{FitConfig, FitResult, ModelKind, identify};

fn small(model: ModelKind) -> FitConfig {
    let mut c = FitConfig::new(model);
    c.de.population = 32;
    c.de.generations = 60;
    c.holdout = 0.2;
    c
}

fn fit<D: Damper>(d: &D, model: ModelKind, duration: f64, noise: f64) -> FitResult {
    let rec = synthetic_record(d, &SyntheticConfig { duration, noise, ..Default::default() }).unwrap();
    identify(&rec, &small(model)).unwrap()
}

/// Largest relative error over the fitted (not held) parameters.
fn worst(r: &FitResult, truth: &ParametricModel) -> (String, f64) {
    r.model
        .named()
        .into_iter()
        .zip(truth.named())
        .filter(|((n, _), _)| !r.fixed.iter().any(|f| f == n))
        .map(|((n, v), (_, t))| (n.to_string(), (v / t - 1.0).abs()))
        .fold((String::new(), 0.0), |a, b| if b.1 > a.1 { b } else { a })
}

#[test]
fn modified_bouc_wen_noise_free_within_one_percent() {
    let truth = ModifiedBoucWenParams::table_4_1();
    let r = fit(&ModifiedBoucWen::new(truth).unwrap(), ModelKind::ModifiedBoucWen, 1.5, 0.0);
    let (name, err) = worst(&r, &ParametricModel::ModifiedBoucWen(truth));
    assert!(err < 0.01, "{name}: relative error {err}");
    assert_eq!(r.fixed, ["a", "n"]);
    assert!(r.nrmse_fit < 1e-3 && r.nrmse_holdout.unwrap() < 1e-3, "{r:?}");
}

#[test]
fn modified_bouc_wen_with_noise_within_three_standard_errors() {
    // White force noise of 5 N (≈ 1.5 % of this record's force RMS). With correct standard
    // errors each estimate lies within 3 SE with probability 0.997 (all 12 with ≈ 0.97); the
    // run is seeded, so the outcome is fixed. 3 SE, not 1, because 1 SE fails a third of
    // the parameters by chance.
    let truth = ModifiedBoucWenParams::table_4_1();
    let r = fit(&ModifiedBoucWen::new(truth).unwrap(), ModelKind::ModifiedBoucWen, 2.0, 5.0);
    let t = ParametricModel::ModifiedBoucWen(truth).named();
    for ((n, v), (_, tv)) in r.model.named().into_iter().zip(t) {
        let Some(se) = r.standard_errors[n] else { continue };
        let z = (v - tv) / se;
        assert!(z.abs() < 3.0, "{n}: {v} vs {tv}, se {se}, z {z}");
        // Not vacuous: every standard error is below 30 % of the value (most are 0.01–3 %;
        // k1's is ≈ 14 %: its force k1·x ≤ 13 N is comparable with the noise on 2 s).
        assert!(se < 0.3 * tv.abs(), "{n}: se {se} vs {tv}");
    }
    // (The estimates are strongly correlated, so how many fall within 1 SE in one seeded run
    // is not a useful criterion; the 3-SE bound per parameter is.)
    assert!((r.residual_std - 5.0).abs() < 0.5, "σ = {}", r.residual_std);
}

#[test]
fn bouc_wen_and_bingham_noise_free() {
    let bw = BoucWenParams::equivalent_to_table_4_1();
    let r = fit(&BoucWen::new(bw).unwrap(), ModelKind::BoucWen, 1.5, 0.0);
    let (name, err) = worst(&r, &ParametricModel::BoucWen(bw));
    assert!(err < 0.01, "bouc-wen {name}: relative error {err}");
    let bi = BinghamParams::equivalent_to_table_4_1();
    let r = fit(&Bingham::new(bi).unwrap(), ModelKind::Bingham, 1.5, 0.0);
    let (name, err) = worst(&r, &ParametricModel::Bingham(bi));
    assert!(err < 0.01, "bingham {name}: relative error {err}");
}

#[test]
fn the_result_is_a_parameter_file_and_reproducible() {
    let truth = BinghamParams::equivalent_to_table_4_1();
    let d = Bingham::new(truth).unwrap();
    let rec = synthetic_record(&d, &SyntheticConfig { duration: 1.0, ..Default::default() }).unwrap();
    let mut cfg = small(ModelKind::Bingham);
    cfg.de.generations = 20;
    let (a, b) = (identify(&rec, &cfg).unwrap(), identify(&rec, &cfg).unwrap());
    assert_eq!(a.model, b.model);
    let text = serde_json::to_string(&a).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    for key in ["model", "parameters", "standard_errors", "nrmse_fit", "nrmse_holdout"] {
        assert!(v.get(key).is_some(), "missing {key} in {text}");
    }
    assert_eq!(ParametricModel::from_json_str(&text, "fit").unwrap(), a.model);
    // A fixed parameter is reported as held, and a bad name is refused.
    cfg.fixed = vec![("f0".into(), -20.58)];
    assert!(identify(&rec, &cfg).unwrap().fixed.contains(&"f0".to_string()));
    cfg.fixed = vec![("k9".into(), 1.0)];
    let e = identify(&rec, &cfg).unwrap_err().to_string();
    assert!(e.starts_with("fixed = k9"), "{e}");
}
