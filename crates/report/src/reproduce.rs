//! Every reproduced table as an artifact: a JSON fixture for `fixtures/reproduced/` and a
//! section of `docs/reproduction.md`. `cargo xtask reproduce-tables` and `mrdamp reproduce`
//! both call [`all`] with the [`Sources`] they know.

use std::path::Path;

use mrdamp_core::Error;
use serde_json::Value;

pub use crate::artifact::{Artifact, GENERATED, Generator, stamp};
pub use crate::sources::Sources;

/// Rewrites, in place, every string of `json` that is a path under `root` as the path
/// relative to `root` (with `/` separators).
pub fn portable_paths(json: &mut Value, root: &Path) {
    match json {
        Value::String(text) => {
            if let Ok(rel) = Path::new(text.as_str()).strip_prefix(root) {
                *text = rel.to_string_lossy().replace('\\', "/");
            }
        }
        Value::Array(items) => items.iter_mut().for_each(|v| portable_paths(v, root)),
        Value::Object(map) => map.values_mut().for_each(|v| portable_paths(v, root)),
        _ => {}
    }
}

/// Runs every study and returns its artifacts, reporting each study's name to `progress`.
pub fn all(sources: &Sources, progress: &mut dyn FnMut(&str)) -> Result<Vec<Artifact>, Error> {
    let mut out = Vec::new();
    out.push(crate::chebyshev::artifact(sources.dyke_record.clone(), progress)?);
    out.push(crate::networks::artifact(sources, progress)?);
    out.extend(crate::vehicle::artifacts(&sources.vehicle(), progress)?);
    out.extend(crate::seat::artifacts(&sources.seat(), progress)?);
    out.push(crate::smc_sensitivity::sensitivity_and_ranking(sources, progress)?);
    progress("Random-road bound: Lyapunov ratios of the linear passive car");
    out.push(crate::road_bound::artifact()?);
    out.push(crate::comfort_study::artifact(sources, progress)?);
    progress("Fault injection: every controller under every sensor fault");
    out.push(crate::fault_study::artifact(sources)?);
    for a in &mut out {
        portable_paths(&mut a.json, &sources.root);
    }
    Ok(out)
}

/// The whole report, `docs/reproduction.md`, from the artifacts, with `generator`'s notice.
pub fn report(artifacts: &[Artifact], generator: Generator) -> String {
    let mut s = format!(
        "# Reproduction report\n\n<!-- {} -->\n\n\
         Printed values are transcribed in `fixtures/thesis/`; reproduced values are in \
         `fixtures/reproduced/`. Relative differences are `(reproduced − printed)/printed`.\n\n\
         The thesis's experiments used a real Lord RD-1005-3 damper on a servo-hydraulic test \
         machine and a hardware-in-the-loop rig. mrdamp has no such machine: wherever the thesis \
         says \"experimental\" or \"HILS\", a virtual test rig (the Table 4.1 modified Bouc-Wen \
         model with sensor, actuator and temperature models) stands in for it.\n\n",
        generator.notice()
    );
    for a in artifacts {
        s.push_str(&a.markdown);
        s.push('\n');
    }
    s.push_str(include_str!("discussion.md"));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_under_the_root_become_relative_and_others_stay() {
        let root = Path::new("/repo");
        let mut v = serde_json::json!({
            "a": "/repo/fixtures/networks/inverse-rnn.json",
            "b": ["/elsewhere/x.json", 1.0],
            "c": "plain text"
        });
        portable_paths(&mut v, root);
        assert_eq!(v["a"], "fixtures/networks/inverse-rnn.json");
        assert_eq!(v["b"][0], "/elsewhere/x.json");
        assert_eq!(v["c"], "plain text");
    }
}
