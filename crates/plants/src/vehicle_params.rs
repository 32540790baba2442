//! Vehicle parameters for the half and full car, their JSON file form and the shipped preset.

use std::borrow::Cow;
use std::path::Path;

use mrdamp_core::{Error, PhysicalRange, ensure_positive};
use serde::{Deserialize, Serialize};

/// One axle's corner: suspension spring, passive damper, wheel and tyre (values per corner).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxleParams {
    /// Suspension stiffness at the wheel `k_s` (N/m), per corner.
    pub k_s: f64,
    /// Passive damping `c_s` (N·s/m), per corner: the conventional damper of the `passive`
    /// suspension (an MR damper replaces it in every other suspension).
    pub c_s: f64,
    /// Unsprung (wheel) mass `m_w` (kg), per corner.
    pub m_w: f64,
    /// Tyre stiffness `k_t` (N/m), per tyre (tyre damping neglected).
    pub k_t: f64,
    /// Track width (m): the lateral distance between the axle's two wheels.
    pub track: f64,
}

/// The seat and its occupant on the body: one mass on a linear spring and a linear damper,
/// mounted at `(x, y)` from the body's centre of mass.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeatMount {
    /// Seat-plus-occupant mass (kg).
    pub m: f64,
    /// Seat suspension stiffness (N/m).
    pub k: f64,
    /// Seat suspension damping (N·s/m).
    pub c: f64,
    /// Longitudinal position of the mount (m), positive ahead of the centre of mass.
    pub x: f64,
    /// Lateral position of the mount (m), positive to the left (ignored by the half car).
    pub y: f64,
}

impl SeatMount {
    /// Thesis §7.2: `m = 86.4 kg`, `k = 7004 N/m`, `c = 830 N·s/m` (the seat-plus-driver of
    /// eqs 7.1–7.2), at **our** position: 0.3 m ahead of and 0.35 m to the left of the centre
    /// of mass (a left-hand-drive driver's seat; not from a source).
    pub const THESIS_DRIVER: Self = Self { m: 86.4, k: 7004.0, c: 830.0, x: 0.3, y: 0.35 };
}

/// A vehicle's body, axles and seat, as read from a parameter file
/// (`fixtures/vehicles/*.json`). Displacements are measured from static equilibrium under
/// gravity; the seat's mass is carried in addition to `m_s`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleParams {
    /// Where the numbers come from (paper and table).
    pub source: Cow<'static, str>,
    /// Sprung (body) mass `m_s` (kg).
    pub m_s: f64,
    /// Pitch moment of inertia about the centre of mass (kg·m²).
    pub i_pitch: f64,
    /// Roll moment of inertia about the centre of mass (kg·m²).
    pub i_roll: f64,
    /// Distance from the centre of mass to the front axle `a` (m).
    pub a: f64,
    /// Distance from the centre of mass to the rear axle `b` (m).
    pub b: f64,
    /// The front corners.
    pub front: AxleParams,
    /// The rear corners.
    pub rear: AxleParams,
    /// The seat and occupant; `null` for none.
    pub seat: Option<SeatMount>,
}

impl VehicleParams {
    /// The sedan of Ikenaga, Lewis, Campos and Davis, "Active suspension control of ground
    /// vehicle based on a full-vehicle model", Proc. American Control Conference 2000,
    /// pp. 4019–4024, table of vehicle parameters, a set used by many semi-active
    /// suspension papers; with the thesis's seat ([`SeatMount::THESIS_DRIVER`]).
    ///
    /// **Unverified.** No copy of the paper or of its parameter table could be found (a
    /// search of public pages and code for the paper and for these numbers found neither), so
    /// none of the values is confirmed against the source: `m_s`, `i_pitch`, `i_roll`, `a`,
    /// `b`, the tracks, springs, dampers, wheel masses and tyre stiffness are as the set is
    /// commonly quoted. They give a plausible sedan (the vehicle-modes test finds the seat and
    /// body modes within 0.9–2 Hz and the wheel hop within 9–13 Hz). Replace the file with a
    /// set you can source.
    pub const SEDAN: Self = Self {
        source: Cow::Borrowed(
            "Attributed to Ikenaga, Lewis, Campos, Davis, Active suspension control of ground vehicle \
             based on a full-vehicle model, Proc. American Control Conference 2000, pp. 4019-4024, \
             vehicle parameter table; UNVERIFIED: no copy of the paper or of its table was found, so \
             no value (m_s 1460, i_pitch 2460, i_roll 460, a 1.011, b 1.803, tracks 1.522, springs, \
             dampers, wheels, tyres) is confirmed against it; they are the values as commonly quoted. \
             Seat: thesis section 7.2 at a chosen mount (0.3 m ahead, 0.35 m left of the centre of \
             mass)",
        ),
        m_s: 1460.0,
        i_pitch: 2460.0,
        i_roll: 460.0,
        a: 1.011,
        b: 1.803,
        front: AxleParams { k_s: 19_960.0, c_s: 1290.0, m_w: 40.0, k_t: 175_500.0, track: 1.522 },
        rear: AxleParams { k_s: 17_500.0, c_s: 1620.0, m_w: 35.5, k_t: 175_500.0, track: 1.522 },
        seat: Some(SeatMount::THESIS_DRIVER),
    };

