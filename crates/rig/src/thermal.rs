//! The temperature law of the rig's damper (thesis §5.6, Fig 5.17) and the trait through
//! which the rig applies it to a damper model.

use mrdamp_bouc_wen::{ModifiedBoucWen, ModifiedBoucWenParams};
use mrdamp_core::{Damper, DamperEval, DamperKinematics, Error, Result, ensure_positive, ensure_range};
use serde::{Deserialize, Serialize};

use crate::config::TEMPERATURE_RANGE;

/// How the damper's viscous and hysteretic coefficients scale with surface temperature `T`
/// (°C):
///
/// ```text
/// s(T) = s∞ + (1 − s∞)·exp(−(T − T_ref)/T_c)        s(T_ref) = 1
/// c0(T) = s(T)·c0,   c1(T) = s(T)·c1,   α(T) = s(T)·α   (both the a and b terms of eqs 4.4–4.6)
/// ```
///
/// Since c0, c1 and α scale together, ẏ of eq 4.2 is nearly unchanged and the force above the
/// preload scales by about `s(T)`. With the defaults `T_ref = 20 °C`, `s∞ = 0.83`,
/// `T_c = 22 °C`: s(0) ≈ 1.25, s(20) = 1, s(40) ≈ 0.90, s(60) ≈ 0.86 — force falls with
/// temperature, most between 0 and 40 °C (−28 %) and little beyond (−4 % from 40 to 60 °C),
/// the behaviour the thesis reports in Fig 5.17.
///
/// **This is a modelling assumption, not thesis data.** The thesis prints no numbers for
/// the temperature effect, only the qualitative statement above; the constants were chosen
/// (before any network was trained on them) so that the 0 °C damper is a quarter stronger
/// than at room temperature, a plausible effect of the carrier oil's viscosity, and so that
/// the law saturates above 40 °C. Outside 0–60 °C it is an extrapolation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TemperatureLaw {
    /// Reference temperature `T_ref` (°C) at which the damper has its nominal (Table 4.1)
    /// parameters. Default 20 °C.
    pub reference: f64,
    /// High-temperature limit `s∞` of the scale factor (dimensionless, within (0, 1]).
    /// Default 0.83.
    pub s_inf: f64,
    /// Temperature scale `T_c` (°C, > 0). Default 22 °C.
    pub t_c: f64,
}

impl Default for TemperatureLaw {
    fn default() -> Self {
        Self { reference: 20.0, s_inf: 0.83, t_c: 22.0 }
    }
}

impl TemperatureLaw {
    /// A law that leaves the damper unchanged at every temperature (`s ≡ 1`).
    pub fn none() -> Self {
        Self { s_inf: 1.0, ..Self::default() }
    }

    /// Checks `reference` within the rig's temperature range, `s_inf` within (0, 1] and
    /// `t_c` > 0.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the field (`temperature_law.s_inf`, …).
    pub fn validate(&self) -> Result<()> {
        let (lo, hi) = TEMPERATURE_RANGE;
        ensure_range("temperature_law.reference", self.reference, lo, hi, "°C")?;
        if !(self.s_inf.is_finite() && self.s_inf > 0.0 && self.s_inf <= 1.0) {
            return Err(Error::invalid("temperature_law.s_inf", self.s_inf, "must be within (0, 1]"));
        }
        ensure_positive("temperature_law.t_c", self.t_c, "°C")
    }

    /// The scale factor `s(T)` (dimensionless) at surface temperature `celsius` (°C).
    /// Positive, non-increasing, and 1 at the reference temperature.
    pub fn factor(&self, celsius: f64) -> f64 {
        self.s_inf + (1.0 - self.s_inf) * (-(celsius - self.reference) / self.t_c).exp()
    }

    /// The modified Bouc-Wen parameters at `celsius` (°C), given those at the reference
    /// temperature: `c0a, c0b, c1a, c1b, alpha_a, alpha_b` multiplied by [`Self::factor`].
    pub fn apply(&self, p: &ModifiedBoucWenParams, celsius: f64) -> ModifiedBoucWenParams {
        let s = self.factor(celsius);
        ModifiedBoucWenParams {
            c0a: s * p.c0a,
            c0b: s * p.c0b,
            c1a: s * p.c1a,
            c1b: s * p.c1b,
            alpha_a: s * p.alpha_a,
            alpha_b: s * p.alpha_b,
            ..*p
        }
    }
}

