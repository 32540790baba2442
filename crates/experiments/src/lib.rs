#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod chebyshev;
pub mod comfort_study;
pub mod damper_test;
pub mod fault_study;
pub mod identification;
pub mod networks;
pub mod passive;
pub mod random_road_bound;
pub mod seat;
pub mod smc_sensitivity;
pub mod thesis;
pub mod tracking;
pub mod tracking_ranking;
pub mod vehicle;
