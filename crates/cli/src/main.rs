//! `mrdamp`: model and control MR dampers in vehicle suspensions from the command line.
#![warn(missing_docs)]

#[macro_use]
mod output;
mod cmd;
mod error;

use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser};

use crate::error::CliError;

/// Model and control magnetorheological dampers in vehicle suspensions.
#[derive(Debug, Parser)]
#[command(name = "mrdamp", version, about)]
struct Cli {
    #[command(subcommand)]
    command: cmd::Command,
}

fn main() -> ExitCode {
    output::install_signal_cleanup();
    // Negative numbers are values (`--dt -1` must reach validation), in every subcommand.
    fn allow_negative(c: clap::Command) -> clap::Command {
        c.allow_negative_numbers(true).mut_subcommands(allow_negative)
    }
    let parsed = allow_negative(Cli::command()).try_get_matches().and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(c) => c,
        Err(e) => return error::clap_exit(e),
    };
    match cmd::dispatch(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Usage(msg)) => {
            note!("error: {}", error::human(&msg));
            ExitCode::from(2)
        }
        // A closed pipe (`mrdamp damper … | head`) is the reader's choice, not a failure.
        Err(CliError::Other(e))
            if e.downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe) =>
        {
            ExitCode::SUCCESS
        }
        Err(CliError::Other(e)) => {
            note!("error: {}", error::human(&format!("{e:#}")));
            ExitCode::from(1)
        }
    }
}
