//! The variable table: the single source of truth for value references, causality, variability, units, start values and
//! ranges. The export layer checks every get/set against it, and `modelDescription.xml` is rendered from it.
//!
//! Rule of this layer: the value reference of a variable equals its index in the table (checked by [`check_table`]), so a
//! lookup is one bounds check.

/// FMI 2.0 causality (specification §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// A value set by the user before initialisation (or between steps when tunable).
    Parameter,
    /// A parameter computed from other parameters during initialisation.
    CalculatedParameter,
    /// A value set by the master at every communication point.
    Input,
    /// A value read by the master.
    Output,
    /// Internal value exposed for inspection.
    Local,
}

impl Causality {
    /// The attribute value in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changeable between steps (parameters only).
    Tunable,
    /// Changes only at events.
    Discrete,
    /// Changes continuously.
    Continuous,
}

impl Variability {
    /// The attribute value in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// The start value is a guess the FMU may change during initialisation.
    Approx,
    /// Computed during initialisation; no start value.
    Calculated,
}

impl Initial {
    /// The attribute value in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Approx => "approx",
            Self::Calculated => "calculated",
        }
    }
}

/// Type, start value and range of a variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    /// `fmi2Real` with its unit (a name from [`crate::unit::UNITS`]).
    Real {
        /// Unit name.
        unit: &'static str,
        /// Start value (required for parameters and inputs).
        start: Option<f64>,
        /// Smallest accepted value (inclusive).
        min: Option<f64>,
        /// Largest accepted value (inclusive).
        max: Option<f64>,
    },
    /// `fmi2Integer`.
    Integer {
        /// Start value.
        start: Option<i32>,
        /// Smallest accepted value.
        min: Option<i32>,
        /// Largest accepted value.
        max: Option<i32>,
    },
    /// `fmi2Boolean`.
    Boolean {
        /// Start value.
        start: Option<bool>,
    },
    /// `fmi2String`.
    String {
        /// Start value.
        start: Option<String>,
    },
}

/// The four FMI base types, for messages and type checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

impl Kind {
    /// The base type of this kind.
    pub fn base_type(&self) -> BaseType {
        match self {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } => BaseType::Integer,
            Kind::Boolean { .. } => BaseType::Boolean,
            Kind::String { .. } => BaseType::String,
        }
    }
}

/// One scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `wheelset1.Fz`.
    pub name: String,
    /// Value reference (equals the index in the table).
    pub value_reference: u32,
    /// Human-readable description, including the source of a default.
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute, where the standard allows one.
    pub initial: Option<Initial>,
    /// Type, start and range.
    pub kind: Kind,
    /// For outputs: the inputs this output depends on directly (feed-through) at a communication point, in ascending
    /// value-reference order. Empty promises that setting any input leaves the output unchanged until the next step.
    pub dependencies: Vec<Dependency>,
}

/// How a known enters an unknown (FMI 2.0 §2.2.8, `dependenciesKind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    /// No particular structure: unknown = f(..., known, ...).
    Dependent,
    /// unknown = c·known + ..., c a constant.
    Constant,
    /// unknown = p·known + ..., p fixed after initialisation (e.g. a reciprocal mass).
    Fixed,
}

impl DependencyKind {
    /// The attribute value in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Dependent => "dependent",
            Self::Constant => "constant",
            Self::Fixed => "fixed",
        }
    }
}

/// One direct dependency of an output on an input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dependency {
    /// Value reference of the input.
    pub input: u32,
    /// How it enters.
    pub kind: DependencyKind,
}

