//! The fault grammar: `signal[_corner]:kind[=value]@start[-end]`, parsed by [`Fault`]'s
//! `FromStr` and written back by its `Display` (the canonical form, also its serde form).

use std::fmt;
use std::str::FromStr;

use mrdamp_core::Error;

/// One sensor of the suspension, a field of [`mrdamp_core::Observation`]. "Upper" is the body
/// (quarter car) or the seat; "lower" the wheel or the seat's base.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sensor {
    /// Upper-mass displacement (m).
    UpperDisplacement,
    /// Upper-mass velocity (m/s).
    UpperVelocity,
    /// Upper-mass acceleration (m/s²).
    UpperAcceleration,
    /// Lower-mass displacement (m).
    LowerDisplacement,
    /// Lower-mass velocity (m/s).
    LowerVelocity,
    /// Suspension working space: the damper's relative displacement (m).
    Sws,
    /// The damper's relative velocity (m/s).
    StrokeVelocity,
    /// The measured damper force (N).
    Force,
}

impl Sensor {
    /// Every sensor, in the order of [`Sensor::NAMES`].
    pub const ALL: [Sensor; 8] = [
        Self::UpperDisplacement,
        Self::UpperVelocity,
        Self::UpperAcceleration,
        Self::LowerDisplacement,
        Self::LowerVelocity,
        Self::Sws,
        Self::StrokeVelocity,
        Self::Force,
    ];
    /// The names in the fault grammar, in the order of [`Sensor::ALL`].
    pub const NAMES: [&'static str; 8] = [
        "upper-displacement",
        "upper-velocity",
        "upper-acceleration",
        "lower-displacement",
        "lower-velocity",
        "sws",
        "stroke-velocity",
        "force",
    ];

    /// Its position in [`Sensor::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// Its name in the fault grammar.
    pub fn name(self) -> &'static str {
        Self::NAMES[self.index()]
    }

    /// The sensor's reading in `obs`.
    #[inline]
    pub fn read(self, obs: &mrdamp_core::Observation) -> f64 {
        match self {
            Self::UpperDisplacement => obs.upper_displacement,
            Self::UpperVelocity => obs.upper_velocity,
            Self::UpperAcceleration => obs.upper_acceleration,
            Self::LowerDisplacement => obs.lower_displacement,
            Self::LowerVelocity => obs.lower_velocity,
            Self::Sws => obs.damper.x,
            Self::StrokeVelocity => obs.damper.xdot,
            Self::Force => obs.damper_force,
        }
    }

    /// Sets the sensor's reading in `obs` to `value`.
    #[inline]
    pub fn write(self, obs: &mut mrdamp_core::Observation, value: f64) {
        let slot = match self {
            Self::UpperDisplacement => &mut obs.upper_displacement,
            Self::UpperVelocity => &mut obs.upper_velocity,
            Self::UpperAcceleration => &mut obs.upper_acceleration,
            Self::LowerDisplacement => &mut obs.lower_displacement,
            Self::LowerVelocity => &mut obs.lower_velocity,
            Self::Sws => &mut obs.damper.x,
            Self::StrokeVelocity => &mut obs.damper.xdot,
            Self::Force => &mut obs.damper_force,
        };
        *slot = value;
    }
}

/// What a fault acts on: one sensor, every sensor at once, or the coil's power supply.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaultTarget {
    /// One sensor.
    Sensor(Sensor),
    /// Every sensor (the whole sensor bus).
    All,
    /// The coil's power supply (only the `loss` kind).
    Power,
}

impl FaultTarget {
    /// The sensors it acts on (none for the power supply).
    pub fn sensors(self) -> &'static [Sensor] {
        match self {
            Self::Sensor(s) => std::slice::from_ref(&Sensor::ALL[s.index()]),
            Self::All => &Sensor::ALL,
            Self::Power => &[],
        }
    }

    /// The valid target names, for error messages.
    pub fn valid_names() -> String {
        format!("{}, all, power", Sensor::NAMES.join(", "))
    }
}

impl fmt::Display for FaultTarget {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Sensor(s) => f.write_str(s.name()),
            Self::All => f.write_str("all"),
            Self::Power => f.write_str("power"),
        }
    }
}

