#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod chebyshev;
pub mod damper_test;
pub mod identification;
pub mod networks;
pub mod passive;
pub mod seat;
pub mod thesis;
pub mod tracking;
pub mod vehicle;
