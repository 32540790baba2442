//! The ride-comfort study artifact (beyond the thesis): the ISO 8608 / ISO 2631-1 comparison
//! of every suspension on the quarter car and the full car
//! ([`mrdamp_experiments::comfort_study`]), its tables, the weighted-against-unweighted
//! ranking, and carpet plots (SVG, with PNG copies).

use mrdamp_core::Error;
use mrdamp_experiments::comfort_study::{
    CellSummary, ComfortPlant, ComfortStudy, ComfortStudyConfig, RankComparison, RunMetrics, comfort_study,
};
use plotters::prelude::*;
use serde_json::json;

use crate::artifact::{Artifact, GENERATED};
use crate::sources::Sources;
use crate::svg::line_panel;
use crate::tables::significant;

/// The suspensions' line colours, in table order.
const COLOURS: [RGBColor; 7] = [
    RGBColor(0, 0, 0),
    RGBColor(127, 127, 127),
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
];

type Metric = (&'static str, fn(&RunMetrics) -> f64, f64);

/// The plotted metrics: `(label, value, scale to the plotted unit)`.
const PLOTTED: [Metric; 4] = [
    ("seat a_w (m/s², Wk)", |m| m.seat_a_w, 1.0),
    ("body a_w (m/s², Wk)", |m| m.body_a_w, 1.0),
    ("RMS travel (mm)", |m| m.travel_rms, 1e3),
    ("RMS dynamic tyre load (N)", |m| m.tyre_load_rms, 1.0),
];

fn kmh(speed: f64) -> f64 {
    speed * 3.6
}

fn pm(mean: f64, spread: f64, digits: i32) -> String {
    format!("{} ± {}", significant(mean, digits), significant(spread, 2))
}

fn figure_name(plant: ComfortPlant) -> String {
    format!("comfort-study-{}", plant.name())
}

/// The carpet plot of one vehicle: a row per metric, a column per road class, a line per
/// suspension over the speed (mean over the seeds).
fn carpet(study: &ComfortStudy, plant: ComfortPlant) -> Result<String, Error> {
    let cfg = &study.config;
    let bad = |e: String| Error::data("comfort study figure", e);
    let mut out = String::new();
    {
        let (cols, rows) = (cfg.classes.len(), PLOTTED.len());
        let root =
            SVGBackend::with_string(&mut out, (380 * cols as u32, 260 * rows as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| bad(e.to_string()))?;
        let areas = root.split_evenly((rows, cols));
        let speeds: Vec<f64> = cfg.speeds.iter().map(|s| kmh(*s)).collect();
        let (lo, hi) = (speeds.first().copied().unwrap_or(0.0), speeds.last().copied().unwrap_or(1.0));
        let names: Vec<String> = cfg.suspensions.iter().map(ToString::to_string).collect();
        for (r, (label, value, scale)) in PLOTTED.iter().enumerate() {
            for (c, class) in cfg.classes.iter().enumerate() {
                let mut lines = Vec::new();
                for (i, name) in names.iter().enumerate() {
                    let points: Vec<(f64, f64)> = cfg
                        .speeds
                        .iter()
                        .filter_map(|s| {
                            study
                                .cell(plant, *class, *s)
                                .get(i)
                                .map(|cell| (kmh(*s), value(&cell.mean) * scale))
                        })
                        .collect();
                    let legend = if r == 0 && c == 0 { name.as_str() } else { "" };
                    lines.push((points, COLOURS[i % COLOURS.len()], legend));
                }
                line_panel(
                    &areas[r * cols + c],
                    format!("{} class {}: {label}", plant.name(), class.letter()),
                    ("speed (km/h)", label),
                    lo..hi,
                    lines,
                    SeriesLabelPosition::UpperLeft,
                )
                .map_err(bad)?;
            }
        }
        root.present().map_err(|e| bad(e.to_string()))?;
    }
    Ok(out)
}

/// The table of one cell (class, speed) of a vehicle: every metric, mean ± spread.
fn cell_table(cells: &[&CellSummary]) -> String {
    let mut md = String::from(
        "| suspension | seat a_w (m/s²) | seat VDV (m/s^1.75) | seat RMS (m/s²) | body a_w (m/s²) | body VDV (m/s^1.75) | body RMS (m/s²) | RMS travel (mm) | RMS tyre load (N) | damper power (W) | seat a_w ÷ passive |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for c in cells {
        let (m, s) = (&c.mean, &c.spread);
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            c.suspension,
            pm(m.seat_a_w, s.seat_a_w, 3),
            pm(m.seat_vdv, s.seat_vdv, 3),
            pm(m.seat_rms, s.seat_rms, 3),
            pm(m.body_a_w, s.body_a_w, 3),
            pm(m.body_vdv, s.body_vdv, 3),
            pm(m.body_rms, s.body_rms, 3),
            pm(1e3 * m.travel_rms, 1e3 * s.travel_rms, 3),
            pm(m.tyre_load_rms, s.tyre_load_rms, 3),
            pm(m.damper_power, s.damper_power, 3),
            pm(c.ratio_mean.seat_a_w, c.ratio_spread.seat_a_w, 3),
        ));
    }
    md
}

