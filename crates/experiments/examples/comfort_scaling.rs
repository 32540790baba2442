//! Timing of the comfort study (`mrdamp_experiments::comfort_study`).
//!
//! `cargo run -p mrdamp-experiments --example comfort_scaling -- single` times one run of
//! every suspension on each vehicle (class C, 72 km/h, seed 1) at the study's run length;
//! `… -- sweep [THREADS…]` (default `1 2`) runs the whole sweep once per thread count, side by
//! side in one process, and prints the wall time, the process's user and system CPU time
//! spent in it (from `/proc/self/stat`, Linux, in 1/100 s) and the speed-up against the first;
//! it fails when the results differ between thread counts. `MRDAMP_COMFORT_SEEDS=N` keeps the
//! first N seeds.

use std::time::Instant;

use mrdamp_experiments::comfort_study::{ComfortPlant, ComfortStudyConfig, RunKey, comfort_study, run_one};
use mrdamp_road::Iso8608Class;

/// `(user, system)` CPU seconds of this process so far (`/proc/self/stat` fields 14 and 15,
/// in clock ticks of 1/100 s, the fixed USER_HZ of Linux).
fn cpu_seconds() -> (f64, f64) {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit_once(')').map_or("", |(_, rest)| rest);
    let fields: Vec<&str> = after.split_whitespace().collect();
    let tick = |i: usize| fields.get(i).and_then(|f| f.parse::<f64>().ok()).unwrap_or(f64::NAN) / 100.0;
    // After the `)`: field 3 (state) is index 0, so utime (14) is index 11, stime (15) 12.
    (tick(11), tick(12))
}

fn network() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/networks/inverse-rnn.json")
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut cfg = ComfortStudyConfig::standard(network());
    // `MRDAMP_COMFORT_SEEDS=N` runs the sweep on the first N seeds only (a shorter measurement).
    if let Some(n) = std::env::var("MRDAMP_COMFORT_SEEDS").ok().and_then(|n| n.parse::<usize>().ok()) {
        cfg.seeds.truncate(n);
    }
    match args.first().map(String::as_str) {
        Some("single") => {
            for plant in [ComfortPlant::QuarterCar, ComfortPlant::FullCar] {
                for &suspension in &cfg.suspensions {
                    let key = RunKey { plant, class: Iso8608Class::C, speed: 20.0, seed: 1, suspension };
                    let (start, cpu) = (Instant::now(), cpu_seconds());
                    let m = run_one(&cfg, &key)?;
                    let (wall, cpu_end) = (start.elapsed().as_secs_f64(), cpu_seconds());
                    println!(
                        "{:12} {:18} {:6.3} s wall {:6.2} s user  ({} s simulated)  seat a_w {:.4} m/s²",
                        plant.name(),
                        suspension.to_string(),
                        wall,
                        cpu_end.0 - cpu.0,
                        cfg.sim.duration,
                        m.seat_a_w
                    );
                }
            }
        }
        Some("sweep") => {
            let threads: Vec<usize> = if args.len() > 1 {
                args[1..].iter().map(|a| a.parse()).collect::<Result<_, _>>()?
            } else {
                vec![1, 2]
            };
            let mut first: Option<(f64, String)> = None;
            for n in threads {
                let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build()?;
                let (start, cpu) = (Instant::now(), cpu_seconds());
                let study = pool.install(|| comfort_study(&cfg))?;
                let (wall, cpu_end) = (start.elapsed().as_secs_f64(), cpu_seconds());
                let json = serde_json::to_string(&study)?;
                let speedup = first.as_ref().map_or(1.0, |(w, _)| w / wall);
                println!(
                    "{n} thread(s): {} runs  {wall:7.1} s wall  {:7.1} s user  {:5.1} s system  speed-up {speedup:.2}",
                    cfg.runs().len(),
                    cpu_end.0 - cpu.0,
                    cpu_end.1 - cpu.1,
                );
                match &first {
                    None => first = Some((wall, json)),
                    Some((_, j)) if *j != json => return Err("results differ between thread counts".into()),
                    Some(_) => println!("  results identical to the first thread count"),
                }
            }
        }
        _ => return Err("usage: comfort_scaling single | sweep [THREADS…]".into()),
    }
    Ok(())
}
