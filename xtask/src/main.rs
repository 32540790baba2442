//! `cargo xtask reproduce-tables [--check]`.

use anyhow::{Result, bail};

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = xtask::root();
    match args.first().map(String::as_str) {
        Some("reproduce-tables") => {
            let check = match args.get(1).map(String::as_str) {
                None => false,
                Some("--check") => true,
                Some(other) => bail!("reproduce-tables: unknown argument `{other}` (expected --check)"),
            };
            let arts = xtask::artifacts()?;
            if check {
                xtask::check(&root, &arts)?;
                eprintln!("fixtures/reproduced and docs/reproduction.md are up to date");
            } else {
                xtask::write(&root, &arts)?;
                eprintln!("wrote {} fixtures and docs/reproduction.md", arts.len());
            }
            Ok(())
        }
        _ => bail!("usage: cargo xtask reproduce-tables [--check]"),
    }
}
