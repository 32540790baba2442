//! Sweeps over a scenario's fields: a [`SweepGrid`] (a partial base scenario and axes of values
//! for any field by its path) and its expansion into runs ([`expand`]).
//!
//! Expansion works on the scenario's serde value tree, not on its Rust fields, so a field
//! added to [`crate::Scenario`] (or to any struct inside it) can be swept without a change here:
//! every run's tree is the base with the run's values set at their paths, filled in with the
//! defaults of `mrdamp simulate` ([`crate::Scenario::new`]'s parameters, seed 1, the road's usual
//! duration), then deserialised into a [`crate::Scenario`] and checked by a short dry run. Any
//! error names the grid key, its value and the valid range, before any run starts.
//!
//! The grid file (TOML; any serde format works) has two tables:
//!
//! ```toml
//! [base]                      # optional: any Scenario fields, as in `simulate --format json`
//! plant = "quarter-car"
//! road = "random"             # a road's kind alone, or its table {kind = "random", speed = 20}
//!
//! [grid]                      # axes in the order written: the first varies slowest
//! suspension = ["passive", "skyhook+cs"]
//! road.speed = { start = 10, through = 30, step = 10 }  # inclusive of 30: 10, 20, 30
//! sliding_mode.lambda = { start = 60, stop = 180, step = 60 }  # exclusive of 180: 60, 120
//! seeds = [1, 2, 3]           # the road's seed (`road.seed`)
//! ```

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Number, Value};

use mrdamp_core::Error;

use crate::{NetworkSource, ValidScenario};

mod tree;

/// The grid key that sweeps the road's seed: `seeds` sets `road.seed`.
pub const SEEDS: &str = "seeds";

/// The most runs one grid may expand into. Every run is resolved before the first starts
/// (its scenario checked, so a bad point is refused before any work), ≈ 3 KB and 0.1–0.2 ms
/// each: 99 100 runs take ≈ 275 MB and ≈ 17 s on two cores before the first result, and
/// 10⁷ would ask for ≈ 28 GB.
pub const MAX_RUNS: usize = 100_000;

/// A sweep: a partial base scenario and the axes swept over it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepGrid {
    /// The base scenario's fields as given (any subset of a [`crate::Scenario`]'s value tree).
    pub base: Map<String, Value>,
    /// The axes, in order: the first varies slowest, the last fastest.
    pub axes: Vec<GridAxis>,
}

/// One axis of a [`SweepGrid`]: a scenario field and the values it takes.
#[derive(Clone, Debug, PartialEq)]
pub struct GridAxis {
    /// The key as written in the grid (`suspension`, `road.speed`, `seeds`).
    pub key: String,
    /// The field it sets, by its dotted path in the scenario (`seeds` sets `road.seed`).
    pub path: String,
    /// The values, in order.
    pub values: Vec<Value>,
}

impl GridAxis {
    /// True for the axis of the road's seed (`seeds` or `road.seed`): replicates of a point.
    pub fn is_seed(&self) -> bool {
        self.path == "road.seed"
    }
}

/// One run of an expanded grid.
#[derive(Clone, Debug, PartialEq)]
pub struct GridRun {
    /// Its place in grid order (0-based).
    pub index: usize,
    /// The value of each axis in this run, by grid key, in the axes' order.
    pub point: Vec<(String, Value)>,
    /// The complete scenario, validated.
    pub scenario: ValidScenario,
}

/// What [`expand`] needs from the program beyond the grid: the networks it knows by name.
#[derive(Clone, Debug, Default)]
pub struct ExpandOptions {
    /// Networks a scenario may name by [`NetworkSource::name`] (e.g. the ones a program
    /// ships, `inverse-rnn (shipped)`); any other name is a file's path.
    pub networks: Vec<NetworkSource>,
    /// The network of a run whose suspension needs one and names none.
    pub default_network: Option<NetworkSource>,
}

impl SweepGrid {
    /// The number of runs: the product of the axes' lengths (1 with no axes).
    pub fn len(&self) -> usize {
        self.axes.iter().fold(1usize, |n, a| n.saturating_mul(a.values.len()))
    }

    /// True when it expands into no run (an axis without values).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The value of each axis in run `index` (row-major: the last axis varies fastest).
    pub fn point(&self, index: usize) -> Vec<(String, Value)> {
        let mut rest = index;
        let mut point: Vec<(String, Value)> = self
            .axes
            .iter()
            .rev()
            .map(|a| {
                let n = a.values.len().max(1);
                let value = a.values.get(rest % n).cloned().unwrap_or(Value::Null);
                rest /= n;
                (a.key.clone(), value)
            })
            .collect();
        point.reverse();
        point
    }

