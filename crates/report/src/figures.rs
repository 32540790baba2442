//! Every figure of the vehicle and seat studies, in thesis order.

use mrdamp_core::Error;
use mrdamp_experiments::seat::SeatConfig;
use mrdamp_experiments::vehicle::VehicleConfig;

use crate::seat_figures::{fig_7_9_svg, fig_7_10_svg};
use crate::vehicle_figures::{fig_6_8_svg, fig_6_9_svg, fig_6_10_svg, fig_6_11_svg};

/// Every figure: `(file name, SVG document)`, in thesis order (6.8, 6.9, 6.10, 6.11, 7.9,
/// 7.10). Runs the studies it needs on `vehicle` and `seat` (about 30 closed-loop runs).
///
/// # Errors
/// Invalid configs (e.g. no random seed), a missing or invalid network, a failed run, or a
/// drawing failure ([`Error::Data`] naming the figure).
pub fn figures(vehicle: &VehicleConfig, seat: &SeatConfig) -> Result<Vec<(String, String)>, Error> {
    Ok(vec![
        ("fig-6.8.svg".to_string(), fig_6_8_svg(vehicle)?),
        ("fig-6.9.svg".to_string(), fig_6_9_svg(vehicle)?),
        ("fig-6.10.svg".to_string(), fig_6_10_svg(vehicle)?),
        ("fig-6.11.svg".to_string(), fig_6_11_svg(vehicle)?),
        ("fig-7.9.svg".to_string(), fig_7_9_svg(seat)?),
        ("fig-7.10.svg".to_string(), fig_7_10_svg(seat)?),
    ])
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use std::path::{Path, PathBuf};

    use mrdamp_nn::{Narx, NarxSpec, NetworkKind, Normalisation};

    use mrdamp_experiments::seat::SeatConfig;
    use mrdamp_experiments::vehicle::VehicleConfig;

    use super::*;
    use crate::vehicle_figures::fig_6_9_svg;

    /// Untrained (all-zero) networks of the thesis structure: the inverse one outputs its
    /// normalisation mean voltage (1 V), the direct one its mean force (0 N). They exercise the
    /// real inverse-RNN and neural-damper paths while the shipped networks may not exist.
    fn zero_networks(dir: &Path) -> (PathBuf, PathBuf) {
        std::fs::create_dir_all(dir).unwrap();
        let write = |kind: NetworkKind, mean: [f64; 3], std: [f64; 3]| {
            let net = Narx::zeros(NarxSpec::thesis(kind), Normalisation { mean, std }).unwrap();
            let path = dir.join(format!("{}.json", kind.name()));
            std::fs::write(&path, net.to_json().unwrap()).unwrap();
            path
        };
        let inverse = write(NetworkKind::InverseRnn, [0.0, 0.0, 1.0], [500.0, 0.01, 1.0]);
        let direct = write(NetworkKind::DirectRnn, [1.0, 0.0, 0.0], [1.0, 0.01, 500.0]);
        (inverse, direct)
    }

    /// Short runs: 1 s bump and HILS, a 2 s random road (df = 0.5 Hz: 40 bins in the band).
    fn short_configs(dir: &Path) -> (VehicleConfig, SeatConfig) {
        let (inverse, direct) = zero_networks(dir);
        let vehicle = VehicleConfig {
            bump_duration: 1.0,
            random_duration: 2.0,
            random_seeds: vec![3],
            hils_duration: 1.0,
            inverse_network: inverse.clone(),
            direct_network: direct,
            ..VehicleConfig::standard(dir)
        };
        let seat = SeatConfig {
            bump_duration: 1.0,
            random_duration: 2.0,
            random_seeds: vec![3],
            ..SeatConfig::standard(inverse)
        };
        (vehicle, seat)
    }

    const LABELS: [&str; 12] = [
        "conventional passive",
        "MR passive",
        "SMC + CS",
        "SMC + inverse RNN",
        "Pas/Pas",
        "Pas/Con",
        "Con/Pas",
        "Con/Con",
        "passive vehicle",
        "controlled vehicle",
        "HILS (rig in the loop)",
        "direct RNN damper",
    ];

    fn count(s: &str, pat: &str) -> usize {
        s.matches(pat).count()
    }

    /// Polylines of more than two points: the data lines (mesh lines, axes and legend samples
    /// are two-point polylines).
    fn data_lines(svg: &str) -> usize {
        svg.split("<polyline")
            .skip(1)
            .filter(|el| {
                let points = el.split("points=\"").nth(1).and_then(|p| p.split('"').next()).unwrap_or("");
                points.split_whitespace().count() > 2
            })
            .count()
    }

    #[test]
    fn figures_are_well_formed_svg_with_every_series_and_deterministic() {
        let dir = std::env::temp_dir().join(format!("mrdamp-figures-ch67-{}", std::process::id()));
        let (vehicle, seat) = short_configs(&dir);
        let figs = figures(&vehicle, &seat).unwrap();
        let names: Vec<&str> = figs.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            ["fig-6.8.svg", "fig-6.9.svg", "fig-6.10.svg", "fig-6.11.svg", "fig-7.9.svg", "fig-7.10.svg"]
        );
        // Per figure: (labelled lines, unlabelled lines, panels).
        let expected = [
            (4 * 3 + 2, 1, 5),     // 6.8: road; SWS, BA, DTL × 4 systems; voltage × 2 controlled
            (4 * 3 + 2 * 2, 0, 5), // 6.9: three spectra × 4; voltage and its zoom × 2
            (4 * 3 + 2, 0, 4),     // 6.10: SWS, BA, DTL × 4; voltage × 2
            (2, 1, 2),             // 6.11: HILS and RNN body displacement; their difference
            (2 + 4 * 2, 0, 3),     // 7.9: body under Pas and Con vehicles; travel, acceleration × 4
            (2 + 4 * 2, 0, 3),     // 7.10: the same, as spectra
        ];
        for ((name, svg), (labelled, plain, panels)) in figs.iter().zip(expected) {
            assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{name}");
            assert_eq!(count(svg, "<svg"), 1, "{name}");
            assert_eq!(data_lines(svg), labelled + plain, "{name}: series");
            let legend_entries: usize = LABELS.iter().map(|l| count(svg, &format!("\n{l}\n</text>"))).sum();
            assert_eq!(legend_entries, labelled, "{name}: legend entries");
            assert_eq!(count(svg, "Fig "), panels, "{name}: panels");
            assert!(!svg.contains("NaN") && !svg.contains("inf"), "{name}: non-finite value");
            assert!(svg.len() < 2_000_000, "{name}: {} bytes", svg.len());
        }
        for label in ["conventional passive", "MR passive", "SMC + CS", "SMC + inverse RNN"] {
            assert!(figs[0].1.contains(label), "fig 6.8 legend lacks {label}");
        }
        for label in ["Pas/Pas", "Pas/Con", "Con/Pas", "Con/Con", "passive vehicle", "controlled vehicle"] {
            assert!(figs[4].1.contains(label), "fig 7.9 legend lacks {label}");
        }
        // Same configs, same bytes (one figure re-run: the drawing is the same code for all).
        assert_eq!(fig_6_9_svg(&vehicle).unwrap(), figs[1].1);
        std::fs::remove_dir_all(&dir).ok();
    }
}