/// Every cell's seat `a_w` (mean ± spread) of a vehicle: a row per suspension, a column per
/// (class, speed).
fn grid_table(study: &ComfortStudy, plant: ComfortPlant, pick: fn(&CellSummary) -> (f64, f64)) -> String {
    let cfg = &study.config;
    let mut head = String::from("| suspension |");
    let mut rule = String::from("|---|");
    for class in &cfg.classes {
        for s in &cfg.speeds {
            head.push_str(&format!(" {} {} km/h |", class.letter(), kmh(*s)));
            rule.push_str("---:|");
        }
    }
    let mut md = format!("{head}\n{rule}\n");
    for (i, name) in cfg.suspensions.iter().enumerate() {
        md.push_str(&format!("| {name} |"));
        for class in &cfg.classes {
            for s in &cfg.speeds {
                let cell = study.cell(plant, *class, *s);
                let text = cell.get(i).map_or("—".to_string(), |c| {
                    let (m, sp) = pick(c);
                    pm(m, sp, 3)
                });
                md.push_str(&format!(" {text} |"));
            }
        }
        md.push('\n');
    }
    md
}

fn ranking_table(comparisons: &[RankComparison]) -> String {
    let mut md = String::from(
        "| vehicle | location | rank by Wk a_w (best first) | rank by unweighted RMS (best first) | Kendall τ | cells where τ < 1 (class, km/h: τ) |\n\
         |---|---|---|---|---:|---|\n",
    );
    for r in comparisons {
        let changed: Vec<String> = r
            .per_cell
            .iter()
            .filter(|(_, _, tau)| *tau < 1.0)
            .map(|(class, speed, tau)| {
                format!("{} {}: {}", class.letter(), kmh(*speed), significant(*tau, 2))
            })
            .collect();
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} |\n",
            r.plant.name(),
            r.location,
            r.weighted.join(" < "),
            r.unweighted.join(" < "),
            significant(r.kendall_tau, 3),
            if changed.is_empty() { "none".to_string() } else { changed.join("; ") }
        ));
    }
    md
}

/// Where the two rankings disagree: pairs of suspensions in opposite order.
fn swapped_pairs(r: &RankComparison) -> Vec<String> {
    let pos = |list: &[String], name: &str| list.iter().position(|n| n == name).unwrap_or(usize::MAX);
    let mut out = Vec::new();
    for (i, a) in r.weighted.iter().enumerate() {
        for b in &r.weighted[i + 1..] {
            if pos(&r.unweighted, a) > pos(&r.unweighted, b) {
                out.push(format!("{a} / {b}"));
            }
        }
    }
    out
}

fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// `spread / mean` of every cell but the passive reference.
fn relative(study: &ComfortStudy, pick: fn(&CellSummary) -> (f64, f64)) -> Vec<f64> {
    let passive = study.config.suspensions.first().map(ToString::to_string);
    study
        .cells
        .iter()
        .filter(|c| Some(&c.suspension) != passive.as_ref())
        .map(|c| {
            let (m, s) = pick(c);
            s / m
        })
        .collect()
}

/// In every cell, the gaps between neighbouring suspensions' mean seat a_w ratios to
/// passive (sorted), relative to the smaller.
fn neighbour_gaps(study: &ComfortStudy) -> Vec<f64> {
    let cfg = &study.config;
    let mut out = Vec::new();
    for &plant in &cfg.plants {
        for class in &cfg.classes {
            for speed in &cfg.speeds {
                let mut r: Vec<f64> =
                    study.cell(plant, *class, *speed).iter().map(|c| c.ratio_mean.seat_a_w).collect();
                r.sort_by(f64::total_cmp);
                out.extend(r.windows(2).map(|w| (w[1] - w[0]) / w[0]));
            }
        }
    }
    out
}

