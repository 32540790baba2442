//! SVG plots of a fit: measured vs fitted force over time, force–displacement and
//! force–velocity loops. Rendered to strings (the caller writes the files).

use mrdamp_core::Error;
use mrdamp_records::DamperRecord;
use plotters::prelude::*;

/// The three plots of a fit, as SVG documents.
#[derive(Clone, Debug, PartialEq)]
pub struct FitPlots {
    /// Measured and fitted force (N) against time (s).
    pub force_time: String,
    /// Force (N) against displacement (mm).
    pub force_displacement: String,
    /// Force (N) against velocity (m/s).
    pub force_velocity: String,
}

fn range(a: &[f64], b: &[f64]) -> (f64, f64) {
    let (lo, hi) =
        a.iter().chain(b).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    let pad = 0.05 * (hi - lo).max(1e-9);
    (lo - pad, hi + pad)
}

fn err(e: impl std::fmt::Display) -> Error {
    Error::data("plot", e.to_string())
}

fn chart(title: &str, xl: &str, x: &[f64], x2: &[f64], y: &[f64], y2: &[f64]) -> Result<String, Error> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (x0, x1) = range(x, x2);
        let (y0, y1) = range(y, y2);
        let mut c = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        c.configure_mesh().x_desc(xl).y_desc("force (N)").draw().map_err(err)?;
        c.draw_series(LineSeries::new(x.iter().copied().zip(y.iter().copied()), BLUE))
            .map_err(err)?
            .label("measured")
            .legend(|(a, b)| PathElement::new(vec![(a, b), (a + 20, b)], BLUE));
        c.draw_series(LineSeries::new(x2.iter().copied().zip(y2.iter().copied()), RED))
            .map_err(err)?
            .label("model")
            .legend(|(a, b)| PathElement::new(vec![(a, b), (a + 20, b)], RED));
        c.configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// Plots `model_force` (N, one value per sample) against the measured force of `rec`, over
/// the samples `range` (at most 20 000 are drawn, evenly thinned).
///
/// # Errors
/// [`Error::InvalidParameter`] when the lengths differ or the range is empty.
pub fn fit_plots(
    rec: &DamperRecord,
    model_force: &[f64],
    range: std::ops::Range<usize>,
    title: &str,
) -> Result<FitPlots, Error> {
    if model_force.len() != rec.len() {
        return Err(Error::invalid(
            "model_force.len",
            model_force.len(),
            format!("must equal {}", rec.len()),
        ));
    }
    let r = range.start.min(rec.len())..range.end.min(rec.len());
    if r.is_empty() {
        return Err(Error::invalid("range", format!("{range:?}"), "must hold at least one sample"));
    }
    let step = r.len().div_ceil(20_000).max(1);
    let idx: Vec<usize> = r.step_by(step).collect();
    let take = |v: &[f64], s: f64| idx.iter().map(|&k| v[k] * s).collect::<Vec<_>>();
    let t: Vec<f64> = idx.iter().map(|&k| rec.time(k)).collect();
    let (f, m) = (take(&rec.force, 1.0), take(model_force, 1.0));
    let x = take(&rec.x, 1e3);
    let v = take(&rec.xdot, 1.0);
    Ok(FitPlots {
        force_time: chart(&format!("{title}: force"), "time (s)", &t, &t, &f, &m)?,
        force_displacement: chart(
            &format!("{title}: force-displacement"),
            "displacement (mm)",
            &x,
            &x,
            &f,
            &m,
        )?,
        force_velocity: chart(&format!("{title}: force-velocity"), "velocity (m/s)", &v, &v, &f, &m)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_three_svgs() {
        let n = 50;
        let x: Vec<f64> = (0..n).map(|k| (k as f64 * 0.1).sin() * 0.01).collect();
        let rec =
            DamperRecord::new(1e-3, 0.0, x, None, vec![1.0; n], (0..n).map(|k| k as f64).collect()).unwrap();
        let p = fit_plots(&rec, &rec.force.clone(), 0..n, "test").unwrap();
        for s in [&p.force_time, &p.force_displacement, &p.force_velocity] {
            assert!(s.starts_with("<svg") && s.contains("measured"));
        }
        assert!(fit_plots(&rec, &[0.0], 0..n, "t").is_err());
    }
}
