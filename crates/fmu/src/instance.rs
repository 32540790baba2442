//! One FMU instance and its state machine (FMI 3.0 co-simulation), in safe code: the C ABI
//! (`ffi`) checks pointers and turns calls into these methods.

use std::cell::{Cell, RefCell};
use std::path::PathBuf;
use std::rc::Rc;

use crate::io::{IntermediateUpdateCallback, Io};
use crate::models::{AnyModel, ModelKind};
use crate::variables::{Causality, Kind, ModelInfo, Variability};

/// Where an instance is in the FMI 3.0 co-simulation state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// After instantiation.
    Instantiated,
    /// Between fmi3EnterInitializationMode and fmi3ExitInitializationMode.
    Initialization,
    /// Stepping.
    Step,
    /// After fmi3Terminate.
    Terminated,
    /// After an error: only reset or free.
    Failed,
}

/// The FMI type a getter or setter handles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// fmi3Get/SetFloat64.
    Float64,
    /// fmi3Get/SetInt64 (Int64 and Enumeration variables).
    Int64,
    /// fmi3Get/SetBoolean.
    Boolean,
    /// fmi3Get/SetString.
    String,
}

/// An error to report to the importer: the message is logged, the status returned.
pub type CallResult<T = ()> = Result<T, String>;

/// One instance of one of the FMUs.
#[derive(Debug)]
pub struct Instance {
    /// The importer's name for it.
    pub name: String,
    kind: ModelKind,
    info: ModelInfo,
    io: Rc<Io>,
    mode: Cell<Mode>,
    model: RefCell<Option<AnyModel>>,
    resources: Option<PathBuf>,
    time: Cell<f64>,
}

impl Instance {
    /// A new instance of `kind`.
    pub fn new(
        name: String,
        kind: ModelKind,
        resources: Option<PathBuf>,
        callback: Option<IntermediateUpdateCallback>,
        environment: *mut std::ffi::c_void,
    ) -> Self {
        let info = kind.info();
        let io = Rc::new(Io::new(&info.start_values(), callback, environment));
        for (i, text) in info.start_texts().iter().enumerate() {
            io.set_text(i, text);
        }
        Self {
            name,
            kind,
            info,
            io,
            mode: Cell::new(Mode::Instantiated),
            model: RefCell::new(None),
            resources,
            time: Cell::new(0.0),
        }
    }

    /// Its mode.
    pub fn mode(&self) -> Mode {
        self.mode.get()
    }

    /// True while fmi3DoStep runs (the importer is inside the intermediate update).
    pub fn in_step(&self) -> bool {
        self.io.in_step()
    }

    fn fail(&self, message: String) -> String {
        self.mode.set(Mode::Failed);
        message
    }

    fn check_vr(&self, vr: u32, access: Access) -> CallResult<usize> {
        let i = vr as usize;
        let v = self.info.variables.get(i).ok_or_else(|| {
            format!(
                "valueReference = {vr}: must be within [0, {}]",
                self.info.variables.len().saturating_sub(1)
            )
        })?;
        let ok = matches!(
            (v.kind, access),
            (Kind::Float64, Access::Float64)
                | (Kind::Int64 | Kind::Enumeration(_), Access::Int64)
                | (Kind::Boolean, Access::Boolean)
                | (Kind::String, Access::String)
        );
        if !ok {
            return Err(format!("valueReference = {vr} ({}): is {:?}, not {access:?}", v.name, v.kind));
        }
        Ok(i)
    }

    /// fmi3Get*: the values of `vrs`.
    pub fn get(&self, vrs: &[u32], access: Access, out: &mut [f64]) -> CallResult {
        if vrs.len() != out.len() {
            return Err(format!(
                "nValues = {}: must equal nValueReferences = {} (scalars)",
                out.len(),
                vrs.len()
            ));
        }
        if self.in_step() {
            return Err("fmi3Get*: not allowed inside an intermediate update (get not offered)".into());
        }
        if matches!(self.mode(), Mode::Initialization | Mode::Step) {
            let mut model =
                self.model.try_borrow_mut().map_err(|_| "fmi3Get*: the instance is busy".to_string())?;
            if let Some(m) = model.as_mut() {
                m.update_outputs(&self.io);
            }
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let i = self.check_vr(vr, access)?;
            *o = if self.info.variables[i].causality == Causality::Independent {
                self.time.get()
            } else {
                self.io.get(i)
            };
        }
        Ok(())
    }

