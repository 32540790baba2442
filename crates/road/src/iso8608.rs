//! ISO 8608 road profiles: the displacement PSD of a road class or of user values, its band,
//! and the text form `iso8608:C` / `iso8608:gd=2.56e-4,w=2` of the CLI and scenario files.
//!
//! **Units.** The spatial frequency `n` is in **cycles/m** everywhere in this module (not
//! rad/m), with `n₀ = 0.1 cycles/m`; the displacement PSD `G_d(n)` is in m³ (m² per
//! cycle/m). A code working in rad/m (`Ω = 2πn`, `Ω₀ = 1 rad/m`) has PSD values 2π smaller.

use std::fmt;
use std::str::FromStr;

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// The reference spatial frequency `n₀` of ISO 8608 (cycles/m).
pub const N0: f64 = 0.1;
/// The default lower band edge (cycles/m): ISO 8608's lowest octave band, 0.011 cycles/m
/// (a 91 m wavelength).
pub const DEFAULT_N_MIN: f64 = 0.011;
/// The default upper band edge (cycles/m): 2.83 cycles/m (a 0.35 m wavelength).
pub const DEFAULT_N_MAX: f64 = 2.83;
/// The default road length (m), the period of a generated profile.
pub const DEFAULT_LENGTH: f64 = 8192.0;
/// The valid band edges (cycles/m): `N_RANGE.0 ≤ n_min < n_max ≤ N_RANGE.1`.
pub const N_RANGE: (f64, f64) = (0.001, 10.0);
/// The valid road lengths (m).
pub const LENGTH_RANGE: (f64, f64) = (100.0, 100_000.0);
/// The valid waviness exponents `w` (dimensionless), ISO 8608's nominal value being 2.
pub const WAVINESS_RANGE: (f64, f64) = (0.5, 4.0);

/// An ISO 8608 road class, A (very good) to H (very poor), by the geometric mean of its
/// displacement PSD at `n₀ = 0.1 cycles/m`: `G_d(n₀) = 16·4^k × 10⁻⁶ m³` for the k-th class
/// (A 16, B 64, C 256, D 1024, E 4096, F 16 384, G 65 536, H 262 144 × 10⁻⁶ m³), waviness
/// `w = 2` (ISO 8608:1995, Table 1; the geometric means of the class ranges).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Iso8608Class {
    /// `G_d(n₀)` = 16e-6 m³.
    A,
    /// `G_d(n₀)` = 64e-6 m³.
    B,
    /// `G_d(n₀)` = 256e-6 m³.
    C,
    /// `G_d(n₀)` = 1024e-6 m³.
    D,
    /// `G_d(n₀)` = 4096e-6 m³.
    E,
    /// `G_d(n₀)` = 16 384e-6 m³.
    F,
    /// `G_d(n₀)` = 65 536e-6 m³.
    G,
    /// `G_d(n₀)` = 262 144e-6 m³.
    H,
}

impl Iso8608Class {
    /// Every class, A to H.
    pub const ALL: [Self; 8] = [Self::A, Self::B, Self::C, Self::D, Self::E, Self::F, Self::G, Self::H];

    /// The class letter.
    pub fn letter(self) -> char {
        (b'A' + self.index() as u8) as char
    }

    fn index(self) -> u32 {
        Self::ALL.iter().position(|c| *c == self).unwrap_or(0) as u32
    }

    /// The geometric-mean displacement PSD at `n₀ = 0.1 cycles/m` (m³): `16·4^k × 10⁻⁶`.
    pub fn gd_n0(self) -> f64 {
        16e-6 * 4f64.powi(self.index() as i32)
    }
}

impl FromStr for Iso8608Class {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let upper = s.trim().to_ascii_uppercase();
        Self::ALL
            .iter()
            .find(|c| upper.len() == 1 && upper.starts_with(c.letter()))
            .copied()
            .ok_or_else(|| Error::invalid("iso8608 class", s, "must be one of A, B, C, D, E, F, G, H"))
    }
}

/// How the right wheel track relates to the left one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Tracks {
    /// Both tracks are the same profile (full coherence; a pure-pitch excitation).
    #[default]
    Identical,
    /// The right track is an independent realisation of the same PSD (its own random stream;
    /// zero coherence), an upper bound on roll excitation.
    Independent,
}

impl Tracks {
    fn name(self) -> &'static str {
        match self {
            Self::Identical => "identical",
            Self::Independent => "independent",
        }
    }
}