impl Variable {
    /// A fixed parameter of kind `kind` (its start value the value until set).
    fn parameter(name: impl Into<String>, kind: Kind, description: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value_reference: 0,
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind,
            dependencies: Vec::new(),
        }
    }

    /// A real parameter with a unit, a start value and an inclusive range.
    pub fn real_parameter(
        name: impl Into<String>,
        unit: &'static str,
        start: f64,
        min: f64,
        max: f64,
        description: impl Into<String>,
    ) -> Self {
        Self::parameter(name, Kind::Real { unit, start: Some(start), min: Some(min), max: Some(max) }, description)
    }

    /// An integer parameter with a start value and an inclusive range.
    pub fn integer_parameter(
        name: impl Into<String>,
        start: i32,
        min: i32,
        max: i32,
        description: impl Into<String>,
    ) -> Self {
        Self::parameter(name, Kind::Integer { start: Some(start), min: Some(min), max: Some(max) }, description)
    }

    /// A string parameter with a start value (a path, say).
    pub fn string_parameter(name: impl Into<String>, start: &str, description: impl Into<String>) -> Self {
        Self::parameter(name, Kind::String { start: Some(start.to_string()) }, description)
    }

    /// A boolean parameter with a start value.
    pub fn boolean_parameter(name: impl Into<String>, start: bool, description: impl Into<String>) -> Self {
        Self::parameter(name, Kind::Boolean { start: Some(start) }, description)
    }

    /// A continuous real input with start value 0.
    pub fn real_input(name: impl Into<String>, unit: &'static str, description: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value_reference: 0,
            description: description.into(),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Real { unit, start: Some(0.0), min: None, max: None },
            dependencies: Vec::new(),
        }
    }

    /// A continuous real output computed by the model, without direct feed-through from inputs (add them to
    /// [`Variable::dependencies`] where there are).
    pub fn real_output(name: impl Into<String>, unit: &'static str, description: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value_reference: 0,
            description: description.into(),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            kind: Kind::Real { unit, start: None, min: None, max: None },
            dependencies: Vec::new(),
        }
    }

    /// A Boolean output computed by the model, without direct feed-through.
    pub fn boolean_output(name: impl Into<String>, description: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value_reference: 0,
            description: description.into(),
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            kind: Kind::Boolean { start: None },
            dependencies: Vec::new(),
        }
    }

    /// The same variable with real start value `start` (an input's value before the master sets one).
    pub fn with_start(mut self, start: f64) -> Self {
        if let Kind::Real { start: s, .. } = &mut self.kind {
            *s = Some(start);
        }
        self
    }

    /// Whether `fmi2Set*` may change this variable while the instance is instantiated (before initialisation).
    pub fn settable_when_instantiated(&self) -> bool {
        self.variability != Variability::Constant
            && (self.causality == Causality::Input
                || matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx)))
    }

    /// Whether `fmi2Set*` may change this variable in initialisation mode.
    pub fn settable_in_initialization(&self) -> bool {
        self.variability != Variability::Constant
            && (self.causality == Causality::Input || self.initial == Some(Initial::Exact))
    }

    /// Whether `fmi2Set*` may change this variable between steps.
    pub fn settable_between_steps(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// Give every variable its index as value reference.
pub fn number(mut table: Vec<Variable>) -> Vec<Variable> {
    for (i, v) in table.iter_mut().enumerate() {
        v.value_reference = i as u32;
    }
    table
}

/// Check the rules this layer and the FMI 2.0 standard put on a table; returns every violation found.
pub fn check_table(table: &[Variable]) -> Vec<String> {
    let mut problems = Vec::new();
    let mut names = std::collections::HashSet::new();
    for (i, v) in table.iter().enumerate() {
        if v.value_reference as usize != i {
            problems.push(format!("{}: value reference {} differs from its index {i}", v.name, v.value_reference));
        }
        if !names.insert(v.name.as_str()) {
            problems.push(format!("{}: duplicate name", v.name));
        }
        let has_start = match &v.kind {
            Kind::Real { start, min, max, unit } => {
                if crate::unit::lookup(unit).is_none() {
                    problems.push(format!("{}: unit {unit:?} is not defined", v.name));
                }
                if let (Some(s), Some(lo)) = (start, min)
                    && s < lo
                {
                    problems.push(format!("{}: start {s} below min {lo}", v.name));
                }
                if let (Some(s), Some(hi)) = (start, max)
                    && s > hi
                {
                    problems.push(format!("{}: start {s} above max {hi}", v.name));
                }
                start.is_some()
            }
            Kind::Integer { start, .. } => start.is_some(),
            Kind::Boolean { start } => start.is_some(),
            Kind::String { start } => start.is_some(),
        };
        match v.causality {
            Causality::Parameter | Causality::Input if !has_start => {
                problems.push(format!("{}: a parameter or input needs a start value", v.name));
            }
            Causality::Input if v.initial.is_some() => {
                problems.push(format!("{}: an input has no initial attribute", v.name));
            }
            _ => {}
        }
        if v.initial == Some(Initial::Calculated) && has_start {
            problems.push(format!("{}: initial=calculated must not have a start value", v.name));
        }
        if !v.dependencies.is_empty() && v.causality != Causality::Output {
            problems.push(format!("{}: only outputs declare direct dependencies", v.name));
        }
        for d in &v.dependencies {
            match table.get(d.input as usize) {
                Some(dep) if dep.causality == Causality::Input => {}
                _ => problems.push(format!("{}: dependency {} is not an input", v.name, d.input)),
            }
        }
        if v.dependencies.windows(2).any(|w| w[0].input >= w[1].input) {
            problems.push(format!("{}: dependencies must be listed once each, in ascending order", v.name));
        }
    }
    problems
}