    /// Every field finite and in its physical range ([`PhysicalRange`]: masses, inertias,
    /// `a`, `b`, tracks, dampings; stiffnesses also > 0), the seat mount within the wheelbase (`−b ≤ x ≤ a`) and the wider track.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the field (`front.k_s`, `seat.x`, …), its value
    /// and the valid range.
    pub fn validate(&self) -> Result<(), Error> {
        let stiffness = |name: &str, k: f64| {
            ensure_positive(name, k, "N/m")?;
            PhysicalRange::STIFFNESS.of(name, k)
        };
        PhysicalRange::MASS.of("m_s", self.m_s)?;
        PhysicalRange::INERTIA.of("i_pitch", self.i_pitch)?;
        PhysicalRange::INERTIA.of("i_roll", self.i_roll)?;
        PhysicalRange::LENGTH.of("a", self.a)?;
        PhysicalRange::LENGTH.of("b", self.b)?;
        for (name, axle) in [("front", &self.front), ("rear", &self.rear)] {
            stiffness(&format!("{name}.k_s"), axle.k_s)?;
            PhysicalRange::DAMPING.of(&format!("{name}.c_s"), axle.c_s)?;
            PhysicalRange::MASS.of(&format!("{name}.m_w"), axle.m_w)?;
            stiffness(&format!("{name}.k_t"), axle.k_t)?;
            PhysicalRange::LENGTH.of(&format!("{name}.track"), axle.track)?;
        }
        if let Some(seat) = &self.seat {
            PhysicalRange::MASS.of("seat.m", seat.m)?;
            stiffness("seat.k", seat.k)?;
            PhysicalRange::DAMPING.of("seat.c", seat.c)?;
            mrdamp_core::ensure_range("seat.x", seat.x, -self.b, self.a, "m, from -b to a")?;
            let half = 0.5 * self.front.track.max(self.rear.track);
            mrdamp_core::ensure_range("seat.y", seat.y, -half, half, "m, within the wider half track")?;
        }
        Ok(())
    }

    /// Parses and validates a parameter file's text; `source_name` names it in errors.
    ///
    /// # Errors
    /// [`Error::Data`] for malformed JSON, a missing or unknown field; the errors of
    /// [`VehicleParams::validate`].
    pub fn from_json(source_name: &str, text: &str) -> Result<Self, Error> {
        let p: Self = serde_json::from_str(mrdamp_core::strip_bom(text))
            .map_err(|e| Error::data(source_name, format!("vehicle parameters: {e}")))?;
        p.validate()?;
        Ok(p)
    }

    /// Reads a parameter file (see [`VehicleParams::from_json`]).
    ///
    /// # Errors
    /// [`Error::Data`] when the file cannot be read; those of [`VehicleParams::from_json`].
    pub fn load(path: &Path) -> Result<Self, Error> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| mrdamp_core::read_failure(&name, &e))?;
        Self::from_json(&name, &text)
    }

    /// The wheelbase `a + b` (m).
    pub fn wheelbase(&self) -> f64 {
        self.a + self.b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_is_the_preset() {
        let text = include_str!("../../../fixtures/vehicles/sedan.json");
        let p = VehicleParams::from_json("sedan.json", text).unwrap();
        assert_eq!(p, VehicleParams::SEDAN);
    }

    #[test]
    fn bad_files_name_field_value_and_range() {
        let mut v = serde_json::to_value(VehicleParams::SEDAN).unwrap();
        v["front"]["k_s"] = serde_json::json!(-5.0);
        let e = VehicleParams::from_json("f", &v.to_string()).unwrap_err().to_string();
        assert!(e.starts_with("front.k_s = -5") && e.contains("> 0"), "{e}");
        let mut v = serde_json::to_value(VehicleParams::SEDAN).unwrap();
        v["seat"]["x"] = serde_json::json!(3.0);
        let e = VehicleParams::from_json("f", &v.to_string()).unwrap_err().to_string();
        assert!(e.starts_with("seat.x = 3") && e.contains("[-1.803, 1.011]"), "{e}");
        let mut v = serde_json::to_value(VehicleParams::SEDAN).unwrap();
        v["mass"] = serde_json::json!(1.0);
        let e = VehicleParams::from_json("f.json", &v.to_string()).unwrap_err().to_string();
        assert!(e.starts_with("f.json") && e.contains("mass"), "{e}");
    }
}
