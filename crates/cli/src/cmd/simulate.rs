//! `mrdamp simulate`: one closed-loop run, its metrics, and optionally its time series.

use std::path::PathBuf;

use comfy_table::Table;
use mrdamp_road::{BumpParams, RoadSpec, SampledProfile};
use mrdamp_scenario::{self as scenario, MrDamper, PlantKind, Scenario, Suspension};
use mrdamp_sim::SimConfig;

use crate::error::CliError;
use crate::output::{OutFile, OutputFormat, print_json};

mod car;
mod smc_flags;

/// Arguments of `mrdamp simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The plant: quarter-car, seat, half-car or full-car.
    #[arg(long, value_parser = PlantKind::NAMES.to_vec())]
    pub plant: String,
    /// The road: bump, random, band-limited, csv:PATH (a t,x profile in s and m), or
    /// iso8608:CLASS / iso8608:gd=G,w=W[,…] (see `mrdamp road --help`).
    #[arg(long)]
    pub road: String,
    /// Vehicle speed (m/s) for bump (default 0.856), random and iso8608 (default 20); for the
    /// half and full car on other roads, the forward speed that delays the rear wheels (default 20).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Seed of the random, band-limited and iso8608 roads.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The plant's own suspension: passive, mr-passive, or SYSTEM+DAMPER with SYSTEM one of
    /// smc, skyhook, groundhook, hybrid (per corner on a car) or modal-skyhook (cars only) and
    /// DAMPER one of cs, hsf, sfm, inverse-rnn.
    #[arg(long)]
    pub suspension: String,
    /// For the seat: the suspension of the quarter car beneath it (default passive).
    #[arg(long)]
    pub base: Option<String>,
    /// The inverse network for `…+inverse-rnn`: a network file (JSON), trained at --dt
    /// (default: the shipped inverse-rnn, built into the binary).
    #[arg(long)]
    pub network: Option<PathBuf>,
    /// Simulated time (s); default 5 (bump), 10 (random, band-limited), the profile's length (csv).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Controller sample interval (s).
    #[arg(long, default_value_t = 1e-3)]
    pub dt: f64,
    /// RK4 sub-steps per sample.
    #[arg(long, default_value_t = 10)]
    pub substeps: usize,
    /// Output format.
    #[arg(
        long,
        default_value = "table",
        value_parser = OutputFormat::parser(
            "One JSON object `{\"scenario\", \"metrics\", \"comfort\"}` (comfort: ISO 2631-1 Wk a_w, VDV)",
            "A human-readable table",
        )
    )]
    pub format: OutputFormat,
    /// Also write the time series as CSV (header row, `t` first).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The MR damper's model and parameters from a file (`{"model", "parameters"}` with model
    /// modified-bouc-wen, bouc-wen or bingham, e.g. written by `mrdamp identify`) instead of
    /// Table 4.1.
    #[arg(long)]
    pub damper_params: Option<PathBuf>,
    /// The sliding mode's settings (`--smc-lambda`, …; Table 6.2 by default).
    #[command(flatten)]
    pub smc: smc_flags::SmcFlags,
    /// For --plant half-car|full-car: the vehicle's parameters from a file (the form of
    /// fixtures/vehicles/sedan.json) instead of the shipped sedan.
    #[arg(long)]
    pub vehicle_params: Option<PathBuf>,
    /// A fault in the sensor stage or the coil supply, TARGET:KIND[=VALUE]@START[-END], e.g.
    /// sws:stuck@2.0, force:bias=5%@1-3, power:loss@2 (repeatable; see README "Fault injection").
    #[arg(long = "fault", value_name = "FAULT")]
    pub fault: Vec<String>,
}

const FLAGS: &[&str] = &["speed", "seed", "duration", "dt", "substeps", "fault"];

fn parse<T: std::str::FromStr<Err = mrdamp_core::Error>>(flag: &str, s: &str) -> Result<T, CliError> {
    s.parse().map_err(|e: mrdamp_core::Error| match e {
        mrdamp_core::Error::InvalidParameter { value, expected, .. } => {
            CliError::usage(flag, value, expected)
        }
        other => CliError::from_core(other, FLAGS),
    })
}

