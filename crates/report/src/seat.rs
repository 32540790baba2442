//! The seat artifacts (thesis chapter 7): Tables 7.2 and 7.3.

use mrdamp_core::Error;
use mrdamp_experiments::seat::{self, SeatConfig};
use serde_json::json;

use crate::artifact::Artifact;
use crate::tables::{build, lowest, markdown};
use crate::vehicle::{means, table_artifact};

const SEAT_REFS: [&str; 3] = ["pas-pas", "pas-con", "con-pas"];

/// The controller presets behind the "Con" rows: Table 6.2 for the vehicle, and the seat's
/// values chosen in `mrdamp-system-control` (the thesis prints none), recorded in the fixtures.
fn controllers_used() -> serde_json::Value {
    use mrdamp_damper_control::InverseRnnParams;
    use mrdamp_system_control::SlidingModeParams;
    json!({
        "vehicle_sliding_mode_table_6_2": SlidingModeParams::table_6_2(),
        "seat_sliding_mode_chosen": SlidingModeParams::seat_chosen(),
        "inverse_rnn": InverseRnnParams::vehicle(),
    })
}

/// Tables 7.2 (bump) and 7.3 (random road).
pub fn artifacts(cfg: &SeatConfig, progress: &mut dyn FnMut(&str)) -> Result<Vec<Artifact>, Error> {
    let s = &seat::SIGNALS;
    progress("Table 7.2: the seat on the bump");
    let rows72 = seat::bump_rows(cfg)?;
    let mut t72 = build("7.2", &rows72, s, None, &SEAT_REFS);
    t72.claims.push(lowest(
        &rows72,
        "con-con",
        s,
        "Con/Con is the best seat system (lowest seat travel and acceleration)",
    ));
    progress("Table 7.3: the seat on the random road over 10 seeds");
    let rows73 = seat::random_rows(cfg)?;
    let m73 = means(&rows73);
    let mut t73 = build("7.3", &m73, s, None, &SEAT_REFS);
    t73.claims.push(lowest(
        &m73,
        "con-con",
        s,
        "Con/Con is the best seat system (lowest RMS seat travel and acceleration)",
    ));
    let note = "Con = sliding mode + inverse RNN on the Table 4.1 damper (vehicle and seat); the seat's sliding-mode \
                values are ours (the thesis prints none): see mrdamp-system-control.";
    Ok(vec![
        table_artifact(
            "table-7.2.json",
            "7.2",
            "seat on the bump at V0, peak-to-peak",
            json!({ "statistic": "ptp", "settings": cfg, "controllers": controllers_used(),
                    "values": t72.values, "improvements": t72.improvements, "claims": t72.claims }),
            markdown(&t72),
            &format!("Pas/Pas is deterministic and asserted within 2 % by a test. {note}"),
        ),
        table_artifact(
            "table-7.3.json",
            "7.3",
            "seat on the random road, RMS, mean over seeds",
            json!({ "statistic": "rms", "settings": cfg, "controllers": controllers_used(),
                    "spread": rows73.iter().map(|(n, m)| json!({"system": n, "signals": m})).collect::<Vec<_>>(),
                    "values": t73.values, "improvements": t73.improvements, "claims": t73.claims }),
            markdown(&t73),
            note,
        ),
    ])
}
