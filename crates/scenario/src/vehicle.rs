//! Half- and full-car scenarios ([`PlantKind::HalfCar`], [`PlantKind::FullCar`]): the
//! vehicle in the scenario ([`CarSetup`]), the road under each wheel, the per-corner and
//! modal controllers' presets, and the run through the one controller stage
//! ([`crate::ControllerSpec::run`]).

use mrdamp_bouc_wen::{LinearViscous, ParametricDamper};
use mrdamp_core::{Error, VehicleDynamics, VehicleOutputs, WheelRoad};
use mrdamp_plants::{Car, FullCar, HalfCar, VehicleParams};
use mrdamp_road::{AnyRoad, Iso8608Road, RoadSpec, Side, SingleTrack, TwoTracks, wheelbase_delay};
use mrdamp_sim::{CORNER_COLUMNS, corner_column};
use mrdamp_system_control::{
    CornerProperties, Groundhook, GroundhookParams, Hybrid, HybridParams, ModalSkyhook, ModalSkyhookParams,
    Skyhook, SkyhookParams, SlidingMode, SlidingModeParams,
};
use serde::{Deserialize, Serialize};

use crate::{
    AnySystem, CarPresets, ControllerSpec, Corners, Hardware, PlantKind, RunSummary, Scenario, Sinks,
    SlidingModeSettings, Suspension, SystemKind, Target,
};

/// The vehicle of a half- or full-car scenario, listed in the scenario's JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarSetup {
    /// The vehicle's parameters ([`VehicleParams::SEDAN`], `fixtures/vehicles/sedan.json`, by
    /// default); the half car is one side of them ([`VehicleParams::half_car`]).
    pub params: VehicleParams,
    /// Forward speed (m/s) that sets the rear wheels' delay `(a + b)/speed` on a road that
    /// carries no speed of its own (band-limited, csv); `None` on the bump and the random
    /// road, which are driven at their own speed.
    pub speed: Option<f64>,
}

impl CarSetup {
    /// The default vehicle on `road`: the sedan, driven at [`RoadSpec::DEFAULT_SPEED`] (the
    /// speed that sets the rear wheels' delay) where the road has no speed of its own.
    pub fn new(road: &RoadSpec) -> Self {
        Self {
            params: VehicleParams::SEDAN,
            speed: road.speed().is_none().then_some(RoadSpec::DEFAULT_SPEED),
        }
    }

    /// The forward speed (m/s) on `road`: the road's own, or [`CarSetup::speed`].
    ///
    /// # Errors
    /// A speed given for a road that has its own, or none for one that has not.
    pub fn forward_speed(&self, road: &RoadSpec) -> Result<f64, Error> {
        match (road.speed(), self.speed) {
            (Some(s), None) => Ok(s),
            (None, Some(s)) => mrdamp_road::ensure_speed("vehicle.speed", s).map(|()| s),
            (Some(own), Some(s)) => Err(Error::invalid(
                "vehicle.speed",
                s,
                format!("must be null: the road is driven at its own speed {own} m/s"),
            )),
            (None, None) => Err(Error::invalid(
                "vehicle.speed",
                "null",
                "a forward speed > 0 (m/s) for the rear wheels' delay on a road without its own speed",
            )),
        }
    }
}

/// The road under the left and right wheel tracks, sampled at `dt` (s), before the rear
/// wheels' delay is applied (by [`SingleTrack`] and [`TwoTracks`]).
///
/// An ISO 8608 road has its own left and right tracks (identical or independent, as its
/// profile says); every other road description has one track, so both sides get the same
/// one (the half car uses the left). **This is the one place a road description becomes
/// per-track roads.**
///
/// # Errors
/// Those of [`RoadSpec::build`] and [`Iso8608Road::new`].
pub fn left_right_tracks(road: &RoadSpec, dt: f64) -> Result<(AnyRoad, AnyRoad), Error> {
    if let RoadSpec::Iso8608 { profile, seed, speed } = road {
        let iso = Iso8608Road::new(*profile, *seed)?;
        let wheel = |side| iso.wheel(side, *speed, 0.0).map(AnyRoad::Iso8608);
        return Ok((wheel(Side::Left)?, wheel(Side::Right)?));
    }
    let left = road.build(dt)?;
    Ok((left.clone(), left))
}

/// The error for a suspension that exists only on a vehicle with corners (`modal-skyhook+…`)
/// asked of the quarter car or the seat.
pub(crate) fn only_for_vehicles(s: Suspension) -> Error {
    Error::invalid("suspension", s, "modal-skyhook applies only to the half-car and full-car plants")
}

/// The rules between a plant and its controllers: `modal-skyhook+…` only on a car, and a car
/// keeps Table 6.2's sliding mode (its corners take the quarter-car presets scaled to each
/// corner, `SlidingModeParams::corner`: other settings would be ignored, so they are refused).
/// `sliding_mode_path` names the setting the sliding mode came from.
///
/// # Errors
/// [`Error::InvalidParameter`] naming `suspension` or `sliding_mode_path`.
pub(crate) fn check_plant_rules(
    plant: PlantKind,
    suspension: Suspension,
    sliding_mode: &SlidingModeSettings,
    sliding_mode_path: &str,
) -> Result<(), Error> {
    if !plant.is_car() {
        return match suspension {
            Suspension::ModalSkyhook(_) => Err(only_for_vehicles(suspension)),
            _ => Ok(()),
        };
    }
    if *sliding_mode != SlidingModeSettings::table_6_2() {
        return Err(Error::invalid(
            sliding_mode_path,
            plant.name(),
            "applies only to the quarter-car and seat plants; a car's sliding mode uses each corner's scaled preset",
        ));
    }
    Ok(())
}

