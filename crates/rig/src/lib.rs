#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod config;
mod files;
mod head;
mod hils;
mod program;
mod record;
mod rig;
mod session;
mod thermal;

pub use config::{LVDT_RESOLUTION, RD_1005_3_FULL_SCALE, RigConfig, TEMPERATURE_RANGE, VOLTAGE_RANGE};
pub use files::{
    CSV_COLUMNS, CSV_UNITS, ColumnInfo, RecordSettings, parse_csv, read_record, read_settings, sidecar_path,
    to_csv, write_record,
};
pub use hils::RigDamper;
pub use program::{MAX_SAMPLES, Program, ProgramSpec, THESIS_DT};
pub use record::{RigRecord, RigTruth};
pub use rig::Rig;
pub use session::{LOAD_CELL_STREAM, RigSample, RigSession};
pub use thermal::{DamperInfo, Isothermal, TemperatureLaw, ThermalDamper};
