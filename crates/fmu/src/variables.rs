//! The variable table of an FMU and the `modelDescription.xml` generated from it (FMI 3.0).
//! Nothing in an FMU's description is written by hand: [`ModelInfo::model_description`] turns
//! the table into the XML, and the instantiation token is a hash of that XML, so a binary and
//! a description that disagree never instantiate.

use std::fmt::Write;

/// What a variable is to the importer (FMI 3.0 `causality`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// The independent variable, time (s).
    Independent,
    /// A parameter (fixed or tunable).
    Parameter,
    /// A parameter that changes the FMU's structure (set before initialisation only).
    StructuralParameter,
    /// An input.
    Input,
    /// An output.
    Output,
}

/// When a variable may change (FMI 3.0 `variability`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialisation only.
    Fixed,
    /// Settable between communication steps.
    Tunable,
    /// Changes only at communication points.
    Discrete,
    /// Changes continuously.
    Continuous,
}

/// A variable's FMI type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `Float64`, read and written through `fmi3GetFloat64`/`fmi3SetFloat64`.
    Float64,
    /// `Int64` (`fmi3GetInt64`/`fmi3SetInt64`).
    Int64,
    /// `Boolean` (`fmi3GetBoolean`).
    Boolean,
    /// `Enumeration` of the named type (`fmi3GetInt64`/`fmi3SetInt64`).
    Enumeration(&'static str),
    /// `String` (`fmi3GetString`/`fmi3SetString`); its start is [`Variable::text`].
    String,
}

/// One row of the table. Its value reference is its index in [`ModelInfo::variables`].
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Name (a flat name: letters, digits, `_`).
    pub name: String,
    /// What it means, with its unit (shown by importers).
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Type.
    pub kind: Kind,
    /// Unit, one of [`UNITS`] (empty for none).
    pub unit: &'static str,
    /// Start value (inputs, parameters); `None` for outputs and time.
    pub start: Option<f64>,
    /// An input the importer may set inside an intermediate update (at an RK4 stage).
    pub intermediate_update: bool,
    /// The start text of a [`Kind::String`] variable.
    pub text: Option<String>,
}

impl Variable {
    /// A `Float64` variable.
    pub fn float(name: &str, unit: &'static str, causality: Causality, description: &str) -> Self {
        let variability = match causality {
            Causality::Parameter => Variability::Tunable,
            Causality::StructuralParameter => Variability::Fixed,
            _ => Variability::Continuous,
        };
        Self {
            name: name.to_string(),
            description: description.to_string(),
            causality,
            variability,
            kind: Kind::Float64,
            unit,
            start: None,
            intermediate_update: false,
            text: None,
        }
    }

    /// A `String` parameter, fixed (set before initialisation only), starting at `start`.
    pub fn string(name: &str, description: &str, start: &str) -> Self {
        Self {
            kind: Kind::String,
            text: Some(start.to_string()),
            ..Self::float(name, "", Causality::Parameter, description).variability(Variability::Fixed)
        }
    }

    /// The same variable with the start value `start`.
    pub fn start(mut self, start: f64) -> Self {
        self.start = Some(start);
        self
    }

    /// The same variable with variability `v`.
    pub fn variability(mut self, v: Variability) -> Self {
        self.variability = v;
        self
    }

    /// The same variable of kind `k`.
    pub fn kind(mut self, k: Kind) -> Self {
        self.kind = k;
        self
    }

    /// The same input, settable in intermediate updates.
    pub fn intermediate(mut self) -> Self {
        self.intermediate_update = true;
        self
    }
}

/// An enumeration type: its name and `(item, value)` pairs.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    /// Type name.
    pub name: &'static str,
    /// What it chooses.
    pub description: &'static str,
    /// Items and their values (1, 2, …).
    pub items: Vec<(String, i64)>,
}

