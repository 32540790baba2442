//! `mrdamp validate`: free-run and one-step errors of a network on a Table 5.2 set (with the
//! two-step force test for an inverse network) or on any CSV record.

use std::io::Write;
use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_experiments::networks::{
    NetworksConfig, ROOM_TEMPERATURE, Validation, damper_record, two_step, validate, validate_scored,
    validation_record,
};
use mrdamp_nn::{Direction, Narx};
use mrdamp_records::DataQuality;

use super::record_args::RecordArgs;
use crate::error::CliError;
use crate::output::{OutputFormat, print_json};

/// The `--format json` help.
const VALIDATE_JSON_HELP: &str = "`{\"nrmse\": f, \"one_step_nrmse\": f, \"samples\": n}` \
     (`samples`: the predictions scored; + `\"data_quality\"` on --data, `\"force_nrmse\"` for an \
     inverse network on --set)";

/// Arguments of `mrdamp validate`.
#[derive(Debug, clap::Args)]
// clap writes the flattened, optional record group's `--data` as required in the usage line.
#[command(override_usage = "mrdamp validate [OPTIONS] --network <NETWORK> <--set <SET>|--data <DATA>>")]
pub struct Args {
    /// Network file (JSON, as written by `mrdamp train` or `cargo xtask train-networks`).
    #[arg(long)]
    pub network: PathBuf,
    /// Table 5.2 validation set (1, 2 or 3), recorded on the virtual rig.
    #[arg(long, required_unless_present = "data", conflicts_with = "data")]
    pub set: Option<u8>,
    /// Any record instead of a set (`--data` and the flags of its columns).
    #[command(flatten)]
    pub record: Option<RecordArgs>,
    /// Rig surface temperature (°C) for --set, within [-40, 150].
    #[arg(long, default_value_t = ROOM_TEMPERATURE, allow_negative_numbers = true)]
    pub temperature: f64,
    /// Seed of the rig records for --set (set 3's voltage and the load-cell noise), as
    /// `cargo xtask train-networks --seed`.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output format.
    #[arg(
        long,
        default_value = "table",
        value_parser = OutputFormat::parser(VALIDATE_JSON_HELP, "A human-readable table")
    )]
    pub format: OutputFormat,
}

const FLAGS: &[&str] = &["network", "set", "data", "columns", "units", "temperature", "seed", "format"];

/// The JSON of `validate`: the errors, and the record's defects on `--data`.
#[derive(serde::Serialize)]
struct Report<'a> {
    #[serde(flatten)]
    validation: &'a Validation,
    #[serde(skip_serializing_if = "Option::is_none")]
    data_quality: Option<&'a DataQuality>,
}

/// Runs `mrdamp validate`.
///
/// On `--set` the record is the virtual rig's own simulation (no sensor defects by
/// construction): it is not assessed and every sample is scored. On `--data` the record is
/// assessed; saturated samples (unless `--keep-saturated`) and samples inside gaps of the time
/// stamps are left out of the NRMSEs.
pub fn run(a: Args) -> Result<(), CliError> {
    let core = |e| CliError::from_core(e, FLAGS);
    if !a.network.is_file() {
        return Err(CliError::usage(
            "--network",
            a.network.display(),
            "must be a readable network JSON file",
        ));
    }
    let net = Narx::load(&a.network).map_err(core)?;
    let (result, quality) = if let Some(set) = a.set {
        if !(1..=3).contains(&set) {
            return Err(CliError::usage("--set", set, "must be 1, 2 or 3 (Table 5.2)"));
        }
        let cfg = NetworksConfig::standard(a.seed);
        let (_, rec) = validation_record(&cfg, set, a.temperature).map_err(core)?;
        let mut v = validate(&net, &damper_record(&rec)).map_err(core)?;
        if net.spec.direction == Direction::Inverse {
            v.force_nrmse = Some(two_step(&cfg, &net, set, a.temperature).map_err(core)?.force_nrmse);
        }
        (v, None)
    } else if let Some(record) = &a.record {
        let (rec, quality, scored) = record.read_resampled(net.spec.dt, FLAGS)?;
        (validate_scored(&net, &rec, Some(&scored)).map_err(core)?, Some(quality))
    } else {
        return Err(CliError::usage("--set", "none", "give --set 1|2|3 or --data FILE.csv"));
    };
    match a.format {
        OutputFormat::Json => print_json(&Report { validation: &result, data_quality: quality.as_ref() }),
        OutputFormat::Table => print_table(&net, &result),
    }
}

fn print_table(net: &Narx, v: &Validation) -> Result<(), CliError> {
    let mut t = Table::new();
    t.set_header(vec!["network", "samples", "free-run NRMSE", "one-step NRMSE", "two-step force NRMSE"]);
    let f = v.force_nrmse.map(|f| format!("{f:.4}")).unwrap_or_else(|| "-".into());
    t.add_row(vec![
        net.spec.kind().to_string(),
        v.samples.to_string(),
        format!("{:.4}", v.nrmse),
        format!("{:.4}", v.one_step_nrmse),
        f,
    ]);
    writeln!(std::io::stdout().lock(), "{t}").map_err(CliError::stdout)?;
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::cmd::train;

    /// `mrdamp train` then `mrdamp validate --data` on a short rig record: the commands run
    /// end to end, write the network atomically, and reject bad flags with usage errors.
    #[test]
    fn train_then_validate_a_record() {
        let dir = std::env::temp_dir().join(format!("mrdamp-train-validate-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("rec.csv");
        let rig = mrdamp_rig::Rig::new(mrdamp_rig::RigConfig::default()).unwrap();
        // Set 3 has a varying voltage (a constant one cannot be z-score normalised).
        let rec = rig.run(&mrdamp_rig::Program::validation(3, 1).unwrap()).unwrap();
        std::fs::write(&csv, mrdamp_rig::to_csv(&rec).unwrap()).unwrap();
        let out = dir.join("net.json");
        let record = |columns: Option<&str>| RecordArgs {
            data: csv.clone(),
            units: mrdamp_records::Units::Si,
            columns: columns.map(String::from),
            keep_saturated: false,
        };
        let args = |model| train::Args {
            model,
            record: record(None),
            seed: 3,
            iterations: Some(2),
            out: out.clone(),
        };
        train::run(args(mrdamp_nn::NetworkKind::DirectFnn)).unwrap();
        let net = Narx::load(&out).unwrap();
        assert_eq!(net.provenance.seed, 3);
        assert_eq!(net.provenance.data_quality.as_ref().unwrap().saturated_samples, 0);
        let v = |format| Args {
            network: out.clone(),
            set: None,
            record: Some(record(None)),
            temperature: 20.0,
            seed: 1,
            format,
        };
        run(v(OutputFormat::Json)).unwrap();
        run(Args { set: Some(4), record: None, ..v(OutputFormat::Table) }).unwrap_err();
        let bad = train::run(train::Args {
            record: record(Some("t,x")),
            ..args(mrdamp_nn::NetworkKind::DirectRnn)
        });
        assert!(matches!(bad, Err(CliError::Usage(m)) if m.contains("--columns")));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
