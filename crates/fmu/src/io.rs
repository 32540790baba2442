//! The values an instance exchanges with its importer, and the importer's intermediate
//! update, through which it sets inputs at the instants inside a communication step where
//! the RK4 sub-steps evaluate them.

use std::cell::{Cell, RefCell};
use std::ffi::c_void;

/// `fmi3IntermediateUpdateCallback` (FMI 3.0, fmi3FunctionTypes.h).
pub type IntermediateUpdateCallback = unsafe extern "C" fn(
    instance_environment: *mut c_void,
    intermediate_update_time: f64,
    intermediate_variable_set_requested: bool,
    intermediate_variable_get_allowed: bool,
    intermediate_step_finished: bool,
    can_return_early: bool,
    early_return_requested: *mut bool,
    early_return_time: *mut f64,
);

/// Every variable's value by value reference, in cells: an importer may set an input from
/// inside the intermediate update while a step holds the model, so values are never borrowed.
#[derive(Debug)]
pub struct Io {
    values: Vec<Cell<f64>>,
    /// The text of each `String` variable by value reference (empty for the others).
    texts: RefCell<Vec<String>>,
    generation: Cell<u64>,
    updated: Cell<bool>,
    in_step: Cell<bool>,
    callback: Option<IntermediateUpdateCallback>,
    environment: *mut c_void,
}

impl Io {
    /// Values starting at `start` (by value reference) and the importer's callback, if any.
    pub fn new(
        start: &[f64],
        callback: Option<IntermediateUpdateCallback>,
        environment: *mut c_void,
    ) -> Self {
        Self {
            values: start.iter().map(|&v| Cell::new(v)).collect(),
            texts: RefCell::new(vec![String::new(); start.len()]),
            generation: Cell::new(0),
            updated: Cell::new(false),
            in_step: Cell::new(false),
            callback,
            environment,
        }
    }

    /// Values for tests and tools, with no importer behind them.
    pub fn detached(start: &[f64]) -> Self {
        Self::new(start, None, std::ptr::null_mut())
    }

    /// The value of variable `vr` (0 for an unknown reference).
    #[inline]
    pub fn get(&self, vr: usize) -> f64 {
        self.values.get(vr).map_or(0.0, Cell::get)
    }

    /// Sets variable `vr` (ignored for an unknown reference; the caller checks references).
    #[inline]
    pub fn set(&self, vr: usize, value: f64) {
        if let Some(c) = self.values.get(vr) {
            c.set(value);
            self.generation.set(self.generation.get().wrapping_add(1));
            if self.in_step.get() {
                self.updated.set(true);
            }
        }
    }

    /// The text of `String` variable `vr` (empty for an unknown reference).
    pub fn text(&self, vr: usize) -> String {
        self.texts.borrow().get(vr).cloned().unwrap_or_default()
    }

    /// Sets the text of `String` variable `vr` (ignored for an unknown reference).
    pub fn set_text(&self, vr: usize, text: &str) {
        if let Some(t) = self.texts.borrow_mut().get_mut(vr) {
            text.clone_into(t);
            self.generation.set(self.generation.get().wrapping_add(1));
        }
    }

    /// Writes an output (does not count as a change of the inputs).
    #[inline]
    pub fn output(&self, vr: usize, value: f64) {
        if let Some(c) = self.values.get(vr) {
            c.set(value);
        }
    }

    /// A counter that moves whenever the importer sets a value.
    pub fn generation(&self) -> u64 {
        self.generation.get()
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True for a table without variables.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Marks a communication step as running (intermediate updates allowed) or finished.
    pub fn set_in_step(&self, on: bool) {
        self.in_step.set(on);
    }

    /// True inside a communication step.
    pub fn in_step(&self) -> bool {
        self.in_step.get()
    }

    /// Asks the importer for the inputs at `time` (s) inside the current step; true when it
    /// set at least one. False, and nothing asked, outside a step or without a callback.
    pub fn intermediate(&self, time: f64) -> bool {
        let Some(callback) = self.callback.filter(|_| self.in_step.get()) else {
            return false;
        };
        self.updated.set(false);
        let mut early_return_requested = false;
        let mut early_return_time = time;
        #[allow(unsafe_code)]
        // SAFETY: `callback` is the importer's `intermediateUpdate` function, given non-null
        // to fmi3InstantiateCoSimulation with `environment`, both valid for the instance's
        // lifetime by the FMI 3.0 contract; it is called only inside fmi3DoStep (checked
        // above) with a time inside the step; the two out-pointers are to locals that outlive
        // the call. A re-entrant fmi3Set* from the callback touches only these cells.
        unsafe {
            callback(
                self.environment,
                time,
                true,
                false,
                false,
                false,
                &raw mut early_return_requested,
                &raw mut early_return_time,
            );
        }
        self.updated.get()
    }
}