/// Each corner of `car` as its controllers see it: the body's static share, the spring, the
/// wheel and the tyre.
pub fn corner_properties<const N: usize, const D: usize>(car: &Car<N, D>) -> [CornerProperties; N] {
    let (mass, k_s, m_w, k_t) =
        (car.corner_mass(), car.corner_stiffness(), car.wheel_mass(), car.tyre_stiffness());
    std::array::from_fn(|i| CornerProperties {
        mass: mass[i],
        stiffness: k_s[i],
        wheel_mass: m_w[i],
        tyre_stiffness: k_t[i],
    })
}

/// The preset system controller of `kind` for one corner (the quarter-car presets' rules at
/// the corner: `SkyhookParams::corner`, `GroundhookParams::corner`, `HybridParams::corner`,
/// `SlidingModeParams::corner`).
///
/// # Errors
/// When the corner's numbers give invalid gains.
pub fn corner_system(kind: SystemKind, corner: &CornerProperties) -> Result<AnySystem, Error> {
    Ok(match kind {
        SystemKind::Smc => AnySystem::Smc(SlidingMode::new(SlidingModeParams::corner(corner))?),
        SystemKind::Skyhook => AnySystem::Skyhook(Skyhook::new(SkyhookParams::corner(corner))?),
        SystemKind::Groundhook => AnySystem::Groundhook(Groundhook::new(GroundhookParams::corner(corner))?),
        SystemKind::Hybrid => AnySystem::Hybrid(Hybrid::new(HybridParams::corner(corner))?),
    })
}

/// The modal skyhook of `car` with the preset gains (`ModalSkyhookParams::preset`).
///
/// # Errors
/// Those of `ModalSkyhook::new`.
pub fn modal_skyhook<const N: usize, const D: usize>(car: &Car<N, D>) -> Result<ModalSkyhook<N>, Error> {
    let (m, i_pitch, i_roll) = car.body_inertia();
    let corners = car.corner_positions();
    ModalSkyhook::new(
        ModalSkyhookParams::preset(m, i_pitch, i_roll, &corners, &car.corner_stiffness()),
        corners,
    )
}

/// Runs a half- or full-car scenario with the MR damper `mr` at every corner (the
/// conventional dampers `c_s` of the vehicle's parameters for `passive`).
pub(crate) fn run_car(
    scenario: &Scenario,
    mr: ParametricDamper,
    sinks: Sinks<'_>,
) -> Result<RunSummary, Error> {
    let setup = scenario.vehicle.clone().unwrap_or_else(|| CarSetup::new(&scenario.road));
    setup.params.validate()?;
    scenario
        .controllers
        .check_plant(scenario.plant)
        .map_err(|e| crate::setting_names::under("controllers", e))?;
    let delay = wheelbase_delay(setup.params.wheelbase(), setup.forward_speed(&scenario.road)?)?;
    let (left, right) = left_right_tracks(&scenario.road, scenario.sim.dt)?;
    match scenario.plant {
        PlantKind::HalfCar => {
            let car = HalfCar::new(&setup.params.half_car())?;
            run_on(scenario, car, SingleTrack::new(left, delay)?, mr, sinks)
        }
        PlantKind::FullCar => {
            run_on(scenario, FullCar::new(&setup.params)?, TwoTracks::new(left, right, delay)?, mr, sinks)
        }
        other => Err(Error::invalid("plant", format!("{other:?}"), "half-car or full-car")),
    }
}

fn run_on<const N: usize, const D: usize, R: WheelRoad<N>>(
    scenario: &Scenario,
    car: Car<N, D>,
    road: R,
    mr: ParametricDamper,
    mut sinks: Sinks<'_>,
) -> Result<RunSummary, Error> {
    let mut names: Vec<String> = car.output_names().iter().map(|s| (*s).to_string()).collect();
    if scenario.suspension.uses_mr_damper() {
        for column in CORNER_COLUMNS {
            names.extend(car.corner_names().iter().map(|c| corner_column(column, c)));
        }
    }
    if !scenario.faults.is_empty() {
        names.push("fail_safe".into());
    }
    let mut sum = sinks.summarise(names, &["body_acceleration", "seat_acceleration"]);
    let corners = Corners { names: *car.corner_names(), car: Some(CarPresets::of(&car)?) };
    let passive = car.passive_damping().map(|c| LinearViscous { c });
    let hardware = Hardware { plant: car, road, mr: [mr; N], passive, corners };
    let report = ControllerSpec::of(scenario, Target::Vehicle).run(hardware, &scenario.sim, &mut sum)?;
    Ok(crate::summary_of(scenario, sum, None, report))
}

impl<const N: usize> CarPresets<N> {
    /// The presets of `car`: each corner's properties ([`corner_properties`]) and its modal
    /// skyhook ([`modal_skyhook`]).
    ///
    /// # Errors
    /// Those of [`modal_skyhook`].
    pub fn of<const D: usize>(car: &Car<N, D>) -> Result<Self, Error> {
        Ok(Self { properties: corner_properties(car), modal: modal_skyhook(car)? })
    }
}
