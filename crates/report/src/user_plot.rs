//! Figures of a user's own results (`mrdamp plot`): time series, power spectral densities
//! and loops (one channel against another, e.g. force against velocity) of the columns of
//! any CSV file mrdamp writes. SVG text; [`crate::png::svg_to_png`] gives the PNG.

use mrdamp_core::Error;
use mrdamp_records::SampledColumn;
use plotters::prelude::*;

use crate::svg::{envelope, line_panel, y_range};

/// Width of every figure (px).
const WIDTH: u32 = 1000;
/// Height of one panel (px).
const PANEL_HEIGHT: u32 = 260;
/// Most points drawn per line (longer records are drawn as their min/max envelope).
const BINS: usize = 2000;

/// What `mrdamp plot` draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlotKind {
    /// Each column against time, one panel per column.
    TimeSeries,
    /// The Welch power spectral density of each column (log–log), one panel per column.
    Psd,
    /// The second column against the first (a force–velocity or force–displacement loop).
    Loop,
}

impl std::str::FromStr for PlotKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "time" => Ok(Self::TimeSeries),
            "psd" => Ok(Self::Psd),
            "loop" => Ok(Self::Loop),
            other => Err(Error::invalid("kind", other, "must be one of time, psd, loop")),
        }
    }
}

fn drawing(e: impl std::fmt::Display) -> Error {
    Error::data("figure", e.to_string())
}

/// The figure of `kind` for `columns` (for [`PlotKind::Loop`]: exactly two, x then y),
/// titled `title`.
///
/// # Errors
/// [`Error::InvalidParameter`] naming `columns` when their number does not suit the kind or a
/// PSD's column is too short (fewer than 16 samples); a drawing error as [`Error::Data`].
pub fn plot(kind: PlotKind, columns: &[SampledColumn], title: &str) -> Result<String, Error> {
    if columns.is_empty() || (kind == PlotKind::Loop && columns.len() != 2) {
        let need = if kind == PlotKind::Loop { "exactly two (x, then y)" } else { "at least one" };
        return Err(Error::invalid("columns", columns.len(), format!("{need} column names are needed")));
    }
    let height = if kind == PlotKind::Loop { 3 * PANEL_HEIGHT } else { PANEL_HEIGHT * columns.len() as u32 };
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (WIDTH, height + 30)).into_drawing_area();
        root.fill(&WHITE).map_err(drawing)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(drawing)?;
        match kind {
            PlotKind::Loop => loop_panel(&root, &columns[0], &columns[1])?,
            PlotKind::TimeSeries => {
                for (area, c) in root.split_evenly((columns.len(), 1)).iter().zip(columns) {
                    let t: Vec<f64> = (0..c.values.len()).map(|k| c.t0 + k as f64 * c.dt).collect();
                    let x =
                        t.first().copied().unwrap_or(0.0)..t.last().copied().unwrap_or(1.0).max(c.t0 + c.dt);
                    let points = envelope(&t, &c.values, BINS);
                    line_panel(
                        area,
                        c.name.clone(),
                        ("t (s)", &c.name),
                        x,
                        vec![(points, BLUE, "")],
                        SeriesLabelPosition::UpperRight,
                    )
                    .map_err(drawing)?;
                }
            }
            PlotKind::Psd => {
                for (area, c) in root.split_evenly((columns.len(), 1)).iter().zip(columns) {
                    psd_panel(area, c)?;
                }
            }
        }
        root.present().map_err(drawing)?;
    }
    Ok(text)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn loop_panel(area: &Area<'_>, x: &SampledColumn, y: &SampledColumn) -> Result<(), Error> {
    let points: Vec<(f64, f64)> = x.values.iter().zip(&y.values).map(|(a, b)| (*a, *b)).collect();
    let (lo, hi) = y_range(points.iter().map(|p| p.0));
    line_panel(
        area,
        format!("{} against {}", y.name, x.name),
        (&x.name, &y.name),
        lo..hi,
        vec![(points, BLUE, "")],
        SeriesLabelPosition::UpperLeft,
    )
    .map_err(drawing)
}

/// The Welch PSD (segments of a quarter of the record rounded down to a power of two,
/// half overlapping, Hann window) on log–log axes, without the DC bin.
fn psd_panel(area: &Area<'_>, c: &SampledColumn) -> Result<(), Error> {
    let n = c.values.len();
    if n < 16 {
        return Err(Error::invalid("columns", &c.name, format!("has {n} samples; a PSD needs at least 16")));
    }
    let segment = 1usize << (usize::BITS - 1 - (n / 4).max(16).leading_zeros());
    let (f, p) = mrdamp_signal::welch_psd(&c.values, c.dt, segment.min(n), segment.min(n) / 2)?;
    let points: Vec<(f64, f64)> = f.into_iter().zip(p).filter(|(f, p)| *f > 0.0 && *p > 0.0).collect();
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        // A constant channel (a held voltage, say) has no spectrum to draw: its panel says so.
        let style = ("sans-serif", 15).into_font().color(&BLACK);
        let text = format!("{} is constant: its PSD is zero", c.name);
        return area.draw_text(&text, &style, (60, 40)).map_err(drawing);
    };
    let (lo, hi) = points.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), q| (l.min(q.1), h.max(q.1)));
    let mut chart = ChartBuilder::on(area)
        .caption(format!("PSD of {} (Welch, {segment}-sample segments)", c.name), ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(28)
        .y_label_area_size(65)
        .build_cartesian_2d((first.0..last.0).log_scale(), (lo / 2.0..hi * 2.0).log_scale())
        .map_err(drawing)?;
    chart
        .configure_mesh()
        .x_desc("f (Hz)")
        .y_desc(format!("{}²/Hz", c.name))
        .y_label_formatter(&|v| format!("{v:.1e}"))
        .draw()
        .map_err(drawing)?;
    chart.draw_series(LineSeries::new(points, BLUE)).map_err(drawing)?;
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn sine(name: &str, f: f64) -> SampledColumn {
        let dt = 1e-3;
        let values = (0..4000).map(|k| (2.0 * std::f64::consts::PI * f * k as f64 * dt).sin()).collect();
        SampledColumn { name: name.into(), dt, t0: 0.0, values }
    }

    #[test]
    fn every_kind_draws_and_refuses_a_wrong_column_count() {
        let (a, b) = (sine("xdot", 2.0), sine("force", 2.0));
        for kind in [PlotKind::TimeSeries, PlotKind::Psd] {
            let svg = plot(kind, &[a.clone(), b.clone()], "test").unwrap();
            assert!(svg.starts_with("<svg") && svg.contains("force"), "{kind:?}");
            assert_eq!(svg, plot(kind, &[a.clone(), b.clone()], "test").unwrap());
        }
        assert!(
            plot(PlotKind::Loop, &[a.clone(), b.clone()], "loop").unwrap().contains("force against xdot")
        );
        assert!(plot(PlotKind::Loop, std::slice::from_ref(&a), "loop").is_err());
        assert!(plot(PlotKind::TimeSeries, &[], "none").is_err());
        let short = SampledColumn { values: vec![1.0; 8], ..a.clone() };
        assert!(plot(PlotKind::Psd, &[short], "short").is_err());
        let constant = SampledColumn { name: "voltage".into(), values: vec![1.0; 4000], ..a };
        assert!(plot(PlotKind::Psd, &[constant], "constant").unwrap().contains("voltage is constant"));
    }
}