    /// fmi3Set*: sets `vrs` to `values`, where the mode allows it.
    pub fn set(&self, vrs: &[u32], access: Access, values: &[f64]) -> CallResult {
        if vrs.len() != values.len() {
            return Err(format!(
                "nValues = {}: must equal nValueReferences = {} (scalars)",
                values.len(),
                vrs.len()
            ));
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            let i = self.settable(vr, access)?;
            if !value.is_finite() {
                return Err(format!("{} = {value}: must be finite", self.info.variables[i].name));
            }
            self.io.set(i, value);
        }
        Ok(())
    }

    /// fmi3GetString: the texts of `vrs`.
    pub fn get_texts(&self, vrs: &[u32]) -> CallResult<Vec<String>> {
        if self.in_step() {
            return Err("fmi3GetString: not allowed inside an intermediate update".into());
        }
        vrs.iter().map(|&vr| self.check_vr(vr, Access::String).map(|i| self.io.text(i))).collect()
    }

    /// fmi3SetString: sets `vrs` to `texts`, where the mode allows it (the text is read when
    /// the model is built, at the end of initialisation, and refused there if invalid).
    pub fn set_texts(&self, vrs: &[u32], texts: &[String]) -> CallResult {
        if vrs.len() != texts.len() {
            return Err(format!(
                "nValues = {}: must equal nValueReferences = {} (scalars)",
                texts.len(),
                vrs.len()
            ));
        }
        for (&vr, text) in vrs.iter().zip(texts) {
            let i = self.settable(vr, Access::String)?;
            self.io.set_text(i, text);
        }
        Ok(())
    }

    /// The index of `vr` when the mode allows the importer to set it with `access`.
    fn settable(&self, vr: u32, access: Access) -> CallResult<usize> {
        let mode = self.mode();
        let i = self.check_vr(vr, access)?;
        let v = &self.info.variables[i];
        let allowed = match (v.causality, v.variability) {
            (Causality::Input, _) if self.in_step() => v.intermediate_update,
            (Causality::Input, _) => {
                matches!(mode, Mode::Instantiated | Mode::Initialization | Mode::Step)
            }
            _ if self.in_step() => false,
            (Causality::Parameter, Variability::Tunable) => {
                matches!(mode, Mode::Instantiated | Mode::Initialization | Mode::Step)
            }
            (Causality::Parameter | Causality::StructuralParameter, _) => {
                matches!(mode, Mode::Instantiated | Mode::Initialization)
            }
            _ => false,
        };
        if !allowed {
            return Err(format!(
                "{} (valueReference {vr}): a {:?} {:?} variable cannot be set in {mode:?} mode{}",
                v.name,
                v.variability,
                v.causality,
                if self.in_step() { " inside an intermediate update" } else { "" }
            ));
        }
        Ok(i)
    }

