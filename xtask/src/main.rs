//! `cargo xtask reproduce-tables [--check]`, `train-networks`, `fmu`.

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
        Some("train-networks") => train_networks(&root, &args[1..]),
        Some("fmu") => {
            for path in xtask::fmu::build(&root)? {
                eprintln!("wrote {}", path.display());
            }
            Ok(())
        }
        _ => bail!("usage: cargo xtask reproduce-tables [--check] | train-networks [--seed N] | fmu"),
    }
}

/// `cargo xtask train-networks [--seed N]`: trains every shipped network and writes
/// `fixtures/networks/` (see `mrdamp_report::network_artifacts::artifacts`).
fn train_networks(root: &std::path::Path, args: &[String]) -> Result<()> {
    use mrdamp_experiments::networks::NetworksConfig;
    use mrdamp_report::network_artifacts::artifacts;
    let seed = match args {
        [] => 1,
        [flag, n] if flag == "--seed" => {
            n.parse().map_err(|_| anyhow::anyhow!("--seed = {n}: must be an integer"))?
        }
        _ => bail!("train-networks: expected [--seed N], got {args:?}"),
    };
    let dyke = xtask::dyke_record(root);
    let cfg = NetworksConfig { progress: true, ..NetworksConfig::standard(seed) };
    let arts = artifacts(&cfg, dyke.exists().then_some(dyke.as_path()))?;
    for (rel, text) in &arts {
        let path = root.join(rel);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let tmp = path.with_extension("tmp");
        std::fs::write(&tmp, text)?;
        std::fs::rename(&tmp, &path)?;
    }
    eprintln!("wrote {} files under fixtures/networks", arts.len());
    Ok(())
}
