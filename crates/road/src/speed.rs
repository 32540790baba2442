//! The one range of vehicle speeds every road and car accepts.

use mrdamp_core::{Error, Result};

/// The largest vehicle speed (m/s) a road is driven at: 100 m/s (360 km/h), above any road
/// vehicle's; the thesis drives at 0.856–3.4 m/s (the bump, Table 6.5) and 20 m/s (the
/// random road).
pub const MAX_SPEED: f64 = 100.0;

/// `Ok` when `speed` (m/s) is within `(0, MAX_SPEED]`; the error names `field`.
///
/// # Errors
/// [`Error::InvalidParameter`] with the valid range.
pub fn ensure_speed(field: &str, speed: f64) -> Result<()> {
    if speed.is_finite() && speed > 0.0 && speed <= MAX_SPEED {
        Ok(())
    } else {
        Err(Error::invalid(field, speed, format!("must be within (0, {MAX_SPEED}] (m/s)")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_range_is_closed_above_and_open_below() {
        assert!(ensure_speed("speed", MAX_SPEED).is_ok() && ensure_speed("speed", 0.856).is_ok());
        for bad in [0.0, -1.0, 1e300, f64::NAN, f64::INFINITY] {
            let e = ensure_speed("speed", bad).unwrap_err().to_string();
            assert!(e.starts_with("speed = ") && e.contains("(0, 100]"), "{e}");
        }
    }
}
