//! Example programs for mrdamp; see `README.md` beside this file. The library is empty: the
//! programs are the package's `[[example]]` targets.
#![doc = include_str!("README.md")]
