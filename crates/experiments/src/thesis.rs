//! The printed tables of the thesis, as transcribed in `fixtures/thesis/` (embedded at build
//! time, so the binary needs no data files).

use mrdamp_core::Error;
use serde_json::Value;

/// `(table number, JSON text)` of every transcribed table.
pub const TABLES: &[(&str, &str)] = &[
    ("4", include_str!("../../../fixtures/thesis/chapter-4.json")),
    ("5", include_str!("../../../fixtures/thesis/chapter-5.json")),
    ("6.4", include_str!("../../../fixtures/thesis/table-6.4.json")),
    ("6.5", include_str!("../../../fixtures/thesis/table-6.5.json")),
    ("6.6", include_str!("../../../fixtures/thesis/table-6.6.json")),
    ("6.7", include_str!("../../../fixtures/thesis/table-6.7.json")),
    ("7.2", include_str!("../../../fixtures/thesis/table-7.2.json")),
    ("7.3", include_str!("../../../fixtures/thesis/table-7.3.json")),
];

/// A printed table, parsed.
pub fn table(number: &str) -> Result<Value, Error> {
    let text = TABLES.iter().find(|(n, _)| *n == number).map(|(_, t)| *t).ok_or_else(|| {
        Error::invalid("table", number, "must be one of 4, 5, 6.4, 6.5, 6.6, 6.7, 7.2, 7.3")
    })?;
    serde_json::from_str(text)
        .map_err(|e| Error::data(format!("fixtures/thesis table {number}"), e.to_string()))
}

/// A printed value: row `system` (e.g. `mr-passive`), column `signal` (e.g. `sws`); for
/// tables with one column per speed (6.5), `index` picks the speed (0 = V₀).
pub fn printed(number: &str, system: &str, signal: &str, index: Option<usize>) -> Result<f64, Error> {
    let t = table(number)?;
    let rows = t["rows"].as_array().ok_or_else(|| Error::data(number, "no rows"))?;
    let row = rows
        .iter()
        .find(|r| r["system"] == system)
        .ok_or_else(|| Error::data(format!("table {number}"), format!("no row `{system}`")))?;
    let cell = match index {
        Some(i) => &row[signal][i],
        None => &row[signal],
    };
    cell.as_f64()
        .ok_or_else(|| Error::data(format!("table {number}"), format!("no number at {system}/{signal}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_table_parses_and_cells_resolve() {
        for (n, _) in TABLES {
            assert!(table(n).is_ok(), "table {n}");
        }
        assert_eq!(printed("6.4", "conventional-passive", "sws", None).unwrap(), 0.076);
        assert_eq!(printed("6.5", "mr-passive", "dynamic_tyre_load", Some(2)).unwrap(), 3420.0);
        assert!(printed("6.4", "nope", "sws", None).is_err());
    }
}
