//! `mrdamp sweep GRID.toml --out results.jsonl`: every run of a grid over the scenario's
//! fields ([`mrdamp_scenario::SweepGrid`]), on a rayon pool, one JSON line per run in grid order
//! (so the file is the same bytes for any thread count), and a summary table. The results
//! file is a journal ([`results`]): locked while a sweep writes it, and resumed by the next.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use mrdamp_scenario::{ExpandOptions, GridRun, SweepGrid, expand, run_in_order};

use crate::error::CliError;
use crate::output::OutFile;
use mrdamp_scenario::shipped::{DEFAULT_INVERSE, NETWORKS, ShippedNetwork};

mod inputs;
mod results;
mod summary;

/// Arguments of `mrdamp sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The grid (TOML): `[base]`, any scenario fields as in `mrdamp simulate --format json`'s
    /// `scenario` (plant, road, suspension are required there or in the grid), and `[grid]`,
    /// a list or a range `{start, step, stop|through}` for any field by its path
    /// (`suspension`, `road.speed`, `sliding_mode.lambda`, `seeds` for the road's seed), the
    /// first varying slowest.
    pub grid: PathBuf,
    /// The results: one JSON line per run (`index`, `scenario`, `inputs` for a run that reads
    /// files, `metrics`, or `error` for a run that failed), in grid order. An existing file
    /// of the same grid is resumed: its runs are kept, except those whose input file (a
    /// `csv:` road, a network file) has changed since, which are run again, and a torn last
    /// line is redone. A file of another grid, or not a sweep's results, is refused
    /// untouched, and so is one another sweep is writing.
    #[arg(long)]
    pub out: PathBuf,
    /// Worker threads, within [1, 256] (default: one per core). The output does not depend
    /// on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Show progress on stderr even when it is not a terminal (plain lines, one a second);
    /// on a terminal it is always shown.
    #[arg(long)]
    pub progress: bool,
    /// The metrics whose RMS the summary shows (repeatable; default: the plant's body or
    /// seat acceleration, working space and tyre load where it has them).
    #[arg(long = "metric")]
    pub metrics: Vec<String>,
}

/// The sweep's view of the networks the binary ships: each by its name, the default one for
/// a run that needs a network and names none.
fn network_options() -> ExpandOptions {
    ExpandOptions {
        networks: NETWORKS.iter().map(ShippedNetwork::source).collect(),
        default_network: ShippedNetwork::named(DEFAULT_INVERSE).map(|n| n.source()),
    }
}

/// Reads and expands the grid file: every error exits 2 naming the grid key.
fn load_grid(path: &std::path::Path) -> Result<(SweepGrid, Vec<GridRun>), CliError> {
    let shown = path.display();
    crate::output::reads("GRID", path)?;
    let text = std::fs::read_to_string(path).map_err(|e| CliError::unreadable("GRID", path, &e))?;
    let grid: SweepGrid = toml::from_str(mrdamp_core::strip_bom(&text)).map_err(|e| {
        let message: Vec<String> = e.to_string().split_whitespace().map(String::from).collect();
        CliError::Usage(format!("{shown}: {}", message.join(" ")))
    })?;
    let runs = expand(&grid, &network_options()).map_err(|e| match e {
        mrdamp_core::Error::InvalidParameter { field, value, expected } => {
            CliError::Usage(format!("{shown}: {field} = {value}: {expected}"))
        }
        other => CliError::Usage(format!("{shown}: {other}")),
    })?;
    Ok((grid, runs))
}

/// The most worker threads a sweep starts (each holds a run's state; beyond the cores they
/// only share them).
const MAX_THREADS: usize = 256;

