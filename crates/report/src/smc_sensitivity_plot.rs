//! The sensitivity figure (reproduced ÷ printed against λ, one panel per table row) and the
//! tracking-ranking tables.

use mrdamp_core::Error;
use mrdamp_experiments::smc_sensitivity::{Axis, SensitivityPoint, SensitivityStudy};
use mrdamp_experiments::thesis::printed;
use mrdamp_experiments::tracking_ranking::RankingStudy;
use mrdamp_experiments::vehicle::Rows;
use plotters::prelude::*;

use crate::svg::{Line, line_panel};

/// The Table 6.5 speed columns.
pub(crate) const SPEEDS: [&str; 3] = ["V0", "2V0", "4V0"];

/// One reproduced ÷ printed series: `(table, system, signal, column index, label)`.
pub(crate) type Cell = (&'static str, &'static str, &'static str, Option<usize>, String);

/// Every controlled cell of Tables 6.5 (which holds 6.4's V₀ column) and 7.2.
pub(crate) fn cells() -> Vec<Cell> {
    let mut v = Vec::new();
    for system in ["cs", "inverse-rnn"] {
        for (i, col) in SPEEDS.iter().enumerate() {
            for signal in mrdamp_experiments::vehicle::SIGNALS {
                v.push(("6.5", system, signal, Some(i), format!("{system} {signal} {col}")));
            }
        }
    }
    for system in ["pas-con", "con-pas", "con-con"] {
        for signal in mrdamp_experiments::seat::SIGNALS {
            v.push(("7.2", system, signal, None, format!("{system} {signal}")));
        }
    }
    v
}

/// Reproduced ÷ printed of a cell at a point (NaN when either is missing).
pub(crate) fn ratio(p: &SensitivityPoint, cell: &Cell) -> f64 {
    let (table, system, signal, index, _) = cell;
    let rows: &Rows = match index {
        Some(i) => &p.bump[*i],
        None => &p.seat,
    };
    let got = rows.iter().find(|(n, _)| n == system).and_then(|(_, v)| v.get(*signal)).copied();
    match (got, printed(table, system, signal, *index)) {
        (Some(g), Ok(pr)) => g / pr,
        _ => f64::NAN,
    }
}

/// Where λ = 0 is drawn on the `log10 λ` axis.
const ZERO_AT: f64 = -1.0;

fn x_of(lambda: f64) -> f64 {
    if lambda > 0.0 { lambda.log10().max(ZERO_AT + 0.2) } else { ZERO_AT }
}

/// The figure: a panel per row of Tables 6.5 and 7.2 (system × speed), a line per
/// criterion, reproduced ÷ printed against `log10 λ` (λ = 0 at −1), 1 = print.
///
/// # Errors
/// [`Error::Data`] if drawing fails.
pub fn svg(s: &SensitivityStudy) -> Result<String, Error> {
    let pts: Vec<_> = s.points.iter().filter(|p| p.axis == Axis::Lambda).collect();
    let all = cells();
    let mut groups: Vec<(String, Vec<usize>)> = Vec::new();
    for (i, c) in all.iter().enumerate() {
        let key = match c.3 {
            Some(k) => format!("Table 6.5 {} at {}", c.1, ["V0", "2V0", "4V0"][k]),
            None => format!("Table 7.2 {}", c.1),
        };
        match groups.iter_mut().find(|g| g.0 == key) {
            Some(g) => g.1.push(i),
            None => groups.push((key, vec![i])),
        }
    }
    let colours = [RGBColor(31, 119, 180), RGBColor(214, 39, 40), RGBColor(44, 160, 44)];
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (1200, 960)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| Error::data("smc sensitivity figure", e.to_string()))?;
        let areas = root.split_evenly((3, 3));
        let (lo, hi) = (ZERO_AT - 0.1, pts.last().map_or(3.0, |p| x_of(p.value)) + 0.1);
        for ((title, idx), area) in groups.iter().zip(areas.iter()) {
            let mut lines: Vec<Line<'_>> = idx
                .iter()
                .enumerate()
                .map(|(k, &i)| {
                    let c = &all[i];
                    let v: Vec<(f64, f64)> = pts.iter().map(|p| (x_of(p.value), ratio(p, c))).collect();
                    (v, colours[k % colours.len()], c.2)
                })
                .collect();
            lines.push((vec![(lo, 1.0), (hi, 1.0)], RGBColor(120, 120, 120), "printed"));
            line_panel(
                area,
                title.clone(),
                ("log10 λ (1/s); λ = 0 at −1", "reproduced ÷ printed"),
                lo..hi,
                lines,
                SeriesLabelPosition::UpperLeft,
            )
            .map_err(|e| Error::data("smc sensitivity figure", e))?;
        }
        root.present().map_err(|e| Error::data("smc sensitivity figure", e.to_string()))?;
    }
    Ok(out)
}

/// The tracking-ranking section: one table per desired-force case, and the ranking verdict.
pub fn ranking_markdown(r: &RankingStudy) -> String {
    let mut md = String::from(
        "\n### §5.7.5 tracking on desired forces the damper can produce\n\n\
         The study of Chapter 5's tracking table, on (a) `smc-feasible`: the sliding mode's demand at the \
         feasible reading above (SMC + CS vehicle, eq 6.23 road, seed 1, 10 s; V_max 2 V), and (b) \
         `recorded-N`: the rig damper's own measured force under the recorded displacement and voltage \
         programme of Table 5.2 set N (20 °C, 2 s; V_max 5 V, the programmes reach 3 V). The thesis ranks \
         the inverse RNN first, then CS, SFM, HSF (Fig 5.22).\n\n",
    );
    for c in &r.cases {
        md.push_str(&format!(
            "`{}`: desired force peak {:.0} N, RMS {:.0} N, V_max {} V.\n\n",
            c.name, c.desired_peak, c.desired_rms, c.v_max
        ));
        md.push_str(&crate::networks::tracking_table(&c.runs));
        let rank = c.ranking();
        let verdict = if rank.first().map(String::as_str) == Some("inverse-rnn") {
            "the inverse RNN ranks first — supports the thesis"
        } else {
            "the inverse RNN does not rank first — **does not support** the thesis"
        };
        md.push_str(&format!("\nRanking by force NRMSE: {} ({verdict}).\n\n", rank.join(" < ")));
    }
    md
}
