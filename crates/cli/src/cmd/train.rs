//! `mrdamp train`: train a NARX network (thesis §5.4–5.5) on a CSV record.

use std::path::PathBuf;

use mrdamp_experiments::networks::NetworksConfig;
use mrdamp_nn::{NarxSpec, NetworkKind};

use indicatif::{ProgressBar, ProgressStyle};
use mrdamp_nn::TrainProgress;

use super::record_args::RecordArgs;
use crate::error::CliError;
use crate::output::OutFile;

/// Arguments of `mrdamp train`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Network kind.
    #[arg(long, value_enum)]
    pub model: NetworkKind,
    /// The training record; its `data_quality` goes into the network's provenance.
    #[command(flatten)]
    pub record: RecordArgs,
    /// Seed of the weight initialisation.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Cap on LM iterations per training stage (default: the shipped networks' settings,
    /// FNN 60; RNN 60 series-parallel then 30, 40, 60, 100 closed-loop), within [1, 10000].
    #[arg(long)]
    pub iterations: Option<usize>,
    /// Output network file (JSON with provenance).
    #[arg(long)]
    pub out: PathBuf,
}

const FLAGS: &[&str] = &["model", "data", "columns", "units", "seed", "iterations", "out"];

/// Runs `mrdamp train`.
pub fn run(a: Args) -> Result<(), CliError> {
    let core = |e| CliError::from_core(e, FLAGS);
    let out = OutFile::check("--out", &a.out)?;
    let cols = a.record.column_names()?;
    let kind = a.model;
    let spec = NarxSpec::thesis(kind);
    let dt = spec.dt;
    let (rec, quality, scored) = a.record.read_resampled(dt, FLAGS)?;
    refuse_constant_voltage(&a.record.data, &rec)?;
    let base = NetworksConfig::standard(a.seed);
    let mut cfg = if kind.feedback() == mrdamp_nn::Feedback::Parallel { base.rnn } else { base.fnn };
    if let Some(n) = a.iterations {
        if !(1..=10_000).contains(&n) {
            return Err(CliError::usage("--iterations", n, "must be within [1, 10000]"));
        }
        cfg.series_parallel_iterations = cfg.series_parallel_iterations.min(n);
        cfg.parallel_stages.iter_mut().for_each(|s| s.iterations = s.iterations.min(n));
    }
    let data =
        format!("{} ({:?} units, columns {})", a.record.data.display(), a.record.units, cols.join(","));
    let mut bar = StageBar::default();
    // A clean record passes no mask, so it trains to the same bytes as without one.
    let mask = scored.iter().any(|s| !s).then_some(&scored[..]);
    let mut net = mrdamp_nn::train_scored(spec, &rec, mask, &data, &cfg, &mut |p| bar.update(p))
        .map_err(|e| too_short(&a.record.data, dt, e))?;
    bar.finish();
    net.provenance.generated_by = format!("mrdamp train --model {}", kind.name());
    let scored_samples = scored.iter().skip(1).filter(|s| **s).count();
    let left_out = match (quality.saturated_excluded, quality.gap_samples > 0) {
        (true, true) => " (saturated and gap samples left out)",
        (true, false) => " (saturated samples left out)",
        (false, true) => " (gap samples left out)",
        (false, false) => "",
    };
    net.provenance.data_quality = Some(quality);
    let text = net.to_json().map_err(core)?;
    out.write(|w| w.write_all(text.as_bytes()))?;
    note!(
        "{}: trained {} iterations; training-record NRMSE one-step {:.4}, free-run {:.4} over {} of {} samples{}",
        a.out.display(),
        net.provenance.iterations,
        net.provenance.errors.get("train_one_step_nrmse").copied().unwrap_or(f64::NAN),
        net.provenance.errors.get("train_free_run_nrmse").copied().unwrap_or(f64::NAN),
        scored_samples,
        rec.len().saturating_sub(1),
        left_out,
    );
    Ok(())
}

/// Refuses a record with a constant voltage column (every network takes it; a constant one
/// has no standard deviation to normalise by), naming its value. A constant displacement or
/// force is refused by the reader, for every command.
fn refuse_constant_voltage(
    data: &std::path::Path,
    rec: &mrdamp_records::DamperRecord,
) -> Result<(), CliError> {
    let values = &rec.voltage;
    if let Some(&first) = values.first()
        && values.iter().all(|&v| v == first)
    {
        return Err(CliError::Usage(format!(
            "--data {}: the voltage column is constant ({first} V in all {} samples): a network cannot learn \
             from it; train on a record whose voltage varies (e.g. `mrdamp rig --record training`)",
            data.display(),
            values.len()
        )));
    }
    Ok(())
}

/// A training error, with the trainer's own minimum record length (beyond the reader's,
/// [`mrdamp_records::MIN_RECORD_SAMPLES`]) said of `--data`.
fn too_short(data: &std::path::Path, dt: f64, e: mrdamp_core::Error) -> CliError {
    match e {
        mrdamp_core::Error::InvalidParameter { field, value, expected }
            if field == "record.len" || field == "scored samples" =>
        {
            CliError::Usage(format!(
                "--data {}: {field} = {value} (resampled at the network's dt = {dt} s): {expected} to train a \
                 network",
                data.display()
            ))
        }
        other => CliError::from_core(other, FLAGS),
    }
}

/// One progress bar per training stage on stderr, with a log line per iteration (plain
/// lines when stderr is not a terminal).
#[derive(Default)]
struct StageBar {
    stage: String,
    bar: Option<ProgressBar>,
}

impl StageBar {
    fn update(&mut self, p: &TrainProgress<'_>) {
        if self.bar.is_none() || self.stage != p.stage {
            self.finish();
            let pb = ProgressBar::new(p.report.max_iterations as u64);
            if let Ok(style) =
                ProgressStyle::with_template("{prefix} [{elapsed_precise}] {bar:30} {pos}/{len} {msg}")
            {
                pb.set_style(style);
            }
            pb.set_prefix(p.stage.to_string());
            self.stage = p.stage.to_string();
            self.bar = Some(pb);
        }
        let Some(pb) = &self.bar else { return };
        let val = p.log.validation_mse.unwrap_or(f64::NAN);
        let line = format!(
            "{} it {:4} mse {:.4e} val {:.4e} mu {:.0e} {:.2} s",
            p.stage, p.log.iteration, p.log.train_mse, val, p.log.mu, p.log.seconds
        );
        if pb.is_hidden() {
            note!("{line}");
        } else {
            pb.println(&line);
        }
        pb.set_message(format!("mse {:.3e} val {:.3e}", p.log.train_mse, val));
        pb.inc(1);
    }

    fn finish(&mut self) {
        if let Some(pb) = self.bar.take() {
            pb.finish();
        }
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// `--help` states the iteration defaults `NetworksConfig::standard` really uses.
    #[test]
    fn help_states_the_real_iteration_defaults() {
        #[derive(clap::Parser)]
        struct Cli {
            #[command(flatten)]
            args: super::Args,
        }
        let help =
            Cli::command().render_long_help().to_string().split_whitespace().collect::<Vec<_>>().join(" ");
        let cfg = super::NetworksConfig::standard(1);
        let stages: Vec<String> = cfg.rnn.parallel_stages.iter().map(|s| s.iterations.to_string()).collect();
        let expected = format!(
            "FNN {}; RNN {} series-parallel then {} closed-loop",
            cfg.fnn.series_parallel_iterations,
            cfg.rnn.series_parallel_iterations,
            stages.join(", ")
        );
        assert!(help.contains(&expected), "help should say {expected:?}: {help}");
    }
}
