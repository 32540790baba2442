//! The one policy for the text of a user's file, shared by every reader (CSV records and
//! profiles, JSON parameter, vehicle, network and scenario files): a UTF-8 byte-order mark
//! is accepted and dropped, and file content quoted in a message is escaped ([`shown`]) so
//! that control characters never reach a terminal raw.

use std::path::Path;

use crate::Error;

/// `text` without a leading UTF-8 byte-order mark (written by some spreadsheet programs).
pub fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// The error of a user's file `path` that could not be read, by whose doing: a path that
/// names no readable file (absent, a directory, no permission) or text that is not UTF-8 is
/// the user's input ([`Error::Data`]); any other failure (an I/O error of the device or file
/// system) is [`Error::Io`]. Both say `PATH: cannot read: …`.
pub fn read_failure(path: &str, e: &std::io::Error) -> Error {
    use std::io::ErrorKind as K;
    let message = format!("cannot read: {e}");
    match e.kind() {
        K::NotFound | K::PermissionDenied | K::IsADirectory | K::InvalidData | K::InvalidInput => {
            Error::data(path, message)
        }
        _ => Error::Io { path: path.to_string(), message },
    }
}

/// The text of the file at `path`, a byte-order mark dropped ([`strip_bom`]).
///
/// # Errors
/// As [`read_failure`] when it cannot be read or is not UTF-8.
pub fn read_text(path: &Path) -> Result<String, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| read_failure(&path.display().to_string(), &e))?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

/// The most characters of a user's text [`shown`] quotes.
pub const SHOWN_CHARS: usize = 120;

/// `text` (a cell, a header: content of a user's file) fit to quote in a one-line message:
/// control characters (but tab) escaped as `\u{1b}`, `\n`, …, and a text of more than
/// [`SHOWN_CHARS`] characters cut there, with its length (`…` (1436 characters)).
pub fn shown(text: &str) -> String {
    let mut out = String::with_capacity(text.len().min(4 * SHOWN_CHARS));
    for c in text.chars().take(SHOWN_CHARS) {
        if c.is_control() && c != '\t' {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    let count = text.chars().count();
    if count > SHOWN_CHARS {
        out.push_str(&format!("… ({count} characters)"));
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn boms_are_dropped_and_control_characters_escaped() {
        assert_eq!(strip_bom("\u{feff}{}"), "{}");
        assert_eq!(strip_bom("{}"), "{}");
        assert_eq!(shown("x\u{1b}[2J\ty\r"), "x\\u{1b}[2J\ty\\r");
        let long = "a,".repeat(700);
        assert_eq!(shown(&long), format!("{}… (1400 characters)", &long[..SHOWN_CHARS]));
        assert_eq!(shown(&long[..SHOWN_CHARS]), long[..SHOWN_CHARS]);
        let e = read_text(Path::new("/nonexistent/mrdamp.json")).unwrap_err().to_string();
        assert!(e.starts_with("/nonexistent/mrdamp.json: cannot read"), "{e}");
    }
}