/// A magnitude in the sensor's SI unit (`0.01`) or as a fraction of its full scale
/// (`5%` = 0.05 of [`crate::fault::SensorRanges`]'s full scale).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Level {
    /// In the sensor's SI unit (m, m/s, m/s², N).
    Si(f64),
    /// A fraction of the sensor's full scale (`5%` is 0.05).
    FullScale(f64),
}

impl Level {
    /// Its value for a sensor of full scale `full_scale` (SI).
    pub fn resolve(self, full_scale: f64) -> f64 {
        match self {
            Self::Si(v) => v,
            Self::FullScale(fraction) => fraction * full_scale,
        }
    }
}

impl fmt::Display for Level {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Si(v) => write!(f, "{v}"),
            Self::FullScale(fraction) => write!(f, "{}%", fraction * 100.0),
        }
    }
}

/// What a dropped-out sensor reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dropout {
    /// The last reading before the dropout, held.
    Hold,
    /// Zero.
    Zero,
}

/// The kind of a fault.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FaultKind {
    /// The reading is NaN (`nan`).
    Nan,
    /// The reading drops out (`dropout`, `dropout=hold`, `dropout=zero`).
    Dropout(Dropout),
    /// The reading is stuck at the value it had when the fault began (`stuck`) or at a
    /// given value (`stuck=VALUE`).
    Stuck(Option<Level>),
    /// A constant offset is added (`bias=VALUE`).
    Bias(Level),
    /// Seeded Gaussian noise of standard deviation VALUE is added (`noise=VALUE`).
    Noise(Level),
    /// The reading is the one of `VALUE` seconds before (`delay=SECONDS`, at most 1 s).
    Delay(f64),
    /// The reading is rounded to a multiple of the step VALUE (`quantise=VALUE`).
    Quantise(Level),
    /// The coil's supply is lost: the damper gets 0 V (`power:loss`).
    Loss,
}

/// The kind names of the grammar, with their value, for error messages.
pub const KIND_SYNTAX: &str = "nan, dropout[=hold|zero], stuck[=VALUE], bias=VALUE, noise=VALUE, \
                               delay=SECONDS, quantise=VALUE (VALUE in SI units or N% of full scale), \
                               and loss (power only)";

/// The longest delay a fault may impose (s).
pub const MAX_DELAY: f64 = 1.0;

/// The corner names a fault may address (`sws_fl`): the full car's `fl`, `fr`, `rl`, `rr`
/// and the half car's `f`, `r` (the plants' own corner names).
pub const CORNER_NAMES: [&str; 6] = ["fl", "fr", "rl", "rr", "f", "r"];

/// One fault: a target (at one corner, or at every corner), a kind and the window
/// `[start, end)` in which it acts.
///
/// Grammar (`FromStr`): `TARGET[_CORNER]:KIND[=VALUE]@START[-END]`, times in seconds, `END`
/// absent for a fault that lasts to the end of the run; e.g. `sws:stuck@2.0`,
/// `force:bias=150@1-3`, `all:noise=5%@0.5`, `upper-velocity:delay=0.02@1`,
/// `power:loss@2-2.5`. On a vehicle with corners, `_CORNER` ([`CORNER_NAMES`]) puts the fault
/// at one corner (`sws_fl:stuck@1.2`, `power_rr:loss@2`); without it the fault acts at every
/// corner. A plant with one damper has one unnamed corner and takes no `_CORNER`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fault {
    /// What it acts on.
    pub target: FaultTarget,
    /// The corner it acts at (one of [`CORNER_NAMES`]); `None`: every corner.
    pub corner: Option<&'static str>,
    /// What it does.
    pub kind: FaultKind,
    /// When it begins (s), ≥ 0.
    pub start: f64,
    /// When it ends (s), > `start`; `None`: at the end of the run.
    pub end: Option<f64>,
}

impl Fault {
    /// True at time `t` (s) when the fault acts: `start ≤ t < end`.
    #[inline]
    pub fn active(&self, t: f64) -> bool {
        t >= self.start && self.end.is_none_or(|end| t < end)
    }