    /// fmi3EnterInitializationMode.
    pub fn enter_initialization(&self, start_time: f64) -> CallResult {
        if self.mode() != Mode::Instantiated {
            return Err(format!("fmi3EnterInitializationMode: not allowed in {:?} mode", self.mode()));
        }
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time}: must be finite"));
        }
        self.time.set(start_time);
        self.mode.set(Mode::Initialization);
        Ok(())
    }

    /// fmi3ExitInitializationMode: builds the model from the parameters and inputs set.
    pub fn exit_initialization(&self) -> CallResult {
        if self.mode() != Mode::Initialization {
            return Err(format!("fmi3ExitInitializationMode: not allowed in {:?} mode", self.mode()));
        }
        let model = AnyModel::initialize(self.kind, &self.io, self.resources.as_deref())
            .map_err(|e| self.fail(format!("initialisation: {e}")))?;
        *self.model.try_borrow_mut().map_err(|_| "the instance is busy".to_string())? = Some(model);
        self.mode.set(Mode::Step);
        Ok(())
    }

    /// fmi3DoStep from `time` (s) by `step` (s).
    pub fn do_step(&self, time: f64, step: f64) -> CallResult {
        if self.mode() != Mode::Step || self.in_step() {
            return Err(format!("fmi3DoStep: not allowed in {:?} mode", self.mode()));
        }
        if !(step.is_finite() && step > 0.0) {
            return Err(format!("communicationStepSize = {step}: must be > 0 (s)"));
        }
        let now = self.time.get();
        if (time - now).abs() > 1e-9 * now.abs().max(step) {
            return Err(format!("currentCommunicationPoint = {time}: must be the instance's time {now} (s)"));
        }
        let mut model =
            self.model.try_borrow_mut().map_err(|_| "fmi3DoStep: the instance is busy".to_string())?;
        let Some(m) = model.as_mut() else {
            return Err("fmi3DoStep: no model (initialisation did not finish)".into());
        };
        self.io.set_in_step(true);
        let result = m.do_step(&self.io, time, step);
        self.io.set_in_step(false);
        drop(model);
        result.map_err(|e| self.fail(format!("step from t = {time} s: {e}")))?;
        self.time.set(time + step);
        Ok(())
    }

    /// fmi3Terminate.
    pub fn terminate(&self) -> CallResult {
        match self.mode() {
            Mode::Step | Mode::Initialization | Mode::Failed => {
                self.mode.set(Mode::Terminated);
                Ok(())
            }
            m => Err(format!("fmi3Terminate: not allowed in {m:?} mode")),
        }
    }

    /// fmi3Reset: back to the instantiated state with the start values.
    pub fn reset(&self) -> CallResult {
        if self.in_step() {
            return Err("fmi3Reset: not allowed inside an intermediate update".into());
        }
        *self.model.try_borrow_mut().map_err(|_| "fmi3Reset: the instance is busy".to_string())? = None;
        for (i, v) in self.info.start_values().into_iter().enumerate() {
            self.io.output(i, v);
        }
        for (i, text) in self.info.start_texts().iter().enumerate() {
            self.io.set_text(i, text);
        }
        self.time.set(0.0);
        self.mode.set(Mode::Instantiated);
        Ok(())
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn instance(kind: ModelKind) -> (Instance, ModelInfo) {
        (Instance::new("test".into(), kind, None, None, std::ptr::null_mut()), kind.info())
    }

    fn vr(info: &ModelInfo, name: &str) -> u32 {
        info.vr(name).unwrap()
    }

    #[test]
    fn every_description_names_each_variable_once_and_its_token_tracks_the_table() {
        for kind in ModelKind::ALL {
            let info = kind.info();
            let mut names: Vec<&str> = info.variables.iter().map(|v| v.name.as_str()).collect();
            names.sort_unstable();
            names.dedup();
            assert_eq!(names.len(), info.variables.len(), "{}", info.name);
            let xml = info.model_description();
            assert!(xml.contains(&format!("instantiationToken=\"{}\"", info.token())));
            assert_eq!(ModelKind::from_token(&info.token()), Some(kind));
            let mut changed = info.clone();
            changed.variables[1].start = Some(123.0);
            assert_ne!(changed.token(), info.token());
        }
        // The damper's parameters are the 14 of Table 4.1, tunable, with their values.
        let info = ModelKind::Damper.info();
        let c0a = &info.variables[vr(&info, "c0a") as usize];
        assert_eq!((c0a.start, c0a.variability), (Some(784.0), Variability::Tunable));
        assert_eq!(info.variables.iter().filter(|v| v.variability == Variability::Tunable).count(), 14);
    }

    #[test]
    fn the_state_machine_refuses_what_the_standard_forbids() {
        let (i, info) = instance(ModelKind::Damper);
        assert!(i.set(&[vr(&info, "force")], Access::Float64, &[1.0]).is_err(), "an output");
        assert!(i.set(&[vr(&info, "substeps")], Access::Float64, &[5.0]).is_err(), "an Int64 as Float64");
        assert!(i.set(&[99], Access::Float64, &[1.0]).unwrap_err().contains("valueReference = 99"));
        assert!(i.do_step(0.0, 1e-3).is_err(), "before initialisation");
        i.set(&[vr(&info, "x"), vr(&info, "xdot")], Access::Float64, &[0.0, 0.1]).unwrap();
        i.enter_initialization(0.0).unwrap();
        i.exit_initialization().unwrap();
        assert!(i.set(&[vr(&info, "substeps")], Access::Int64, &[5.0]).is_err(), "fixed, in Step mode");
        i.set(&[vr(&info, "c0a")], Access::Float64, &[800.0]).unwrap();
        assert!(i.do_step(0.5, 1e-3).unwrap_err().contains("currentCommunicationPoint"));
        i.do_step(0.0, 1e-3).unwrap();
        let mut f = [0.0];
        i.get(&[vr(&info, "force")], Access::Float64, &mut f).unwrap();
        assert!(f[0].is_finite() && f[0] != 0.0);
        let mut t = [0.0];
        i.get(&[0], Access::Float64, &mut t).unwrap();
        assert_eq!(t[0], 1e-3);
        // A tunable parameter out of range fails the step, naming it.
        i.set(&[vr(&info, "c0a")], Access::Float64, &[-1.0]).unwrap();
        assert!(i.do_step(1e-3, 1e-3).unwrap_err().contains("c0a"));
        assert_eq!(i.mode(), Mode::Failed);
        i.reset().unwrap();
        assert_eq!(i.mode(), Mode::Instantiated);
    }

    #[test]
    fn the_quarter_car_steps_whole_samples_only_and_names_a_bad_choice() {
        let (i, info) = instance(ModelKind::QuarterCar);
        i.set(&[vr(&info, "system"), vr(&info, "damper_controller")], Access::Int64, &[2.0, 1.0]).unwrap();
        i.enter_initialization(0.0).unwrap();
        i.exit_initialization().unwrap();
        assert!(i.do_step(0.0, 1.5e-3).unwrap_err().contains("communicationStepSize"));
        let (j, _) = instance(ModelKind::QuarterCar);
        j.set(&[vr(&info, "system")], Access::Int64, &[9.0]).unwrap();
        j.enter_initialization(0.0).unwrap();
        assert!(j.exit_initialization().unwrap_err().contains("system = 9"));
        // The inverse RNN needs the FMU's resources (none here).
        let (k, _) = instance(ModelKind::Controller);
        k.enter_initialization(0.0).unwrap();
        assert!(k.exit_initialization().unwrap_err().contains("resourcePath"));
    }

    #[test]
    fn the_faults_parameter_is_a_fixed_string_parsed_at_initialisation() {
        let (i, info) = instance(ModelKind::QuarterCar);
        let (faults, choice) = (vr(&info, "faults"), [vr(&info, "system"), vr(&info, "damper_controller")]);
        assert_eq!(i.get_texts(&[faults]).unwrap(), vec![String::new()]);
        assert!(i.set(&[faults], Access::Float64, &[1.0]).is_err(), "a String as Float64");
        i.set(&choice, Access::Int64, &[2.0, 1.0]).unwrap(); // skyhook+cs
        i.set_texts(&[faults], &["sws:stuck@0.5; wheel:nan@1".into()]).unwrap();
        i.enter_initialization(0.0).unwrap();
        let e = i.exit_initialization().unwrap_err();
        assert!(e.contains("faults = wheel:nan@1") && e.contains("unknown target"), "{e}");
        assert_eq!(i.mode(), Mode::Failed);
        // A list that parses: the power is cut from 2.5 ms, flagged by `fail_safe`.
        let (j, _) = instance(ModelKind::QuarterCar);
        j.set(&choice, Access::Int64, &[2.0, 1.0]).unwrap();
        j.set_texts(&[faults], &["power:loss@0.0025".into()]).unwrap();
        j.enter_initialization(0.0).unwrap();
        j.exit_initialization().unwrap();
        assert!(j.set_texts(&[faults], &[String::new()]).is_err(), "fixed, in Step mode");
        let mut flag = [0.0];
        for k in 0..3 {
            j.get(&[vr(&info, "fail_safe")], Access::Boolean, &mut flag).unwrap();
            assert_eq!(flag[0], 0.0, "before the loss, at sample {k}");
            j.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        j.get(&[vr(&info, "fail_safe")], Access::Boolean, &mut flag).unwrap();
        assert_eq!(flag[0], 1.0);
        assert_eq!(j.get_texts(&[faults]).unwrap(), vec!["power:loss@0.0025".to_string()]);
    }

    #[test]
    fn the_damper_fmu_without_an_importer_follows_a_constant_speed_stroke_as_the_driver_does() {
        // With no intermediate update the stroke is extrapolated with xdot: on x = v·t that is
        // the motion itself, so the FMU must give `prescribed::drive`'s force to round-off.
        use mrdamp_bouc_wen::ModifiedBoucWen;
        use mrdamp_core::Damper;
        use mrdamp_sim::prescribed::{Analytic, DriveSettings, drive};
        let speed = 0.05;
        let (i, info) = instance(ModelKind::Damper);
        let (x, xdot, voltage, force) =
            (vr(&info, "x"), vr(&info, "xdot"), vr(&info, "voltage"), vr(&info, "force"));
        i.set(&[xdot, voltage], Access::Float64, &[speed, 2.0]).unwrap();
        i.enter_initialization(0.0).unwrap();
        i.exit_initialization().unwrap();
        let n = 200;
        let mut fmu = Vec::new();
        for k in 0..n {
            let t = k as f64 * 1e-3;
            i.set(&[x, xdot], Access::Float64, &[speed * t, speed]).unwrap();
            let mut f = [0.0];
            i.get(&[force], Access::Float64, &mut f).unwrap();
            fmu.push(f[0]);
            i.do_step(t, 1e-3).unwrap();
        }
        let d = ModifiedBoucWen::table_4_1();
        let motion = Analytic { trajectory: |t: f64| (speed * t, speed), t0: 0.0, dt: 1e-3 };
        let settings = DriveSettings { t0: 0.0, dt: 1e-3, substeps: 10, divergence_limit: 1e4 };
        let driven = drive(&d, &motion, &vec![2.0; n], settings, d.rest_state(0.0, 0.0)).unwrap();
        for (a, b) in fmu.iter().zip(&driven.force) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0), "{a} vs {b}");
        }
    }
}
