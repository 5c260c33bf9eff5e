//! The variable table: one row per model variable, the single source of the
//! modelDescription.xml, the get/set dispatch and the documentation. A row
//! carries the variable's accessors, so a variable is declared exactly once.
//! A variable's value reference is its row index.

use super::units::Unit;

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

/// A settable Real: where the model keeps it. Build it with [`field!`](crate::field)
/// for a plain field, or by hand where setting it does more.
pub struct Field<M: 'static> {
    pub get: fn(&M) -> f64,
    pub set: fn(&mut M, f64),
}

impl<M> Field<M> {
    const fn access(self) -> Access<M> {
        Access::Real {
            get: self.get,
            set: Some(self.set),
        }
    }
}

/// A settable Integer.
pub struct IntegerField<M: 'static> {
    pub get: fn(&M) -> i32,
    pub set: fn(&mut M, i32),
}

/// How the framework reads and writes a variable.
pub enum Access<M: 'static> {
    Real {
        get: fn(&M) -> f64,
        set: Option<fn(&mut M, f64)>,
    },
    Integer {
        get: fn(&M) -> i32,
        set: Option<fn(&mut M, i32)>,
    },
}

impl<M> Clone for Access<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M> Copy for Access<M> {}

/// A continuous state of Model Exchange: how `fmi2SetContinuousStates`
/// writes it (its getter is the row's) and its `nominal`.
pub struct StateAccess<M: 'static> {
    pub set: fn(&mut M, f64),
    pub nominal: f64,
}

impl<M> Clone for StateAccess<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M> Copy for StateAccess<M> {}

/// One model variable. `T` is the model's own tag for it (see
/// [`Model::Tag`](crate::Model::Tag)).
pub struct Variable<M: 'static, T: 'static> {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// Unit of a Real ("" for an Integer), in the notation of [`crate::units`].
    pub unit: &'static str,
    /// Start value (parameters and inputs); an Integer's is integral.
    pub start: Option<f64>,
    pub validity: Validity,
    pub access: Access<M>,
    pub tag: T,
    /// For outputs: the names of the inputs and continuous states they
    /// depend on directly (`ModelStructure`).
    pub depends_on: &'static [&'static str],
    /// Set for a continuous state of Model Exchange ([`Variable::state`]).
    pub state: Option<StateAccess<M>>,
    /// For a state derivative: the name of its state ([`Variable::derivative_of`]).
    pub derivative_of: Option<&'static str>,
}

impl<M, T: Copy> Clone for Variable<M, T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M, T: Copy> Copy for Variable<M, T> {}

impl<M, T: std::fmt::Debug> std::fmt::Debug for Variable<M, T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Variable")
            .field("name", &self.name)
            .field("causality", &self.causality)
            .field("tag", &self.tag)
            .finish_non_exhaustive()
    }
}

