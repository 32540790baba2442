//! Every reader of user files, fed arbitrary bytes, returns an error or a value and never
//! panics: the record CSV readers (whole and decimating as it reads), the column reader of
//! `comfort` and `plot`, the network file, the Chebyshev fit file, the road profile CSV, the
//! damper parameter file, the vehicle and controller parameter files, the scenario file and
//! the sweep grid. 2000 cases each by default (a few seconds); set PROPTEST_CASES for more.

use mrdamp_records::{ColumnMap, Units, parse_columns, parse_csv, parse_csv_every};
use mrdamp_scenario::{ControllerSettings, ExpandOptions, SlidingModeSettings, SweepGrid};
use proptest::prelude::*;

/// Bytes that look enough like the files for the readers to go past their first check:
/// a plausible header or opening, then arbitrary bytes, digits, separators and newlines.
fn near_text(prefixes: &'static [&'static str]) -> impl Strategy<Value = Vec<u8>> {
    let token = prop_oneof![
        Just(b",".to_vec()),
        Just(b"\n".to_vec()),
        Just(b"\r\n".to_vec()),
        Just(b"\xEF\xBB\xBF".to_vec()),
        Just(b"1e300".to_vec()),
        Just(b"-0.5".to_vec()),
        Just(b"NaN".to_vec()),
        Just(b"\"".to_vec()),
        Just(b"{".to_vec()),
        Just(b"}".to_vec()),
        Just(b"[".to_vec()),
        Just(b"]".to_vec()),
        Just(b":".to_vec()),
        (0u32..100_000).prop_map(|n| n.to_string().into_bytes()),
        prop::collection::vec(any::<u8>(), 0..8),
    ];
    (prop::sample::select(prefixes), prop::collection::vec(token, 0..64))
        .prop_map(|(p, tokens)| [p.as_bytes().to_vec(), tokens.concat()].concat())
}

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(2000);
    ProptestConfig { cases, ..ProptestConfig::default() }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn record_csv_reader_never_panics(bytes in near_text(&["t,x,v,force\n", "t,x,voltage,force,temperature\n0,", "\"t\",\"D\",\"Y\",\"V\",\"F\",\"fs\",\n", ""])) {
        let text = String::from_utf8_lossy(&bytes);
        for units in [Units::Si, Units::Dyke] {
            let _ = parse_csv(&text, "fuzz.csv", &ColumnMap::of(units));
        }
        let _ = mrdamp_experiments::networks::records::parse_csv(&text, "fuzz.csv", ["t", "x", "v", "force"], Units::Si, 1e-3);
    }

    #[test]
    fn decimating_record_reader_never_panics(bytes in near_text(&["t,x,v,force\n", "\"t\",\"D\",\"Y\",\"V\",\"F\",\"fs\",\n0,", ""])) {
        for (units, step) in [(Units::Si, 1), (Units::Dyke, 3)] {
            let _ = parse_csv_every(&bytes[..], "fuzz.csv", &ColumnMap::of(units), step);
        }
    }

    #[test]
    fn column_reader_never_panics(bytes in near_text(&["t,body_acceleration,sws\n", "t,x\n0,", ""])) {
        let _ = parse_columns(&String::from_utf8_lossy(&bytes), "fuzz.csv", &["body_acceleration", "sws"]);
    }

    #[test]
    fn damper_parameter_file_reader_never_panics(bytes in near_text(&["{\"model\":\"bingham\",\"parameters\":{", "{\"model\":\"modified-bouc-wen\",", ""])) {
        if let Ok(model) = mrdamp_bouc_wen::ParametricModel::from_json_str(&String::from_utf8_lossy(&bytes), "fuzz.json") {
            let _ = model.damper();
        }
    }

    #[test]
    fn vehicle_parameter_file_reader_never_panics(bytes in near_text(&["{\"m_s\":1460,\"front\":{", "{\"front\":{\"k_s\":", ""])) {
        let _ = mrdamp_plants::VehicleParams::from_json("fuzz.json", &String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn controller_parameter_file_reader_never_panics(bytes in near_text(&["{\"skyhook\":{\"c_sky\":", "{\"sliding_mode\":{", ""])) {
        let (mut controllers, mut sliding_mode) = (ControllerSettings::default(), SlidingModeSettings::default());
        let _ = mrdamp_scenario::apply_controller_params("fuzz.json", &String::from_utf8_lossy(&bytes), &mut controllers, &mut sliding_mode);
    }

    #[test]
    fn scenario_file_reader_never_panics(bytes in near_text(&["plant = \"quarter-car\"\nroad = ", "{\"plant\":\"seat\",\"sim\":{", ""])) {
        let _ = mrdamp_scenario::scenario_from_toml("fuzz.toml", &String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn sweep_grid_reader_never_panics(bytes in near_text(&["[base]\nplant = \"quarter-car\"\n[grid]\nseeds = ", "[grid]\nroad.speed = { start = ", ""])) {
        if let Ok(grid) = toml::from_str::<SweepGrid>(&String::from_utf8_lossy(&bytes))
            && grid.len() <= 1000
        {
            let _ = mrdamp_scenario::expand(&grid, &ExpandOptions::default());
        }
    }

    #[test]
    fn network_reader_never_panics(bytes in near_text(&["{\"spec\":", "{\"spec\":{\"kind\":\"inverse-rnn\"},\"mlp\":{\"sizes\":[", ""])) {
        let _ = mrdamp_nn::Narx::from_json("fuzz.json", &String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn chebyshev_fit_reader_never_panics(bytes in near_text(&["{\"kind\":\"dyke\",", "{\"kind\":\"surface\",\"fit\":{", ""])) {
        let _ = mrdamp_experiments::chebyshev::ChebyshevFitFile::from_json(&String::from_utf8_lossy(&bytes), "fuzz.json");
    }

    #[test]
    fn road_csv_reader_never_panics(bytes in near_text(&["t,x\n", "T,displacement\n0,", "\u{feff}t,x_r\n", ""])) {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("road.csv");
        std::fs::write(&path, &bytes).unwrap();
        let _ = mrdamp_road::SampledProfile::from_csv(&path);
    }
}

/// A real network file, truncated at every 997th byte, is refused, never a panic.
#[test]
fn truncated_shipped_network_is_refused_at_every_cut() {
    let root =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/networks/inverse-rnn.json");
    let text = std::fs::read_to_string(root).unwrap();
    for cut in (0..text.len()).step_by(997) {
        assert!(mrdamp_nn::Narx::from_json("cut.json", &text[..cut]).is_err(), "cut at {cut}");
    }
}
