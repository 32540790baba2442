//! The three models behind the FMUs, each a [`FmuModel`] with its variable table.

mod choice;
pub mod controller;
pub mod damper;
pub mod quarter_car;
mod setup;

use std::path::Path;
use std::rc::Rc;

use mrdamp_core::Error;

use crate::io::Io;
use crate::variables::ModelInfo;

pub use controller::ControllerFmu;
pub use damper::DamperFmu;
pub use quarter_car::QuarterCarFmu;

/// A model behind an FMU.
pub trait FmuModel: Sized {
    /// Its identity and variable table.
    fn info() -> ModelInfo;
    /// Builds it from the parameters and inputs in `io` at the end of initialisation and
    /// writes its outputs; `resources` is the FMU's `resources/` folder.
    ///
    /// # Errors
    /// A parameter out of its range (named), a missing resource.
    fn initialize(io: &Rc<Io>, resources: Option<&Path>) -> Result<Self, Error>;
    /// Advances from `time` (s) by `step` (s) and writes the outputs at `time + step`.
    ///
    /// # Errors
    /// A step the model cannot take (named), a parameter out of range, divergence.
    fn do_step(&mut self, io: &Io, time: f64, step: f64) -> Result<(), Error>;
    /// Brings the outputs up to date with the inputs set since (direct feedthrough).
    fn update_outputs(&mut self, io: &Io);
}

/// Which FMU an instance is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelKind {
    /// `mrdamp-damper.fmu`.
    Damper,
    /// `mrdamp-controller.fmu`.
    Controller,
    /// `mrdamp-quarter-car.fmu`.
    QuarterCar,
}

impl ModelKind {
    /// All three.
    pub const ALL: [Self; 3] = [Self::Damper, Self::Controller, Self::QuarterCar];

    /// Its identity and variable table.
    pub fn info(self) -> ModelInfo {
        match self {
            Self::Damper => DamperFmu::info(),
            Self::Controller => ControllerFmu::info(),
            Self::QuarterCar => QuarterCarFmu::info(),
        }
    }

    /// The kind whose instantiation token is `token`.
    pub fn from_token(token: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.info().token() == token)
    }
}

/// Any of the three models.
#[derive(Debug)]
pub enum AnyModel {
    /// The damper.
    Damper(Box<DamperFmu>),
    /// The controller.
    Controller(Box<ControllerFmu>),
    /// The quarter car.
    QuarterCar(Box<QuarterCarFmu>),
}

impl AnyModel {
    /// [`FmuModel::initialize`] of the model of `kind`.
    pub fn initialize(kind: ModelKind, io: &Rc<Io>, resources: Option<&Path>) -> Result<Self, Error> {
        Ok(match kind {
            ModelKind::Damper => Self::Damper(Box::new(DamperFmu::initialize(io, resources)?)),
            ModelKind::Controller => Self::Controller(Box::new(ControllerFmu::initialize(io, resources)?)),
            ModelKind::QuarterCar => Self::QuarterCar(Box::new(QuarterCarFmu::initialize(io, resources)?)),
        })
    }

    /// [`FmuModel::do_step`].
    pub fn do_step(&mut self, io: &Io, time: f64, step: f64) -> Result<(), Error> {
        match self {
            Self::Damper(m) => m.do_step(io, time, step),
            Self::Controller(m) => m.do_step(io, time, step),
            Self::QuarterCar(m) => m.do_step(io, time, step),
        }
    }

    /// [`FmuModel::update_outputs`].
    pub fn update_outputs(&mut self, io: &Io) {
        match self {
            Self::Damper(m) => m.update_outputs(io),
            Self::Controller(m) => m.update_outputs(io),
            Self::QuarterCar(m) => m.update_outputs(io),
        }
    }
}

/// The value reference of `name` in `info`, for a model's own fixed table.
pub(crate) fn vr_of(info: &ModelInfo, name: &str) -> usize {
    info.variables.iter().position(|v| v.name == name).unwrap_or(usize::MAX)
}
