//! Fig 5.22 as SVG: (a) the relative displacement, then per controller (b) its voltage and
//! (c) the desired and measured forces.

use mrdamp_core::{Error, ensure_finite};
use mrdamp_experiments::tracking::TrackingStudy;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use crate::svg::{Line, line_panel};

/// The time window (s) plotted.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlotWindow {
    /// Start (s).
    pub start: f64,
    /// End (s), > start.
    pub end: f64,
}

impl Default for PlotWindow {
    /// 2–5 s: after the road's start-up from rest (its variance is within 1 % of σ² after
    /// 0.26 s) and short enough to show individual voltage pulses.
    fn default() -> Self {
        Self { start: 2.0, end: 5.0 }
    }
}

fn draw_err(e: impl std::fmt::Display) -> Error {
    Error::data("fig 5.22", e.to_string())
}

/// Fig 5.22 of the study over `window`, as an SVG document.
///
/// # Errors
/// [`Error::InvalidParameter`] for a window outside the record or empty; [`Error::Data`] if
/// drawing fails.
pub fn fig_5_22_svg(study: &TrackingStudy, window: PlotWindow) -> Result<String, Error> {
    ensure_finite("window.start", window.start)?;
    ensure_finite("window.end", window.end)?;
    let dt = study.signals.dt;
    let n = study.runs.first().map_or(study.signals.x.len(), |r| r.voltage.len());
    let t_max = n as f64 * dt;
    if window.start < 0.0 || window.end <= window.start || window.start >= t_max {
        return Err(Error::invalid(
            "window",
            format!("{}..{}", window.start, window.end),
            format!("must satisfy 0 <= start < end and start < {t_max} (s)"),
        ));
    }
    let k0 = (window.start / dt).round() as usize;
    let k1 = ((window.end / dt).round() as usize).min(n);
    let t = |k: usize| k as f64 * dt;
    let rows = study.runs.len();
    let (w, h) = (1200u32, 260 + 230 * rows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(260);
        let series = |area: &DrawingArea<SVGBackend<'_>, _>,
                      caption: String,
                      y_desc: &str,
                      lines: Vec<Line<'_>>|
         -> Result<(), Error> {
            line_panel(
                area,
                caption,
                ("t (s)", y_desc),
                t(k0)..t(k1),
                lines,
                SeriesLabelPosition::MiddleRight,
            )
            .map_err(draw_err)
        };
        let x: Vec<(f64, f64)> = (k0..k1).map(|k| (t(k), 1e3 * study.signals.x[k])).collect();
        series(&top, "(a) relative displacement x".into(), "x (mm)", vec![(x, BLUE, "")])?;
        let cells = rest.split_evenly((rows.max(1), 2));
        for (i, run) in study.runs.iter().enumerate() {
            let name = &run.metrics.controller;
            let v: Vec<(f64, f64)> = (k0..k1).map(|k| (t(k), run.voltage[k])).collect();
            series(&cells[2 * i], format!("(b) voltage, {name}"), "v (V)", vec![(v, RED, "")])?;
            let fd: Vec<(f64, f64)> = (k0..k1).map(|k| (t(k), study.signals.f_d[k])).collect();
            let fa: Vec<(f64, f64)> = (k0..k1).map(|k| (t(k), run.force[k])).collect();
            series(
                &cells[2 * i + 1],
                format!("(c) force, {name} (NRMSE {:.3})", run.metrics.force_nrmse),
                "F (N)",
                vec![(fd, BLACK, "desired F_d"), (fa, RED, "measured F_a")],
            )?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(svg)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use mrdamp_experiments::tracking::{TrackController, TrackingConfig, study};

    use super::*;

    #[test]
    fn fig_5_22_renders() {
        let cfg = TrackingConfig { duration: 0.5, ..TrackingConfig::default() };
        let s = study(&cfg, &[TrackController::Hsf, TrackController::Cs], None).unwrap();
        let svg = fig_5_22_svg(&s, PlotWindow { start: 0.1, end: 0.4 }).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("voltage, hsf") && svg.trim_end().ends_with("</svg>")
        );
        assert!(fig_5_22_svg(&s, PlotWindow { start: 0.4, end: 0.1 }).is_err());
    }
}
