//! SVG figures of chapter 4: the force surfaces (Figs 4.4, 4.6, 4.8 as heat maps with the
//! grid points marked) and the validations (Figs 4.5, 4.7, 4.9–4.11 and the §4.6 repeats:
//! force history, force–displacement and force–velocity loops).

use mrdamp_core::{Error, Result};
use mrdamp_experiments::chebyshev::{StoredFit, ValidationTrace};
use plotters::prelude::*;

fn e<E: std::fmt::Display>(err: E) -> String {
    err.to_string()
}

fn to_error(what: &str) -> impl Fn(String) -> Error + '_ {
    move |m| Error::data(what, format!("drawing failed: {m}"))
}

/// Blue (low) – white – red (high) for `s ∈ [0, 1]`.
fn heat(s: f64) -> RGBColor {
    let s = s.clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64, t: f64| (a + (b - a) * t).round() as u8;
    if s < 0.5 {
        let t = s / 0.5;
        RGBColor(lerp(30.0, 255.0, t), lerp(70.0, 255.0, t), lerp(200.0, 255.0, t))
    } else {
        let t = (s - 0.5) / 0.5;
        RGBColor(lerp(255.0, 200.0, t), lerp(255.0, 30.0, t), lerp(255.0, 30.0, t))
    }
}

/// The fitted surface `F̂(x, ẋ)` over the fit's normalisation rectangle (at `voltage` V for a
/// 3-D fit) as a heat map, with the grid points of eq 4.17 as circles; `title` heads it.
///
/// # Errors
/// [`Error::InvalidParameter`] when a 3-D fit has no voltage; [`Error::Data`] if drawing fails.
pub fn surface_svg(fit: &StoredFit, voltage: Option<f64>, title: &str) -> Result<String> {
    let s = &fit.series;
    let u = match (s.dim(), voltage) {
        (3, Some(u)) => Some(u),
        (3, None) => return Err(Error::invalid("voltage", "none", "a 3-D surface needs a voltage (V)")),
        _ => None,
    };
    let (xr, vr) = (s.ranges()[0], s.ranges()[1]);
    let n = 60;
    let mut ev = s.evaluator();
    let mut cells = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            let x = xr.min + (i as f64 + 0.5) / n as f64 * (xr.max - xr.min);
            let v = vr.min + (j as f64 + 0.5) / n as f64 * (vr.max - vr.min);
            let f = match u {
                Some(u) => ev.eval3(x, v, u),
                None => ev.eval2(x, v),
            };
            cells.push((x, v, f));
        }
    }
    let (lo, hi) =
        cells.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| (a.min(c.2), b.max(c.2)));
    let mut svg = String::new();
    draw_surface(&mut svg, &cells, n, (lo, hi), fit, title).map_err(to_error("surface plot"))?;
    Ok(svg)
}

