//! Printed-versus-reproduced tables with the thesis's improvement columns and its claims.

use mrdamp_experiments::thesis::{printed, table};
use mrdamp_experiments::vehicle::Values;
use serde::Serialize;
use serde_json::Value;

/// One printed-versus-reproduced cell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// Row key as in `fixtures/thesis` (e.g. `mr-passive`).
    pub system: String,
    /// Signal key (e.g. `sws`).
    pub signal: String,
    /// Column qualifier (e.g. `V0`, `2V0`), where the table has several.
    pub column: Option<String>,
    /// The printed value, where the thesis prints one.
    pub printed: Option<f64>,
    /// Our value (SI).
    pub reproduced: f64,
    /// `(reproduced − printed)/printed`, a fraction.
    pub relative_difference: Option<f64>,
}

impl Comparison {
    /// A cell; `printed` looked up in `fixtures/thesis` table `table`.
    pub fn new(
        table: &str,
        system: &str,
        signal: &str,
        column: Option<(&str, usize)>,
        reproduced: f64,
    ) -> Self {
        let printed = printed(table, system, signal, column.map(|c| c.1)).ok();
        Self {
            system: system.to_string(),
            signal: signal.to_string(),
            column: column.map(|c| c.0.to_string()),
            printed,
            reproduced,
            relative_difference: printed.map(|p| (reproduced - p) / p),
        }
    }
}

/// A Markdown table of comparisons.
pub fn markdown_table(rows: &[Comparison]) -> String {
    let mut s = String::from(
        "| system | signal | column | printed | reproduced | relative difference |\n|---|---|---|---:|---:|---:|\n",
    );
    for r in rows {
        let p = r.printed.map_or("—".to_string(), |p| format!("{p}"));
        let d = r.relative_difference.map_or("—".to_string(), |d| format!("{:+.2} %", 100.0 * d));
        s.push_str(&format!(
            "| {} | {} | {} | {p} | {} | {d} |\n",
            r.system,
            r.signal,
            r.column.as_deref().unwrap_or(""),
            significant(r.reproduced, 5)
        ));
    }
    s
}

/// `x` with `digits` significant figures, in plain notation.
pub fn significant(x: f64, digits: i32) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let decimals = (digits - 1 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

/// Improvement of `system` over `reference` as the thesis computes it: `(ref − sys)/ref`, a fraction.
pub fn improvement(reference: f64, system: f64) -> f64 {
    (reference - system) / reference
}

/// One improvement cell: `(reference − system)/reference`, as the thesis computes its
/// "% Imp." columns, here as fractions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Improvement {
    /// The improved system.
    pub system: String,
    /// The criterion.
    pub signal: String,
    /// The reference system.
    pub reference: String,
    /// Printed value (the thesis's percent / 100), where printed.
    pub printed: Option<f64>,
    /// Ours.
    pub reproduced: f64,
}

/// A claim of the thesis and whether our numbers support it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Claim {
    /// The claim, in the thesis's words where possible.
    pub claim: String,
    /// True when our numbers support it.
    pub supported: bool,
    /// The numbers behind the verdict.
    pub detail: String,
}

/// One table: values, improvements and claims.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table {
    /// Value cells.
    pub values: Vec<Comparison>,
    /// Improvement cells.
    pub improvements: Vec<Improvement>,
    /// Claims.
    pub claims: Vec<Claim>,
}

fn printed_improvement(
    number: &str,
    system: &str,
    signal: &str,
    reference: &str,
    index: Option<usize>,
) -> Option<f64> {
    let t = table(number).ok()?;
    let row = t["rows"].as_array()?.iter().find(|r| r["system"] == system)?;
    let key = format!("vs_{}", reference.replace('-', "_"));
    let cell: &Value = match index {
        Some(i) => &row["improvement_percent"][signal][key][i],
        None => &row["improvement_percent"][signal][key],
    };
    cell.as_f64().map(|p| p / 100.0)
}

/// Builds a table from `rows` (`system → signal → value`), in row order; improvements of
/// every system over each of `references` that precedes it.
pub fn build(
    number: &str,
    rows: &[(String, Values)],
    signals: &[&str],
    column: Option<(&str, usize)>,
    references: &[&str],
) -> Table {
    let mut values = Vec::new();
    let mut improvements = Vec::new();
    for (system, vals) in rows {
        for s in signals {
            values.push(Comparison::new(number, system, s, column, vals[*s]));
        }
    }
    for reference in references {
        let Some((_, rv)) = rows.iter().find(|(n, _)| n == reference) else { continue };
        for (system, vals) in rows.iter().skip_while(|(n, _)| n != reference).skip(1) {
            for s in signals {
                improvements.push(Improvement {
                    system: system.clone(),
                    signal: (*s).to_string(),
                    reference: (*reference).to_string(),
                    printed: if column.is_none() {
                        printed_improvement(number, system, s, reference, None)
                    } else {
                        None
                    },
                    reproduced: improvement(rv[*s], vals[*s]),
                });
            }
        }
    }
    Table { values, improvements, claims: Vec::new() }
}

/// "`better` beats `worse` on every criterion": lower is better.
pub fn beats(rows: &[(String, Values)], better: &str, worse: &str, signals: &[&str], claim: &str) -> Claim {
    let get = |n: &str| rows.iter().find(|(k, _)| k == n).map(|(_, v)| v);
    match (get(better), get(worse)) {
        (Some(b), Some(w)) => {
            let per: Vec<String> =
                signals.iter().map(|s| format!("{s} {:+.1} %", 100.0 * improvement(w[*s], b[*s]))).collect();
            Claim {
                claim: claim.to_string(),
                supported: signals.iter().all(|s| b[*s] < w[*s]),
                detail: format!("{better} vs {worse}: {}", per.join(", ")),
            }
        }
        _ => Claim { claim: claim.to_string(), supported: false, detail: "rows missing".to_string() },
    }
}

/// "`best` has the lowest value of every criterion among all rows".
pub fn lowest(rows: &[(String, Values)], best: &str, signals: &[&str], claim: &str) -> Claim {
    let mut detail = Vec::new();
    let mut ok = true;
    for s in signals {
        let winner =
            rows.iter().min_by(|a, b| a.1[*s].total_cmp(&b.1[*s])).map(|(n, _)| n.as_str()).unwrap_or("");
        ok &= winner == best;
        detail.push(format!("lowest {s}: {winner}"));
    }
    Claim { claim: claim.to_string(), supported: ok, detail: detail.join("; ") }
}

/// The Markdown of a table.
pub fn markdown(t: &Table) -> String {
    let mut s = markdown_table(&t.values);
    if !t.improvements.is_empty() {
        s.push_str("\nImprovements `(reference − system)/reference`:\n\n| system | signal | over | printed | reproduced |\n|---|---|---|---:|---:|\n");
        for i in &t.improvements {
            let p = i.printed.map_or("—".to_string(), |p| format!("{:.1} %", 100.0 * p));
            s.push_str(&format!(
                "| {} | {} | {} | {p} | {:.1} % |\n",
                i.system,
                i.signal,
                i.reference,
                100.0 * i.reproduced
            ));
        }
    }
    if !t.claims.is_empty() {
        s.push_str("\nClaims:\n\n");
        for c in &t.claims {
            let mark = if c.supported { "supported" } else { "**not supported**" };
            s.push_str(&format!("- {} — {mark} ({})\n", c.claim, c.detail));
        }
    }
    s
}