/// An ISO 8608 road: the one-sided displacement PSD `G_d(n) = G_d(n₀)·(n/n₀)^(−w)` (m³,
/// `n` in cycles/m, `n₀` = 0.1 cycles/m) over the spatial band `[n_min, n_max]` (cycles/m),
/// a road `length` (m) and the relation of the two tracks.
///
/// Text form (after `iso8608:` on the command line, and in scenario files): a class letter
/// `C`, or `gd=G,w=W` for user values (`gd` in m³ at `n₀` = 0.1 cycles/m, `w` default 2),
/// each optionally followed by `,n_min=…,n_max=…` (cycles/m), `,length=…` (m) and
/// `,tracks=identical|independent`, e.g. `C`, `D,tracks=independent`,
/// `gd=2.56e-4,w=2.5,n_min=0.02`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Iso8608Profile {
    /// The class, or `None` for user values.
    pub class: Option<Iso8608Class>,
    /// `G_d(n₀)` (m³), at `n₀` = 0.1 cycles/m.
    pub gd_n0: f64,
    /// Waviness `w` (dimensionless), 2 for the classes.
    pub waviness: f64,
    /// Lower band edge (cycles/m).
    pub n_min: f64,
    /// Upper band edge (cycles/m).
    pub n_max: f64,
    /// Road length (m): the generated profile is periodic with this period.
    pub length: f64,
    /// Left/right track relation.
    pub tracks: Tracks,
}

impl Iso8608Profile {
    /// The class `class` with `w = 2` on the default band 0.011–2.83 cycles/m, 8192 m long,
    /// identical tracks.
    pub fn of_class(class: Iso8608Class) -> Self {
        Self { class: Some(class), ..Self::custom(class.gd_n0(), 2.0) }
    }

    /// User values `G_d(n₀)` (m³, `n₀` = 0.1 cycles/m) and waviness `w`, on the default band.
    pub fn custom(gd_n0: f64, waviness: f64) -> Self {
        Self {
            class: None,
            gd_n0,
            waviness,
            n_min: DEFAULT_N_MIN,
            n_max: DEFAULT_N_MAX,
            length: DEFAULT_LENGTH,
            tracks: Tracks::Identical,
        }
    }

    /// `G_d(n)` (m³) at the spatial frequency `n` (cycles/m), ignoring the band.
    pub fn psd(&self, n: f64) -> f64 {
        self.gd_n0 * (n / N0).powf(-self.waviness)
    }

    /// `∫ G_d(n) dn` over `[a, b]` (m²), `n` in cycles/m, analytically.
    pub fn psd_integral(&self, a: f64, b: f64) -> f64 {
        let w = self.waviness;
        let scale = self.gd_n0 * N0.powf(w);
        if (w - 1.0).abs() < 1e-12 {
            scale * (b / a).ln()
        } else {
            scale * (b.powf(1.0 - w) - a.powf(1.0 - w)) / (1.0 - w)
        }
    }

    /// The profile's variance (m²): the integral of `G_d` over the band `[n_min, n_max]`.
    pub fn band_variance(&self) -> f64 {
        self.psd_integral(self.n_min, self.n_max)
    }

    /// Checks every field against its valid range.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `gd`, `w`, `n_min`, `n_max` or `length`.
    pub fn validate(&self) -> Result<()> {
        if !(self.gd_n0.is_finite() && self.gd_n0 > 0.0) {
            return Err(Error::invalid(
                "gd",
                self.gd_n0,
                "must be finite and > 0 (m³, at n0 = 0.1 cycles/m)",
            ));
        }
        let (wl, wh) = WAVINESS_RANGE;
        if !(self.waviness >= wl && self.waviness <= wh) {
            return Err(Error::invalid("w", self.waviness, format!("must be within [{wl}, {wh}]")));
        }
        let (lo, hi) = N_RANGE;
        if !(self.n_min >= lo && self.n_min < hi) {
            return Err(Error::invalid(
                "n_min",
                self.n_min,
                format!("must be within [{lo}, {hi}) (cycles/m)"),
            ));
        }
        if !(self.n_max > self.n_min && self.n_max <= hi) {
            return Err(Error::invalid(
                "n_max",
                self.n_max,
                format!("must be within ({}, {hi}] (cycles/m), above n_min", self.n_min),
            ));
        }
        let (ll, lh) = LENGTH_RANGE;
        if !(self.length >= ll && self.length <= lh) {
            return Err(Error::invalid("length", self.length, format!("must be within [{ll}, {lh}] (m)")));
        }
        // At least 8 spectral lines (spacing 1/length) must fall in the band.
        if (self.n_max - self.n_min) * self.length < 8.0 {
            return Err(Error::invalid(
                "length",
                self.length,
                format!(
                    "must be >= {} m so that the band [{}, {}] cycles/m holds 8 lines of spacing 1/length",
                    8.0 / (self.n_max - self.n_min),
                    self.n_min,
                    self.n_max
                ),
            ));
        }
        Ok(())
    }

