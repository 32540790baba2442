//! Errors of the CLI: bad input (exit 2) and failures (exit 1).

use std::process::ExitCode;

use mrdamp_core::Error;

/// What went wrong in a subcommand.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: one line naming the flag or field, the value and the valid range.
    Usage(String),
    /// A failure that is not the user's input (I/O, divergence of a valid scenario, …).
    Other(anyhow::Error),
}

impl CliError {
    /// Bad input for `flag`.
    pub fn usage(flag: &str, value: impl std::fmt::Display, expected: impl std::fmt::Display) -> Self {
        Self::Usage(format!("{flag} = {value}: {expected}"))
    }

    /// A library error, with parameter names mapped to the flags in `flags` (`dt` → `--dt`).
    /// Invalid parameters and malformed data are the user's input: exit 2.
    pub fn from_core(e: Error, flags: &[&str]) -> Self {
        match e {
            Error::InvalidParameter { field, value, expected } => {
                let flag = field.replace('_', "-");
                let name = if flags.contains(&flag.as_str()) { format!("--{flag}") } else { field };
                Self::usage(&name, value, expected)
            }
            Error::Data { .. } => Self::Usage(e.to_string()),
            other => Self::Other(other.into()),
        }
    }
}

impl From<anyhow::Error> for CliError {
    fn from(e: anyhow::Error) -> Self {
        Self::Other(e)
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        Self::Other(e.into())
    }
}

/// Exits for a command-line parse error: help and version as clap prints them (exit 0);
/// anything else as one line (exit 2).
pub fn clap_exit(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            }
        }
        _ => {
            let text = e.render().to_string();
            let parts: Vec<&str> = text
                .lines()
                .map(str::trim)
                .filter(|l| {
                    !l.is_empty() && !l.starts_with("Usage:") && !l.starts_with("For more information")
                })
                .collect();
            let line = parts.join("; ");
            eprintln!("{}", if line.starts_with("error:") { line } else { format!("error: {line}") });
            ExitCode::from(2)
        }
    }
}
