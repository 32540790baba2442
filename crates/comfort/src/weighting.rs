//! The ISO 2631-1 frequency weightings Wk, Wd and Wf as s-domain transfer functions
//! (ISO 2631-1:1997, Annex A, Table A.1; the same parameters as ISO 8041).

use std::f64::consts::{FRAC_1_SQRT_2, PI};
use std::fmt;
use std::str::FromStr;

use mrdamp_core::Error;
use serde::{Deserialize, Serialize};

/// A principal frequency weighting of ISO 2631-1:1997 (section 6.4, Table 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Weighting {
    /// Wk: vertical (z) acceleration at the seat surface, standing or recumbent, for health,
    /// comfort and perception.
    Wk,
    /// Wd: horizontal (x, y) acceleration at the seat surface.
    Wd,
    /// Wf: vertical acceleration for motion sickness (0.1–0.5 Hz).
    Wf,
}

/// The parameters of a weighting's transfer function (frequencies in Hz, the Q's
/// dimensionless); `None` stands for the standard's "∞" (that factor is absent).
///
/// `H = H_h·H_l·H_t·H_s` with `s = j2πf` and `ωᵢ = 2πfᵢ`:
/// - band-limiting high-pass `H_h = s² / (s² + s ω₁/Q₁ + ω₁²)`,
/// - band-limiting low-pass `H_l = ω₂² / (s² + s ω₂/Q₂ + ω₂²)`,
/// - acceleration–velocity transition `H_t = (1 + s/ω₃) / (1 + s/(Q₄ω₄) + s²/ω₄²)`,
/// - upward step `H_s = (1 + s/(Q₅ω₅) + s²/ω₅²) / (1 + s/(Q₆ω₆) + s²/ω₆²) · (ω₅/ω₆)²`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WeightingParams {
    /// High-pass corner `f₁` (Hz).
    pub f1: f64,
    /// High-pass quality factor `Q₁` (1/√2).
    pub q1: f64,
    /// Low-pass corner `f₂` (Hz).
    pub f2: f64,
    /// Low-pass quality factor `Q₂` (1/√2).
    pub q2: f64,
    /// Transition numerator frequency `f₃` (Hz), `None` for ∞.
    pub f3: Option<f64>,
    /// Transition denominator frequency `f₄` (Hz).
    pub f4: f64,
    /// Transition quality factor `Q₄`.
    pub q4: f64,
    /// Upward step `(f₅, Q₅, f₆, Q₆)` (Hz, –, Hz, –), `None` when absent.
    pub step: Option<(f64, f64, f64, f64)>,
}

impl Weighting {
    /// Every weighting of this crate.
    pub const ALL: [Self; 3] = [Self::Wk, Self::Wd, Self::Wf];
    /// The command-line names.
    pub const NAMES: [&'static str; 3] = ["wk", "wd", "wf"];

    /// The transfer-function parameters of ISO 2631-1:1997 Table A.1 (as printed there,
    /// with `Q₁ = Q₂ = 1/√2`, the exact value the table rounds to 0.71; ISO 8041:2005 Table
    /// B.1 states the same values).
    pub fn params(self) -> WeightingParams {
        let band = |f1, f2| (f1, FRAC_1_SQRT_2, f2, FRAC_1_SQRT_2);
        let (f1, q1, f2, q2) = match self {
            Self::Wk | Self::Wd => band(0.4, 100.0),
            Self::Wf => band(0.08, 0.63),
        };
        match self {
            Self::Wk => WeightingParams {
                f1,
                q1,
                f2,
                q2,
                f3: Some(12.5),
                f4: 12.5,
                q4: 0.63,
                step: Some((2.37, 0.91, 3.35, 0.91)),
            },
            Self::Wd => WeightingParams { f1, q1, f2, q2, f3: Some(2.0), f4: 2.0, q4: 0.63, step: None },
            Self::Wf => WeightingParams {
                f1,
                q1,
                f2,
                q2,
                f3: None,
                f4: 0.25,
                q4: 0.86,
                step: Some((0.0625, 0.80, 0.1, 0.80)),
            },
        }
    }

    /// `|H(j2πf)|` (dimensionless) of the analogue transfer function at `f` (Hz).
    pub fn magnitude(self, f: f64) -> f64 {
        let omega = 2.0 * PI * f;
        self.params().sections().iter().map(|s| s.magnitude(omega)).product()
    }
}

impl fmt::Display for Weighting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let i = Self::ALL.iter().position(|w| w == self).unwrap_or(0);
        f.write_str(Self::NAMES[i])
    }
}

impl FromStr for Weighting {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        Self::NAMES.iter().position(|n| n.eq_ignore_ascii_case(s.trim())).map(|i| Self::ALL[i]).ok_or_else(
            || Error::invalid("weighting", s, format!("must be one of {}", Self::NAMES.join(", "))),
        )
    }
}

/// A second-order s-domain factor `(b₂s² + b₁s + b₀) / (a₂s² + a₁s + a₀)` and the angular
/// frequency (rad/s) at which its bilinear transform is prewarped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Section {
    /// `[b₂, b₁, b₀]`.
    pub num: [f64; 3],
    /// `[a₂, a₁, a₀]`.
    pub den: [f64; 3],
    /// Prewarping frequency (rad/s).
    pub warp: f64,
}

/// `|c₂(jω)² + c₁(jω) + c₀|`.
fn poly_magnitude(c: [f64; 3], omega: f64) -> f64 {
    (c[2] - c[0] * omega * omega).hypot(c[1] * omega)
}

impl Section {
    fn magnitude(&self, omega: f64) -> f64 {
        poly_magnitude(self.num, omega) / poly_magnitude(self.den, omega)
    }
}

impl WeightingParams {
    /// The factors `H_h, H_l, H_t[, H_s]`, each prewarped at its own (denominator) frequency.
    pub(crate) fn sections(&self) -> Vec<Section> {
        let w = |f: f64| 2.0 * PI * f;
        let (w1, w2, w4) = (w(self.f1), w(self.f2), w(self.f4));
        let mut out = vec![
            Section { num: [1.0, 0.0, 0.0], den: [1.0, w1 / self.q1, w1 * w1], warp: w1 },
            Section { num: [0.0, 0.0, w2 * w2], den: [1.0, w2 / self.q2, w2 * w2], warp: w2 },
            Section {
                num: [0.0, self.f3.map_or(0.0, |f3| 1.0 / w(f3)), 1.0],
                den: [1.0 / (w4 * w4), 1.0 / (self.q4 * w4), 1.0],
                warp: w4,
            },
        ];
        if let Some((f5, q5, f6, q6)) = self.step {
            let (w5, w6) = (w(f5), w(f6));
            let gain = (w5 / w6).powi(2);
            out.push(Section {
                num: [gain / (w5 * w5), gain / (q5 * w5), gain],
                den: [1.0 / (w6 * w6), 1.0 / (q6 * w6), 1.0],
                warp: w6,
            });
        }
        out
    }

    /// The highest section frequency (Hz), which bounds the sample interval.
    pub(crate) fn highest_frequency(&self) -> f64 {
        let step = self.step.map_or(0.0, |(f5, _, f6, _)| f5.max(f6));
        [self.f1, self.f2, self.f3.unwrap_or(0.0), self.f4, step].into_iter().fold(0.0, f64::max)
    }
}
