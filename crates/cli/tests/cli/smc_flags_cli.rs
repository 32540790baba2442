//! `mrdamp simulate --smc-…`: the sliding mode's settings reach the run and the scenario JSON;
//! bad values exit 2 naming the flag and its range.

use crate::common::*;

#[test]
fn lambda_zero_runs_and_changes_the_demand() {
    let base = json(&simulate_bump(&["--suspension", "smc+cs", "--format", "json"]));
    let zero = json(&simulate_bump(&["--suspension", "smc+cs", "--smc-lambda", "0", "--format", "json"]));
    assert_eq!(base["scenario"]["sliding_mode"]["lambda"], 120.0);
    assert_eq!(zero["scenario"]["sliding_mode"]["lambda"], 0.0);
    assert_eq!(zero["scenario"]["sliding_mode"]["mu"], 1.25);
    let peak = |v: &serde_json::Value| v["metrics"]["desired_force"]["max_abs"].as_f64().unwrap();
    // λ·ė enters f_d0 with m_0: dropping it must lower the bump's peak demand.
    assert!(peak(&zero) < peak(&base), "{} vs {}", peak(&zero), peak(&base));
}

#[test]
fn bad_values_name_the_flag_and_range() {
    for (flag, value, needle) in [
        ("--smc-lambda", "-1", "physical range [0, 10000] 1/s"),
        ("--smc-lambda", "NaN", "NaN 1/s is outside"),
        ("--smc-lambda", "1e308", "1e308 1/s is outside"),
        ("--smc-mu", "0.5", "within [1, 1000]"),
        ("--smc-phi", "-2", "physical range [0, 10000] m/s^2"),
        ("--smc-boundary", "0", "> 0"),
        ("--smc-c-ref", "-5", "> 0"),
        ("--smc-k-ref", "0", "> 0"),
        ("--smc-m0", "inf", "physical range [0.1, 100000] kg"),
    ] {
        let out = simulate_bump(&["--suspension", "smc+cs", flag, value]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(err.starts_with(&format!("error: {flag} = ")) && err.contains(needle), "{err}");
    }
    let out = simulate_bump(&["--suspension", "passive", "--smc-lambda", "3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("smc+DAMPER"));
}

#[test]
fn a_bad_name_is_refused_by_its_flag_on_one_line() {
    // The plant, road and suspensions are parsed as the flags are read (their types' own
    // parsers), the error in the library's words for the flag; clap's usage errors exit 2 too.
    for (args, needle) in [
        (&["--road", "bump", "--suspension", "sky"][..], "error: --suspension = sky: must be passive"),
        (&["--road", "bus", "--suspension", "passive"][..], "error: --road = bus: must be one of bump"),
        (
            &["--road", "bump", "--suspension", "passive", "--base", "sky"][..],
            "error: --base = sky: must be passive",
        ),
        (&["--road", "bump", "--suspension", "passive", "--smc-m0", "x"][..], "'--smc-m0 <SMC_M0>'"),
    ] {
        let out = mrdamp(&[&["simulate", "--plant", "seat"][..], args].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.starts_with("error: ") && err.contains(needle), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
    let help = stdout_ok(&mrdamp(&["simulate", "--help"]));
    for flag in [
        "--plant <PLANT>",
        "--road <ROAD>",
        "--smc-m-ref <SMC_M_REF>",
        "--controller-params <FILE>",
        "--scenario <SCENARIO>",
    ] {
        assert!(help.contains(flag), "{flag} missing from the help");
    }
}
