//! The vehicle artifacts (thesis chapter 6): Tables 6.4–6.7 and Fig 6.11.

use mrdamp_core::Error;
use mrdamp_experiments::vehicle::{self, Rows, SpreadRows, Values, VehicleConfig};
use serde_json::json;

use crate::artifact::{Artifact, GENERATED};
use crate::tables::{Claim, Table, beats, build, lowest, markdown};

const VEHICLE_REFS: [&str; 3] = ["conventional-passive", "mr-passive", "cs"];

/// One table's artifact: the fixture `file` (its number, title and `body`'s fields) and its
/// report section (`md` and `note` under the table's heading).
pub(crate) fn table_artifact(
    file: &str,
    number: &str,
    title: &str,
    body: serde_json::Value,
    md: String,
    note: &str,
) -> Artifact {
    let mut json = json!({ "_generated": GENERATED, "table": number, "title": title });
    if let (Some(o), Some(b)) = (json.as_object_mut(), body.as_object()) {
        o.extend(b.clone());
    }
    Artifact {
        file: file.to_string(),
        json,
        markdown: format!("### Table {number}: {title}\n\n{md}\n{note}\n"),
        figures: Vec::new(),
    }
}

fn vehicle_claims(t: &mut Table, rows: &[(String, Values)]) {
    let s = &vehicle::SIGNALS;
    t.claims.push(beats(rows, "inverse-rnn", "cs", s, "the inverse RNN beats CS on SWS, BA and DTL"));
    t.claims.push(lowest(rows, "inverse-rnn", s, "the inverse-RNN system has the lowest SWS, BA and DTL"));
    t.claims.push(beats(rows, "cs", "mr-passive", s, "CS control improves on MR passive on every criterion"));
}

/// The means of rows over seeds.
pub(crate) fn means(rows: &SpreadRows) -> Rows {
    rows.iter().map(|(n, m)| (n.clone(), m.iter().map(|(k, v)| (k.clone(), v.mean)).collect())).collect()
}

/// Tables 6.4 and 6.5 (bump), 6.6 (random road), 6.7 (HILS) and Fig 6.11.
pub fn artifacts(cfg: &VehicleConfig, progress: &mut dyn FnMut(&str)) -> Result<Vec<Artifact>, Error> {
    let mut out = Vec::new();
    let settings = serde_json::to_value(cfg).unwrap_or_default();
    progress("Tables 6.4, 6.5: the bump at V0, 2V0, 4V0");
    let speeds = vehicle::speeds();
    let cols = ["V0", "2V0", "4V0"];
    let mut by_speed = Vec::new();
    for sp in speeds {
        by_speed.push(vehicle::bump_rows(cfg, sp)?);
    }
    let mut t64 = build("6.4", &by_speed[0], &vehicle::SIGNALS, None, &VEHICLE_REFS);
    vehicle_claims(&mut t64, &by_speed[0]);
    out.push(table_artifact(
        "table-6.4.json",
        "6.4",
        "bump at V0 (0.856 m/s), peak-to-peak, Table 4.1 damper",
        json!({ "statistic": "ptp", "settings": settings, "values": t64.values, "improvements": t64.improvements, "claims": t64.claims }),
        markdown(&t64),
        "Conventional and MR passive are deterministic and asserted within 2 % by a test (SPEC §7); \
         the controlled rows depend on the network, solver and sampling the thesis does not print.",
    ));
    let mut t65 = Table { values: Vec::new(), improvements: Vec::new(), claims: Vec::new() };
    for (i, rows) in by_speed.iter().enumerate() {
        let t = build("6.5", rows, &vehicle::SIGNALS, Some((cols[i], i)), &VEHICLE_REFS);
        t65.values.extend(t.values);
        let c = beats(
            rows,
            "inverse-rnn",
            "cs",
            &vehicle::SIGNALS,
            &format!("at {}, RNN control still beats CS", cols[i]),
        );
        t65.claims.push(c);
    }
    out.push(table_artifact(
        "table-6.5.json",
        "6.5",
        "bump at V0, 2V0, 4V0, peak-to-peak",
        json!({ "statistic": "ptp", "speeds_m_per_s": speeds, "values": t65.values, "claims": t65.claims }),
        markdown(&t65),
        "The V0 passive values are asserted within 2 %; everything else is reported, not asserted.",
    ));

    progress("Table 6.6: the random road over 10 seeds");
    let (rows66, wins) = vehicle::random_rows(cfg)?;
    let m66 = means(&rows66);
    let mut t66 = build("6.6", &m66, &vehicle::SIGNALS, None, &VEHICLE_REFS);
    vehicle_claims(&mut t66, &m66);
    let n_win = wins.iter().filter(|w| **w).count();
    t66.claims.push(Claim {
        claim: "the inverse RNN beats CS on every criterion, seed by seed".to_string(),
        supported: n_win == wins.len(),
        detail: format!("{n_win} of {} seeds", wins.len()),
    });
    out.push(table_artifact(
        "table-6.6.json",
        "6.6",
        "random road (eq 6.23, 20 m/s), RMS, mean over seeds",
        json!({ "statistic": "rms", "duration_s": cfg.random_duration, "seeds": cfg.random_seeds,
                "spread": rows66.iter().map(|(n, m)| json!({"system": n, "signals": m})).collect::<Vec<_>>(),
                "values": t66.values, "improvements": t66.improvements, "claims": t66.claims }),
        markdown(&t66),
        &format!(
            "Reproduced values are means over seeds {:?} of {} s runs; the spread (std, min, max) is in the fixture. \
             The road is eq 6.23 read so that its variance is σ² = 300 mm² (SPEC §6).",
            cfg.random_seeds, cfg.random_duration
        ),
    ));

    progress("Table 6.7: the virtual rig in the loop (HILS)");
    let rows67 = vehicle::hils_rows(cfg)?;
    let mut t67 = build("6.7", &rows67, &vehicle::SIGNALS, None, &VEHICLE_REFS);
    vehicle_claims(&mut t67, &rows67);
    progress("Fig 6.11: the direct RNN as a substitute for the rig");
    let (f611, _, _) = vehicle::fig_6_11(cfg)?;
    t67.claims.push(Claim {
        claim: "the forward RNN substitutes for HILS: body-displacement error below 0.4 % (Fig 6.11)"
            .to_string(),
        supported: f611.nrmse < 0.004,
        detail: format!(
            "NRMSE {:.2} %, peak error {:.2} % of peak",
            100.0 * f611.nrmse,
            100.0 * f611.peak_error
        ),
    });
    out.push(table_artifact(
        "table-6.7.json",
        "6.7",
        "band-limited road 0-3 Hz, ±0.02 m, virtual rig in the loop, RMS",
        json!({ "statistic": "rms", "duration_s": cfg.hils_duration, "road_seed": cfg.hils_seed, "rig": cfg.rig,
                "values": t67.values, "improvements": t67.improvements, "claims": t67.claims, "fig_6_11": f611 }),
        markdown(&t67),
        "HILS is the virtual rig (load-cell noise, quantisation, 5 ms actuator lag) in the loop, not a real damper. \
         The conventional passive row is the ideal 980 N·s/m damper (the thesis scaled a real 1170 N·s/m shock absorber).",
    ));
    Ok(out)
}
