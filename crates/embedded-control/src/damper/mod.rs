//! The damper controllers (thesis §5.7, §6.3.2): each turns the system controller's desired
//! force `F_d` (N) into a coil voltage (V) once per sample, from the sensor values it reads.

mod continuous;
mod heaviside;
mod inverse;
mod signum;

pub use continuous::{ContinuousState, ContinuousStateParams};
pub use heaviside::{Heaviside, HeavisideParams};
pub use inverse::{InverseModel, InverseRnn, InverseRnnParams};
pub use signum::{MAX_LEVELS, Signum, SignumParams};