    /// Checks that a drive of `distance` (m) stays within one period of the road.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] (field `distance`) when `distance > length`.
    pub fn check_distance(&self, distance: f64) -> Result<()> {
        if distance > self.length {
            return Err(Error::invalid(
                "distance",
                distance,
                format!(
                    "must be <= the road length {} m (speed·duration; the profile is periodic): give length=… in the profile, up to {} m",
                    self.length, LENGTH_RANGE.1
                ),
            ));
        }
        Ok(())
    }
}

/// A finite number from `key=value`.
fn number(key: &str, value: &str) -> Result<f64> {
    value.trim().parse::<f64>().map_err(|_| Error::invalid(key, value, "must be a number"))
}

impl FromStr for Iso8608Profile {
    type Err = Error;

    /// Parses the text form (see [`Iso8608Profile`]) and validates it.
    fn from_str(s: &str) -> Result<Self> {
        let mut parts = s.split(',').map(str::trim);
        let first = parts.next().unwrap_or("");
        let mut profile;
        let mut pending: Vec<&str> = Vec::new();
        if first.contains('=') {
            profile = Self::custom(f64::NAN, 2.0);
            pending.push(first);
        } else {
            profile = Self::of_class(first.parse()?);
        }
        pending.extend(parts);
        for item in pending {
            let (key, value) = item.split_once('=').ok_or_else(|| {
                Error::invalid("iso8608", item, "expected key=value (gd, w, n_min, n_max, length, tracks)")
            })?;
            match key.trim() {
                "gd" | "w" if profile.class.is_some() => {
                    return Err(Error::invalid(
                        key,
                        value,
                        "applies only to a user profile (gd=…,w=…), not to a class letter",
                    ));
                }
                "gd" => profile.gd_n0 = number("gd", value)?,
                "w" => profile.waviness = number("w", value)?,
                "n_min" => profile.n_min = number("n_min", value)?,
                "n_max" => profile.n_max = number("n_max", value)?,
                "length" => profile.length = number("length", value)?,
                "tracks" => {
                    profile.tracks = match value.trim() {
                        "identical" => Tracks::Identical,
                        "independent" => Tracks::Independent,
                        other => {
                            return Err(Error::invalid("tracks", other, "must be identical or independent"));
                        }
                    }
                }
                other => {
                    return Err(Error::invalid(
                        "iso8608 key",
                        other,
                        "must be one of gd, w, n_min, n_max, length, tracks",
                    ));
                }
            }
        }
        if profile.class.is_none() && profile.gd_n0.is_nan() {
            return Err(Error::invalid(
                "gd",
                "missing",
                "a user profile needs gd=… (m³ at n0 = 0.1 cycles/m)",
            ));
        }
        profile.validate()?;
        Ok(profile)
    }
}

impl fmt::Display for Iso8608Profile {
    /// The canonical text form: the class letter or `gd=…,w=…`, then every non-default key.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.class {
            Some(c) => write!(f, "{}", c.letter())?,
            None => write!(f, "gd={},w={}", self.gd_n0, self.waviness)?,
        }
        if self.n_min != DEFAULT_N_MIN {
            write!(f, ",n_min={}", self.n_min)?;
        }
        if self.n_max != DEFAULT_N_MAX {
            write!(f, ",n_max={}", self.n_max)?;
        }
        if self.length != DEFAULT_LENGTH {
            write!(f, ",length={}", self.length)?;
        }
        if self.tracks != Tracks::Identical {
            write!(f, ",tracks={}", self.tracks.name())?;
        }
        Ok(())
    }
}

impl TryFrom<String> for Iso8608Profile {
    type Error = Error;
    fn try_from(s: String) -> Result<Self> {
        s.parse()
    }
}

impl From<Iso8608Profile> for String {
    fn from(p: Iso8608Profile) -> Self {
        p.to_string()
    }
}
