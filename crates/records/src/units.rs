//! Column layouts and units of record files, declared once.

use mrdamp_core::Error;
use serde::{Deserialize, Serialize};

/// The column layout and units of a CSV record.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Units {
    /// SI, as `mrdamp rig` writes: `t` (s), `x` (m), the voltage as `voltage` or `v` (V),
    /// `force` or `F` (N); optional velocity `xdot` or `velocity` (m/s) and `temperature`
    /// (°C). Other columns are ignored.
    #[default]
    Si,
    /// The Dyke (1996) white-noise test as converted (`fixtures/data/dyke-1996`): `t` (s),
    /// `D` displacement (cm), `Y` voltage (V), `V` velocity (cm/s), `F` force (N), `fs` the
    /// sampling rate (Hz) on the first row, a trailing comma on every line; converted to SI
    /// on reading.
    Dyke,
}

impl std::str::FromStr for Units {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "si" => Ok(Self::Si),
            "dyke" => Ok(Self::Dyke),
            other => Err(Error::invalid("units", other, "must be `si` or `dyke`")),
        }
    }
}

/// One channel's column: the header names it may have (the first present is used) and the
/// factor converting its values to SI.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ColumnSpec {
    /// Accepted header names, in order of preference for error messages.
    pub names: Vec<String>,
    /// Multiplier to SI units (0.01 for centimetres).
    pub scale: f64,
}

impl ColumnSpec {
    /// A column named `names` (any of them), scaled by `scale` to SI.
    pub fn new(names: &[&str], scale: f64) -> Self {
        Self { names: names.iter().map(|n| (*n).to_string()).collect(), scale }
    }
}

/// Where each channel of a record is found in a CSV file and how it converts to SI.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ColumnMap {
    /// Time (s).
    pub time: ColumnSpec,
    /// Displacement.
    pub displacement: ColumnSpec,
    /// Velocity, when the file has it (otherwise it is differentiated from `x`).
    pub velocity: Option<ColumnSpec>,
    /// Command voltage.
    pub voltage: ColumnSpec,
    /// Force.
    pub force: ColumnSpec,
    /// Temperature (°C), when the file has it.
    pub temperature: Option<ColumnSpec>,
    /// A column holding the sampling rate (Hz) on the first data row; when present, the
    /// sample interval is its inverse and the time column need only increase.
    pub rate: Option<String>,
}

impl ColumnMap {
    /// The layout of `units`.
    pub fn of(units: Units) -> Self {
        match units {
            Units::Si => Self {
                time: ColumnSpec::new(&["t"], 1.0),
                displacement: ColumnSpec::new(&["x"], 1.0),
                velocity: Some(ColumnSpec::new(&["xdot", "velocity"], 1.0)),
                voltage: ColumnSpec::new(&["v", "voltage"], 1.0),
                force: ColumnSpec::new(&["force", "F"], 1.0),
                temperature: Some(ColumnSpec::new(&["temperature"], 1.0)),
                rate: None,
            },
            Units::Dyke => Self {
                time: ColumnSpec::new(&["t"], 1.0),
                displacement: ColumnSpec::new(&["D"], 0.01),
                velocity: Some(ColumnSpec::new(&["V"], 0.01)),
                voltage: ColumnSpec::new(&["Y"], 1.0),
                force: ColumnSpec::new(&["F"], 1.0),
                temperature: None,
                rate: Some("fs".to_string()),
            },
        }
    }

    /// The layout of `units` with the time, displacement, voltage and force columns renamed
    /// to `[t, x, voltage, force]` (a user's own file; the units' scales are kept, and a name
    /// the layout already accepts keeps its aliases).
    pub fn with_names(units: Units, names: [&str; 4]) -> Self {
        let base = Self::of(units);
        // A name the layout already accepts keeps the layout's aliases (`v` or `voltage`).
        let spec = |name: &str, s: &ColumnSpec| {
            if s.names.iter().any(|n| n == name) { s.clone() } else { ColumnSpec::new(&[name], s.scale) }
        };
        Self {
            time: spec(names[0], &base.time),
            displacement: spec(names[1], &base.displacement),
            voltage: spec(names[2], &base.voltage),
            force: spec(names[3], &base.force),
            ..base
        }
    }

    /// The default names `[t, x, voltage, force]` of the required columns (the first name of
    /// each).
    pub fn required_names(&self) -> [&str; 4] {
        fn first(s: &ColumnSpec) -> &str {
            s.names.first().map_or("", String::as_str)
        }
        [first(&self.time), first(&self.displacement), first(&self.voltage), first(&self.force)]
    }
}

impl From<Units> for ColumnMap {
    fn from(units: Units) -> Self {
        Self::of(units)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn units_parse_and_map() {
        assert_eq!("dyke".parse::<Units>().unwrap(), Units::Dyke);
        let e = "cgs".parse::<Units>().unwrap_err().to_string();
        assert!(e.starts_with("units = cgs") && e.contains("`si` or `dyke`"), "{e}");
        let m = ColumnMap::with_names(Units::Dyke, ["time", "disp", "u", "f"]);
        assert_eq!(m.required_names(), ["time", "disp", "u", "f"]);
        assert_eq!(m.displacement.scale, 0.01);
        assert_eq!(ColumnMap::from(Units::Si).required_names(), ["t", "x", "v", "force"]);
        let si = ColumnMap::with_names(Units::Si, ["t", "x", "v", "F"]);
        assert_eq!(
            (si.voltage.names.len(), si.force.names.clone()),
            (2, vec!["force".to_string(), "F".into()])
        );
    }
}
