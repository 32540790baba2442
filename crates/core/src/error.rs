//! The error kind shared by every mrdamp crate.

/// Result alias used across mrdamp.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Errors shared by all mrdamp crates. Each variant carries the offending values.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter or input is outside its valid range.
    #[error("{field} = {value}: {expected}")]
    InvalidParameter {
        /// The parameter, field or flag (e.g. `dt`, `m_b`).
        field: String,
        /// The offending value, as text.
        value: String,
        /// The valid range, in words (e.g. `must be > 0 (s)`).
        expected: String,
    },
    /// A state became non-finite or exceeded its divergence limit.
    #[error("simulation diverged at t = {time} s: state `{state}` = {value}")]
    Diverged {
        /// Simulated time (s) of the sample at which divergence was detected.
        time: f64,
        /// Name of the state that diverged.
        state: String,
        /// Its value.
        value: f64,
    },
    /// A run of settings that each pass their own checks diverged (a state, a controller's
    /// demand or a metric became non-finite or left its bounds): the user's settings, the
    /// ones `changed` from their defaults, are its cause.
    #[error("{}", unstable_message(changed, *time, state, *value))]
    Unstable {
        /// Simulated time (s) of the sample at which divergence was detected.
        time: f64,
        /// Name of the state, demand or metric that diverged.
        state: String,
        /// Its value.
        value: f64,
        /// The settings of the run that differ from their defaults (none: the road or the
        /// structure of the run alone).
        changed: Vec<Changed>,
    },
    /// A file that exists could not be read (a device or file-system failure, not the
    /// user's input): [`crate::read_failure`] tells the two apart.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// What failed (the system's message).
        message: String,
    },
    /// Malformed input data (a CSV record, a JSON file).
    #[error("{source_name}: {message}")]
    Data {
        /// File or stream name.
        source_name: String,
        /// What is wrong, with the line or field where known.
        message: String,
    },
}

/// A setting of a run that differs from its default ([`Error::Unstable`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Changed {
    /// The setting (a field path, or a front end's name for it).
    pub field: String,
    /// Its value, as text.
    pub value: String,
    /// Its default, as text.
    pub default: String,
}

fn unstable_message(changed: &[Changed], time: f64, state: &str, value: f64) -> String {
    let what = format!("the run diverged at t = {time} s (`{state}` = {})", short_number(value));
    match changed {
        [] => format!("{what} with the defaults of its plant, suspension and road; try a smaller dt"),
        [one] => format!("{} = {}: {what}; its default is {}", one.field, one.value, one.default),
        many => {
            let list = |f: fn(&Changed) -> String| many.iter().map(f).collect::<Vec<_>>().join(", ");
            format!(
                "{what} with {}; their defaults are {}",
                list(|c| format!("{} = {}", c.field, c.value)),
                list(|c| c.default.clone())
            )
        }
    }
}

/// `value` as short text: `NaN`, `inf`, plain below 10⁶ and above 10⁻⁴, else scientific.
pub fn short_number(value: f64) -> String {
    let magnitude = value.abs();
    if !value.is_finite() || magnitude == 0.0 || (1e-4..1e6).contains(&magnitude) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

impl Error {
    /// An [`Error::InvalidParameter`].
    pub fn invalid(field: impl Into<String>, value: impl ToString, expected: impl Into<String>) -> Self {
        Self::InvalidParameter { field: field.into(), value: value.to_string(), expected: expected.into() }
    }
    /// An [`Error::Data`].
    pub fn data(source_name: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Data { source_name: source_name.into(), message: message.into() }
    }
}

/// The no_std controllers' parameter error, with the same text.
impl From<mrdamp_embedded_control::ParameterError> for Error {
    fn from(e: mrdamp_embedded_control::ParameterError) -> Self {
        Self::invalid(e.field, e.value, e.expected.to_string())
    }
}

/// `Ok` when `value` is finite.
pub fn ensure_finite(field: &str, value: f64) -> Result<()> {
    if value.is_finite() { Ok(()) } else { Err(Error::invalid(field, value, "must be finite")) }
}

/// `Ok` when `value` is finite and strictly positive; `unit` names the unit for the message.
pub fn ensure_positive(field: &str, value: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, value, format!("must be finite and > 0 ({unit})")))
    }
}

/// `Ok` when `value` is finite and ≥ 0.
pub fn ensure_non_negative(field: &str, value: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, value, format!("must be finite and >= 0 ({unit})")))
    }
}

/// `Ok` when `lo ≤ value ≤ hi`.
pub fn ensure_range(field: &str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(Error::invalid(field, value, format!("must be within [{lo}, {hi}] ({unit})")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_field_value_and_range() {
        let e = ensure_positive("dt", -1.0, "s").unwrap_err();
        assert_eq!(e.to_string(), "dt = -1: must be finite and > 0 (s)");
        assert!(ensure_range("v", 6.0, 0.0, 5.0, "V").is_err());
        assert!(ensure_range("v", 5.0, 0.0, 5.0, "V").is_ok());
        assert!(ensure_non_negative("t", f64::NAN, "s").is_err());
        assert!(ensure_finite("x", f64::INFINITY).is_err());
    }
}
