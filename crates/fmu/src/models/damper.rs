//! `mrdamp-damper.fmu`: the modified Bouc-Wen MR damper (thesis eqs 4.1–4.7) driven by the
//! importer's stroke, its parameters those of Table 4.1, each a tunable parameter.

use std::path::Path;
use std::rc::Rc;

use mrdamp_bouc_wen::{ModifiedBoucWen, ModifiedBoucWenParams};
use mrdamp_core::{Damper, DamperKinematics, Error};
use mrdamp_sim::SimConfig;
use mrdamp_sim::integrate::{self, MAX_SUBSTEPS};
use mrdamp_sim::prescribed::{advance, check_state};

use super::{FmuModel, vr_of};
use crate::io::Io;
use crate::variables::{Causality, Kind, ModelInfo, Variability, Variable};

/// Unit and meaning of each Table 4.1 parameter, by its name in
/// [`ModifiedBoucWenParams::named`].
fn parameter_doc(name: &str) -> (&'static str, &'static str) {
    match name {
        "c0a" => ("N.s/m", "viscous damping at large velocities at 0 V (eq 4.6)"),
        "c0b" => ("N.s/(m.V)", "voltage coefficient of c0 (eq 4.6)"),
        "k0" => ("N/m", "stiffness at large velocities (eq 4.2)"),
        "c1a" => ("N.s/m", "viscous damping at low velocities at 0 V (eq 4.5)"),
        "c1b" => ("N.s/(m.V)", "voltage coefficient of c1 (eq 4.5)"),
        "k1" => ("N/m", "accumulator stiffness (eq 4.1)"),
        "x0" => ("m", "accumulator initial displacement (eq 4.1)"),
        "alpha_a" => ("N/m", "hysteretic scale at 0 V (eq 4.4)"),
        "alpha_b" => ("N/(m.V)", "voltage coefficient of alpha (eq 4.4)"),
        "gamma" => ("1/m2", "hysteresis shape gamma (eq 4.3)"),
        "beta" => ("1/m2", "hysteresis shape beta (eq 4.3)"),
        "a" => ("", "hysteresis scale A, dimensionless (eq 4.3)"),
        "n" => ("", "hysteresis exponent n, dimensionless (eq 4.3)"),
        "eta" => ("1/s", "voltage filter rate (eq 4.7)"),
        _ => ("", ""),
    }
}

/// The damper model of the FMU: its states `[y (m), z (m), u (V)]`.
#[derive(Clone, Debug)]
pub struct DamperFmu {
    damper: ModifiedBoucWen,
    state: [f64; 3],
    vr: Refs,
}

#[derive(Clone, Copy, Debug)]
struct Refs {
    x: usize,
    xdot: usize,
    voltage: usize,
    force: usize,
    substeps: usize,
    first_parameter: usize,
}

impl DamperFmu {
    fn refs() -> Refs {
        let info = Self::info();
        Refs {
            x: vr_of(&info, "x"),
            xdot: vr_of(&info, "xdot"),
            voltage: vr_of(&info, "voltage"),
            force: vr_of(&info, "force"),
            substeps: vr_of(&info, "substeps"),
            first_parameter: vr_of(&info, "c0a"),
        }
    }

    /// The parameters now set, validated.
    fn params(io: &Io, vr: &Refs) -> Result<ModifiedBoucWen, Error> {
        let p = |i: usize| io.get(vr.first_parameter + i);
        ModifiedBoucWen::new(ModifiedBoucWenParams {
            c0a: p(0),
            c0b: p(1),
            k0: p(2),
            c1a: p(3),
            c1b: p(4),
            k1: p(5),
            x0: p(6),
            alpha_a: p(7),
            alpha_b: p(8),
            gamma: p(9),
            beta: p(10),
            a: p(11),
            n: p(12),
            eta: p(13),
        })
    }

    fn kinematics(io: &Io, vr: &Refs) -> DamperKinematics {
        DamperKinematics { x: io.get(vr.x), xdot: io.get(vr.xdot) }
    }

    /// Its states `[y (m), z (m), u (V)]`.
    pub fn state(&self) -> [f64; 3] {
        self.state
    }
}

