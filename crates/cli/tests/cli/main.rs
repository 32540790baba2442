//! The command-line contract of the built `mrdamp` binary, one test binary for every CLI
//! suite (one module per topic; the shared helpers in `common`): linking one binary instead of
//! fifteen keeps `cargo test` fast, and the helpers exist once.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // test helpers outside #[test] functions

mod common;

mod broken_pipe;
mod car_cli;
mod contract_hostile_settings;
mod contract_inputs;
mod contract_meaning;
mod contract_no_input_lost;
mod contract_outputs;
mod contract_readers_bounded;
mod controller_params_cli;
mod data_quality_chebyshev;
mod data_quality_networks;
mod determinism;
mod fault_cli;
mod identify_cli;
mod identify_warnings;
mod installed;
mod plot_cli;
mod readers_policy;
mod readers_proptest;
mod readme;
mod road_comfort_cli;
mod scenario_file_cli;
mod simulate_stream;
mod smc_flags_cli;
mod sweep_cli;
mod sweep_journal;