    /// Builds a grid from its base and its axes' specifications (lists or ranges), each by
    /// its key; checks the keys (no field set twice) and the ranges.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the key: an empty list, a bad range, a field set
    /// twice, or more than [`MAX_RUNS`] runs.
    pub fn new(base: Map<String, Value>, axes: Vec<(String, AxisValues)>) -> Result<Self, Error> {
        let mut out: Vec<GridAxis> = Vec::with_capacity(axes.len());
        for (key, spec) in axes {
            let path = if key == SEEDS { "road.seed".to_string() } else { key.clone() };
            if path.is_empty() || path.split('.').any(str::is_empty) {
                return Err(Error::invalid("grid key", &key, "must be a field path such as `road.speed`"));
            }
            if let Some(other) = out.iter().find(|a| a.path == path) {
                return Err(Error::invalid(
                    &key,
                    &path,
                    format!("sets the same field as grid key `{}`: sweep each field once", other.key),
                ));
            }
            let values = spec.values(&key)?;
            if values.is_empty() {
                return Err(Error::invalid(&key, "[]", "must list at least one value"));
            }
            out.push(GridAxis { key, path, values });
        }
        let grid = Self { base, axes: out };
        let runs = grid.axes.iter().try_fold(1usize, |n, a| n.checked_mul(a.values.len()));
        match runs {
            Some(n) if n <= MAX_RUNS => Ok(grid),
            _ => {
                Err(Error::invalid("grid", "(all axes)", format!("must expand into at most {MAX_RUNS} runs")))
            }
        }
    }
}

/// The values of an axis as written: a list, or a range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum AxisValues {
    /// Each value as given.
    List(Vec<Value>),
    /// `start, start + step, …` up to `stop` (exclusive) or `through` (inclusive).
    Range(GridRange),
}

/// A range of numbers: `start + i·step` for `i = 0, 1, …` while short of `stop` (exclusive)
/// or up to `through` (inclusive); exactly one of the two is given. All-integer ranges give
/// integers; other values are rounded to 12 significant digits, so that `0.1` steps give
/// `0.3`, not `0.30000000000000004`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridRange {
    /// The first value.
    pub start: Number,
    /// The step (≠ 0; negative for a falling range).
    pub step: Number,
    /// The end, not included.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop: Option<Number>,
    /// The end, included.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub through: Option<Number>,
}

/// The most values one range may give.
const MAX_RANGE: usize = 1_000_000;

impl AxisValues {
    /// The values, in order.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `key` for a bad range.
    pub fn values(&self, key: &str) -> Result<Vec<Value>, Error> {
        match self {
            Self::List(v) => Ok(v.clone()),
            Self::Range(r) => r.values(key),
        }
    }
}

impl GridRange {
    /// The values, in order.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `key`: neither or both of `stop` and `through`, a
    /// zero or non-finite step, a step pointing away from the end, or more than a million values.
    pub fn values(&self, key: &str) -> Result<Vec<Value>, Error> {
        let (end, inclusive) = match (self.stop.clone(), self.through.clone()) {
            (Some(e), None) => (e, false),
            (None, Some(e)) => (e, true),
            _ => {
                return Err(Error::invalid(
                    key,
                    self.text(),
                    "a range gives exactly one of `stop` (exclusive) and `through` (inclusive)",
                ));
            }
        };
        let f = |n: &Number| n.as_f64().unwrap_or(f64::NAN);
        let (start, step, end_f) = (f(&self.start), f(&self.step), f(&end));
        if !(start.is_finite() && step.is_finite() && end_f.is_finite()) || step == 0.0 {
            return Err(Error::invalid(key, self.text(), "start, step and the end must be finite, step ≠ 0"));
        }
        let span = (end_f - start) / step;
        if span < 0.0 && !(inclusive && span > -1e-9) {
            return Err(Error::invalid(key, self.text(), "the step must point from start towards the end"));
        }
        let count = if inclusive { (span + 1e-9).floor() + 1.0 } else { (span - 1e-9).ceil().max(0.0) };
        if count > MAX_RANGE as f64 {
            return Err(Error::invalid(key, self.text(), format!("must give at most {MAX_RANGE} values")));
        }
        let count = count as usize;
        let ints = (self.start.as_i64(), self.step.as_i64(), end.as_i64());
        if let (Some(s), Some(d), Some(_)) = ints {
            return Ok((0..count as i64).map(|i| Value::from(s + i * d)).collect());
        }
        Ok((0..count).map(|i| Value::from(round12(start + i as f64 * step))).collect())
    }

