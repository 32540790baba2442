//! The random-road bound artifact: stationary ratio curves of the linear passive car and seat
//! against the road corner `a`, their extremes, and the printed Tables 6.6 / 7.3 beside them.

use mrdamp_core::Error;
use mrdamp_experiments::random_road_bound::{RoadBound, StationaryRms, extremes, road_bound};
use mrdamp_experiments::thesis::printed;
use plotters::prelude::*;
use serde_json::json;

use crate::artifact::{Artifact, GENERATED};
use crate::svg::line_panel;
use crate::tables::significant;

type Ratio =
    (&'static str, fn(&StationaryRms) -> f64, &'static str, &'static str, &'static str, &'static str);

/// `(name, ratio, table, system, numerator signal, denominator signal)`.
const RATIOS: [Ratio; 4] = [
    (
        "RMS(BA)/RMS(SWS) (1/s²)",
        StationaryRms::ba_per_sws,
        "6.6",
        "conventional-passive",
        "body_acceleration",
        "sws",
    ),
    (
        "RMS(DTL)/RMS(SWS) (N/m)",
        StationaryRms::dtl_per_sws,
        "6.6",
        "conventional-passive",
        "dynamic_tyre_load",
        "sws",
    ),
    (
        "RMS(seat acc)/RMS(seat travel) (1/s²)",
        StationaryRms::seat_acc_per_travel,
        "7.3",
        "pas-pas",
        "seat_acceleration",
        "seat_travel",
    ),
    ("RMS(seat travel)/RMS(SWS)", |s| s.seat_travel / s.sws, "7.3+6.6", "pas-pas", "seat_travel", "sws"),
];

fn printed_ratio(r: &Ratio) -> Option<f64> {
    let (_, _, table, system, num, den) = *r;
    if table == "7.3+6.6" {
        return Some(
            printed("7.3", system, num, None).ok()?
                / printed("6.6", "conventional-passive", den, None).ok()?,
        );
    }
    Some(printed(table, system, num, None).ok()? / printed(table, system, den, None).ok()?)
}

fn svg(b: &RoadBound) -> Result<String, Error> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (1200, 800)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| Error::data("road bound figure", e.to_string()))?;
        let areas = root.split_evenly((2, 2));
        let xs: Vec<f64> = b.curve.iter().map(|s| s.corner.log10()).collect();
        let (lo, hi) = (xs.first().copied().unwrap_or(-2.0), xs.last().copied().unwrap_or(4.0));
        for (r, area) in RATIOS.iter().zip(areas.iter()) {
            let curve: Vec<(f64, f64)> = b.curve.iter().zip(&xs).map(|(s, x)| (*x, (r.1)(s))).collect();
            let mut lines = vec![(curve, RGBColor(31, 119, 180), "linear passive, Lyapunov")];
            if let Some(p) = printed_ratio(r) {
                lines.push((vec![(lo, p), (hi, p)], RGBColor(214, 39, 40), "printed"));
            }
            let a = b.thesis.corner.log10();
            let y = (r.1)(&b.thesis);
            lines.push((vec![(a, 0.9 * y), (a, 1.1 * y)], RGBColor(44, 160, 44), "a = ρV = 9 1/s"));
            line_panel(
                area,
                r.0.to_string(),
                ("log10 a (1/s)", r.0),
                lo..hi,
                lines,
                SeriesLabelPosition::UpperRight,
            )
            .map_err(|e| Error::data("road bound figure", e))?;
        }
        root.present().map_err(|e| Error::data("road bound figure", e.to_string()))?;
    }
    Ok(out)
}

/// The artifact `random-road-bound.json`, its section and figure.
///
/// # Errors
/// As [`road_bound`], or a drawing failure.
pub fn artifact() -> Result<Artifact, Error> {
    let b = road_bound(1e-2, 1e4, 121)?;
    let mut md = String::from(
        "## The random road, settled: stationary ratios of the linear passive car\n\n\
         For the conventional passive quarter car (Table 6.1, 980 N·s/m) with the §7.2 passive seat on its body, \
         on any road `ẋ_r + a·x_r = w` with `w` white, the stationary covariance solves the Lyapunov equation \
         `A·P + P·Aᵀ + B·W·Bᵀ = 0` (7 states; `mrdamp_optim::dense::lyapunov`, checked against a 600 s \
         simulation within 5 %). The ratios below do not depend on the intensity `W`, so their range over every \
         corner `a` (10⁻² … 10⁴ 1/s, 121 points) bounds what any reading of eq 6.23 can give. \
         Fig: `docs/figures/random-road-bound.svg`.\n\n\
         | ratio | minimum over a | at a (1/s) | maximum over a | at a (1/s) | at a = ρV = 9 1/s | printed | printed within range |\n\
         |---|---:|---:|---:|---:|---:|---:|---|\n",
    );
    let mut rows = Vec::new();
    for r in &RATIOS {
        let ((min, a_min), (max, a_max)) = extremes(&b.curve, r.1);
        let at = (r.1)(&b.thesis);
        let p = printed_ratio(r);
        let within = p.map(|p| p >= min && p <= max);
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.0,
            significant(min, 4),
            significant(a_min, 3),
            significant(max, 4),
            significant(a_max, 3),
            significant(at, 4),
            p.map_or("—".to_string(), |p| significant(p, 4)),
            match within {
                Some(true) => "yes",
                Some(false) => "**no**",
                None => "—",
            }
        ));
        rows.push(json!({ "ratio": r.0, "min": min, "a_at_min": a_min, "max": max, "a_at_max": a_max,
                          "at_thesis_corner": at, "printed": p, "printed_within_range": within }));
    }
    md.push_str(
        "\nPrinted ratios: Table 6.6 conventional passive 1.17/0.0139 and 455.9/0.0139; Table 7.3 Pas/Pas \
         1.156/0.0102; and Table 7.3's seat travel over Table 6.6's SWS (same road, same passive car). \
         A printed ratio outside the range cannot come from any road of this form under the linear passive model.\n\n\
         ![stationary ratios against the road corner](figures/random-road-bound.svg)\n\n",
    );
    let every = b.curve.iter().step_by(10).collect::<Vec<_>>();
    md.push_str(
        "| a (1/s) | BA/SWS | DTL/SWS | seat acc/travel | seat travel/SWS |\n|---:|---:|---:|---:|---:|\n",
    );
    for s in every {
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            significant(s.corner, 3),
            significant(s.ba_per_sws(), 4),
            significant(s.dtl_per_sws(), 4),
            significant(s.seat_acc_per_travel(), 4),
            significant(s.seat_travel / s.sws, 4)
        ));
    }
    Ok(Artifact {
        file: "random-road-bound.json".to_string(),
        json: json!({ "_generated": GENERATED, "title": "random-road bound", "ratios": rows, "bound": b }),
        markdown: md,
        figures: vec![("random-road-bound.svg".to_string(), svg(&b)?)],
    })
}
