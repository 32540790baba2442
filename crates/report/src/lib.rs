#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod artifact;
pub mod chebyshev;
pub mod chebyshev_plots;
pub mod comfort_study;
pub mod fault_study;
pub mod figures;
pub mod identify_plot;
pub mod network_artifacts;
pub mod network_figures;
pub mod networks;
pub mod png;
pub mod reproduce;
pub mod rig_figures;
pub mod road_bound;
pub mod seat;
pub mod seat_figures;
pub mod smc_sensitivity;
pub mod smc_sensitivity_plot;
pub mod sources;
mod svg;
pub mod tables;
pub mod tracking_plot;
pub mod user_plot;
pub mod vehicle;
pub mod vehicle_figures;
