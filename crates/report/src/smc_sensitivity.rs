//! The sliding-mode sensitivity artifact: Tables 6.4/6.5/7.2 controlled rows, desired forces
//! and claims against λ, φ, μ, the feasible reading, and the tracking ranking on feasible
//! desired forces.

use mrdamp_core::Error;
use mrdamp_experiments::smc_sensitivity::{SensitivityPoint, SensitivityStudy};
use mrdamp_experiments::tracking_ranking::RankingStudy;
use mrdamp_experiments::vehicle::Rows;
use serde_json::json;

use crate::artifact::{Artifact, GENERATED};
use crate::smc_sensitivity_plot::{SPEEDS, cells, ratio};
use crate::tables::{Claim, beats, lowest};

/// The thesis's bump claims at a point (Tables 6.4, 6.5, 7.2).
pub fn claims(s: &SensitivityStudy, p: &SensitivityPoint) -> Vec<Claim> {
    let sig = &mrdamp_experiments::vehicle::SIGNALS;
    let rows = |i: usize| -> Rows { s.passive_bump[i].iter().chain(&p.bump[i]).cloned().collect() };
    let v0 = rows(0);
    let mut out = vec![
        beats(&v0, "inverse-rnn", "cs", sig, "6.4: the inverse RNN beats CS on SWS, BA and DTL"),
        lowest(&v0, "inverse-rnn", sig, "6.4: the inverse-RNN system has the lowest SWS, BA and DTL"),
        beats(&v0, "cs", "mr-passive", sig, "6.4: CS improves on MR passive on every criterion"),
    ];
    for (i, col) in SPEEDS.iter().enumerate().skip(1) {
        out.push(beats(
            &rows(i),
            "inverse-rnn",
            "cs",
            sig,
            &format!("6.5: at {col}, RNN control still beats CS"),
        ));
    }
    let seat: Rows =
        std::iter::once(("pas-pas".to_string(), s.pas_pas.clone())).chain(p.seat.clone()).collect();
    out.push(lowest(
        &seat,
        "con-con",
        &mrdamp_experiments::seat::SIGNALS,
        "7.2: Con/Con is the best seat system",
    ));
    out
}

/// The feasible reading: among points whose every desired force peaks within the capacity,
/// the one with the most claims supported (ties: the largest λ, then study order); `None`
/// when no point is feasible.
pub fn feasible(s: &SensitivityStudy) -> Option<usize> {
    let cap = s.config.force_capacity;
    let mut best: Option<(usize, usize)> = None;
    for (i, p) in s.points.iter().enumerate() {
        if !p.feasible(cap) {
            continue;
        }
        let n = claims(s, p).iter().filter(|c| c.supported).count();
        let better = match best {
            None => true,
            Some((j, m)) => n > m || (n == m && p.settings.lambda > s.points[j].settings.lambda),
        };
        if better {
            best = Some((i, n));
        }
    }
    best.map(|b| b.0)
}

fn label(p: &SensitivityPoint) -> String {
    format!("{} = {}", p.axis.name(), p.value)
}

fn kn(x: f64) -> String {
    format!("{:.2}", x / 1000.0)
}

fn summary_table(s: &SensitivityStudy) -> String {
    let names: Vec<String> =
        s.points.first().map_or_else(Vec::new, |p| p.desired_force.iter().map(|(n, _)| n.clone()).collect());
    let mut md = String::from("| setting |");
    for n in &names {
        md.push_str(&format!(" peak f_d {n} (kN) |"));
    }
    for n in &names {
        md.push_str(&format!(" RMS f_d {n} (kN) |"));
    }
    md.push_str(" feasible | claims supported |\n|---|");
    md.push_str(&"---:|".repeat(2 * names.len()));
    md.push_str("---|---|\n");
    for p in &s.points {
        let c = claims(s, p);
        let marks: String = c.iter().map(|c| if c.supported { '✓' } else { '✗' }).collect();
        md.push_str(&format!("| {} |", label(p)));
        for (_, f) in &p.desired_force {
            md.push_str(&format!(" {} |", kn(f.peak)));
        }
        for (_, f) in &p.desired_force {
            md.push_str(&format!(" {} |", kn(f.rms)));
        }
        let ok = if p.feasible(s.config.force_capacity) { "yes" } else { "no" };
        md.push_str(&format!(
            " {ok} | {} of {} {marks} |\n",
            c.iter().filter(|c| c.supported).count(),
            c.len()
        ));
    }
    md
}

fn ratio_table(s: &SensitivityStudy, axis_points: &[&SensitivityPoint]) -> String {
    let mut md = String::from("| row |");
    for p in axis_points {
        md.push_str(&format!(" {} |", label(p)));
    }
    md.push_str("\n|---|");
    md.push_str(&"---:|".repeat(axis_points.len()));
    md.push('\n');
    for cell in cells() {
        md.push_str(&format!("| {} |", cell.4));
        for p in axis_points {
            md.push_str(&format!(" {:.2} |", ratio(p, &cell)));
        }
        md.push('\n');
    }
    let _ = s;
    md
}