/// Runs `mrdamp sweep`.
pub fn run(a: Args) -> Result<(), CliError> {
    let out = OutFile::check("--out", &a.out)?;
    let threads = match a.threads {
        Some(n) if !(1..=MAX_THREADS).contains(&n) => {
            return Err(CliError::usage("--threads", n, format!("must be within [1, {MAX_THREADS}]")));
        }
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, usize::from),
    };
    let (grid, runs) = load_grid(&a.grid)?;
    for run in &runs {
        for (setting, path) in run.scenario.files_read() {
            crate::output::reads(&format!("{} ({setting})", a.grid.display()), path)?;
        }
    }
    let lines = results::Prefix::all(&runs, &a.grid)?;
    // Locked before it is read: no other sweep writes it until this one ends.
    let mut journal = out.journal()?;
    let existing = results::Existing::read(&journal.read()?, &a.out, &lines)?;
    inputs::note_changed(&existing.stale, &runs);
    let pending: Vec<usize> = (0..runs.len()).filter(|i| !existing.kept.contains_key(i)).collect();
    let mut progress = Progress::new(runs.len(), existing.kept.len(), a.progress);
    // Each run streams into nothing but its metrics: a sweep's memory does not grow with the
    // runs' duration.
    let one = |i: usize| {
        results::line(&lines[i], mrdamp_scenario::run_streaming(&runs[i].scenario, &mut mrdamp_sim::Discard))
    };

    // Runs missing before the last kept one (lines deleted, or dropped for a changed input):
    // run them, then rewrite the file whole (staged and renamed, so an interruption leaves
    // the old file).
    let last_kept = existing.kept.keys().next_back().copied();
    let (holes, tail): (Vec<usize>, Vec<usize>) =
        pending.iter().partition(|&&i| last_kept.is_some_and(|last| i < last));
    let mut texts = existing.kept.clone();
    if !holes.is_empty() || !existing.appendable {
        run_in_order(
            holes.len(),
            threads,
            |k| one(holes[k]),
            |k, line| -> Result<(), Failed> {
                texts.insert(holes[k], line);
                progress.tick();
                Ok(())
            },
        )
        .map_err(|Failed(e)| e)?;
        journal.replace(|w| texts.values().try_for_each(|line| w.write_all(line.as_bytes())))?;
    } else {
        journal.keep(existing.valid_len);
    }
    run_in_order(
        tail.len(),
        threads,
        |k| one(tail[k]),
        |k, line| -> Result<(), Failed> {
            journal.write_line(&line).map_err(Failed)?;
            texts.insert(tail[k], line);
            progress.tick();
            Ok(())
        },
    )
    .map_err(|Failed(e)| e)?;
    journal.finish()?;
    progress.finish();
    summary::print(&grid, &runs, &texts, pending.len(), &a.metrics)
}

/// Why a sweep stopped: the results file could not be written, or the pool not started.
struct Failed(CliError);

impl From<mrdamp_core::Error> for Failed {
    fn from(e: mrdamp_core::Error) -> Self {
        Self(CliError::Other(e.into()))
    }
}

/// Progress on stderr: a bar on a terminal, plain lines (when asked) elsewhere.
struct Progress {
    bar: Option<ProgressBar>,
    plain: bool,
    total: usize,
    done: usize,
    skipped: usize,
    start: Instant,
    last_line: Instant,
}

impl Progress {
    fn new(total: usize, skipped: usize, asked: bool) -> Self {
        let terminal = std::io::stderr().is_terminal();
        let bar = terminal.then(|| {
            let pb = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            if let Ok(style) = ProgressStyle::with_template(
                "sweep [{elapsed_precise}] {bar:30} {pos}/{len} runs, {per_sec}, ETA {eta}",
            ) {
                pb.set_style(style);
            }
            pb.set_position(skipped as u64);
            pb.reset_eta();
            pb
        });
        if skipped > 0 && (terminal || asked) {
            note!("sweep: {skipped} of {total} runs already in the results file");
        }
        let now = Instant::now();
        Self { bar, plain: asked && !terminal, total, done: 0, skipped, start: now, last_line: now }
    }

    fn tick(&mut self) {
        self.done += 1;
        if let Some(pb) = &self.bar {
            pb.inc(1);
        } else if self.plain && (self.last_line.elapsed().as_secs_f64() >= 1.0 || self.count() == self.total)
        {
            self.last_line = Instant::now();
            let seconds = self.start.elapsed().as_secs_f64();
            let rate = self.done as f64 / seconds.max(1e-9);
            let eta = (self.total - self.count()) as f64 / rate.max(1e-9);
            note!("sweep: {}/{} runs, {rate:.1} runs/s, ETA {eta:.0} s", self.count(), self.total);
        }
    }

    fn count(&self) -> usize {
        self.skipped + self.done
    }

    fn finish(&self) {
        if let Some(pb) = &self.bar {
            pb.finish_and_clear();
        }
        if self.bar.is_some() || self.plain {
            let seconds = self.start.elapsed().as_secs_f64();
            note!("sweep: {} runs in {seconds:.1} s ({} kept)", self.done, self.skipped);
        }
    }
}