    fn text(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}

/// `x` rounded to 12 significant digits.
fn round12(x: f64) -> f64 {
    format!("{x:.11e}").parse().unwrap_or(x)
}

// ---------------------------------------------------------------------------------------
// The file form: `[base]` and `[grid]`, the grid's keys in the order written.

impl<'de> Deserialize<'de> for SweepGrid {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let file = FileForm::deserialize(d)?;
        let mut axes = Vec::new();
        flatten("", file.grid, &mut axes).map_err(de::Error::custom)?;
        SweepGrid::new(file.base, axes).map_err(de::Error::custom)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileForm {
    #[serde(default)]
    base: Map<String, Value>,
    #[serde(default)]
    grid: Ordered,
}

/// A table whose keys keep the order the format gives them in.
#[derive(Default)]
struct Ordered(Vec<(String, TreeNode)>);

enum TreeNode {
    Leaf(Value),
    Table(Ordered),
}

/// The axes of a `[grid]` table: a list or a range at each leaf; other tables are paths.
fn flatten(prefix: &str, table: Ordered, out: &mut Vec<(String, AxisValues)>) -> Result<(), Error> {
    for (name, node) in table.0 {
        let key = if prefix.is_empty() { name } else { format!("{prefix}.{name}") };
        match node {
            TreeNode::Leaf(Value::Array(values)) => out.push((key, AxisValues::List(values))),
            TreeNode::Leaf(v) => {
                return Err(Error::invalid(
                    &key,
                    v,
                    "a grid key takes a list of values or a range {start, step, stop|through}; \
                     put single values in [base]",
                ));
            }
            TreeNode::Table(t)
                if t.0.iter().any(|(k, _)| ["start", "step", "stop", "through"].contains(&k.as_str())) =>
            {
                let map: Map<String, Value> = t.0.into_iter().map(|(k, n)| (k, n.into_value())).collect();
                let text = Value::Object(map.clone()).to_string();
                let range: GridRange = serde_json::from_value(Value::Object(map)).map_err(|e| {
                    Error::invalid(
                        &key,
                        &text,
                        format!("a range is {{start, step, stop|through}} of numbers: {e}"),
                    )
                })?;
                out.push((key, AxisValues::Range(range)));
            }
            TreeNode::Table(t) => flatten(&key, t, out)?,
        }
    }
    Ok(())
}

impl TreeNode {
    fn into_value(self) -> Value {
        match self {
            Self::Leaf(v) => v,
            Self::Table(t) => Value::Object(t.0.into_iter().map(|(k, n)| (k, n.into_value())).collect()),
        }
    }
}

impl<'de> Deserialize<'de> for Ordered {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        match TreeNode::deserialize(d)? {
            TreeNode::Table(t) => Ok(t),
            TreeNode::Leaf(_) => Err(de::Error::custom("[grid] must be a table")),
        }
    }
}

impl<'de> Deserialize<'de> for TreeNode {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(TreeNodeVisitor)
    }
}

struct TreeNodeVisitor;

impl<'de> Visitor<'de> for TreeNodeVisitor {
    type Value = TreeNode;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a table, a list or a value")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<TreeNode, A::Error> {
        let mut entries = Vec::new();
        while let Some((k, v)) = map.next_entry::<String, TreeNode>()? {
            entries.push((k, v));
        }
        Ok(TreeNode::Table(Ordered(entries)))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<TreeNode, A::Error> {
        let mut values = Vec::new();
        while let Some(v) = seq.next_element::<Value>()? {
            values.push(v);
        }
        Ok(TreeNode::Leaf(Value::Array(values)))
    }

    fn visit_bool<E>(self, v: bool) -> Result<TreeNode, E> {
        Ok(TreeNode::Leaf(Value::Bool(v)))
    }
    fn visit_i64<E>(self, v: i64) -> Result<TreeNode, E> {
        Ok(TreeNode::Leaf(Value::from(v)))
    }
    fn visit_u64<E>(self, v: u64) -> Result<TreeNode, E> {
        Ok(TreeNode::Leaf(Value::from(v)))
    }
    fn visit_f64<E>(self, v: f64) -> Result<TreeNode, E> {
        Ok(TreeNode::Leaf(Value::from(v)))
    }
    fn visit_str<E>(self, v: &str) -> Result<TreeNode, E> {
        Ok(TreeNode::Leaf(Value::from(v)))
    }
    fn visit_unit<E>(self) -> Result<TreeNode, E> {
        Ok(TreeNode::Leaf(Value::Null))
    }
}

// ---------------------------------------------------------------------------------------
// Expansion.

/// Expands `grid` into its runs, in grid order, every scenario complete and checked.
///
/// # Errors
/// [`Error::InvalidParameter`] whose field is the grid key (or `[base] FIELD`, or the run's
/// point when no one key is to blame), whose value is that key's value in the first run that
/// fails, and whose expectation says the valid range — before any run starts.
pub fn expand(grid: &SweepGrid, options: &ExpandOptions) -> Result<Vec<GridRun>, Error> {
    (0..grid.len())
        .map(|index| {
            let point = grid.point(index);
            let blame = |e| tree::attribute(e, grid, &point);
            let scenario = tree::scenario_at(grid, &point, options).map_err(blame)?;
            tree::known_fields(grid, &point, &scenario)?;
            let scenario = tree::check(scenario).map_err(blame)?;
            Ok(GridRun { index, point, scenario })
        })
        .collect()
}

#[cfg(test)]
mod tests;
