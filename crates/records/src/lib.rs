#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod bounds;
mod columns;
mod csv;
mod csv_every;
mod ops;
mod quality;
mod record;
pub mod table;
mod units;

pub use bounds::{
    MAX_RESAMPLED_PER_ROW, MAX_RESAMPLED_SAMPLES, MIN_RECORD_SAMPLES, check_sample_interval, resampled_len,
};
pub use columns::{SampledColumn, parse_column, parse_columns, read_column, read_columns};
pub use csv::{
    Channel, parse_csv, parse_csv_resampled, parse_csv_resampled_with_gaps, read_csv, read_csv_resampled,
    read_csv_resampled_with_gaps, to_csv,
};
pub use csv_every::{parse_csv_every, read_csv_every};
pub use mrdamp_core::PhysicalRange;
pub use quality::{
    DataQuality, GAP_FACTOR, Offset, QualityConfig, SaturatedInterval, TimeGap, assess, find_gaps,
};
pub use record::{DamperRecord, Motion, VelocitySource, differentiate};
pub use table::{CsvLines, CsvText};
pub use units::{ColumnMap, ColumnSpec, Units};
