//! SVG figures of the network validations: Figs 5.7, 5.9, 5.12, 5.14–5.16 (time histories)
//! and 5.18 (the room-temperature inverse RNN at 0 °C, with loops).

use mrdamp_core::{Error, Result};
use mrdamp_experiments::networks::{
    NetworksConfig, ROOM_TEMPERATURE, TwoStep, damper_record, two_step, validation_record,
};
use mrdamp_nn::Narx;
use plotters::prelude::*;

type TraceSeries<'a> = (&'a str, Vec<(f64, f64)>, RGBColor);

/// One panel: a title, axis labels and named series.
struct TracePanel<'a> {
    title: String,
    x_label: &'a str,
    y_label: &'a str,
    series: Vec<TraceSeries<'a>>,
}

const MEASURED: RGBColor = RGBColor(0, 0, 0);
const NETWORK: RGBColor = RGBColor(220, 30, 30);

fn pts(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().zip(y).map(|(a, b)| (*a, *b)).collect()
}

fn range(series: &[TraceSeries<'_>], pick: impl Fn(&(f64, f64)) -> f64) -> std::ops::Range<f64> {
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.1.iter().map(&pick))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !(lo.is_finite() && hi.is_finite()) {
        return 0.0..1.0;
    }
    let pad = ((hi - lo) * 0.06).max(1e-9);
    (lo - pad)..(hi + pad)
}

fn draw(panels: &[TracePanel<'_>], cols: usize, size: (u32, u32)) -> std::result::Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let rows = panels.len().div_ceil(cols);
        let areas = root.split_evenly((rows, cols));
        for (area, p) in areas.iter().zip(panels) {
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(32)
                .y_label_area_size(60)
                .build_cartesian_2d(range(&p.series, |q| q.0), range(&p.series, |q| q.1))
                .map_err(|e| e.to_string())?;
            chart.configure_mesh().x_desc(p.x_label).y_desc(p.y_label).draw().map_err(|e| e.to_string())?;
            for (name, data, c) in &p.series {
                let c = *c;
                chart
                    .draw_series(LineSeries::new(data.clone(), &c))
                    .map_err(|e| e.to_string())?
                    .label(*name)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

fn plot_err(figure: &'static str) -> impl Fn(String) -> Error {
    move |e| Error::data(figure, format!("drawing failed: {e}"))
}

/// Figs 5.7 and 5.12: a direct network (FNN one-step, RNN free-run) on validation set 1
/// at room temperature, `F` measured against `F̂`.
///
/// # Errors
/// As [`validation_record`]; [`Error::Data`] if drawing fails.
pub fn direct_figure(cfg: &NetworksConfig, net: &Narx, figure: &'static str) -> Result<String> {
    let (_, rec) = validation_record(cfg, 1, ROOM_TEMPERATURE)?;
    let d = damper_record(&rec);
    let (e0, x, y) = net.spec.direction.channels(&d);
    let f_hat = net.predict(e0, x, y)?;
    let panel = TracePanel {
        title: format!(
            "Fig {figure}: {} on validation set 1 (A = 0.008 m, V = 3 V), virtual rig",
            net.spec.kind()
        ),
        x_label: "t (s)",
        y_label: "F (N)",
        series: vec![
            ("F (rig)", pts(&rec.times(), &rec.force), MEASURED),
            ("F^ (network)", pts(&rec.times(), &f_hat), NETWORK),
        ],
    };
    draw(&[panel], 1, (1000, 450)).map_err(plot_err(figure))
}

/// The two panels of an inverse figure: (a) `v` against `v̂`, (b) `F` against `F̃`.
fn inverse_panels<'a>(figure: &str, what: &str, r: &TwoStep) -> Vec<TracePanel<'a>> {
    vec![
        TracePanel {
            title: format!("Fig {figure}(a) {what}: voltage"),
            x_label: "t (s)",
            y_label: "v (V)",
            series: vec![
                ("v", pts(&r.t, &r.voltage), MEASURED),
                ("v^", pts(&r.t, &r.predicted_voltage), NETWORK),
            ],
        },
        TracePanel {
            title: format!("Fig {figure}(b) {what}: force"),
            x_label: "t (s)",
            y_label: "F (N)",
            series: vec![
                ("F", pts(&r.t, &r.force), MEASURED),
                ("F~ (replayed v^)", pts(&r.t, &r.force_tilde), NETWORK),
            ],
        },
    ]
}

/// Figs 5.9 (inverse FNN, set 2) and 5.14–5.16 (inverse RNN, sets 1–3): the two-step test.
///
/// # Errors
/// As [`two_step`]; [`Error::Data`] if drawing fails.
pub fn inverse_figure(cfg: &NetworksConfig, net: &Narx, set: u8, figure: &'static str) -> Result<String> {
    let r = two_step(cfg, net, set, ROOM_TEMPERATURE)?;
    let what = format!("{} two-step test, validation set {set}", net.spec.kind());
    draw(&inverse_panels(figure, &what, &r), 1, (1000, 800)).map_err(plot_err(figure))
}

/// Fig 5.18: the room-temperature inverse RNN on validation set 3 at the cold temperature:
/// (a) voltage, (b) force, (c) force–displacement, (d) force–velocity (true head velocity).
///
/// # Errors
/// [`Error::Data`] if drawing fails.
pub fn fig_5_18(r: &TwoStep) -> Result<String> {
    let what = format!("inverse RNN (20 degC) at {} degC, set 3", r.temperature);
    let mut panels = inverse_panels("5.18", &what, r);
    let mm: Vec<f64> = r.x.iter().map(|x| 1e3 * x).collect();
    panels.push(TracePanel {
        title: "Fig 5.18(c) force-displacement".into(),
        x_label: "x (mm)",
        y_label: "F (N)",
        series: vec![("F", pts(&mm, &r.force), MEASURED), ("F~", pts(&mm, &r.force_tilde), NETWORK)],
    });
    panels.push(TracePanel {
        title: "Fig 5.18(d) force-velocity".into(),
        x_label: "velocity (m/s)",
        y_label: "F (N)",
        series: vec![
            ("F", pts(&r.velocity, &r.force), MEASURED),
            ("F~", pts(&r.velocity, &r.force_tilde), NETWORK),
        ],
    });
    draw(&panels, 2, (1200, 900)).map_err(plot_err("5.18"))
}