fn markdown(study: &ComfortStudy, comparisons: &[RankComparison]) -> String {
    let cfg: &ComfortStudyConfig = &study.config;
    let measured = cfg.sim.duration - cfg.warm_up;
    let fastest = cfg.speeds.iter().copied().fold(0.0, f64::max);
    let slowest = cfg.speeds.iter().copied().fold(f64::INFINITY, f64::min);
    let mut md = format!(
        "## Beyond the thesis: ride comfort on ISO 8608 roads\n\n\
         Every suspension of the study on the Table 6.1 quarter car and on the sedan full car \
         (`fixtures/vehicles/sedan.json`, four MR dampers, each corner with its own controllers; \
         `mrdamp simulate --plant full-car --road iso8608:C --suspension …` runs any one of them), on ISO 8608 \
         roads of classes {classes} at {speeds} km/h, {seeds} road seeds each; generated by \
         `mrdamp_experiments::comfort_study`. Values are the mean ± the sample standard deviation over the seeds; \
         \"÷ passive\" is the paired ratio to the passive suspension on the same road (mean ± spread over the \
         seeds), which removes the road-to-road variation the suspensions share.\n\n\
         - **Seat.** Quarter car: the §7.2 seat (86.4 kg, 7004 N/m, 830 N·s/m, passive) on the quarter car's \
         body, driven one way by the body's motion (`--plant seat --base SUSPENSION`; the seat does not load the \
         240 kg body). Full car: its own seat, the same seat 0.3 m ahead of and 0.35 m left of the centre of mass, \
         coupled both ways. The suspension under test is the car's; the seat's damper is passive in every run.\n\
         - **Road.** One road per class and seed, {length} m long, serves every speed and suspension; \
         `tracks=independent` (zero left/right coherence: an upper bound on roll, which reaches the off-centre \
         seat); the quarter car drives the left track. Band 0.011–2.83 cycles/m.\n\
         - **Metrics** (ISO 2631-1 Wk for the vertical axis; `mrdamp_comfort`): `a_w` and VDV at the seat and at \
         the body (full car: heave at the centre of mass), the unweighted RMS beside them; RMS suspension travel \
         and RMS dynamic tyre load (full car: quadratic mean over the corners); damper power `∫F dx / T` per \
         damper. The first {warm} s of every {dur} s run are left out (start from static equilibrium, the Wk \
         filter from rest); VDV is the dose of the {measured} s window.\n\
         - **Run length.** Measured single-run cost (user CPU, dev profile, `cargo run -p mrdamp-experiments \
         --example comfort_scaling -- single`): ≈ 0.06 s per quarter-car run and 0.1–0.26 s per full-car run \
         at {dur} s, ≈ 160 CPU-s for the {runs} runs, so ≈ 80 s on 2 threads. {measured} s resolves \
         1/{measured} Hz = {res} Hz: the Wk band starts at 0.4 Hz and the body modes (≈ 1–1.5 Hz) get ≥ 10 \
         periods. The road's lowest line, 0.011 cycles/m, is {lowf} Hz at {slow} km/h — below Wk's band and \
         quasi-static for travel and tyre load; what the window cannot resolve there carries no weighted \
         acceleration. The {length} m road covers the {cover} m the fastest run drives. Over the cells, the seed spread of \
         the seat a_w is a median {spread} % of its mean, that of its paired ratio to passive a median \
         {ratio_spread} % of the ratio, against a median {gap} % between neighbouring suspensions' ratios \
         in the same cell: common roads resolve the differences that the absolute values' spread would hide.\n\n\
         Figures: `docs/figures/{fq}.svg`, `docs/figures/{ff}.svg` (PNG copies beside them): a row per metric, a \
         column per class, a line per suspension over the speed.\n\n",
        classes = cfg.classes.iter().map(|c| c.letter().to_string()).collect::<Vec<_>>().join(", "),
        speeds = cfg.speeds.iter().map(|s| kmh(*s).to_string()).collect::<Vec<_>>().join(", "),
        seeds = cfg.seeds.len(),
        length = cfg.road_length,
        warm = cfg.warm_up,
        dur = cfg.sim.duration,
        measured = measured,
        res = significant(1.0 / measured, 2),
        lowf = significant(0.011 * slowest, 2),
        slow = kmh(slowest),
        cover = fastest * cfg.sim.duration,
        runs = cfg.runs().len(),
        spread = significant(100.0 * median(relative(study, |c| (c.mean.seat_a_w, c.spread.seat_a_w))), 2),
        ratio_spread = significant(
            100.0 * median(relative(study, |c| (c.ratio_mean.seat_a_w, c.ratio_spread.seat_a_w))),
            2
        ),
        gap = significant(100.0 * median(neighbour_gaps(study)), 2),
        fq = figure_name(ComfortPlant::QuarterCar),
        ff = figure_name(ComfortPlant::FullCar),
    );
    let headline = cfg.speeds.get(cfg.speeds.len() / 2).copied().unwrap_or(20.0);
    let class = cfg.classes.get(cfg.classes.len() / 2).copied();
    for &plant in &cfg.plants {
        if let Some(class) = class {
            md.push_str(&format!(
                "### {}: class {} at {} km/h, every metric\n\n",
                plant.name(),
                class.letter(),
                kmh(headline)
            ));
            md.push_str(&cell_table(&study.cell(plant, class, headline)));
        }
        md.push_str(&format!("\n### {}: seat a_w (m/s², Wk) in every cell\n\n", plant.name()));
        md.push_str(&grid_table(study, plant, |c| (c.mean.seat_a_w, c.spread.seat_a_w)));
        md.push_str(&format!("\n{}: seat a_w ÷ passive (paired) in every cell\n\n", plant.name()));
        md.push_str(&grid_table(study, plant, |c| (c.ratio_mean.seat_a_w, c.ratio_spread.seat_a_w)));
        md.push_str(&format!("\n![{0} carpet plot](figures/{1}.svg)\n\n", plant.name(), figure_name(plant)));
    }
    md.push_str(
        "### Does the Wk weighting change the ranking?\n\n\
         Suspensions ranked by the mean over every cell (class × speed) of the paired ratio to passive, by the \
         Wk-weighted `a_w` and by the unweighted RMS acceleration, with Kendall's τ between the two scorings; \
         per cell, τ between the suspensions' mean `a_w` and mean RMS.\n\n",
    );
    md.push_str(&ranking_table(comparisons));
    md.push('\n');
    for r in comparisons {
        let pairs = swapped_pairs(r);
        md.push_str(&format!(
            "- {} {}: {}\n",
            r.plant.name(),
            r.location,
            if pairs.is_empty() {
                "the weighting leaves the overall ranking unchanged".to_string()
            } else {
                format!("the weighting swaps {}", pairs.join(", "))
            }
        ));
    }
    md.push_str(
        "\nThe full results (every metric, mean, spread and paired ratio, in every cell) are in \
         `fixtures/reproduced/comfort-study.json`.\n",
    );
    md
}

/// The artifact `comfort-study.json`, its section and its figures (SVG, and PNG copies: a
/// figure name ending in `.png` carries the SVG the xtask rasterises).
///
/// # Errors
/// Those of the study, or a drawing failure.
pub fn artifact(sources: &Sources, progress: &mut dyn FnMut(&str)) -> Result<Artifact, Error> {
    let cfg = ComfortStudyConfig::standard(sources.network("inverse-rnn"));
    progress(&format!("Ride comfort on ISO 8608 roads: {} runs of {} s", cfg.runs().len(), cfg.sim.duration));
    let study = comfort_study(&cfg)?;
    let comparisons = study.rank_comparisons();
    let mut figures = Vec::new();
    for &plant in &cfg.plants {
        let svg = carpet(&study, plant)?;
        figures.push((format!("{}.svg", figure_name(plant)), svg.clone()));
        figures.push((format!("{}.png", figure_name(plant)), svg));
    }
    Ok(Artifact {
        file: "comfort-study.json".to_string(),
        json: json!({ "_generated": GENERATED, "title": "ride comfort on ISO 8608 roads",
                      "study": study, "rankings": comparisons }),
        markdown: markdown(&study, &comparisons),
        figures,
    })
}
