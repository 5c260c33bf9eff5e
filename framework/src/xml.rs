//! modelDescription.xml, generated from a model's table and info.

use super::instance::LOG_CATEGORIES;
use super::units::{BASE_UNITS, Unit};
use super::variables::{Causality, Type};
use super::{Model, capabilities, check_table, continuous_states};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Description {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@author")]
    author: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@generationDateAndTime", skip_serializing_if = "Option::is_none")]
    generation_date: Option<&'static str>,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    model_exchange: Option<ModelExchangeXml>,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    units: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Experiment,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: usize,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct ModelExchangeXml {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@completedIntegratorStepNotNeeded")]
    completed_integrator_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
pub(crate) struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml>,
}

#[derive(Serialize)]
struct UnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@A", skip_serializing_if = "is_zero")]
    a: i32,
    #[serde(rename = "@K", skip_serializing_if = "is_zero")]
    k: i32,
    #[serde(rename = "@mol", skip_serializing_if = "is_zero")]
    mol: i32,
    #[serde(rename = "@cd", skip_serializing_if = "is_zero")]
    cd: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

impl From<[i32; 8]> for BaseUnit {
    fn from([kg, m, s, a, k, mol, cd, rad]: [i32; 8]) -> Self {
        const _: () = assert!(BASE_UNITS.len() == 8);
        Self {
            kg,
            m,
            s,
            a,
            k,
            mol,
            cd,
            rad,
        }
    }
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

#[derive(Serialize)]
pub(crate) struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
pub(crate) struct Experiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "@tolerance")]
    tolerance: String,
    #[serde(rename = "@stepSize")]
    step: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    value_reference: usize,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<TypeAttributes>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<TypeAttributes>,
}

/// The attributes of a `<Real>` or `<Integer>` (which has no unit).
#[derive(Serialize)]
struct TypeAttributes {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
    nominal: Option<String>,
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    derivative: Option<usize>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "Derivatives", skip_serializing_if = "Option::is_none")]
    derivatives: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// A number as the XML writes it: Rust's shortest round-trip form.
pub(crate) fn number(x: f64) -> String {
    format!("{x}")
}

/// 1-based index in `ModelVariables` of the variable named `name`.
fn index_of<M: Model>(name: &str) -> usize {
    M::variables()
        .iter()
        .position(|v| v.name == name)
        .expect("check_table found every dependency")
        + 1
}

/// `generationDateAndTime` of every description: the date of this version of the
/// generator (fmu_framework's `version`), not the time of a build, so that the
/// description is the same from build to build and the committed copies stay
/// comparable. Change it with the version.
pub const GENERATION_DATE_AND_TIME: &str = "2026-12-16T00:00:00Z";

/// The table's units, sorted by name (FMI 2.0 and 3.0 write them alike).
pub(crate) fn unit_definitions<M: Model>() -> Result<UnitDefinitions, String> {
    let mut units: Vec<Unit> = Vec::new();
    for v in M::variables() {
        if let Some(unit) = v.unit()?
            && !units.iter().any(|u| u.name == unit.name)
        {
            units.push(unit);
        }
    }
    units.sort_by_key(|u| u.name);
    let units = units
        .into_iter()
        .map(|u| UnitXml {
            name: u.name,
            base: u.exponents.into(),
        })
        .collect();
    Ok(UnitDefinitions { units })
}

pub(crate) fn log_categories() -> LogCategories {
    LogCategories {
        categories: LOG_CATEGORIES
            .iter()
            .map(|&(name, description)| Category { name, description })
            .collect(),
    }
}

pub(crate) fn default_experiment<M: Model>() -> Experiment {
    let experiment = M::INFO.default_experiment;
    Experiment {
        start: number(experiment.start_time),
        stop: number(experiment.stop_time),
        tolerance: number(experiment.tolerance),
        step: number(experiment.step_size),
    }
}

