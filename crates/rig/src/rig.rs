//! The batch rig: a whole program in, a record out.

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{Error, Result};

use mrdamp_records::DamperRecord;

use crate::{
    Program, RecordSettings, RigConfig, RigDamper, RigRecord, RigSample, RigSession, RigTruth, ThermalDamper,
};

/// The virtual test rig: a damper model (by default the Table 4.1 modified Bouc-Wen) on
/// the ESH machine model of [`RigConfig`].
#[derive(Clone, Debug)]
pub struct Rig<D: ThermalDamper = ModifiedBoucWen> {
    config: RigConfig,
    damper: D,
}

impl Rig<ModifiedBoucWen> {
    /// The rig with the Table 4.1 modified Bouc-Wen damper (at 20 °C; the config's
    /// temperature law moves it to the config's temperature).
    ///
    /// # Errors
    /// As [`Rig::with_damper`].
    pub fn new(config: RigConfig) -> Result<Self> {
        Self::with_damper(config, ModifiedBoucWen::table_4_1())
    }
}

impl<D: ThermalDamper> Rig<D> {
    /// The rig with `damper`, given at the temperature law's reference temperature
    /// (wrap a temperature-independent model in [`crate::Isothermal`]).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for an invalid config, or sub-steps too coarse for the
    /// damper at the config's temperature.
    pub fn with_damper(config: RigConfig, damper: D) -> Result<Self> {
        RigSession::new(config, damper.clone(), 0.0, 0.0)?;
        Ok(Self { config, damper })
    }

    /// The settings.
    pub fn config(&self) -> &RigConfig {
        &self.config
    }

    /// The damper at the reference temperature.
    pub fn damper(&self) -> &D {
        &self.damper
    }

    /// A session with the head at rest at `x0` (m) and the coil settled at `v0` (V).
    ///
    /// # Errors
    /// As [`RigSession::new`].
    pub fn session(&self, x0: f64, v0: f64) -> Result<RigSession<D>> {
        RigSession::new(self.config, self.damper.clone(), x0, v0)
    }

    /// Runs `program`: the head starts at rest at `x[0]` with the coil settled at `v[0]`;
    /// interval `k` ramps the command from `x[k]` to `x[k+1]` with `v[k]` held. Row `k` of
    /// the record is the sample at `t_k` with the voltage `v[k]`; the record's velocity is
    /// differentiated from the measured displacement ([`mrdamp_records::differentiate`]).
    ///
    /// Identical, sample for sample, to driving [`Rig::session`]`(x[0], v[0])` by
    /// `step(x[k+1], v[k])`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when the program's `dt` differs from the config's or its
    /// displacement ramps faster than `max_speed` (naming the first such sample);
    /// [`Error::Diverged`] when the damper's states diverge.
    pub fn run(&self, program: &Program) -> Result<RigRecord> {
        if (program.dt() - self.config.dt).abs() > 1e-12 * self.config.dt {
            return Err(Error::invalid(
                "program.dt",
                program.dt(),
                format!("must equal the rig's dt = {} (s)", self.config.dt),
            ));
        }
        let (x, v) = (program.x(), program.voltage());
        let limit = self.config.max_speed * self.config.dt * (1.0 + 1e-12);
        if let Some(k) = x.windows(2).position(|w| (w[1] - w[0]).abs() > limit) {
            return Err(Error::invalid(
                format!("x[{}]", k + 1),
                x[k + 1],
                format!(
                    "ramps at {:.3} m/s from x[{k}] = {}; the rig follows at most max_speed = {} m/s",
                    (x[k + 1] - x[k]).abs() / self.config.dt,
                    x[k],
                    self.config.max_speed
                ),
            ));
        }
        let mut session = self.session(x[0], v[0])?;
        let n = program.len();
        let mut samples = Vec::with_capacity(n);
        samples.push(*session.last());
        for k in 1..n {
            samples.push(session.step(x[k], v[k - 1])?);
        }
        let col = |f: fn(&RigSample) -> f64| samples.iter().map(f).collect::<Vec<f64>>();
        let record =
            DamperRecord::new(self.config.dt, 0.0, col(|s| s.x), None, v.to_vec(), col(|s| s.force))?
                .with_temperature(col(|s| s.temperature))?;
        let truth = RigTruth {
            x_command: col(|s| s.x_command),
            x: col(|s| s.x_true),
            velocity: col(|s| s.velocity),
            force: col(|s| s.true_force),
        };
        Ok(RigRecord { record, truth: Some(truth) })
    }

    /// The rig as the damper of a closed-loop simulation (hardware in the loop).
    ///
    /// # Errors
    /// As [`RigDamper::new`] (not in practice: the rig was validated on construction).
    pub fn hils_damper(&self) -> Result<RigDamper<D>> {
        RigDamper::new(self.config, self.damper.clone())
    }

    /// The generator settings of a record of `program` on this rig (the JSON sidecar).
    pub fn settings(&self, program: &Program) -> RecordSettings {
        RecordSettings::new(program.spec().clone(), self.config, self.damper.info(), program.len())
    }
}
