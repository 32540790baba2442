//! `mrdamp-quarter-car.fmu`: the closed loop of `mrdamp simulate --plant quarter-car` (the
//! quarter car of eqs 6.1–6.3 with the Table 4.1 MR damper and the chosen controllers), the
//! road `xr` an input. It runs the engine of `mrdamp-sim` sample by sample
//! ([`mrdamp_sim::ClosedLoop::start`], `sample`, `advance`), so its samples are those of
//! `mrdamp simulate` when the importer gives the road at every RK4 stage. The `faults`
//! parameter puts the loop through the fault stage of `mrdamp simulate --fault`.

use std::path::Path;
use std::rc::Rc;

use mrdamp_bouc_wen::ModifiedBoucWen;
use mrdamp_core::{Error, Excitation, PlantDynamics, PlantOutputs, Road, StateVector};
use mrdamp_plants::{QuarterCar, QuarterCarParams};
use mrdamp_scenario::{AnySystem, DamperKind, SystemKind};
use mrdamp_sim::fault::{FaultySensors, SystemGuard};
use mrdamp_sim::{ClosedLoop, LoopSample, RunningLoop, SimConfig};

use super::setup::{Commander, Setup, faults_variable, setup};
use super::{FmuModel, choice, vr_of};
use crate::io::Io;
use crate::variables::{Causality, Kind, ModelInfo, Variability, Variable};

/// The road under the tyre as the importer gives it: `xr` at each time the engine asks for,
/// through the intermediate update inside a step (held between updates otherwise). The
/// quarter car reads the road's displacement only.
#[derive(Debug)]
pub struct InputRoad {
    io: Rc<Io>,
    vr: usize,
}

impl Road for InputRoad {
    fn excitation(&self, t: f64) -> Excitation {
        self.io.intermediate(t);
        Excitation { displacement: self.io.get(self.vr), velocity: 0.0, acceleration: 0.0 }
    }
    fn name(&self) -> &str {
        "fmu-input-xr"
    }
}

type Loop =
    ClosedLoop<QuarterCar, ModifiedBoucWen, InputRoad, SystemGuard<AnySystem>, Commander, FaultySensors, 1>;

/// The closed loop of the FMU, between samples.
#[derive(Debug)]
pub struct QuarterCarFmu {
    lp: Loop,
    run: RunningLoop<QuarterCar, ModifiedBoucWen, SystemGuard<AnySystem>, 1>,
    sample: LoopSample<1>,
    k: u64,
    cfg: SimConfig,
    first_output: usize,
}

fn plant() -> Result<QuarterCar, Error> {
    QuarterCar::new(QuarterCarParams::table_6_1())
}

impl QuarterCarFmu {
    fn write_outputs(&self, io: &Io) {
        let mut out = [0.0; <QuarterCar as PlantOutputs>::OUTPUTS];
        let sample = &self.sample;
        PlantOutputs::outputs(
            &self.lp.plant,
            self.run.plant_state(),
            &sample.excitation[0],
            sample.force[0],
            &mut out,
        );
        let states = self.run.plant_state();
        let values = out
            .into_iter()
            .chain([
                sample.command[0].voltage,
                sample.desired_force[0],
                f64::from(u8::from(sample.fail_safe())),
            ])
            .chain((0..<QuarterCar as PlantDynamics>::State::LEN).map(|i| states.get(i)));
        for (i, v) in values.enumerate() {
            io.output(self.first_output + i, v);
        }
    }
}