/// The description with `guid`, and with `generation_date` if given (the GUID's
/// hash leaves the date out: it identifies the interface, not the generator).
fn render<M: Model>(guid: &str, generation_date: Option<&'static str>) -> Result<String, String> {
    check_table::<M>()?;
    let info = M::INFO;
    let table = M::variables();
    let variables = table
        .iter()
        .enumerate()
        .map(|(vr, v)| {
            let (min, max) = if v.start.is_some() {
                v.validity.bounds()
            } else {
                (None, None)
            };
            let attributes = |unit| TypeAttributes {
                unit,
                start: v.start.map(number),
                min: min.map(number),
                max: max.map(number),
                nominal: v.state.map(|s| number(s.nominal)),
                derivative: v.derivative_of.map(|state| index_of::<M>(state)),
            };
            ScalarVariable {
                name: v.name,
                value_reference: vr,
                description: v.description,
                causality: v.causality.as_str(),
                variability: v.variability.as_str(),
                initial: v.writes_initial().then(|| v.initial().as_str()),
                real: (v.ty() == Type::Real).then(|| attributes(Some(v.unit))),
                integer: (v.ty() == Type::Integer).then(|| attributes(None)),
            }
        })
        .collect();
    // `own`: whether a row may list itself (a state's derivative may depend
    // on that state; an output that is a state is that state, not a function
    // of it).
    let with_dependencies = |i: usize, own: bool| {
        let mut deps: Vec<usize> = table[i]
            .depends_on
            .iter()
            .map(|name| index_of::<M>(name))
            .filter(|&d| own || d != i + 1)
            .collect();
        deps.sort_unstable();
        Unknown {
            index: i + 1,
            dependencies: Some(deps.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(" ")),
        }
    };
    let outputs = table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| with_dependencies(i, false))
        .collect();
    // In the states' order: fmi2GetContinuousStates and fmi2GetDerivatives
    // follow this list.
    let derivatives: Vec<Unknown> = continuous_states::<M>()
        .into_iter()
        .map(|(_, derivative)| with_dependencies(derivative as usize, true))
        .collect();
    // Initialization Mode unknowns of a CS FMU: the outputs and the calculated
    // parameters (all initial="calculated"). Without `dependencies` they depend
    // on every known, which is exactly true of most of them in that mode.
    let initial_unknowns = table
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
        .map(|(i, _)| Unknown {
            index: i + 1,
            dependencies: None,
        })
        .collect();
    let capabilities = capabilities::<M>();
    let description = Description {
        fmi_version: "2.0",
        model_name: info.model_name,
        guid: guid.to_owned(),
        description: info.description,
        author: info.author,
        version: info.version,
        generation_tool: format!("{} {}", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION")),
        generation_date,
        naming: "flat",
        event_indicators: crate::event_indicators::<M>().len() as u32,
        model_exchange: capabilities.model_exchange.then_some(ModelExchangeXml {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            completed_integrator_step_not_needed: true,
            once_per_process: false,
            no_memory_functions: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: capabilities.provides_directional_derivative,
        }),
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            variable_step: capabilities.variable_step_size,
            interpolate_inputs: capabilities.can_interpolate_inputs,
            max_output_derivative_order: capabilities.max_output_derivative_order,
            asynchronous: false,
            once_per_process: false,
            no_memory_functions: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: capabilities.provides_directional_derivative,
        },
        units: unit_definitions::<M>()?,
        log_categories: log_categories(),
        default_experiment: default_experiment::<M>(),
        variables: ModelVariables { variables },
        structure: ModelStructure {
            outputs: Unknowns { unknowns: outputs },
            derivatives: (!derivatives.is_empty()).then_some(Unknowns { unknowns: derivatives }),
            initial_unknowns: Unknowns {
                unknowns: initial_unknowns,
            },
        },
    };
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    description
        .serialize(serializer)
        .expect("the description serializes: it holds only strings and numbers");
    Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
}

/// A GUID as text, `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`, held inline:
/// no heap, so a cached one is released with the library's static memory.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Guid([u8; 38]);

impl Guid {
    pub fn as_str(&self) -> &str {
        std::str::from_utf8(&self.0).expect("a GUID is ASCII")
    }
}

impl std::fmt::Debug for Guid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::fmt::Display for Guid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A GUID derived from the description's content (with the GUID left empty):
/// stable across builds, new whenever the interface changes. Two 64-bit
/// FNV-1a hashes with different offsets make its 128 bits.
pub fn guid<M: Model>() -> Result<Guid, String> {
    let text = render::<M>("", None)?;
    let fnv = |offset: u64| {
        text.bytes()
            .fold(offset, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
    };
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    let text = format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    );
    let mut bytes = [0; 38];
    bytes.copy_from_slice(text.as_bytes());
    Ok(Guid(bytes))
}

/// The complete modelDescription.xml of model `M`, or why the model's table
/// cannot be exported.
pub fn model_description<M: Model>() -> Result<String, String> {
    render::<M>(guid::<M>()?.as_str(), Some(GENERATION_DATE_AND_TIME))
}
