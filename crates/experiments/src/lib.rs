#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod chapter4;
pub mod damper_test;
pub mod identification;
pub mod networks;
pub mod passive;
pub mod reproduce;
pub mod rig_figures;
pub mod scenario;
pub mod thesis;
pub mod tracking;
