//! The subcommands. Each lives in its own module with `Args` and `run`; register new ones
//! here (a variant and a dispatch arm).

use clap::Subcommand;

use crate::error::CliError;

pub mod chebyshev;
pub mod comfort;
pub mod damper;
pub mod evaluate;
pub mod identify;
pub mod plot;
pub mod record_args;
pub mod reproduce;
pub mod rig;
pub mod road;
pub mod simulate;
pub mod sweep;
pub mod track;
pub mod train;
pub mod validate;

/// The subcommands of `mrdamp`.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Chebyshev restoring-force surfaces (thesis chapter 4): fit and validate.
    Chebyshev(chebyshev::Args),
    /// Simulate a quarter car, a seat, a half or a full car on a road with a suspension.
    Simulate(Box<simulate::Args>),
    /// Sweep a grid over the scenario's fields (rayon, resumable JSON lines, a summary table).
    Sweep(sweep::Args),
    /// Drive a damper model with x = A·sin(2πft) at a constant voltage.
    Damper(damper::Args),
    /// Fit a parametric damper model (modified Bouc-Wen, Bouc-Wen, Bingham) to a test record.
    Identify(identify::Args),
    /// Replay a parameter file's model over a test record and score it (NRMSE).
    Evaluate(evaluate::Args),
    /// Run every thesis study on the built-in defaults, print the tables, write the report.
    Reproduce(reproduce::Args),
    /// Generate a test record (Table 5.1 training, Table 5.2 validation) on the virtual rig.
    Rig(rig::Args),
    /// Force tracking (thesis §5.7.5, Fig 5.22): each damper controller on the virtual rig.
    Track(track::Args),
    /// An ISO 8608 road profile (n in cycles/m) as the t,x series seen at a speed.
    Road(road::Args),
    /// ISO 2631-1 comfort values (Wk/Wd/Wf a_w, VDV, MTVV, crest factor) of a CSV column.
    Comfort(comfort::Args),
    /// Plot any CSV file mrdamp writes: time series, PSDs or loops, as SVG or PNG.
    Plot(plot::Args),
    /// Train a NARX network (direct/inverse FNN/RNN, thesis §5.4–5.5) on a CSV record.
    Train(train::Args),
    /// Free-run and one-step errors of a network on a Table 5.2 set or a CSV record.
    Validate(validate::Args),
}

/// Runs a subcommand.
pub fn dispatch(command: Command) -> Result<(), CliError> {
    match command {
        Command::Chebyshev(a) => chebyshev::run(a),
        Command::Simulate(a) => simulate::run(*a),
        Command::Sweep(a) => sweep::run(a),
        Command::Damper(a) => damper::run(a),
        Command::Identify(a) => identify::run(a),
        Command::Evaluate(a) => evaluate::run(a),
        Command::Reproduce(a) => reproduce::run(a),
        Command::Rig(a) => rig::run(a),
        Command::Track(a) => track::run(a),
        Command::Road(a) => road::run(a),
        Command::Comfort(a) => comfort::run(a),
        Command::Plot(a) => plot::run(a),
        Command::Train(a) => train::run(a),
        Command::Validate(a) => validate::run(a),
    }
}
