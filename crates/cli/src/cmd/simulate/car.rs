//! The half- and full-car part of `mrdamp simulate`: `--vehicle-params`, the forward speed
//! on roads without their own, and the suspensions and flags that apply only to some plants.

use mrdamp_plants::VehicleParams;
use mrdamp_scenario::{PlantKind, Scenario, Suspension, road_speed};

use super::Args;
use crate::error::CliError;

/// True for the plants with corners (half and full car).
pub fn is_car(plant: PlantKind) -> bool {
    matches!(plant, PlantKind::HalfCar | PlantKind::FullCar)
}

/// Checks the flags against the plant and fills in the vehicle of a car scenario: its
/// parameters from `--vehicle-params` and, on a road without a speed of its own, the forward
/// speed from `--speed` (default `mrdamp_scenario::DEFAULT_SPEED`).
pub fn configure(
    a: &Args,
    plant: PlantKind,
    suspension: Suspension,
    scenario: &mut Scenario,
) -> Result<(), CliError> {
    if !is_car(plant) {
        if let Some(p) = &a.vehicle_params {
            return Err(CliError::usage(
                "--vehicle-params",
                p.display(),
                "applies only to --plant half-car|full-car",
            ));
        }
        if let Suspension::ModalSkyhook(_) = suspension {
            return Err(CliError::usage(
                "--suspension",
                suspension,
                "modal-skyhook applies only to --plant half-car|full-car",
            ));
        }
        return Ok(());
    }
    if scenario.sliding_mode != mrdamp_scenario::SlidingModeSettings::table_6_2() {
        // The cars' corners take the quarter-car presets scaled to each corner
        // (`SlidingModeParams::corner`), not these settings: refuse rather than ignore them.
        return Err(CliError::usage(
            "--smc-*",
            &a.plant,
            "applies only to --plant quarter-car|seat; a car's sliding mode uses each corner's scaled preset",
        ));
    }
    let Some(vehicle) = scenario.vehicle.as_mut() else { return Ok(()) };
    if let Some(p) = &a.vehicle_params {
        vehicle.params = VehicleParams::load(p)
            .map_err(|e| CliError::Usage(format!("--vehicle-params {}: {e}", p.display())))?;
    }
    if road_speed(&scenario.road).is_none()
        && let Some(speed) = a.speed
    {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(CliError::usage("--speed", speed, "must be finite and > 0 (m/s)"));
        }
        vehicle.speed = Some(speed);
    }
    Ok(())
}