/// The units used by the FMUs: name and SI base-unit exponents `(kg, m, s, A)`.
pub const UNITS: &[(&str, [i32; 4])] = &[
    ("s", [0, 0, 1, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("1/s", [0, 0, -1, 0]),
    ("1/m2", [0, -2, 0, 0]),
    ("V", [1, 2, -3, -1]),
    ("N", [1, 1, -2, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("N/(m.V)", [0, -2, 1, 1]),
    ("N.s/(m.V)", [0, -2, 2, 1]),
];

/// An FMU's identity and its variable table.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    /// Model name, also the FMU's file stem (`mrdamp-damper`).
    pub name: &'static str,
    /// The shared library's name inside the FMU (`mrdamp_damper`).
    pub identifier: &'static str,
    /// One paragraph on what it is.
    pub description: String,
    /// The variables; a variable's value reference is its index.
    pub variables: Vec<Variable>,
    /// Enumeration types used by the variables.
    pub enums: Vec<EnumType>,
    /// Default experiment: stop time (s) and step size (s).
    pub default_experiment: (f64, f64),
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// A float as XML text that reads back to the same `f64` (Rust's shortest round-trip form).
fn real(x: f64) -> String {
    format!("{x:?}")
}

/// FNV-1a, 64 bits: the instantiation token's hash (stable across Rust versions).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3))
}

impl ModelInfo {
    /// The value reference of the variable `name`.
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.variables.iter().position(|v| v.name == name).and_then(|i| u32::try_from(i).ok())
    }

    /// The start values by value reference (0 where none).
    pub fn start_values(&self) -> Vec<f64> {
        self.variables.iter().map(|v| v.start.unwrap_or(0.0)).collect()
    }

    /// The start texts by value reference (empty where none).
    pub fn start_texts(&self) -> Vec<String> {
        self.variables.iter().map(|v| v.text.clone().unwrap_or_default()).collect()
    }

    /// The instantiation token: `{mrdamp-NAME-VERSION-HASH}`, the hash of the variable table's
    /// XML (so it changes whenever the table does).
    pub fn token(&self) -> String {
        let body = self.body_xml();
        format!("{{{}-{}-{:016x}}}", self.name, env!("CARGO_PKG_VERSION"), fnv1a(body.as_bytes()))
    }

    /// `modelDescription.xml` (FMI 3.0 co-simulation).
    pub fn model_description(&self) -> String {
        let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            s,
            "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{}\" \
             description=\"{}\" generationTool=\"mrdamp-fmu {}\" version=\"{}\" license=\"MIT OR Apache-2.0\" \
             variableNamingConvention=\"flat\">",
            self.name,
            self.token(),
            escape(&self.description),
            env!("CARGO_PKG_VERSION"),
            env!("CARGO_PKG_VERSION"),
        );
        s.push_str(&self.body_xml());
        s.push_str("</fmiModelDescription>\n");
        s
    }

    fn body_xml(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" \
             providesIntermediateUpdate=\"true\" canReturnEarlyAfterIntermediateUpdate=\"false\" \
             canGetAndSetFMUState=\"false\" canSerializeFMUState=\"false\" hasEventMode=\"false\"/>",
            self.identifier
        );
        s.push_str("  <UnitDefinitions>\n");
        for (name, [kg, m, sec, a]) in
            UNITS.iter().filter(|(u, _)| self.variables.iter().any(|v| v.unit == *u))
        {
            let mut base = String::new();
            for (sym, e) in [("kg", kg), ("m", m), ("s", sec), ("A", a)] {
                if *e != 0 {
                    let _ = write!(base, " {sym}=\"{e}\"");
                }
            }
            let _ = writeln!(s, "    <Unit name=\"{}\"><BaseUnit{base}/></Unit>", escape(name));
        }
        s.push_str("  </UnitDefinitions>\n");
        if !self.enums.is_empty() {
            s.push_str("  <TypeDefinitions>\n");
            for e in &self.enums {
                let _ = writeln!(
                    s,
                    "    <EnumerationType name=\"{}\" description=\"{}\">",
                    e.name,
                    escape(e.description)
                );
                for (item, value) in &e.items {
                    let _ = writeln!(s, "      <Item name=\"{}\" value=\"{value}\"/>", escape(item));
                }
                s.push_str("    </EnumerationType>\n");
            }
            s.push_str("  </TypeDefinitions>\n");
        }
        s.push_str("  <LogCategories>\n    <Category name=\"logStatusError\" description=\"Errors, with the field, value and valid range\"/>\n  </LogCategories>\n");
        let (stop, step) = self.default_experiment;
        let _ = writeln!(
            s,
            "  <DefaultExperiment startTime=\"0.0\" stopTime=\"{}\" stepSize=\"{}\"/>",
            real(stop),
            real(step)
        );
        s.push_str("  <ModelVariables>\n");
        for (vr, v) in self.variables.iter().enumerate() {
            let (element, extra) = match v.kind {
                Kind::Float64 => ("Float64", String::new()),
                Kind::Int64 => ("Int64", String::new()),
                Kind::Boolean => ("Boolean", String::new()),
                Kind::Enumeration(t) => ("Enumeration", format!(" declaredType=\"{t}\"")),
                Kind::String => ("String", String::new()),
            };
            let causality = match v.causality {
                Causality::Independent => "independent",
                Causality::Parameter => "parameter",
                Causality::StructuralParameter => "structuralParameter",
                Causality::Input => "input",
                Causality::Output => "output",
            };
            let variability = match v.variability {
                Variability::Fixed => "fixed",
                Variability::Tunable => "tunable",
                Variability::Discrete => "discrete",
                Variability::Continuous => "continuous",
            };
            let _ = write!(
                s,
                "    <{element} name=\"{}\" valueReference=\"{vr}\" description=\"{}\" causality=\"{causality}\" \
                 variability=\"{variability}\"{extra}",
                v.name,
                escape(&v.description)
            );
            if !v.unit.is_empty() {
                let _ = write!(s, " unit=\"{}\"", escape(v.unit));
            }
            if v.intermediate_update {
                s.push_str(" intermediateUpdate=\"true\"");
            }
            if let Some(x) = v.start {
                match v.kind {
                    Kind::Float64 => {
                        let _ = write!(s, " start=\"{}\"", real(x));
                    }
                    Kind::Boolean => {
                        let _ = write!(s, " start=\"{}\"", x != 0.0);
                    }
                    Kind::Int64 | Kind::Enumeration(_) => {
                        let _ = write!(s, " start=\"{}\"", x as i64);
                    }
                    Kind::String => {}
                }
            }
            match &v.text {
                // FMI 3.0: a String's start is a child element.
                Some(text) => {
                    let _ = writeln!(s, ">\n      <Start value=\"{}\"/>\n    </{element}>", escape(text));
                }
                None => s.push_str("/>\n"),
            }
        }
        s.push_str("  </ModelVariables>\n  <ModelStructure>\n");
        let outputs: Vec<usize> =
            (0..self.variables.len()).filter(|&i| self.variables[i].causality == Causality::Output).collect();
        for i in &outputs {
            let _ = writeln!(s, "    <Output valueReference=\"{i}\"/>");
        }
        for i in &outputs {
            let _ = writeln!(s, "    <InitialUnknown valueReference=\"{i}\"/>");
        }
        s.push_str("  </ModelStructure>\n");
        s
    }
}
