//! Each setting of a run by its field path in the [`crate::Scenario`] (`sim.dt`,
//! `sliding_mode.m_0`, `road.speed`), which the library's errors name, and what each front
//! end calls it: the flag of `mrdamp simulate` (`--dt`, `--smc-m0`, `--speed`) and the
//! keyword of `mrdamp.simulate` (`dt`, `smc_m0`, `speed`). An error is put in a front end's
//! words once, by [`in_words`], where the front end reports it.

use mrdamp_core::{Changed, Error};

/// One setting: its field path and its names in each front end.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SettingName {
    /// The field path in the scenario (`sim.dt`).
    pub path: &'static str,
    /// The command-line flag (`--dt`).
    pub flag: &'static str,
    /// The Python keyword (`dt`).
    pub keyword: &'static str,
}

const fn setting(path: &'static str, flag: &'static str, keyword: &'static str) -> SettingName {
    SettingName { path, flag, keyword }
}

/// Every setting of `mrdamp simulate` and `mrdamp.simulate`, by field path.
pub const SETTINGS: &[SettingName] = &[
    setting("plant", "--plant", "plant"),
    setting("road", "--road", "road"),
    setting("road.speed", "--speed", "speed"),
    setting("suspension", "--suspension", "suspension"),
    setting("base", "--base", "base"),
    setting("network", "--network", "network"),
    setting("sim.duration", "--duration", "duration"),
    setting("sim.dt", "--dt", "dt"),
    setting("sim.substeps", "--substeps", "substeps"),
    setting("mr_damper", "--damper-params", "damper_params"),
    setting("vehicle.params", "--vehicle-params", "vehicle_params"),
    setting("vehicle.speed", "--speed", "speed"),
    setting("controllers", "--controller-params", "controller_params"),
    setting("sliding_mode", "--smc-*", "smc_*"),
    setting("sliding_mode.lambda", "--smc-lambda", "smc_lambda"),
    setting("sliding_mode.mu", "--smc-mu", "smc_mu"),
    setting("sliding_mode.phi", "--smc-phi", "smc_phi"),
    setting("sliding_mode.boundary", "--smc-boundary", "smc_boundary"),
    setting("sliding_mode.c_ref", "--smc-c-ref", "smc_c_ref"),
    setting("sliding_mode.k_ref", "--smc-k-ref", "smc_k_ref"),
    setting("sliding_mode.m_0", "--smc-m0", "smc_m0"),
    setting("sliding_mode.m_ref", "--smc-m-ref", "smc_m_ref"),
];

/// An error of a part of the scenario with its field under that part's path (`dt` → `sim.dt`),
/// as the library names the field of every error of a scenario's settings.
pub fn under(part: &str, e: Error) -> Error {
    match e {
        Error::InvalidParameter { field, value, expected } => {
            Error::InvalidParameter { field: format!("{part}.{field}"), value, expected }
        }
        other => other,
    }
}

/// The setting `path` parsed from `text` by `T`'s `FromStr` (a plant, a road name, a
/// suspension): where a front end reads a setting's text, the one parse of it. A bad value is
/// reported under `path` (`base = sky: …`, parsed as a suspension), for [`in_words`].
///
/// # Errors
/// `T`'s error, an invalid parameter's field replaced by `path`.
pub fn parse<T: std::str::FromStr<Err = Error>>(path: &str, text: &str) -> Result<T, Error> {
    text.parse().map_err(|e: Error| match e {
        Error::InvalidParameter { value, expected, .. } => Error::invalid(path, value, expected),
        other => other,
    })
}

/// A front end, which names the settings in its own words.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrontEnd {
    /// `mrdamp simulate`: flags.
    Cli,
    /// `mrdamp.simulate`: keywords.
    Python,
}

/// The front end's name of the field path `path`: the setting whose path is `path`, or the
/// longest that holds it followed by the rest of the path (`controllers.skyhook.c_sky` →
/// `--controller-params skyhook.c_sky`); a path of no setting as it is.
pub fn name_of(path: &str, front: FrontEnd) -> String {
    let holder = SETTINGS
        .iter()
        .filter(|s| path == s.path || path.strip_prefix(s.path).is_some_and(|rest| rest.starts_with('.')))
        .max_by_key(|s| s.path.len());
    let Some(setting) = holder else { return path.to_string() };
    let name = match front {
        FrontEnd::Cli => setting.flag,
        FrontEnd::Python => setting.keyword,
    };
    match path[setting.path.len()..].strip_prefix('.') {
        Some(rest) => format!("{name} {rest}"),
        None => name.to_string(),
    }
}

/// The settings that name a file, whose errors' source is `PATH FILE` (`mr_damper
/// params.json`).
const FILE_SETTINGS: [&str; 3] = ["mr_damper", "vehicle.params", "controllers"];

/// A source `PATH FILE` of a file setting in the front end's words; any other source (a
/// file's own path) as it is.
fn source_in_words(source: String, front: FrontEnd) -> String {
    match source.split_once(' ') {
        Some((path, file)) if FILE_SETTINGS.contains(&path) => format!("{} {file}", name_of(path, front)),
        _ => source,
    }
}

/// The error `e` of a run's settings in the front end's words: the field of an invalid
/// parameter, and the setting that named a file of malformed data or a failing device.
pub fn in_words(e: Error, front: FrontEnd) -> Error {
    match e {
        Error::InvalidParameter { field, value, expected } => {
            Error::InvalidParameter { field: name_of(&field, front), value, expected }
        }
        Error::Data { source_name, message } => {
            Error::Data { source_name: source_in_words(source_name, front), message }
        }
        Error::Io { path, message } => Error::Io { path: source_in_words(path, front), message },
        Error::Unstable { time, state, value, changed } => {
            let changed =
                changed.into_iter().map(|c| Changed { field: name_of(&c.field, front), ..c }).collect();
            Error::Unstable { time, state, value, changed }
        }
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_front_end_names_a_path_in_its_words() {
        assert_eq!(name_of("sliding_mode.m_0", FrontEnd::Cli), "--smc-m0");
        assert_eq!(name_of("sliding_mode.m_0", FrontEnd::Python), "smc_m0");
        assert_eq!(name_of("road.speed", FrontEnd::Cli), "--speed");
        assert_eq!(name_of("controllers.skyhook", FrontEnd::Cli), "--controller-params skyhook");
        assert_eq!(name_of("controllers.skyhook", FrontEnd::Python), "controller_params skyhook");
        assert_eq!(name_of("sim.divergence_limit", FrontEnd::Cli), "sim.divergence_limit");
        let e = in_words(Error::data("mr_damper p.json", "bad"), FrontEnd::Cli);
        assert_eq!(e.to_string(), Error::data("--damper-params p.json", "bad").to_string());
        let own = in_words(Error::data("road 1.csv", "line 3: bad"), FrontEnd::Cli);
        assert!(own.to_string().starts_with("road 1.csv: line 3"), "a file's own path stays: {own}");
        let e = in_words(Error::invalid("plant", "bus", "must be …"), FrontEnd::Python);
        assert!(e.to_string().starts_with("plant = bus"), "{e}");
    }

    #[test]
    fn every_path_and_name_is_one_setting() {
        for (i, a) in SETTINGS.iter().enumerate() {
            for b in &SETTINGS[i + 1..] {
                assert_ne!(a.path, b.path);
            }
            assert!(a.flag.starts_with("--") && !a.keyword.contains('-'), "{a:?}");
        }
    }
}
