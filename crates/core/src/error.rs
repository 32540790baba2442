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