/// What the rig's generator settings record about its damper.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DamperInfo {
    /// Model name (e.g. `modified-bouc-wen`).
    pub model: String,
    /// Its parameters at the reference temperature, as JSON (`null` when not serialisable).
    pub parameters: serde_json::Value,
}

/// A damper model the rig can put at a surface temperature.
///
/// Implemented for [`ModifiedBoucWen`] (through [`TemperatureLaw::apply`]) and for
/// [`Isothermal`], which wraps any other [`Damper`] (a neural network, a Chebyshev surface)
/// whose behaviour does not depend on temperature. The state layout must not change with
/// temperature, so that a session can change temperature between samples.
pub trait ThermalDamper: Damper + Clone {
    /// The damper at `celsius` (°C), `self` being the damper at the law's reference
    /// temperature.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when the scaled parameters are invalid.
    fn at_temperature(&self, law: &TemperatureLaw, celsius: f64) -> Result<Self>;

    /// A description for the records' JSON sidecar.
    fn info(&self) -> DamperInfo {
        DamperInfo { model: std::any::type_name::<Self>().to_string(), parameters: serde_json::Value::Null }
    }
}

impl ThermalDamper for ModifiedBoucWen {
    fn at_temperature(&self, law: &TemperatureLaw, celsius: f64) -> Result<Self> {
        ModifiedBoucWen::new(law.apply(self.params(), celsius))
    }

    fn info(&self) -> DamperInfo {
        DamperInfo {
            model: "modified-bouc-wen".to_string(),
            parameters: serde_json::to_value(self.params()).unwrap_or(serde_json::Value::Null),
        }
    }
}

/// A damper whose behaviour does not depend on temperature: the rig records the configured
/// temperature but leaves the model unchanged.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Isothermal<D>(pub D);

impl<D: Damper + Clone> ThermalDamper for Isothermal<D> {
    fn at_temperature(&self, _: &TemperatureLaw, _: f64) -> Result<Self> {
        Ok(self.clone())
    }
}

impl<D: Damper> Damper for Isothermal<D> {
    type State = D::State;
    fn state_names(&self) -> &'static [&'static str] {
        self.0.state_names()
    }
    fn rest_state(&self, x: f64, v: f64) -> Self::State {
        self.0.rest_state(x, v)
    }
    #[inline]
    fn evaluate(&self, s: &Self::State, k: DamperKinematics, v: f64) -> DamperEval<Self::State> {
        self.0.evaluate(s, k, v)
    }
    fn static_force(&self, x: f64, v: f64) -> f64 {
        self.0.static_force(x, v)
    }
    fn max_rate(&self, max_speed: f64) -> f64 {
        self.0.max_rate(max_speed)
    }
    fn on_sample(&mut self, s: &mut Self::State, k: DamperKinematics, v: f64) {
        self.0.on_sample(s, k, v)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn factor_is_one_at_reference_and_decreasing() {
        let law = TemperatureLaw::default();
        law.validate().unwrap();
        assert!((law.factor(20.0) - 1.0).abs() < 1e-15);
        let mut prev = f64::INFINITY;
        for t in (-40..=150).map(f64::from) {
            let s = law.factor(t);
            assert!(s > 0.0 && s < prev, "s({t}) = {s} not below {prev}");
            prev = s;
        }
        // The design intent: most of the drop between 0 and 40 °C, little beyond.
        let drop_0_40 = law.factor(0.0) - law.factor(40.0);
        let drop_40_60 = law.factor(40.0) - law.factor(60.0);
        assert!(drop_0_40 > 5.0 * drop_40_60, "{drop_0_40} vs {drop_40_60}");
        assert_eq!(TemperatureLaw::none().factor(-30.0), 1.0);
    }

    #[test]
    fn apply_scales_only_c0_c1_alpha() {
        let p = ModifiedBoucWenParams::table_4_1();
        let q = TemperatureLaw::default().apply(&p, 0.0);
        let s = TemperatureLaw::default().factor(0.0);
        assert!((q.c0a / p.c0a - s).abs() < 1e-12 && (q.alpha_b / p.alpha_b - s).abs() < 1e-12);
        assert_eq!(
            (q.k0, q.k1, q.x0, q.gamma, q.beta, q.a, q.n, q.eta),
            (p.k0, p.k1, p.x0, p.gamma, p.beta, p.a, p.n, p.eta)
        );
    }

    #[test]
    fn bad_law_is_named() {
        let e = TemperatureLaw { s_inf: 1.5, ..Default::default() }.validate().unwrap_err();
        assert!(e.to_string().starts_with("temperature_law.s_inf = 1.5"), "{e}");
    }
}