fn draw_surface(
    svg: &mut String,
    cells: &[(f64, f64, f64)],
    n: usize,
    (lo, hi): (f64, f64),
    fit: &StoredFit,
    title: &str,
) -> std::result::Result<(), String> {
    let (xr, vr) = (fit.series.ranges()[0], fit.series.ranges()[1]);
    let root = SVGBackend::with_string(svg, (820, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let (main, bar) = root.split_horizontally(720);
    let mut chart = ChartBuilder::on(&main)
        .caption(title, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(1e3 * xr.min..1e3 * xr.max, vr.min..vr.max)
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("displacement x (mm)")
        .y_desc("velocity (m/s)")
        .draw()
        .map_err(e)?;
    let (dx, dv) = (1e3 * (xr.max - xr.min) / n as f64, (vr.max - vr.min) / n as f64);
    let span = (hi - lo).max(1e-9);
    chart
        .draw_series(cells.iter().map(|&(x, v, f)| {
            let (cx, cv) = (1e3 * x, v);
            Rectangle::new(
                [(cx - dx / 2.0, cv - dv / 2.0), (cx + dx / 2.0, cv + dv / 2.0)],
                heat((f - lo) / span).filled(),
            )
        }))
        .map_err(e)?;
    let (xs, vs) = (fit.grid.physical_nodes(0), fit.grid.physical_nodes(1));
    chart
        .draw_series(
            xs.iter()
                .flat_map(|&x| vs.iter().map(move |&v| Circle::new((1e3 * x, v), 2, BLACK.stroke_width(1)))),
        )
        .map_err(e)?;
    // Colour bar with its end values (N).
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(40)
        .margin_bottom(50)
        .y_label_area_size(0)
        .right_y_label_area_size(60)
        .build_cartesian_2d(0.0..1.0, lo..hi.max(lo + 1e-9))
        .map_err(e)?;
    cb.configure_mesh().disable_mesh().disable_x_axis().y_desc("F (N)").draw().map_err(e)?;
    let steps = 50;
    cb.draw_series((0..steps).map(|k| {
        let a = lo + span * k as f64 / steps as f64;
        let b = lo + span * (k + 1) as f64 / steps as f64;
        Rectangle::new([(0.0, a), (1.0, b)], heat((k as f64 + 0.5) / steps as f64).filled())
    }))
    .map_err(e)?;
    root.present().map_err(e)
}

/// A validation figure: (a) force history, (b) force–displacement loop, (c) force–velocity
/// loop, reference in blue, Chebyshev prediction in red.
///
/// # Errors
/// [`Error::Data`] if drawing fails.
pub fn validation_svg(trace: &ValidationTrace, title: &str) -> Result<String> {
    let mut svg = String::new();
    draw_validation(&mut svg, trace, title).map_err(to_error("validation plot"))?;
    Ok(svg)
}

fn bounds(a: &[f64], b: &[f64]) -> std::ops::Range<f64> {
    let (lo, hi) =
        a.iter().chain(b).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| (l.min(x), h.max(x)));
    let pad = 0.05 * (hi - lo).max(1e-9);
    lo - pad..hi + pad
}

fn draw_validation(svg: &mut String, tr: &ValidationTrace, title: &str) -> std::result::Result<(), String> {
    let root = SVGBackend::with_string(svg, (1100, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let (top, bottom) = root.split_vertically(400);
    let (left, right) = bottom.split_horizontally(550);
    let t: Vec<f64> = (0..tr.reference.len()).map(|k| k as f64 * tr.dt).collect();
    let fr = bounds(&tr.reference, &tr.predicted);
    let red = RGBColor(200, 0, 0);
    let t_end = t.last().copied().unwrap_or(1.0);
    let mut c = ChartBuilder::on(&top)
        .caption(format!("{title} (a) force"), ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, fr.clone())
        .map_err(e)?;
    c.configure_mesh().x_desc("t (s)").y_desc("F (N)").draw().map_err(e)?;
    c.draw_series(LineSeries::new(t.iter().copied().zip(tr.reference.iter().copied()), &BLUE))
        .map_err(e)?
        .label("reference")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    c.draw_series(LineSeries::new(t.iter().copied().zip(tr.predicted.iter().copied()), &red))
        .map_err(e)?
        .label("Chebyshev")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], red));
    c.configure_series_labels().border_style(BLACK).background_style(WHITE).draw().map_err(e)?;
    let xmm: Vec<f64> = tr.x.iter().map(|x| 1e3 * x).collect();
    for (area, (name, xs, label)) in [
        (&left, ("(b) force-displacement", &xmm, "x (mm)")),
        (&right, ("(c) force-velocity", &tr.xdot, "velocity (m/s)")),
    ] {
        let mut c = ChartBuilder::on(area)
            .caption(format!("{title} {name}"), ("sans-serif", 14))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(60)
            .build_cartesian_2d(bounds(xs, xs), fr.clone())
            .map_err(e)?;
        c.configure_mesh().x_desc(label).y_desc("F (N)").draw().map_err(e)?;
        c.draw_series(LineSeries::new(xs.iter().copied().zip(tr.reference.iter().copied()), &BLUE))
            .map_err(e)?;
        c.draw_series(LineSeries::new(xs.iter().copied().zip(tr.predicted.iter().copied()), &red))
            .map_err(e)?;
    }
    root.present().map_err(e)
}