/// Resolves the road and the duration from the flags.
fn road_and_duration(a: &Args) -> Result<(RoadSpec, f64), CliError> {
    let speed_only_for = |kind: &str| -> Result<(), CliError> {
        match a.speed {
            Some(s) if !a.plant.parse().is_ok_and(car::is_car) => Err(CliError::usage(
                "--speed",
                s,
                format!("applies only to --road bump|random|iso8608:…, not {kind}"),
            )),
            _ => Ok(()),
        }
    };
    let check_duration = |d: f64| -> Result<f64, CliError> {
        if d.is_finite() && d > 0.0 {
            Ok(d)
        } else {
            Err(CliError::usage("--duration", d, "must be finite and > 0 (s)"))
        }
    };
    if let Some(path) = a.road.strip_prefix("csv:") {
        speed_only_for("csv")?;
        let profile = SampledProfile::from_csv(path).map_err(|e| CliError::from_core(e, FLAGS))?;
        let length = profile.times().last().copied().unwrap_or(0.0);
        let d = match a.duration {
            Some(d) => check_duration(d)?,
            None => length,
        };
        if d > length + 1e-12 {
            return Err(CliError::usage(
                "--duration",
                d,
                format!("must be within (0, {length}] s, the profile's length"),
            ));
        }
        return Ok((RoadSpec::Csv { path: path.into() }, d));
    }
    if let Some(text) = a.road.strip_prefix("iso8608:") {
        return super::road::iso8608_spec(text, a.seed, a.speed, a.duration);
    }
    match a.road.as_str() {
        "bump" => Ok((
            RoadSpec::Bump { speed: a.speed.unwrap_or(BumpParams::THESIS_SPEED) },
            check_duration(a.duration.unwrap_or(5.0))?,
        )),
        "random" => {
            let d = check_duration(a.duration.unwrap_or(10.0))?;
            Ok((RoadSpec::Random { seed: a.seed, speed: a.speed.unwrap_or(20.0), duration: d }, d))
        }
        "band-limited" => {
            speed_only_for("band-limited")?;
            let d = check_duration(a.duration.unwrap_or(10.0))?;
            Ok((RoadSpec::BandLimited { seed: a.seed, f_max: 3.0, peak: 0.02, duration: d }, d))
        }
        other => Err(CliError::usage(
            "--road",
            other,
            "must be one of bump, random, band-limited, csv:PATH, iso8608:CLASS, iso8608:gd=…,w=…",
        )),
    }
}

/// Runs `mrdamp simulate`.
pub fn run(a: Args) -> Result<(), CliError> {
    let out = a.out.as_deref().map(|p| OutFile::check("--out", p)).transpose()?;
    let plant: PlantKind = parse("--plant", &a.plant)?;
    let suspension: Suspension = parse("--suspension", &a.suspension)?;
    let base: Option<Suspension> = a.base.as_deref().map(|b| parse("--base", b)).transpose()?;
    if plant != PlantKind::Seat
        && let Some(b) = &a.base
    {
        return Err(CliError::usage("--base", b, "applies only to --plant seat"));
    }
    let (road, duration) = road_and_duration(&a)?;
    let sim = SimConfig { dt: a.dt, substeps: a.substeps, duration, ..SimConfig::default() };
    sim.validate().map_err(|e| CliError::from_core(e, FLAGS))?;
    let mut scenario = Scenario::new(plant, road, suspension, base, sim);
    if scenario.uses_network() {
        let (network, _) = crate::shipped::inverse_network("--network", a.network.as_deref(), a.dt)?;
        scenario = scenario.with_network(network);
    } else if let Some(p) = &a.network {
        return Err(CliError::usage("--network", p.display(), "applies only to a …+inverse-rnn suspension"));
    }
    scenario.sliding_mode = a.smc.for_run(suspension, base)?;
    car::configure(&a, plant, suspension, &mut scenario)?;
    if let Some(p) = &a.damper_params {
        let model = mrdamp_bouc_wen::ParametricModel::load(p)
            .map_err(|e| CliError::Usage(format!("--damper-params {}: {e}", p.display())))?;
        if scenario.mr_damper.is_none() {
            return Err(CliError::usage(
                "--damper-params",
                p.display(),
                "applies only to a suspension with an MR damper (not passive)",
            ));
        }
        scenario.mr_damper = Some(MrDamper::from_model(model));
    }
    scenario.faults = a.fault.iter().map(|f| parse("--fault", f)).collect::<Result<_, _>>()?;
    let result = scenario::run(&scenario).map_err(|e| CliError::from_core(e, FLAGS))?;

    if let Some(out) = &out {
        let cols: Vec<&str> = result.signals.iter().map(String::as_str).collect();
        out.write(|w| result.record.write_csv(w, &cols))?;
    }
    match a.format {
        OutputFormat::Json => {
            let comfort = super::comfort::simulate_comfort(&result.record, result.vehicle_record.as_ref());
            let mut json =
                serde_json::json!({ "scenario": result.scenario, "metrics": result.metrics, "comfort": comfort });
            if let Some(faults) = &result.faults {
                json["faults"] = serde_json::json!(faults);
            }
            print_json(&json)
        }
        OutputFormat::Table => {
            let mut t = Table::new();
            t.set_header(["signal", "ptp", "rms", "max_abs"]);
            for name in &result.signals {
                if let Some(m) = result.metrics.get(name) {
                    t.add_row([
                        name.clone(),
                        format!("{:.6e}", m.ptp),
                        format!("{:.6e}", m.rms),
                        format!("{:.6e}", m.max_abs),
                    ]);
                }
            }
            let base = result.scenario.base.map(|b| format!(" on a {b} quarter car")).unwrap_or_default();
            outln!(
                "{} with {} suspension{base}, road {}, {} s (SI units)",
                a.plant,
                suspension,
                a.road,
                duration
            );
            outln!("{t}");
            for f in result.faults.iter().flat_map(|r| &r.faults) {
                let at = |t: Option<f64>| t.map_or("never".to_string(), |t| format!("{t} s"));
                outln!("fault {}: detected {}, passive from {}", f.fault, at(f.detected_at), at(f.fallback_at));
            }
            Ok(())
        }
    }
}
