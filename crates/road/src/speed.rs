//! The one range of vehicle speeds every road and car accepts.

use mrdamp_core::{PhysicalRange, Result};

/// The largest vehicle speed (m/s) a road is driven at: 100 m/s (360 km/h), above any road
/// vehicle's; the thesis drives at 0.856–3.4 m/s (the bump, Table 6.5) and 20 m/s (the
/// random road).
pub const MAX_SPEED: f64 = PhysicalRange::SPEED.hi;

/// `Ok` when `speed` (m/s) is within the physical range of speeds
/// ([`PhysicalRange::SPEED`], up to [`MAX_SPEED`]); the error names `field`.
///
/// # Errors
/// [`Error::InvalidParameter`] with the valid range.
pub fn ensure_speed(field: &str, speed: f64) -> Result<()> {
    PhysicalRange::SPEED.of(field, speed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_range_is_the_physical_range_of_speeds() {
        assert!(ensure_speed("speed", MAX_SPEED).is_ok() && ensure_speed("speed", 0.856).is_ok());
        assert!(ensure_speed("speed", 0.01).is_ok());
        for bad in [0.0, 0.009, 1e-320, -1.0, 100.1, 1e300, f64::NAN, f64::INFINITY] {
            let e = ensure_speed("speed", bad).unwrap_err().to_string();
            assert!(e.starts_with("speed = ") && e.contains("[0.01, 100] m/s"), "{e}");
        }
    }
}
