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

    /// A file given by `flag` that could not be read (`e`): the user's input (exit 2) when
    /// the path names no readable file, an I/O failure (exit 1) otherwise
    /// ([`mrdamp_core::read_failure`]); both name the flag and the path.
    pub fn unreadable(flag: &str, path: &std::path::Path, e: &std::io::Error) -> Self {
        match mrdamp_core::read_failure(&path.display().to_string(), e) {
            Error::Io { .. } => {
                Self::Other(anyhow::anyhow!("{flag} {}: cannot be read: {e}", path.display()))
            }
            _ => Self::usage(flag, path.display(), format!("cannot be read: {e}")),
        }
    }

    /// `message` (naming the flag and file) for the error `e` of reading the user's file: an
    /// I/O failure ([`Error::Io`], exit 1) or bad input (exit 2).
    pub fn of_input(e: &Error, message: String) -> Self {
        if matches!(e, Error::Io { .. }) {
            Self::Other(anyhow::anyhow!(message))
        } else {
            Self::Usage(message)
        }
    }

    /// A failed write to standard output (I/O: exit 1, the stream named; a broken pipe is
    /// the reader's choice, exit 0, see `main`).
    pub fn stdout(e: std::io::Error) -> Self {
        Self::Other(anyhow::Error::from(e).context("writing standard output"))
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
            Error::Data { .. } | Error::Unstable { .. } => Self::Usage(e.to_string()),
            other => Self::Other(other.into()),
        }
    }

    /// A library error of a run driven by the user's `inputs` (their flags and values): a
    /// divergence is then the input's doing (exit 2), and says so with `advice` on what is
    /// stable; other errors as [`CliError::from_core`].
    pub fn diverged_on(e: Error, flags: &[&str], inputs: &str, advice: &str) -> Self {
        match e {
            Error::Diverged { time, state, value } => Self::Usage(format!(
                "{inputs}: the model diverged at t = {time} s (state `{state}` = {value:e}); {advice}"
            )),
            other => Self::from_core(other, flags),
        }
    }
}

/// A message made fit for one line of a terminal: numbers of more than 20 digits (more than any u64)
/// (`1e300` printed with `{}`) shortened to `1e300`-style scientific notation, control
/// characters (from a binary file's header, say) escaped, and any word (a value without
/// spaces) of more than twice [`mrdamp_core::SHOWN_CHARS`] characters cut to that many with
/// its length (its quotes and punctuation kept).
pub fn human(message: &str) -> String {
    let escaped = numbers_and_controls(message);
    let mut out = String::with_capacity(escaped.len().min(8 * mrdamp_core::SHOWN_CHARS));
    let mut rest = escaped.as_str();
    while !rest.is_empty() {
        let word_end = rest.find(char::is_whitespace).unwrap_or(rest.len());
        let (word, tail) = rest.split_at(word_end);
        let quoted = word.trim_start_matches(['`', '\'', '"', '(', '[']);
        let body = quoted.trim_end_matches([':', ',', ';', '`', '\'', '"', ')', ']']);
        let count = body.chars().count();
        if count > 2 * mrdamp_core::SHOWN_CHARS {
            out.push_str(&word[..word.len() - quoted.len()]);
            out.extend(body.chars().take(mrdamp_core::SHOWN_CHARS));
            out.push_str(&format!("… ({count} characters)"));
            out.push_str(&quoted[body.len()..]);
        } else {
            out.push_str(word);
        }
        let space_end = tail.find(|c: char| !c.is_whitespace()).unwrap_or(tail.len());
        out.push_str(&tail[..space_end]);
        rest = &tail[space_end..];
    }
    out
}

/// [`human`]'s numbers and control characters.
fn numbers_and_controls(message: &str) -> String {
    let chars: Vec<char> = message.chars().collect();
    let mut out = String::with_capacity(message.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_ascii_digit() && (i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_')) {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            let token: String = chars[start..i].iter().collect();
            let digits = token.chars().filter(char::is_ascii_digit).count();
            match token.parse::<f64>() {
                Ok(v) if digits > 20 => out.push_str(&format!("{v:e}")),
                _ => out.push_str(&token),
            }
            continue;
        }
        if c.is_control() && c != '\t' {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
        i += 1;
    }
    out
}

impl From<anyhow::Error> for CliError {
    fn from(e: anyhow::Error) -> Self {
        Self::Other(e)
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
            let printed = e.print().and_then(|()| std::io::Write::flush(&mut std::io::stdout()));
            match printed {
                Err(io) if io.kind() != std::io::ErrorKind::BrokenPipe => {
                    note!("error: writing standard output: {io}");
                    ExitCode::from(1)
                }
                _ if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => ExitCode::from(2),
                _ => ExitCode::SUCCESS,
            }
        }
        // A setting's own parser (`mrdamp_scenario::ScenarioPatch`) says `--flag = value: …`
        // already: that line alone.
        ErrorKind::ValueValidation
            if std::error::Error::source(&e).is_some_and(|s| s.to_string().starts_with("--")) =>
        {
            let source = std::error::Error::source(&e).map(ToString::to_string).unwrap_or_default();
            let _ = std::io::Write::write_fmt(
                &mut std::io::stderr().lock(),
                format_args!("error: {}\n", human(&source)),
            );
            ExitCode::from(2)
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
            let line = human(&parts.join("; "));
            let line = if line.starts_with("error:") { line } else { format!("error: {line}") };
            // Never a panic on an unwritable stderr (`2>/dev/full`).
            let _ = std::io::Write::write_fmt(&mut std::io::stderr().lock(), format_args!("{line}\n"));
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::human;

    #[test]
    fn long_numbers_shrink_and_control_characters_are_escaped() {
        let huge = format!("--speed = {}: must be <= 100", 1e300);
        assert_eq!(human(&huge), "--speed = 1e300: must be <= 100");
        assert_eq!(human("x = 0.001 at row 12"), "x = 0.001 at row 12");
        assert_eq!(human("weights[3] = NaN"), "weights[3] = NaN");
        assert_eq!(human("header \u{1b}[2J\0"), "header \\u{1b}[2J\\u{0}");
        let long = "a".repeat(100_000);
        let shown = human(&format!("--plant = {long}: must be one of …"));
        assert!(
            shown.starts_with("--plant = aaa") && shown.ends_with("… (100000 characters): must be one of …")
        );
        assert!(shown.len() < 200, "{shown}");
    }
}