    /// True when it acts at the corner named `corner` (`""` for the one corner of a
    /// one-damper plant): an unaddressed fault acts at every corner.
    pub fn at(&self, corner: &str) -> bool {
        self.corner.is_none_or(|c| c == corner)
    }
}

fn invalid(text: &str, expected: impl Into<String>) -> Error {
    Error::invalid("fault", text, expected)
}

fn number(text: &str, what: &str, whole: &str) -> Result<f64, Error> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(invalid(whole, format!("{what} `{text}` must be a finite number"))),
    }
}

fn level(text: Option<&str>, kind: &str, whole: &str) -> Result<Level, Error> {
    let text =
        text.ok_or_else(|| invalid(whole, format!("`{kind}` needs a value: {kind}=VALUE or {kind}=N%")))?;
    match text.strip_suffix('%') {
        Some(percent) => Ok(Level::FullScale(number(percent, "the percentage", whole)? / 100.0)),
        None => Ok(Level::Si(number(text, "the value", whole)?)),
    }
}

/// Splits `START[-END]` at a `-` that is not an exponent's sign.
fn window(text: &str, whole: &str) -> Result<(f64, Option<f64>), Error> {
    let bytes = text.as_bytes();
    let split = (1..bytes.len()).find(|&i| bytes[i] == b'-' && !matches!(bytes[i - 1], b'e' | b'E'));
    let (start, end) = match split {
        Some(i) => (&text[..i], Some(&text[i + 1..])),
        None => (text, None),
    };
    let start = number(start, "the start time", whole)?;
    if start < 0.0 {
        return Err(invalid(whole, "the start time must be ≥ 0 (s)"));
    }
    let end = end.map(|e| number(e, "the end time", whole)).transpose()?;
    if let Some(end) = end
        && end <= start
    {
        return Err(invalid(whole, "the end time must be greater than the start (s)"));
    }
    Ok((start, end))
}

fn kind(name: &str, value: Option<&str>, target: FaultTarget, whole: &str) -> Result<FaultKind, Error> {
    let no_value = |k: FaultKind| match value {
        None => Ok(k),
        Some(v) => Err(invalid(whole, format!("`{name}` takes no value (got `{v}`)"))),
    };
    let kind = match name {
        "nan" => no_value(FaultKind::Nan)?,
        "dropout" => match value {
            None | Some("hold") => FaultKind::Dropout(Dropout::Hold),
            Some("zero") => FaultKind::Dropout(Dropout::Zero),
            Some(v) => {
                return Err(invalid(whole, format!("dropout={v}: must be dropout=hold or dropout=zero")));
            }
        },
        "stuck" => FaultKind::Stuck(value.map(|v| level(Some(v), name, whole)).transpose()?),
        "bias" => FaultKind::Bias(level(value, name, whole)?),
        "noise" => FaultKind::Noise(level(value, name, whole)?),
        "quantise" => FaultKind::Quantise(level(value, name, whole)?),
        "delay" => {
            let v = value.ok_or_else(|| invalid(whole, "`delay` needs a value: delay=SECONDS"))?;
            let delay = number(v, "the delay", whole)?;
            if !(0.0..=MAX_DELAY).contains(&delay) {
                return Err(invalid(whole, format!("the delay must be within [0, {MAX_DELAY}] (s)")));
            }
            FaultKind::Delay(delay)
        }
        "loss" => no_value(FaultKind::Loss)?,
        other => return Err(invalid(whole, format!("unknown kind `{other}`: must be one of {KIND_SYNTAX}"))),
    };
    match (target, kind) {
        (FaultTarget::Power, FaultKind::Loss) => {}
        (FaultTarget::Power, _) => return Err(invalid(whole, "the power supply takes only `power:loss`")),
        (_, FaultKind::Loss) => return Err(invalid(whole, "`loss` applies only to `power` (power:loss@…)")),
        _ => {}
    }
    match kind {
        FaultKind::Noise(l) | FaultKind::Quantise(l) if l.resolve(1.0) <= 0.0 => {
            Err(invalid(whole, format!("the {name} value must be > 0")))
        }
        _ => Ok(kind),
    }
}

