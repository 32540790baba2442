//! The one validator of a scenario: every part checked against its ranges and the rules
//! between parts, each error naming its field by its path in the scenario (`sim.dt`,
//! `seat.m_s`, `controllers.skyhook.c_sky`, `network`). Scenario files and sweep grids check
//! their scenarios with it, and what it passes is a [`ValidScenario`], the only form the run
//! entry points take ([`Runnable`]).

use std::borrow::Cow;
use std::ops::Deref;

use mrdamp_core::Error;
use mrdamp_plants::{QuarterCar, Seat};
use mrdamp_road::RoadSpec;

use crate::setting_names::under;
use crate::{Scenario, shipped};

/// A scenario that [`Scenario::validate`] has passed; read through `Deref`, unchanged
/// since (no `DerefMut`: a changed scenario is validated again).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(transparent)]
pub struct ValidScenario(Scenario);

impl Deref for ValidScenario {
    type Target = Scenario;
    fn deref(&self) -> &Scenario {
        &self.0
    }
}

impl ValidScenario {
    /// The scenario, to be changed (and validated again before it runs).
    pub fn into_inner(self) -> Scenario {
        self.0
    }

    /// `s` marked as valid without a check: for the tests of the engine's own checks.
    #[cfg(test)]
    pub(crate) fn unchecked(s: Scenario) -> ValidScenario {
        ValidScenario(s)
    }

    /// The same scenario one sample long (`sim.duration` = `sim.dt`), a dry run's: still
    /// valid, since a shorter drive passes every check a longer one does.
    pub(crate) fn one_sample(&self) -> ValidScenario {
        let mut s = self.0.clone();
        s.sim.duration = s.sim.dt;
        ValidScenario(s)
    }
}

/// What the run entry points ([`crate::run`], [`crate::run_streaming`]) take: a
/// [`ValidScenario`] as it is, or a [`Scenario`] they validate first, so that no scenario
/// reaches the engine unchecked.
pub trait Runnable {
    /// The scenario, validated.
    ///
    /// # Errors
    /// Those of [`Scenario::validate`].
    fn validated(&self) -> Result<Cow<'_, ValidScenario>, Error>;
}

impl Runnable for ValidScenario {
    fn validated(&self) -> Result<Cow<'_, ValidScenario>, Error> {
        Ok(Cow::Borrowed(self))
    }
}

impl<T: Runnable + ?Sized> Runnable for &T {
    fn validated(&self) -> Result<Cow<'_, ValidScenario>, Error> {
        (**self).validated()
    }
}

impl Runnable for Scenario {
    fn validated(&self) -> Result<Cow<'_, ValidScenario>, Error> {
        self.clone().validate().map(Cow::Owned)
    }
}

impl Scenario {
    /// The scenario, checked ([`Scenario::check`]) and marked as valid.
    ///
    /// # Errors
    /// Those of [`Scenario::check`].
    pub fn validate(self) -> Result<ValidScenario, Error> {
        self.check()?;
        Ok(ValidScenario(self))
    }

    /// Checks every part of the scenario: the engine settings, the plants' and the damper's
    /// parameters, the controllers' settings and the rules between them and the plant (a car
    /// keeps the presets it scales to each corner; `modal-skyhook+…` only on a car), the road
    /// and its drive, and the inverse network (read and checked at the run's `dt`).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field by its path, its value and
    /// its valid range; [`Error::Io`] when a file it names cannot be read.
    pub fn check(&self) -> Result<(), Error> {
        self.sim.validate().map_err(|e| under("sim", e))?;
        QuarterCar::new(self.quarter_car).map_err(|e| under("quarter_car", e))?;
        if let Some(seat) = self.seat {
            Seat::new(seat).map_err(|e| under("seat", e))?;
        }
        if let Some(d) = self.mr_damper {
            d.model().damper().map_err(|e| under("mr_damper", e))?;
        }
        self.sliding_mode.validate().map_err(|e| under("sliding_mode", e))?;
        self.controllers.validate().map_err(|e| under("controllers", e))?;
        self.check_plant()?;
        if let Some(v) = &self.vehicle {
            v.params.validate().map_err(|e| under("vehicle.params", e))?;
            v.forward_speed(&self.road)?;
        }
        self.check_road()?;
        if self.uses_network() {
            let source = self.network.clone().ok_or_else(|| {
                Error::invalid(
                    "network",
                    "(none)",
                    "an inverse network file (or `inverse-rnn (shipped)`) for …+inverse-rnn",
                )
            })?;
            shipped::checked_inverse("network", source, self.sim.dt)?;
        }
        Ok(())
    }

    /// The rules between the controllers and the plant.
    fn check_plant(&self) -> Result<(), Error> {
        self.controllers.check_plant(self.plant).map_err(|e| under("controllers", e))?;
        crate::vehicle::check_plant_rules(self.plant, self.suspension, &self.sliding_mode, "sliding_mode")
    }

    /// The road, built (a CSV profile read), and an ISO 8608 road's drive within one period.
    fn check_road(&self) -> Result<(), Error> {
        match &self.road {
            RoadSpec::Iso8608 { profile, speed, .. } => {
                crate::check_iso8608_drive(profile, *speed, self.sim.duration)
            }
            road => road.build(self.sim.dt).map(drop).map_err(|e| under("road", e)),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use mrdamp_plants::SeatParams;

    use crate::patch::named;
    use crate::{resolve, scenario_from_toml, scenario_to_toml};

    fn error_of(plant: &str, road: &str, suspension: &str, edit: impl Fn(&mut crate::Scenario)) -> String {
        let mut s = resolve(&named(plant, road, suspension)).unwrap();
        s.check().unwrap();
        edit(&mut s);
        s.validate().unwrap_err().to_string()
    }

    #[test]
    fn each_rule_names_its_field_by_path() {
        let e = error_of("full-car", "bump", "smc+cs", |s| s.sliding_mode.lambda = 3.0);
        assert!(e.starts_with("sliding_mode = full-car: applies only to the quarter-car and seat"), "{e}");
        let e = error_of("quarter-car", "bump", "skyhook+cs", |s| {
            s.suspension = "modal-skyhook+cs".parse().unwrap()
        });
        assert!(e.starts_with("suspension = modal-skyhook+cs"), "{e}");
        let e = error_of("seat", "bump", "passive", |s| {
            s.seat = Some(SeatParams { m_s: -1.0, ..SeatParams::section_7_2() })
        });
        assert!(e.starts_with("seat.m_s = -1"), "{e}");
        let e = error_of("quarter-car", "random", "skyhook+cs", |s| s.controllers.skyhook.c_sky = -1.0);
        assert!(e.starts_with("controllers.skyhook.c_sky = -1"), "{e}");
        let e = error_of("quarter-car", "bump", "smc+inverse-rnn", |s| s.sim.dt = 2e-3);
        assert!(e.starts_with("network = inverse-rnn (shipped): was trained at dt = 0.001 s"), "{e}");
    }

    #[test]
    fn a_scenario_file_is_held_to_the_same_rules() {
        let s = resolve(&named("full-car", "bump", "smc+cs")).unwrap();
        let text = scenario_to_toml(&s).unwrap().replace("lambda = ", "lambda = 1");
        let e = scenario_from_toml("s.toml", &text).unwrap_err().to_string();
        assert!(e.starts_with("s.toml: sliding_mode = full-car: applies only"), "{e}");
    }
}
