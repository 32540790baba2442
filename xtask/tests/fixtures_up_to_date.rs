//! The committed `fixtures/reproduced/` and `docs/reproduction.md` match a fresh run
//! (convention 8: generated files fail a test when out of date).

#[test]
fn reproduced_fixtures_are_up_to_date() {
    let arts = xtask::artifacts().unwrap();
    xtask::check(&xtask::root(), &arts).unwrap();
}

#[test]
fn diff_finds_drift_beyond_tolerance_only() {
    use serde_json::json;
    let a = json!({"x": [1.0, 2.0], "s": "t"});
    assert!(xtask::diff(&a, &json!({"x": [1.0, 2.0 + 1e-12], "s": "t"}), "").is_none());
    assert!(xtask::diff(&a, &json!({"x": [1.0, 2.0001], "s": "t"}), "").is_some());
    assert!(xtask::diff(&a, &json!({"x": [1.0], "s": "t"}), "").is_some());
    assert!(xtask::diff(&a, &json!({"x": [1.0, 2.0]}), "").is_some());
}
