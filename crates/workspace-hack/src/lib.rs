//! No code: see this crate's manifest. Depending on it gives a single package's build the
//! features of the whole workspace's, so the artifacts of `cargo test --workspace` are reused.
#![no_std]
