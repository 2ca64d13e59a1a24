//! The FMI 3.0 modelDescription.xml, derived from the same variable table as FMI 2's: serde
//! structs shaped like the FMI 3.0 schema, written with quick-xml. Units, log categories and the
//! default experiment are FMI 2's (the elements are the same in both schemas).
//!
//! What FMI 3 adds: the independent variable `time`, typed elements (Float64, Int32, UInt64,
//! Enumeration), bearing.n_balls and bearing.rows as structural parameters, the per-ball arrays
//! dimensioned by them (balls × rows), and a ModelStructure addressed by value reference.

use super::variables::{Fmi3Type, TIME_DESCRIPTION, TIME_VALUE_REFERENCE, is_structural, type_of};
use crate::fmu::model_description::{
    DefaultExperiment, DescriptionError, LogCategories, UnitDefinitions, bounds, causality_attr,
    default_experiment, initial_attr, log_categories, unit_definitions, variability_attr, xml_text,
};
use crate::model::variables::{
    self, BallArray, Causality, ENUM_TYPES, EnumType, ModelKind, Variable, by_name,
};
use serde::Serialize;

/// The root element `<fmiModelDescription>`: everything a host reads before it loads the binary.
#[derive(Debug, Serialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription {
    /// `fmiVersion`: the standard the description follows.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: &'static str,
    /// `modelName`: RollingBearing or BearingElement.
    #[serde(rename = "@modelName")]
    pub model_name: &'static str,
    /// `instantiationToken`: what fmi3InstantiateCoSimulation checks (the FMI 2 GUID).
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: &'static str,
    /// `description`: what the model is, in a sentence ([`ModelKind::description`]).
    #[serde(rename = "@description")]
    pub description: &'static str,
    /// `version`: the crate's version.
    #[serde(rename = "@version")]
    pub version: &'static str,
    /// `license`: the crate's license.
    #[serde(rename = "@license")]
    pub license: &'static str,
    /// `generationTool`: `bearing-fmu` and its version.
    #[serde(rename = "@generationTool")]
    pub generation_tool: String,
    /// `variableNamingConvention`: `structured` (dotted names such as `shaft.speed`).
    #[serde(rename = "@variableNamingConvention")]
    pub variable_naming_convention: &'static str,
    /// `<CoSimulation>`: what the Co-Simulation interface can do.
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    /// `<UnitDefinitions>`: every unit the variables use.
    #[serde(rename = "UnitDefinitions")]
    pub unit_definitions: UnitDefinitions,
    /// `<TypeDefinitions>`: the enumeration types the variables use.
    #[serde(rename = "TypeDefinitions")]
    pub type_definitions: TypeDefinitions,
    /// `<LogCategories>`: what fmi?SetDebugLogging can switch.
    #[serde(rename = "LogCategories")]
    pub log_categories: LogCategories,
    /// `<DefaultExperiment>`: what a host runs when the user gives nothing.
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: DefaultExperiment,
    /// `<ModelVariables>`: every variable of the model, in table order.
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    /// `<ModelStructure>`: outputs and initial unknowns with their dependencies.
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>`: the capability flags.
#[derive(Debug, Serialize)]
pub struct CoSimulation {
    /// `modelIdentifier`: the shared library's name in `binaries/<platform>/`.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: &'static str,
    /// `needsExecutionTool`: false, the FMU runs on its own.
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    /// `canBeInstantiatedOnlyOncePerProcess`: false, instances are independent.
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    /// `canGetAndSetFMUState`: true, snapshots of the whole instance.
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    /// `canSerializeFMUState`: true, snapshots as checked bytes.
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    /// `providesDirectionalDerivatives`: BearingElement only (its journal stiffness).
    #[serde(rename = "@providesDirectionalDerivatives")]
    pub provides_directional_derivatives: bool,
    /// `providesAdjointDerivatives`: BearingElement only (the transposed journal stiffness).
    #[serde(rename = "@providesAdjointDerivatives")]
    pub provides_adjoint_derivatives: bool,
    /// `providesPerElementDependencies`: false, an array depends as a whole.
    #[serde(rename = "@providesPerElementDependencies")]
    pub provides_per_element_dependencies: bool,
    /// `canHandleVariableCommunicationStepSize`: true, any step size at any step.
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: bool,
    /// `maxOutputDerivativeOrder`: 0, no output derivatives.
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub max_output_derivative_order: u32,
    /// `providesIntermediateUpdate`: false, no callback during a step.
    #[serde(rename = "@providesIntermediateUpdate")]
    pub provides_intermediate_update: bool,
    /// `mightReturnEarlyFromDoStep`: false, every step completes or fails.
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    pub might_return_early_from_do_step: bool,
    /// `canReturnEarlyAfterIntermediateUpdate`: false.
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    pub can_return_early_after_intermediate_update: bool,
    /// `hasEventMode`: false, the FMU has no Event Mode.
    #[serde(rename = "@hasEventMode")]
    pub has_event_mode: bool,
    /// `providesEvaluateDiscreteStates`: false.
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    pub provides_evaluate_discrete_states: bool,
}

/// `<TypeDefinitions>`.
#[derive(Debug, Serialize)]
pub struct TypeDefinitions {
    /// The `<EnumerationType>` elements, one per enumeration.
    #[serde(rename = "EnumerationType")]
    pub enumeration_types: Vec<EnumerationType>,
}

/// One enumeration type and its items.
#[derive(Debug, Serialize)]
pub struct EnumerationType {
    /// `name`: the type's name (`FaultLocation`, …), as `declaredType` references it.
    #[serde(rename = "@name")]
    pub name: &'static str,
    /// The `<Item>` elements, in value order.
    #[serde(rename = "Item")]
    pub items: Vec<Item>,
}

/// One item of an enumeration.
#[derive(Debug, Serialize)]
pub struct Item {
    /// `name`: the item's name, as the CLI also accepts it (`outer_race`).
    #[serde(rename = "@name")]
    pub name: &'static str,
    /// `value`: the integer the variable holds.
    #[serde(rename = "@value")]
    pub value: i32,
    /// `description`: what the item means.
    #[serde(rename = "@description")]
    pub description: &'static str,
}

/// `<ModelVariables>`.
#[derive(Debug, Serialize)]
pub struct ModelVariables {
    /// The variables, each element named by its type.
    #[serde(rename = "$value")]
    pub variables: Vec<ModelVariable>,
}

/// One variable: the element name is its type.
#[derive(Debug, Serialize)]
pub enum ModelVariable {
    /// `<Float64>`: every Real of the table.
    Float64(Attributes),
    /// `<Int32>`: the integer parameters and outputs.
    Int32(Attributes),
    /// `<UInt64>`: the structural parameter `bearing.n_balls`.
    UInt64(Attributes),
    /// `<Enumeration>`: the enumeration parameters.
    Enumeration(Attributes),
}

impl ModelVariable {
    /// The attributes, whatever the element.
    pub fn attributes(&self) -> &Attributes {
        match self {
            ModelVariable::Float64(a)
            | ModelVariable::Int32(a)
            | ModelVariable::UInt64(a)
            | ModelVariable::Enumeration(a) => a,
        }
    }
}

/// The attributes every FMI 3 variable element carries (those a type lacks stay absent).
#[derive(Debug, Default, Serialize)]
pub struct Attributes {
    /// `name`: the variable's dotted name (`shaft.speed`).
    #[serde(rename = "@name")]
    pub name: &'static str,
    /// `valueReference`: the number a host gets and sets the variable by.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// `description`: what the variable is, in one line.
    #[serde(rename = "@description")]
    pub description: &'static str,
    /// `causality`: parameter, calculatedParameter, input or output (FMI 3: also structuralParameter).
    #[serde(rename = "@causality")]
    pub causality: &'static str,
    /// `variability`: fixed, tunable, discrete or continuous.
    #[serde(rename = "@variability")]
    pub variability: &'static str,
    /// `initial`: `exact` for parameters, `calculated` for calculated parameters, absent otherwise.
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub initial: Option<&'static str>,
    /// `declaredType`: the enumeration type's name.
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    pub declared_type: Option<&'static str>,
    /// `unit`: a `<Unit>` name, if the variable has one.
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    pub unit: Option<&'static str>,
    /// `displayUnit`: the unit a host shows by default, if not `unit`.
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    pub display_unit: Option<&'static str>,
    /// `min`: the valid range's lower bound as FMI's inclusive bound (settable variables only).
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    pub min: Option<String>,
    /// `max`: the valid range's upper bound as FMI's inclusive bound (settable variables only).
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    pub max: Option<String>,
    /// `start`: the default, for parameters and inputs.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
    /// `<Dimension>` elements: the array's sizes (per-ball arrays: `bearing.n_balls`, then
    /// `bearing.rows`).
    #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty")]
    pub dimensions: Vec<Dimension>,
}

/// `<Dimension>`: one size of an array variable.
#[derive(Debug, Serialize)]
pub struct Dimension {
    /// The structural parameter that holds the size.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
}

/// `<ModelStructure>`.
#[derive(Debug, Serialize)]
pub struct ModelStructure {
    /// `<Output>` elements: every output with the inputs it depends on directly.
    #[serde(rename = "Output")]
    pub outputs: Vec<Unknown>,
    /// `<InitialUnknown>` elements: the outputs and calculated parameters.
    #[serde(rename = "InitialUnknown")]
    pub initial_unknowns: Vec<Unknown>,
}

/// An `<Unknown>`: a variable and what it depends on.
#[derive(Debug, Serialize)]
pub struct Unknown {
    /// `valueReference`: the number a host gets and sets the variable by.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// `dependencies`: the variables it depends on directly, space-separated (absent: all).
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    pub dependencies: Option<String>,
    /// `dependenciesKind`: one kind per dependency (`dependent`).
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    pub dependencies_kind: Option<String>,
}

fn causality(v: &Variable) -> &'static str {
    if is_structural(v) {
        "structuralParameter"
    } else {
        causality_attr(v.causality)
    }
}

fn scalar(v: &'static Variable) -> ModelVariable {
    let ty = type_of(v);
    let (min, max) = match ty {
        Fmi3Type::Float64 => bounds(v, |x| format!("{x:?}")),
        // The items bound an enumeration already.
        Fmi3Type::Enumeration => (None, None),
        Fmi3Type::Int32 | Fmi3Type::UInt64 => bounds(v, |x| format!("{}", x as i64)),
    };
    let a = Attributes {
        name: v.name,
        value_reference: v.value_reference,
        description: v.description,
        causality: causality(v),
        variability: variability_attr(v.variability),
        initial: initial_attr(v),
        declared_type: v.enum_type.map(|e| e.name),
        unit: v.unit,
        display_unit: v.display_unit,
        min,
        max,
        start: v.start_value(),
        dimensions: Vec::new(),
    };
    match ty {
        Fmi3Type::Float64 => ModelVariable::Float64(a),
        Fmi3Type::Int32 => ModelVariable::Int32(a),
        Fmi3Type::UInt64 => ModelVariable::UInt64(a),
        Fmi3Type::Enumeration => ModelVariable::Enumeration(a),
    }
}

/// A per-ball array, dimensioned by the structural parameters `dimensions` (in order).
fn array(a: &'static BallArray, dimensions: &[u32]) -> ModelVariable {
    ModelVariable::Float64(Attributes {
        name: a.name,
        value_reference: a.value_reference,
        description: a.description,
        causality: "output",
        variability: "continuous",
        unit: a.unit,
        dimensions: dimensions
            .iter()
            .map(|&value_reference| Dimension { value_reference })
            .collect(),
        ..Attributes::default()
    })
}

fn enumeration_type(e: &'static EnumType) -> EnumerationType {
    EnumerationType {
        name: e.name,
        items: e
            .items
            .iter()
            .map(|&(value, name, description)| Item {
                name,
                value,
                description,
            })
            .collect(),
    }
}

/// An Output element: the inputs it depends on directly, by value reference.
fn output(kind: ModelKind, vr: u32, inputs: &[&str]) -> Result<Unknown, DescriptionError> {
    let mut deps = inputs
        .iter()
        .map(|n| {
            by_name(kind, n).map(|v| v.value_reference).ok_or_else(|| {
                DescriptionError::UnknownDependency {
                    of: format!("value reference {vr}"),
                    on: n.to_string(),
                    kind,
                }
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    deps.sort_unstable();
    let list =
        |item: &dyn Fn(u32) -> String| deps.iter().map(|&d| item(d)).collect::<Vec<_>>().join(" ");
    Ok(Unknown {
        value_reference: vr,
        dependencies: Some(list(&|d| d.to_string())),
        dependencies_kind: Some(list(&|_| "dependent".to_string())),
    })
}

fn initial_unknown(vr: u32) -> Unknown {
    Unknown {
        value_reference: vr,
        dependencies: None,
        dependencies_kind: None,
    }
}

/// The FMI 3 model description of `kind`.
pub fn model_description(kind: ModelKind) -> Result<FmiModelDescription, DescriptionError> {
    let vars: Vec<&'static Variable> = variables::model_variables(kind).collect();
    let arrays: Vec<&'static BallArray> = variables::ball_arrays(kind).collect();
    let dimensions = [variables::BALL_COUNT, variables::ROW_COUNT]
        .into_iter()
        .map(|name| {
            by_name(kind, name)
                .map(|v| v.value_reference)
                .ok_or(DescriptionError::MissingVariable { kind, name })
        })
        .collect::<Result<Vec<u32>, _>>()?;
    let mut model_variables = vec![ModelVariable::Float64(Attributes {
        name: "time",
        value_reference: TIME_VALUE_REFERENCE,
        description: TIME_DESCRIPTION,
        causality: "independent",
        variability: "continuous",
        unit: Some("s"),
        ..Attributes::default()
    })];
    model_variables.extend(vars.iter().map(|v| scalar(v)));
    model_variables.extend(arrays.iter().map(|a| array(a, &dimensions)));
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    for v in &vars {
        if v.causality == Causality::Output {
            outputs.push(output(
                kind,
                v.value_reference,
                variables::direct_dependencies(kind, v),
            )?);
        }
        if matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            initial_unknowns.push(initial_unknown(v.value_reference));
        }
    }
    for a in &arrays {
        outputs.push(output(
            kind,
            a.value_reference,
            variables::array_dependencies(kind, a),
        )?);
        initial_unknowns.push(initial_unknown(a.value_reference));
    }
    let enumeration_types = ENUM_TYPES
        .iter()
        .filter(|e| {
            vars.iter()
                .any(|v| v.enum_type.is_some_and(|t| std::ptr::eq(t, **e)))
        })
        .map(|e| enumeration_type(e))
        .collect();
    Ok(FmiModelDescription {
        fmi_version: "3.0",
        model_name: kind.identifier(),
        instantiation_token: kind.guid(),
        description: kind.description(),
        version: env!("CARGO_PKG_VERSION"),
        license: env!("CARGO_PKG_LICENSE"),
        generation_tool: format!("bearing-fmu {}", env!("CARGO_PKG_VERSION")),
        variable_naming_convention: "structured",
        co_simulation: CoSimulation {
            model_identifier: kind.identifier(),
            needs_execution_tool: false,
            can_be_instantiated_only_once_per_process: false,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: kind == ModelKind::BearingElement,
            provides_adjoint_derivatives: kind == ModelKind::BearingElement,
            provides_per_element_dependencies: false,
            can_handle_variable_communication_step_size: true,
            max_output_derivative_order: 0,
            provides_intermediate_update: false,
            might_return_early_from_do_step: false,
            can_return_early_after_intermediate_update: false,
            has_event_mode: false,
            provides_evaluate_discrete_states: false,
        },
        unit_definitions: unit_definitions(&vars)?,
        type_definitions: TypeDefinitions { enumeration_types },
        log_categories: log_categories(),
        default_experiment: default_experiment(),
        model_variables: ModelVariables {
            variables: model_variables,
        },
        model_structure: ModelStructure {
            outputs,
            initial_unknowns,
        },
    })
}

/// modelDescription.xml of `kind` as text, with the XML declaration and a trailing newline.
pub fn to_xml(kind: ModelKind) -> Result<String, DescriptionError> {
    xml_text(&model_description(kind)?)
}

/// Where the checked-in copy lives, relative to the repository root.
pub fn checked_in_path(kind: ModelKind) -> String {
    format!("modelDescription/fmi3/{}.xml", kind.identifier())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_table_variable_and_array_is_described_with_its_value_reference() {
        for kind in ModelKind::ALL {
            let md = model_description(kind).unwrap();
            let described: Vec<(&str, u32)> = md
                .model_variables
                .variables
                .iter()
                .map(|v| (v.attributes().name, v.attributes().value_reference))
                .collect();
            for v in variables::model_variables(kind) {
                assert!(
                    described.contains(&(v.name, v.value_reference)),
                    "{}",
                    v.name
                );
            }
            for a in variables::ball_arrays(kind) {
                assert!(
                    described.contains(&(a.name, a.value_reference)),
                    "{}",
                    a.name
                );
            }
            assert_eq!(described[0], ("time", 0));
        }
    }

    #[test]
    fn arrays_are_dimensioned_by_the_structural_ball_and_row_counts() {
        let xml = to_xml(ModelKind::RollingBearing).unwrap();
        assert!(xml.contains(
            "<UInt64 name=\"bearing.n_balls\" valueReference=\"1\" description=\"number of balls N_b\" causality=\"structuralParameter\" variability=\"fixed\" initial=\"exact\" min=\"3\" start=\"12\"/>"
        ), "{xml}");
        assert!(
            xml.contains("<UInt64 name=\"bearing.rows\" valueReference=\"110\""),
            "{xml}"
        );
        // Row-major order (FMI 3.0 §2.2.6.2): the rows are the last, fastest index, as the
        // simulation numbers a double row's balls (element k·rows + r).
        let load = &xml[xml.find("<Float64 name=\"ball.load\"").unwrap()..];
        let load = &load[..load.find("</Float64>").unwrap()];
        let dimensions: Vec<&str> = load.split("<Dimension ").skip(1).collect();
        assert_eq!(dimensions.len(), 2, "{load}");
        assert!(dimensions[0].starts_with("valueReference=\"1\""), "{load}");
        assert!(
            dimensions[1].starts_with("valueReference=\"110\""),
            "{load}"
        );
    }

    #[test]
    fn journal_forces_depend_on_journal_position_by_value_reference() {
        let md = model_description(ModelKind::BearingElement).unwrap();
        let fx = md
            .model_structure
            .outputs
            .iter()
            .find(|u| u.value_reference == 217)
            .unwrap();
        assert_eq!(fx.dependencies.as_deref(), Some("103 104"));
    }
}
