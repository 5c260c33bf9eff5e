//! The FMI 3.0 modelDescription.xml, from the same table and info as the
//! FMI 2.0 one ([`crate::xml`]), through the same serializer: Float64 and
//! Int32 variables with the FMI 2.0 names, value references, units,
//! descriptions and start values, an independent `time` (the value reference
//! after the table's), and ModelStructure by value reference.

use super::variables::{Causality, Type};
use super::xml::{
    Experiment, LogCategories, UnitDefinitions, default_experiment, log_categories, number, unit_definitions,
};
use super::{Model, capabilities, check_table, continuous_states};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Description {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@instantiationToken")]
    token: String,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@author")]
    author: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@generationDateAndTime")]
    generation_date: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    model_exchange: Option<ModelExchange>,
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
struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@canGetAndSetFMUState")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    adjoint_derivatives: bool,
    #[serde(rename = "@needsCompletedIntegratorStep")]
    needs_completed_integrator_step: bool,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@canGetAndSetFMUState")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    adjoint_derivatives: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: usize,
    #[serde(rename = "@hasEventMode")]
    has_event_mode: bool,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "$value")]
    variables: Vec<Variable>,
}

#[derive(Serialize)]
enum Variable {
    Float64(Attributes),
    Int32(Attributes),
}

#[derive(Serialize)]
struct Attributes {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    value_reference: usize,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    description: Option<&'static str>,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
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
    #[serde(rename = "$value")]
    unknowns: Vec<Unknown>,
}

/// In the schema's order: Output, ContinuousStateDerivative, InitialUnknown,
/// EventIndicator
/// (the standard's element names).
#[derive(Serialize)]
#[allow(clippy::enum_variant_names)]
enum Unknown {
    Output(Dependencies),
    ContinuousStateDerivative(Dependencies),
    InitialUnknown(Dependencies),
    /// Listed without dependencies (which would be for debugging only).
    EventIndicator(Dependencies),
}

#[derive(Serialize)]
struct Dependencies {
    #[serde(rename = "@valueReference")]
    value_reference: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// The value reference of the independent variable `time`: the one after
/// the table's (the table's rows keep their FMI 2.0 value references).
pub fn time_value_reference<M: Model>() -> u32 {
    M::variables().len() as u32
}

/// An integer as FMI 3.0 writes an Int32 attribute.
fn integer(x: f64) -> String {
    format!("{}", x as i64)
}

fn render<M: Model>(token: &str) -> Result<String, String> {
    check_table::<M>()?;
    let info = M::INFO;
    let table = M::variables();
    let caps = capabilities::<M>();
    let mut variables: Vec<Variable> = table
        .iter()
        .enumerate()
        .map(|(vr, v)| {
            let (min, max) = if v.start.is_some() {
                v.validity.bounds()
            } else {
                (None, None)
            };
            let real = v.ty() == Type::Real;
            let format = if real { number } else { integer };
            let attributes = Attributes {
                name: v.name,
                value_reference: vr,
                description: Some(v.description),
                causality: v.causality.as_str(),
                variability: v.variability.as_str(),
                initial: v.writes_initial().then(|| v.initial().as_str()),
                unit: real.then_some(v.unit),
                start: v.start.map(format),
                min: min.map(format),
                max: max.map(format),
                nominal: v.state.map(|s| number(s.nominal)),
                derivative: v
                    .derivative_of
                    .map(|state| table.iter().position(|w| w.name == state).expect("checked")),
            };
            if real {
                Variable::Float64(attributes)
            } else {
                Variable::Int32(attributes)
            }
        })
        .collect();
    variables.push(Variable::Float64(Attributes {
        name: "time",
        value_reference: time_value_reference::<M>() as usize,
        description: Some("Simulation time"),
        causality: "independent",
        variability: "continuous",
        initial: None,
        unit: None,
        start: None,
        min: None,
        max: None,
        nominal: None,
        derivative: None,
    }));
    let position = |name: &str| table.iter().position(|w| w.name == name).expect("checked");
    // `own` as in the FMI 2.0 description: an output that is a state does
    // not list itself.
    let dependencies = |i: usize, own: bool| {
        let mut deps: Vec<usize> = table[i]
            .depends_on
            .iter()
            .map(|name| position(name))
            .filter(|&d| own || d != i)
            .collect();
        deps.sort_unstable();
        Dependencies {
            value_reference: i,
            dependencies: Some(deps.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(" ")),
        }
    };
    let mut unknowns: Vec<Unknown> = table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| Unknown::Output(dependencies(i, false)))
        .collect();
    unknowns.extend(
        continuous_states::<M>()
            .into_iter()
            .map(|(_, d)| Unknown::ContinuousStateDerivative(dependencies(d as usize, true))),
    );
    // Initialization Mode unknowns: the outputs and calculated parameters
    // (all initial="calculated"; the states and derivatives are outputs).
    unknowns.extend(
        table
            .iter()
            .enumerate()
            .filter(|(_, v)| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
            .map(|(i, _)| {
                Unknown::InitialUnknown(Dependencies {
                    value_reference: i,
                    dependencies: None,
                })
            }),
    );
    unknowns.extend(crate::event_indicators::<M>().into_iter().map(|vr| {
        Unknown::EventIndicator(Dependencies {
            value_reference: vr as usize,
            dependencies: None,
        })
    }));
    let description = Description {
        fmi_version: "3.0",
        model_name: info.model_name,
        token: token.to_owned(),
        description: info.description,
        author: info.author,
        version: info.version,
        generation_tool: format!("{} {}", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION")),
        generation_date: super::xml::GENERATION_DATE_AND_TIME,
        naming: "flat",
        model_exchange: caps.model_exchange.then_some(ModelExchange {
            model_identifier: info.model_identifier,
            get_set_state: true,
            serialize_state: true,
            directional_derivatives: caps.provides_directional_derivative,
            adjoint_derivatives: caps.provides_directional_derivative,
            needs_completed_integrator_step: false,
        }),
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            get_set_state: true,
            serialize_state: true,
            directional_derivatives: caps.provides_directional_derivative,
            adjoint_derivatives: caps.provides_directional_derivative,
            variable_step: caps.variable_step_size,
            max_output_derivative_order: caps.max_output_derivative_order,
            has_event_mode: false,
        },
        units: unit_definitions::<M>()?,
        log_categories: log_categories(),
        default_experiment: default_experiment::<M>(),
        variables: ModelVariables { variables },
        structure: ModelStructure { unknowns },
    };
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    description
        .serialize(serializer)
        .expect("the description serializes: it holds only strings and numbers");
    Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
}

/// The FMI 3.0 modelDescription.xml of model `M`. Its instantiationToken is
/// the FMI 2.0 GUID: both descriptions come from one table.
pub fn model_description<M: Model>() -> Result<String, String> {
    render::<M>(super::xml::guid::<M>()?.as_str())
}
