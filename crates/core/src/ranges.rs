//! The physical-range policy: the ranges a person recognises for each kind of physical
//! quantity, which every reader, flag and file of mrdamp checks its numbers against (in SI
//! units), so that a value in the wrong units or a corrupt one is refused with its range
//! rather than simulated or fitted.

use crate::Error;

/// The range a physical quantity's values must lie in (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicalRange {
    /// Smallest value.
    pub lo: f64,
    /// Largest value.
    pub hi: f64,
    /// The SI unit, for messages.
    pub unit: &'static str,
}

impl PhysicalRange {
    /// Displacement (m): ±1 m, beyond the stroke of any vehicle or seat damper (the Dyke
    /// record's is ±3 cm, the thesis's roads' a few cm).
    pub const DISPLACEMENT: Self = Self { lo: -1.0, hi: 1.0, unit: "m" };
    /// Velocity (m/s): ±10 m/s, beyond any damper's stroke speed (the thesis's at most 1 m/s).
    pub const VELOCITY: Self = Self { lo: -10.0, hi: 10.0, unit: "m/s" };
    /// Command voltage (V): [−1, 12] V — a 12 V coil supply, and slightly negative readings
    /// of a 0 V command through a noisy acquisition (the thesis drives 0–2.25 V).
    pub const VOLTAGE: Self = Self { lo: -1.0, hi: 12.0, unit: "V" };
    /// Force (N): ±1 MN, beyond any MR damper built (the largest, ≈ 200 kN).
    pub const FORCE: Self = Self { lo: -1e6, hi: 1e6, unit: "N" };
    /// Damper surface temperature (°C): [−60, 250] °C.
    pub const TEMPERATURE: Self = Self { lo: -60.0, hi: 250.0, unit: "degC" };
    /// Sample interval (s) of a uniformly sampled record or signal file: [10⁻⁷, 10⁴] s, from
    /// 10 MHz (ten times finer than the finest `--dt` of `mrdamp simulate` and `damper`,
    /// 1 µs) to ≈ 3 h between samples. What reads a record sizes its work by `1/dt` (a
    /// spectrum's frequencies, a 1 s window): a finer interval is a corrupt time column.
    pub const SAMPLE_INTERVAL: Self = Self { lo: 1e-7, hi: 1e4, unit: "s" };

    /// Mass (kg) of a body, wheel, seat or occupant: [0.1 kg, 100 t], from a wheel's hub to
    /// a loaded truck's body (the thesis's quarter car: 240 kg and 36 kg).
    pub const MASS: Self = Self { lo: 0.1, hi: 1e5, unit: "kg" };
    /// Stiffness (N/m) of a spring or tyre: [0, 10⁸] N/m (the thesis's tyre: 1.6·10⁵ N/m;
    /// a truck tyre ≈ 10⁶ N/m).
    pub const STIFFNESS: Self = Self { lo: 0.0, hi: 1e8, unit: "N/m" };
    /// Viscous damping (N·s/m): [0, 10⁷] N·s/m, beyond the largest MR damper's
    /// (≈ 10⁶ N·s/m; the thesis's reference damping 1.3·10⁵ N·s/m).
    pub const DAMPING: Self = Self { lo: 0.0, hi: 1e7, unit: "N·s/m" };
    /// A vehicle's dimension (m) — an axle's distance from the centre of mass, a track
    /// width: [0.01, 20] m (a long bus's wheelbase is ≈ 7 m; the sedan's track 1.52 m).
    pub const LENGTH: Self = Self { lo: 0.01, hi: 20.0, unit: "m" };
    /// A body's moment of inertia (kg·m²): [0.01, 10⁶] kg·m² (the sedan's pitch inertia
    /// 2460 kg·m²; a loaded truck's ≈ 10⁵ kg·m²).
    pub const INERTIA: Self = Self { lo: 0.01, hi: 1e6, unit: "kg·m^2" };
    /// Vehicle or stroke speed (m/s) of a drive: [0.01, 100] m/s (360 km/h).
    pub const SPEED: Self = Self { lo: 0.01, hi: 100.0, unit: "m/s" };
    /// A controller's rate (1/s), such as a sliding surface's slope: [0, 10⁴] 1/s, beyond
    /// the 1 kHz sampling of the thesis's controllers (its λ: 120 1/s).
    pub const RATE: Self = Self { lo: 0.0, hi: 1e4, unit: "1/s" };
    /// Acceleration (m/s²) of a control gain or bound: [0, 10⁴] m/s² (1000 g).
    pub const ACCELERATION: Self = Self { lo: 0.0, hi: 1e4, unit: "m/s^2" };

    /// `Ok` when `value` of `field` lies within the range, else [`Error::InvalidParameter`]
    /// naming `field` and the range.
    ///
    /// # Errors
    /// As above.
    pub fn of(&self, field: &str, value: f64) -> Result<(), Error> {
        self.check(value).map_err(|why| Error::invalid(field, crate::short_number(value), why))
    }

    /// `Ok` when `v` lies within the range, else the message `"{v} {unit} is outside …"`.
    ///
    /// # Errors
    /// The message, for the caller to place (file, line, column).
    pub fn check(&self, v: f64) -> Result<(), String> {
        if (self.lo..=self.hi).contains(&v) {
            Ok(())
        } else {
            let shown =
                if v != 0.0 && !(1e-3..1e6).contains(&v.abs()) { format!("{v:e}") } else { format!("{v}") };
            Err(format!(
                "{shown} {} is outside the physical range [{}, {}] {}",
                self.unit, self.lo, self.hi, self.unit
            ))
        }
    }
}