// The constructors take a row's fields in the order the tables list them.
#[allow(clippy::too_many_arguments)]
impl<M, T> Variable<M, T> {
    const fn real(
        name: &'static str,
        causality: Causality,
        variability: Variability,
        unit: &'static str,
        start: Option<f64>,
        validity: Validity,
        access: Access<M>,
        tag: T,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            description,
            causality,
            variability,
            unit,
            start,
            validity,
            access,
            tag,
            depends_on: &[],
            state: None,
            derivative_of: None,
        }
    }

    /// Makes this (Real) row a continuous state of Model Exchange, written
    /// by `set` and of magnitude `nominal`. Its derivative is the row that
    /// names it in [`Variable::derivative_of`].
    pub const fn state(mut self, set: fn(&mut M, f64), nominal: f64) -> Self {
        self.state = Some(StateAccess { set, nominal });
        self
    }

    /// Makes this row the time derivative of the continuous state `state`
    /// (its `derivative` attribute and a `ModelStructure/Derivatives` entry,
    /// whose dependencies are this row's `depends_on`).
    pub const fn derivative_of(mut self, state: &'static str) -> Self {
        self.derivative_of = Some(state);
        self
    }

    /// A fixed parameter, set before initialization.
    pub const fn parameter(
        name: &'static str,
        unit: &'static str,
        start: f64,
        validity: Validity,
        field: Field<M>,
        tag: T,
        description: &'static str,
    ) -> Self {
        let access = field.access();
        let causality = Causality::Parameter;
        Self::real(
            name,
            causality,
            Variability::Fixed,
            unit,
            Some(start),
            validity,
            access,
            tag,
            description,
        )
    }

    pub const fn input(
        name: &'static str,
        variability: Variability,
        unit: &'static str,
        start: f64,
        validity: Validity,
        field: Field<M>,
        tag: T,
        description: &'static str,
    ) -> Self {
        let access = field.access();
        Self::real(
            name,
            Causality::Input,
            variability,
            unit,
            Some(start),
            validity,
            access,
            tag,
            description,
        )
    }

    /// An output; `depends_on` names the inputs and states it depends on directly.
    pub const fn output(
        name: &'static str,
        variability: Variability,
        unit: &'static str,
        get: fn(&M) -> f64,
        tag: T,
        depends_on: &'static [&'static str],
        description: &'static str,
    ) -> Self {
        let access = Access::Real { get, set: None };
        let mut v = Self::real(
            name,
            Causality::Output,
            variability,
            unit,
            None,
            Validity::Finite,
            access,
            tag,
            description,
        );
        v.depends_on = depends_on;
        v
    }

    pub const fn calculated(
        name: &'static str,
        unit: &'static str,
        get: fn(&M) -> f64,
        tag: T,
        description: &'static str,
    ) -> Self {
        let access = Access::Real { get, set: None };
        let (causality, variability) = (Causality::CalculatedParameter, Variability::Fixed);
        Self::real(
            name,
            causality,
            variability,
            unit,
            None,
            Validity::Finite,
            access,
            tag,
            description,
        )
    }

    /// A discrete Integer output (a mode or a count); `depends_on` as for
    /// [`Variable::output`].
    pub const fn integer_output(
        name: &'static str,
        get: fn(&M) -> i32,
        tag: T,
        depends_on: &'static [&'static str],
        description: &'static str,
    ) -> Self {
        Self {
            name,
            description,
            causality: Causality::Output,
            variability: Variability::Discrete,
            unit: "",
            start: None,
            validity: Validity::Finite,
            access: Access::Integer { get, set: None },
            tag,
            depends_on,
            state: None,
            derivative_of: None,
        }
    }

    /// A fixed Integer parameter in `[min, max]`.
    pub const fn integer_parameter(
        name: &'static str,
        start: i32,
        min: i32,
        max: i32,
        field: IntegerField<M>,
        tag: T,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: "",
            start: Some(start as f64),
            validity: Validity::Range(min as f64, max as f64),
            access: Access::Integer {
                get: field.get,
                set: Some(field.set),
            },
            tag,
            depends_on: &[],
            state: None,
            derivative_of: None,
        }
    }

    pub fn ty(&self) -> Type {
        match self.access {
            Access::Real { .. } => Type::Real,
            Access::Integer { .. } => Type::Integer,
        }
    }

    /// The value as a Real (an Integer converted exactly).
    pub fn value(&self, model: &M) -> f64 {
        match self.access {
            Access::Real { get, .. } => get(model),
            Access::Integer { get, .. } => f64::from(get(model)),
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

    /// The unit's definition, or why it has none.
    pub fn unit(&self) -> Result<Option<Unit>, String> {
        if self.ty() == Type::Integer {
            return Ok(None);
        }
        Unit::parse(self.unit)
            .map(Some)
            .map_err(|why| format!("variable {}: unit \"{}\": {why}", self.name, self.unit))
    }
}

/// A [`Field`] for a plain Real field of the model: `field!(wheel.m_u)`.
#[macro_export]
macro_rules! field {
    ($($path:ident).+) => {
        $crate::Field {
            get: |m| m.$($path).+,
            set: |m, x| m.$($path).+ = x,
        }
    };
}

/// An [`IntegerField`] for a plain Integer field of the model.
#[macro_export]
macro_rules! integer_field {
    ($($path:ident).+) => {
        $crate::IntegerField {
            get: |m| m.$($path).+,
            set: |m, x| m.$($path).+ = x,
        }
    };
}