impl FmuModel for QuarterCarFmu {
    fn info() -> ModelInfo {
        let mut variables = vec![
            Variable::float("time", "s", Causality::Independent, "simulation time (s)"),
            Variable::float("xr", "m", Causality::Input, "road displacement under the tyre (m)")
                .start(0.0)
                .intermediate(),
        ];
        variables.extend(choice::variables((SystemKind::Smc, DamperKind::InverseRnn)));
        let defaults = SimConfig::default();
        variables.push(
            Variable::float(
                "dt",
                "s",
                Causality::Parameter,
                "controller sample interval (s); steps are multiples of it",
            )
            .variability(Variability::Fixed)
            .start(defaults.dt),
        );
        variables.push(
            Variable::float("substeps", "", Causality::Parameter, "RK4 sub-steps per sample, a floor")
                .kind(Kind::Int64)
                .variability(Variability::Fixed)
                .start(defaults.substeps as f64),
        );
        variables.push(faults_variable());
        let units = ["m", "m/s2", "N", "m", "N"];
        let quarter = plant().ok();
        let names = quarter.as_ref().map_or(&[][..], |q| q.output_names());
        for (name, unit) in names.iter().zip(units) {
            variables.push(Variable::float(
                name,
                unit,
                Causality::Output,
                &format!("{name} ({unit}), as in mrdamp simulate"),
            ));
        }
        variables.push(Variable::float(
            "voltage",
            "V",
            Causality::Output,
            "command voltage (V) held from this sample",
        ));
        variables.push(Variable::float(
            "desired_force",
            "N",
            Causality::Output,
            "system controller's desired force (N)",
        ));
        variables.push(
            Variable::float(
                "fail_safe",
                "",
                Causality::Output,
                "true when the damper controller commanded passive (0 V): its own fail-safe, or with \
                 faults the supervisor's (latched from the sample of detection) or a power loss",
            )
            .kind(Kind::Boolean)
            .variability(Variability::Discrete),
        );
        let states = quarter.as_ref().map_or(&[][..], |q| q.state_names());
        for (name, unit) in states.iter().zip(["m", "m/s", "m", "m/s"]) {
            variables.push(Variable::float(
                name,
                unit,
                Causality::Output,
                &format!("plant state {name} ({unit})"),
            ));
        }
        ModelInfo {
            name: "mrdamp-quarter-car",
            identifier: "mrdamp_quarter_car",
            description:
                "Quarter car (thesis eqs 6.1-6.3, Table 6.1) with the Table 4.1 MR damper, a system \
                          and a damper controller chosen by structural parameters, ideal sensors or the \
                          faults of the faults parameter; road xr \
                          an input, given at every RK4 stage through the intermediate update when the \
                          importer provides it (else held over the step)"
                    .to_string(),
            variables,
            enums: choice::enum_types(),
            default_experiment: (5.0, 1e-3),
        }
    }

    fn initialize(io: &Rc<Io>, resources: Option<&Path>) -> Result<Self, Error> {
        let info = Self::info();
        let Setup { cfg, sensors, system, controller } = setup(io, &info, resources)?;
        let road = InputRoad { io: Rc::clone(io), vr: vr_of(&info, "xr") };
        let mut lp = ClosedLoop {
            plant: plant()?,
            dampers: [ModifiedBoucWen::table_4_1()],
            road,
            sensors: [sensors],
            system,
            controllers: [controller],
        };
        let mut run = lp.start(&cfg)?;
        let sample = lp.sample(&mut run, 0.0);
        let first_output = vr_of(&info, "sws");
        let m = Self { lp, run, sample, k: 0, cfg, first_output };
        m.write_outputs(io);
        Ok(m)
    }

    fn do_step(&mut self, io: &Io, _time: f64, step: f64) -> Result<(), Error> {
        let dt = self.cfg.dt;
        let samples = (step / dt).round();
        if !(samples >= 1.0 && (samples * dt - step).abs() <= 1e-9 * step) {
            return Err(Error::invalid(
                "communicationStepSize",
                step,
                format!("must be a positive multiple of the sample interval dt = {dt} s"),
            ));
        }
        for _ in 0..samples as u64 {
            self.lp.advance(&mut self.run, &self.sample, &self.cfg)?;
            self.k += 1;
            // Time from the sample count, as the engine's `k·dt`, so that samples fall where
            // `mrdamp simulate` takes them whatever the importer's rounding.
            self.sample = self.lp.sample(&mut self.run, self.k as f64 * dt);
        }
        self.write_outputs(io);
        Ok(())
    }

    fn update_outputs(&mut self, _io: &Io) {
        // Outputs are the sample's: they change at samples only.
    }
}
