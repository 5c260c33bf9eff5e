//! The variable table: one row per model variable, the single source of the
//! modelDescription.xml, the get/set dispatch and the documentation.
//! A variable's value reference is its row index.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// Which values a settable variable accepts. Every rule also requires a finite value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Validity {
    Finite,
    Positive,
    NonNegative,
    /// An efficiency, in (0, 1].
    Fraction,
    /// In `[min, max]`.
    Range(f64, f64),
}

impl Validity {
    /// Why `x` is refused, if it is.
    pub fn check(self, x: f64) -> Result<(), &'static str> {
        if !x.is_finite() {
            return Err("must be finite");
        }
        match self {
            Validity::Finite => Ok(()),
            Validity::Positive if x <= 0.0 => Err("must be > 0"),
            Validity::NonNegative if x < 0.0 => Err("must be >= 0"),
            Validity::Fraction if !(x > 0.0 && x <= 1.0) => Err("must be in (0, 1]"),
            Validity::Range(min, max) if !(min..=max).contains(&x) => Err("is out of range"),
            _ => Ok(()),
        }
    }

    /// The closest `min` and `max` attributes (XML bounds are inclusive).
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Validity::Finite => (None, None),
            Validity::Positive | Validity::NonNegative => (Some(0.0), None),
            Validity::Fraction => (Some(0.0), Some(1.0)),
            Validity::Range(min, max) => (Some(min), Some(max)),
        }
    }

    pub fn describe(self) -> String {
        match self {
            Validity::Finite => "finite".into(),
            Validity::Positive => "> 0".into(),
            Validity::NonNegative => ">= 0".into(),
            Validity::Fraction => "in (0, 1]".into(),
            Validity::Range(min, max) => format!("{min} to {max}"),
        }
    }
}

/// The FMI types this framework's models use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
}

impl Type {
    pub fn as_str(self) -> &'static str {
        match self {
            Type::Real => "Real",
            Type::Integer => "Integer",
        }
    }
}

/// One model variable.
#[derive(Clone, Copy, Debug)]
pub struct Variable<S: 'static> {
    pub name: &'static str,
    pub ty: Type,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// Unit of a Real ("" for an Integer).
    pub unit: &'static str,
    /// Start value (parameters and inputs); an Integer's is integral.
    pub start: Option<f64>,
    pub validity: Validity,
    /// Where the model keeps or computes the value.
    pub slot: S,
    /// For outputs: the inputs they depend on directly.
    pub depends_on: &'static [S],
}

impl<S: Copy> Variable<S> {
    /// A fixed parameter, set before initialization.
    pub const fn parameter(
        name: &'static str,
        slot: S,
        unit: &'static str,
        start: f64,
        validity: Validity,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            ty: Type::Real,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit,
            start: Some(start),
            validity,
            slot,
            depends_on: &[],
        }
    }

    pub const fn input(
        name: &'static str,
        slot: S,
        variability: Variability,
        unit: &'static str,
        start: f64,
        validity: Validity,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            ty: Type::Real,
            description,
            causality: Causality::Input,
            variability,
            unit,
            start: Some(start),
            validity,
            slot,
            depends_on: &[],
        }
    }

    pub const fn output(
        name: &'static str,
        slot: S,
        variability: Variability,
        unit: &'static str,
        depends_on: &'static [S],
        description: &'static str,
    ) -> Self {
        Self {
            name,
            ty: Type::Real,
            description,
            causality: Causality::Output,
            variability,
            unit,
            start: None,
            validity: Validity::Finite,
            slot,
            depends_on,
        }
    }

    pub const fn calculated(name: &'static str, slot: S, unit: &'static str, description: &'static str) -> Self {
        Self {
            name,
            ty: Type::Real,
            description,
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
            unit,
            start: None,
            validity: Validity::Finite,
            slot,
            depends_on: &[],
        }
    }

    /// A fixed Integer parameter in `[min, max]`.
    pub const fn integer_parameter(
        name: &'static str,
        slot: S,
        start: i32,
        min: i32,
        max: i32,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            ty: Type::Integer,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: "",
            start: Some(start as f64),
            validity: Validity::Range(min as f64, max as f64),
            slot,
            depends_on: &[],
        }
    }

    /// `initial` as the standard fixes it for this causality and variability.
    pub fn initial(&self) -> Initial {
        match self.causality {
            Causality::Parameter => Initial::Exact,
            Causality::Input => Initial::Exact,
            Causality::CalculatedParameter | Causality::Output => Initial::Calculated,
        }
    }

    /// Whether the `initial` attribute is written (inputs have none).
    pub fn writes_initial(&self) -> bool {
        self.causality != Causality::Input
    }

    pub fn is_settable_before_initialization(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }

    pub fn is_settable_while_stepping(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// SI base-unit exponents of the units the models use, for `UnitDefinitions`:
/// (name, kg, m, s, A, rad).
pub const UNITS: &[(&str, [i32; 5])] = &[
    ("1", [0, 0, 0, 0, 0]),
    ("kg", [1, 0, 0, 0, 0]),
    ("kg.m2", [1, 2, 0, 0, 0]),
    ("m", [0, 1, 0, 0, 0]),
    ("1/m", [0, -1, 0, 0, 0]),
    ("s", [0, 0, 1, 0, 0]),
    ("Hz", [0, 0, -1, 0, 0]),
    ("rad/s", [0, 0, -1, 0, 1]),
    ("m/s", [0, 1, -1, 0, 0]),
    ("m/s2", [0, 1, -2, 0, 0]),
    ("N", [1, 1, -2, 0, 0]),
    ("N/m", [1, 0, -2, 0, 0]),
    ("N.s/m", [1, 0, -1, 0, 0]),
    ("N.m/A", [1, 2, -2, -1, 0]),
    ("V.s/rad", [1, 2, -2, -1, -1]),
    ("V", [1, 2, -3, -1, 0]),
    ("A", [0, 0, 0, 1, 0]),
    ("Ohm", [1, 2, -3, -2, 0]),
    ("W", [1, 2, -3, 0, 0]),
    ("J", [1, 2, -2, 0, 0]),
];
