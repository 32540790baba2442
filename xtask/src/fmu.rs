//! `cargo xtask fmu`: builds the FMI 3.0 FMUs of `mrdamp-fmu` into `target/fmu/`.
//!
//! Each FMU is a zip of `modelDescription.xml` (generated from the model's variable table),
//! `binaries/x86_64-linux/<modelIdentifier>.so` (the one `cdylib` of `mrdamp-fmu`) and, for
//! the controller and the quarter car, `resources/inverse-rnn.json` (the shipped network).
//! The zip writer is the small one below (deflate by `flate2`, CRC by `crc32fast`, both
//! already in the dependency tree): fixed timestamps and entry order, so the same build gives
//! the same bytes.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};
use mrdamp_fmu::ModelKind;

/// The platform folder of the shared library inside an FMU (FMI 3.0 `<arch>-<os>`).
pub const PLATFORM: &str = "x86_64-linux";

/// The cargo target directory (`CARGO_TARGET_DIR`, else `<root>/target`).
pub fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from)
}

/// Builds the shared library and writes the three FMUs into `<target>/fmu/`; returns their paths.
pub fn build(root: &Path) -> Result<Vec<PathBuf>> {
    if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        bail!("cargo xtask fmu: only {PLATFORM} binaries are built (this host is another platform)");
    }
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    // With xtask in the same build, the features are the xtask's own, so the library the
    // xtask itself was built with is reused rather than rebuilt with another feature set.
    let status = Command::new(cargo)
        .args(["build", "--quiet", "-p", "xtask", "-p", "mrdamp-fmu", "--lib"])
        .current_dir(root)
        .status()
        .context("running cargo build -p mrdamp-fmu")?;
    if !status.success() {
        bail!("cargo build -p mrdamp-fmu failed");
    }
    let target = target_dir(root);
    let library = target.join("debug/libmrdamp_fmu.so");
    let binary = std::fs::read(&library).with_context(|| format!("reading {}", library.display()))?;
    let network_path = root.join("fixtures/networks/inverse-rnn.json");
    let network =
        std::fs::read(&network_path).with_context(|| format!("reading {}", network_path.display()))?;
    let out_dir = target.join("fmu");
    std::fs::create_dir_all(&out_dir)?;
    let mut written = Vec::new();
    for kind in ModelKind::ALL {
        let info = kind.info();
        let mut entries: Vec<(String, &[u8])> = Vec::new();
        let description = info.model_description();
        entries.push(("modelDescription.xml".into(), description.as_bytes()));
        entries.push((format!("binaries/{PLATFORM}/{}.so", info.identifier), &binary));
        if kind != ModelKind::Damper {
            entries.push(("resources/inverse-rnn.json".into(), &network));
        }
        let path = out_dir.join(format!("{}.fmu", info.name));
        let tmp = path.with_extension("fmu.tmp");
        std::fs::write(&tmp, zip(&entries)?)?;
        std::fs::rename(&tmp, &path)?;
        written.push(path);
    }
    Ok(written)
}

/// A zip archive of `entries` (name, contents), deflated, with the DOS time 1980-01-01 00:00.
pub fn zip(entries: &[(String, &[u8])]) -> Result<Vec<u8>> {
    const DOS_DATE: u16 = (1 << 5) | 1; // 1980-01-01
    let mut out = Vec::new();
    let mut central = Vec::new();
    for (name, data) in entries {
        let mut encoder = flate2::write::DeflateEncoder::new(Vec::new(), flate2::Compression::default());
        encoder.write_all(data)?;
        let packed = encoder.finish()?;
        let crc = crc32fast::hash(data);
        let offset = u32::try_from(out.len()).context("FMU larger than 4 GiB")?;
        let (size, packed_size) = (u32::try_from(data.len())?, u32::try_from(packed.len())?);
        let name_len = u16::try_from(name.len())?;
        let common = |v: &mut Vec<u8>| {
            v.extend_from_slice(&20u16.to_le_bytes()); // version needed: 2.0 (deflate)
            v.extend_from_slice(&0u16.to_le_bytes()); // flags
            v.extend_from_slice(&8u16.to_le_bytes()); // method: deflate
            v.extend_from_slice(&0u16.to_le_bytes()); // time
            v.extend_from_slice(&DOS_DATE.to_le_bytes());
            v.extend_from_slice(&crc.to_le_bytes());
            v.extend_from_slice(&packed_size.to_le_bytes());
            v.extend_from_slice(&size.to_le_bytes());
            v.extend_from_slice(&name_len.to_le_bytes());
            v.extend_from_slice(&0u16.to_le_bytes()); // extra length
        };
        out.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        common(&mut out);
        out.extend_from_slice(name.as_bytes());
        out.extend_from_slice(&packed);
        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&((3u16 << 8) | 20).to_le_bytes()); // made by: Unix, 2.0
        common(&mut central);
        central.extend_from_slice(&0u16.to_le_bytes()); // comment length
        central.extend_from_slice(&0u16.to_le_bytes()); // disk
        central.extend_from_slice(&0u16.to_le_bytes()); // internal attributes
        central.extend_from_slice(&(0o100_644u32 << 16).to_le_bytes()); // external: -rw-r--r--
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name.as_bytes());
    }
    let central_offset = u32::try_from(out.len())?;
    let central_size = u32::try_from(central.len())?;
    let count = u16::try_from(entries.len())?;
    out.extend_from_slice(&central);
    out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out.extend_from_slice(&count.to_le_bytes());
    out.extend_from_slice(&count.to_le_bytes());
    out.extend_from_slice(&central_size.to_le_bytes());
    out.extend_from_slice(&central_offset.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    Ok(out)
}