impl FmuModel for DamperFmu {
    fn info() -> ModelInfo {
        let mut variables = vec![
            Variable::float("time", "s", Causality::Independent, "simulation time (s)"),
            Variable::float("x", "m", Causality::Input, "damper displacement x (m), positive in extension")
                .start(0.0)
                .intermediate(),
            Variable::float("xdot", "m/s", Causality::Input, "damper velocity (m/s)")
                .start(0.0)
                .intermediate(),
            Variable::float(
                "voltage",
                "V",
                Causality::Input,
                "command voltage (V), held over a step, within [0, 10]",
            )
            .start(0.0),
            Variable::float(
                "force",
                "N",
                Causality::Output,
                "damper force (N), positive when resisting extension",
            ),
            Variable::float(
                "substeps",
                "",
                Causality::Parameter,
                "RK4 sub-steps per communication step, a floor (more where the damper is stiffer)",
            )
            .kind(Kind::Int64)
            .variability(Variability::Fixed)
            .start(10.0),
        ];
        for (name, value) in ModifiedBoucWenParams::table_4_1().named() {
            let (unit, what) = parameter_doc(name);
            let description = format!("{what}; Table 4.1 of the thesis");
            variables.push(Variable::float(name, unit, Causality::Parameter, &description).start(value));
        }
        ModelInfo {
            name: "mrdamp-damper",
            identifier: "mrdamp_damper",
            description: "Modified Bouc-Wen MR damper (Spencer et al. 1997; thesis eqs 4.1-4.7, Table 4.1) \
                          driven by the stroke x, xdot and the command voltage; RK4 sub-steps inside each \
                          communication step, inputs x and xdot at the sub-steps' stages through the \
                          intermediate update when the importer provides them (else x extrapolated with xdot)"
                .to_string(),
            variables,
            enums: Vec::new(),
            default_experiment: (2.0, 1e-3),
        }
    }

    fn initialize(io: &Rc<Io>, _resources: Option<&Path>) -> Result<Self, Error> {
        let vr = Self::refs();
        let damper = Self::params(io, &vr)?;
        substeps(io, &vr)?;
        // From rest at x(0) with the coil unpowered, as `mrdamp damper` starts.
        let state = damper.rest_state(io.get(vr.x), 0.0);
        let mut m = Self { damper, state, vr };
        m.update_outputs(io);
        Ok(m)
    }

    fn do_step(&mut self, io: &Io, time: f64, step: f64) -> Result<(), Error> {
        let vr = self.vr;
        self.damper = Self::params(io, &vr)?;
        let voltage = io.get(vr.voltage);
        mrdamp_core::ensure_range("voltage", voltage, 0.0, 10.0, "V")?;
        let start = Self::kinematics(io, &vr);
        // The engine's sub-step rule at the stroke speed of the step's start.
        let damper_rate = self.damper.max_rate(integrate::loop_speed(start.xdot));
        let m = integrate::sample_substeps(step, 0.0, damper_rate, substeps(io, &vr)?);
        let at = |theta: f64| {
            if theta > 0.0 && io.intermediate(time + theta) {
                Self::kinematics(io, &vr)
            } else {
                DamperKinematics { x: start.x + start.xdot * theta, xdot: start.xdot }
            }
        };
        self.state = advance(&self.damper, &self.state, voltage, step, m, at);
        check_state(&self.damper, &self.state, time + step, SimConfig::default().divergence_limit)?;
        self.update_outputs(io);
        Ok(())
    }

    fn update_outputs(&mut self, io: &Io) {
        let k = Self::kinematics(io, &self.vr);
        io.output(self.vr.force, self.damper.force(&self.state, k, io.get(self.vr.voltage)));
    }
}

fn substeps(io: &Io, vr: &Refs) -> Result<usize, Error> {
    let n = io.get(vr.substeps);
    if !(1.0..=MAX_SUBSTEPS as f64).contains(&n) {
        return Err(Error::invalid("substeps", n, format!("must be within [1, {MAX_SUBSTEPS}]")));
    }
    Ok(n as usize)
}