impl Fault {
    /// A list of faults in one text, `;`-separated (`sws:stuck@0.5; power:loss@0.3`), each
    /// parsed by [`Fault`]'s `FromStr`; blanks around entries and empty entries are ignored, so
    /// the empty text is no fault. This is the form of a single text field (an FMU's `faults`
    /// parameter); the command line takes one `--fault` per fault.
    ///
    /// # Errors
    /// The first entry that does not parse, named as `fault = ENTRY`.
    pub fn parse_list(text: &str) -> Result<Vec<Self>, Error> {
        text.split(';').map(str::trim).filter(|f| !f.is_empty()).map(str::parse).collect()
    }
}

impl FromStr for Fault {
    type Err = Error;
    /// Parses `TARGET:KIND[=VALUE]@START[-END]`; errors name the field `fault`, the text and
    /// the valid choices.
    fn from_str(text: &str) -> Result<Self, Error> {
        let whole = text;
        let syntax =
            "must be TARGET[_CORNER]:KIND[=VALUE]@START[-END], e.g. sws:stuck@2.0 or sws_fl:stuck@2.0";
        let (head, times) = text.split_once('@').ok_or_else(|| invalid(whole, syntax))?;
        let (target, kind_text) = head.split_once(':').ok_or_else(|| invalid(whole, syntax))?;
        let (target, corner) = match target.trim().rsplit_once('_') {
            Some((target, corner)) => {
                let corner = CORNER_NAMES.iter().find(|c| **c == corner).ok_or_else(|| {
                    invalid(
                        whole,
                        format!("unknown corner `{corner}`: must be one of {}", CORNER_NAMES.join(", ")),
                    )
                })?;
                (target, Some(*corner))
            }
            None => (target.trim(), None),
        };
        let target = match target {
            "all" => FaultTarget::All,
            "power" => FaultTarget::Power,
            name => FaultTarget::Sensor(
                Sensor::NAMES.iter().position(|n| *n == name).map(|i| Sensor::ALL[i]).ok_or_else(|| {
                    invalid(
                        whole,
                        format!("unknown target `{name}`: must be one of {}", FaultTarget::valid_names()),
                    )
                })?,
            ),
        };
        let (name, value) = match kind_text.split_once('=') {
            Some((n, v)) => (n.trim(), Some(v.trim())),
            None => (kind_text.trim(), None),
        };
        let kind = kind(name, value, target, whole)?;
        let (start, end) = window(times.trim(), whole)?;
        Ok(Self { target, corner, kind, start, end })
    }
}

impl fmt::Display for Fault {
    /// The canonical form, which parses back to the same fault.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.target)?;
        if let Some(corner) = self.corner {
            write!(f, "_{corner}")?;
        }
        f.write_str(":")?;
        match self.kind {
            FaultKind::Nan => f.write_str("nan")?,
            FaultKind::Dropout(Dropout::Hold) => f.write_str("dropout=hold")?,
            FaultKind::Dropout(Dropout::Zero) => f.write_str("dropout=zero")?,
            FaultKind::Stuck(None) => f.write_str("stuck")?,
            FaultKind::Stuck(Some(l)) => write!(f, "stuck={l}")?,
            FaultKind::Bias(l) => write!(f, "bias={l}")?,
            FaultKind::Noise(l) => write!(f, "noise={l}")?,
            FaultKind::Delay(d) => write!(f, "delay={d}")?,
            FaultKind::Quantise(l) => write!(f, "quantise={l}")?,
            FaultKind::Loss => f.write_str("loss")?,
        }
        write!(f, "@{}", self.start)?;
        if let Some(end) = self.end {
            write!(f, "-{end}")?;
        }
        Ok(())
    }
}

