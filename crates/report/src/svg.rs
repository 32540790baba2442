//! Shared SVG plotting helpers (plotters' SVG backend, no system fonts): line panels with an
//! optional legend, padded ranges and min/max envelopes of long records.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::prelude::*;

/// One line of a panel: its points `(x, y)`, colour and legend label (empty: no legend).
pub(crate) type Line<'a> = (Vec<(f64, f64)>, RGBColor, &'a str);

/// Range of `ys` with a 5 % margin (a unit range around a constant signal; `-1..1` when no
/// value is finite).
pub(crate) fn y_range(ys: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), y| (l.min(y), h.max(y)));
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    (lo - pad, hi + pad)
}

/// The envelope of `y` over `t` in at most `bins` bins (min and max of each, in time order),
/// so that a 50 000-sample record draws as ~2·bins points without losing its extremes.
pub(crate) fn envelope(t: &[f64], y: &[f64], bins: usize) -> Vec<(f64, f64)> {
    let n = t.len().min(y.len());
    if n <= 2 * bins {
        return t.iter().zip(y).map(|(a, b)| (*a, *b)).collect();
    }
    let mut out = Vec::with_capacity(2 * bins);
    for b in 0..bins {
        let (lo, hi) = (b * n / bins, ((b + 1) * n / bins).max(b * n / bins + 1));
        let (mut kmin, mut kmax) = (lo, lo);
        for k in lo..hi {
            if y[k] < y[kmin] {
                kmin = k;
            }
            if y[k] > y[kmax] {
                kmax = k;
            }
        }
        let (a, c) = if kmin <= kmax { (kmin, kmax) } else { (kmax, kmin) };
        out.push((t[a], y[a]));
        if c != a {
            out.push((t[c], y[c]));
        }
    }
    out
}

/// Draws `lines` on `area` over `x` (the y range from the data, [`y_range`]), with the
/// caption and axis labels; a legend at `legend` when any line has a label.
///
/// # Errors
/// The drawing error, as text.
pub(crate) fn line_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    caption: String,
    (x_desc, y_desc): (&str, &str),
    x: Range<f64>,
    lines: Vec<Line<'_>>,
    legend: SeriesLabelPosition,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let (lo, hi) = y_range(lines.iter().flat_map(|(p, _, _)| p.iter().map(|q| q.1)));
    let any_label = lines.iter().any(|l| !l.2.is_empty());
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(28)
        .y_label_area_size(55)
        .build_cartesian_2d(x, lo..hi)
        .map_err(|e| err(&e))?;
    chart.configure_mesh().x_desc(x_desc).y_desc(y_desc).draw().map_err(|e| err(&e))?;
    for (points, color, label) in lines {
        let s = chart.draw_series(LineSeries::new(points, color)).map_err(|e| err(&e))?;
        if !label.is_empty() {
            s.label(label).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
        }
    }
    if any_label {
        chart
            .configure_series_labels()
            .position(legend)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| err(&e))?;
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn envelope_keeps_extremes_in_time_order() {
        let t: Vec<f64> = (0..10_000).map(|k| k as f64).collect();
        let y: Vec<f64> = t.iter().map(|t| (t * 0.01).sin()).collect();
        let e = envelope(&t, &y, 100);
        assert!(e.len() <= 200);
        assert!(e.windows(2).all(|w| w[1].0 > w[0].0));
        let ymax = e.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert_eq!(ymax, y.iter().copied().fold(f64::MIN, f64::max));
    }

    #[test]
    fn y_range_pads_and_survives_constants_and_nan() {
        assert_eq!(y_range([0.0, 10.0].into_iter()), (-0.5, 10.5));
        assert_eq!(y_range([3.0, 3.0].into_iter()), (2.0, 4.0));
        assert_eq!(y_range([f64::NAN].into_iter()), (-1.0, 1.0));
    }
}
