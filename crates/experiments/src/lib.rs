#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod chapter4;
pub mod controllers;
pub mod damper_test;
pub mod figures_ch67;
pub mod identification;
pub mod networks;
pub mod passive;
pub mod report_ch45;
pub mod report_ch67;
pub mod reproduce;
pub mod rig_figures;
pub mod scenario;
pub mod seat_study;
mod svg;
pub mod tables;
pub mod thesis;
pub mod tracking;
pub mod vehicle;