/// The artifact `smc-sensitivity.json` with its section and figure; returns the index of
/// the feasible point too.
///
/// # Errors
/// A drawing failure.
pub fn artifact(s: &SensitivityStudy, ranking: Option<&RankingStudy>) -> Result<Artifact, Error> {
    let chosen = feasible(s);
    let claim_names: Vec<String> =
        s.points.first().map(|p| claims(s, p).into_iter().map(|c| c.claim).collect()).unwrap_or_default();
    let mut md = String::from(
        "## Sliding-mode sensitivity: the controlled rows against λ and the switching gain\n\n\
         Each setting changes one value of Table 6.2 (λ = 120 1/s, φ = 1 m/s², μ = 1.25) for the vehicle's \
         and the seat's sliding modes; Table 6.2 stays the default everywhere else (SPEC §8). Desired forces \
         are `max |f_d|` and RMS on the V0 bump (SMC + CS, SMC + inverse RNN) and on the eq 6.23 random road \
         (seed 1, 10 s, SMC + CS: the tracking study's signal). *Feasible*: every peak within the damper's \
         ±2 kN.\n\n",
    );
    md.push_str(&summary_table(s));
    md.push_str("\nClaims, in the order of the ✓/✗ marks:\n\n");
    for (i, c) in claim_names.iter().enumerate() {
        md.push_str(&format!("{}. {c}\n", i + 1));
    }
    let by_axis = |name: &str| s.points.iter().filter(|p| p.axis.name() == name).collect::<Vec<_>>();
    md.push_str("\nReproduced ÷ printed, Tables 6.4/6.5 (V0 is Table 6.4's column) and 7.2, against λ (Fig: `docs/figures/smc-sensitivity.svg`):\n\n");
    md.push_str(&ratio_table(s, &by_axis("lambda")));
    md.push_str("\nReproduced ÷ printed against the switching gain's φ and μ (λ = 120):\n\n");
    let gain: Vec<&SensitivityPoint> = by_axis("phi").into_iter().chain(by_axis("mu")).collect();
    md.push_str(&ratio_table(s, &gain));
    md.push_str("\n![reproduced ÷ printed against λ](figures/smc-sensitivity.svg)\n\n");
    match chosen {
        Some(i) => {
            let p = &s.points[i];
            let c = claims(s, p);
            let held: Vec<String> =
                c.iter().enumerate().filter(|(_, c)| c.supported).map(|(k, _)| (k + 1).to_string()).collect();
            md.push_str(&format!(
                "**Feasible reading** (most claims among the feasible settings, ties to the largest λ): {}; \
                 peaks {} kN; claims supported: {} of {} ({}). A finding, not a default.\n",
                label(p),
                p.desired_force
                    .iter()
                    .map(|(n, f)| format!("{n} {}", kn(f.peak)))
                    .collect::<Vec<_>>()
                    .join(", "),
                held.len(),
                c.len(),
                if held.is_empty() { "none".to_string() } else { held.join(", ") },
            ));
        }
        None => md.push_str("**No setting of the study keeps the desired force within ±2 kN.**\n"),
    }
    if let Some(r) = ranking {
        md.push_str(&crate::smc_sensitivity_plot::ranking_markdown(r));
    }
    let svg = crate::smc_sensitivity_plot::svg(s)?;
    let claims_json: Vec<_> =
        s.points.iter().map(|p| json!({"axis": p.axis, "value": p.value, "claims": claims(s, p)})).collect();
    Ok(Artifact {
        file: "smc-sensitivity.json".to_string(),
        json: json!({ "_generated": GENERATED, "title": "sliding-mode sensitivity", "study": s,
                      "claims": claims_json, "feasible_point": chosen, "tracking_ranking": ranking }),
        markdown: md,
        figures: vec![("smc-sensitivity.svg".to_string(), svg)],
    })
}

/// Runs the sensitivity study, then the tracking ranking at its feasible reading (skipped
/// when none is feasible), and returns their artifact.
///
/// # Errors
/// As the studies, a missing network, or a drawing failure.
pub fn sensitivity_and_ranking(
    sources: &crate::sources::Sources,
    progress: &mut dyn FnMut(&str),
) -> Result<Artifact, Error> {
    use mrdamp_experiments::smc_sensitivity::{SensitivityConfig, study};
    use mrdamp_experiments::tracking::TrackingConfig;
    use mrdamp_experiments::tracking_ranking::ranking_study;
    progress("Sliding-mode sensitivity: λ, φ, μ");
    let s = study(&SensitivityConfig::standard(sources.network("inverse-rnn")))?;
    let ranking = match feasible(&s) {
        Some(i) => {
            progress("Tracking ranking on feasible desired forces");
            let net = mrdamp_nn::Narx::load(&sources.network("inverse-rnn"))?;
            Some(ranking_study(&TrackingConfig::default(), &s.points[i].settings, &net)?)
        }
        None => None,
    };
    artifact(&s, ranking.as_ref())
}