impl serde::Serialize for Sensor {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl serde::Serialize for Fault {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> serde::Deserialize<'de> for Fault {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn examples_parse_and_print_back() {
        for text in [
            "sws:stuck@2",
            "sws:stuck=0.01@2",
            "force:bias=150@1-3",
            "all:noise=5%@0.5",
            "upper-velocity:delay=0.02@1",
            "force:quantise=10@0",
            "lower-velocity:dropout=zero@1.5-2",
            "stroke-velocity:nan@0.25",
            "power:loss@2-2.5",
            "force:bias=-0.001@0.001-2",
            "sws_fl:stuck@1.2",
            "force_rr:bias=5%@0.5",
            "power_f:loss@1",
            "all_r:noise=1%@0",
        ] {
            let f: Fault = text.parse().unwrap();
            assert_eq!(f.to_string(), text, "{f:?}");
            assert_eq!(f.to_string().parse::<Fault>().unwrap(), f);
        }
        let f: Fault = "sws:dropout@2.0".parse().unwrap();
        assert_eq!(f.kind, FaultKind::Dropout(Dropout::Hold));
        assert_eq!((f.start, f.end), (2.0, None));
        let f: Fault = "force:bias=-1e-3@1e-3-2".parse().unwrap();
        assert_eq!((f.start, f.end), (1e-3, Some(2.0)));
        let f: Fault = "sws_fl:stuck@1.2".parse().unwrap();
        assert_eq!((f.target, f.corner), (FaultTarget::Sensor(Sensor::Sws), Some("fl")));
        assert!(f.at("fl") && !f.at("fr"));
        let every: Fault = "sws:stuck@1.2".parse().unwrap();
        assert!(every.at("fl") && every.at("rr") && every.at(""));
    }

    #[test]
    fn bad_text_is_named_with_the_choices() {
        for (text, says) in [
            ("sws", "TARGET[_CORNER]:KIND"),
            ("sws:stuck", "TARGET[_CORNER]:KIND"),
            ("wheel:nan@1", "upper-displacement"),
            ("sws:melt@1", "dropout[=hold|zero]"),
            ("sws:bias@1", "bias=VALUE"),
            ("sws:nan=3@1", "takes no value"),
            ("sws:noise=0@1", "> 0"),
            ("sws:delay=2@1", "[0, 1]"),
            ("sws:nan@-1", "≥ 0"),
            ("sws:nan@2-1", "greater than the start"),
            ("sws:nan@x", "start time"),
            ("power:nan@1", "power:loss"),
            ("sws:loss@1", "only to `power`"),
            ("sws:dropout=maybe@1", "hold or dropout=zero"),
            ("sws_xx:nan@1", "unknown corner `xx`"),
            ("wheel_fl:nan@1", "unknown target `wheel`"),
        ] {
            let e = text.parse::<Fault>().unwrap_err().to_string();
            assert!(e.starts_with(&format!("fault = {text}")), "{e}");
            assert!(e.contains(says), "{text}: {e}");
        }
    }

    #[test]
    fn lists_split_at_semicolons_and_name_the_bad_entry() {
        let faults = Fault::parse_list(" sws:stuck@0.5 ; power:loss@0.3;").unwrap();
        assert_eq!(faults, vec!["sws:stuck@0.5".parse().unwrap(), "power:loss@0.3".parse().unwrap()]);
        assert!(Fault::parse_list("").unwrap().is_empty() && Fault::parse_list(" ; ").unwrap().is_empty());
        let e = Fault::parse_list("sws:stuck@0.5;wheel:nan@1").unwrap_err().to_string();
        assert!(e.starts_with("fault = wheel:nan@1") && e.contains("unknown target"), "{e}");
    }

    #[test]
    fn windows_are_half_open() {
        let f: Fault = "sws:nan@1-2".parse().unwrap();
        assert!(!f.active(0.999) && f.active(1.0) && f.active(1.999) && !f.active(2.0));
        let f: Fault = "sws:nan@1".parse().unwrap();
        assert!(f.active(1e9));
    }

    #[test]
    fn every_sensor_reads_and_writes_its_own_field() {
        let mut obs = mrdamp_core::Observation::default();
        for (i, s) in Sensor::ALL.iter().enumerate() {
            s.write(&mut obs, i as f64 + 1.0);
        }
        for (i, s) in Sensor::ALL.iter().enumerate() {
            assert_eq!(s.read(&obs), i as f64 + 1.0);
            assert_eq!(s.index(), i);
        }
    }
}
