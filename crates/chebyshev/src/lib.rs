#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod basis;
mod lsq;
mod quadrature;
mod range;
mod record;
mod series;
mod surface;
mod weave;

pub use basis::{basis, chebyshev_t, clenshaw};
pub use lsq::fit_least_squares;
pub use quadrature::{Grid, gauss_chebyshev_nodes};
pub use range::Range;
pub use record::{SineTest, run_prescribed};
pub use series::{ChebyshevSeries, Evaluator, MAX_TERMS};
pub use surface::{Surface, SurfacePoint};
pub use weave::{
    DataSet, FAMILY_FREQUENCY, SET_2D_VOLTAGE, TIME_SPAN, WeaveConfig, WovenFit, weave_fit, weave_surface,
};
