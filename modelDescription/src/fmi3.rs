//! The parts of the FMI 3.0 model description (fmi3ModelDescription.xsd) this project writes,
//! as serde structs, and their XML via quick-xml. Attributes are the fields renamed `@…`.
//!
//! Reused from the FMI 2.0 module, because the XML they write is the same in both schemas:
//! [`UnitDefinitions`], [`Unit`], [`BaseUnit`], [`DisplayUnit`] (FMI 3 only adds the
//! optional `DisplayUnit/@inverse` and `Annotations`, neither of which is written here),
//! [`LogCategories`], [`Category`], and the attribute enums [`Causality`], [`Variability`]
//! and [`Initial`] (FMI 3 uses the same strings; its extra `structuralParameter` is not used).

use serde::Serialize;

pub use crate::units::{BaseUnit, DisplayUnit, Unit, UnitDefinitions};
pub use crate::{Category, Causality, Initial, LogCategories, Variability};

/// The value of `fmiModelDescription/@fmiVersion` for this module.
pub const FMI_VERSION: &str = "3.0";

/// `fmiModelDescription`, the root element.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription {
    /// Should be [`FMI_VERSION`] ("3.0").
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// Must match the `instantiationToken` passed to `fmi3Instantiate…`.
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@author", skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    #[serde(rename = "@version", skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    #[serde(rename = "@license", skip_serializing_if = "Option::is_none")]
    pub license: Option<String>,
    #[serde(rename = "@generationTool", skip_serializing_if = "Option::is_none")]
    pub generation_tool: Option<String>,
    /// An `xs:dateTime`, e.g. "2024-01-01T00:00:00Z".
    #[serde(
        rename = "@generationDateAndTime",
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_date_and_time: Option<String>,
    #[serde(
        rename = "@variableNamingConvention",
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<VariableNamingConvention>,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    pub model_exchange: Option<ModelExchange>,
    #[serde(rename = "CoSimulation", skip_serializing_if = "Option::is_none")]
    pub co_simulation: Option<CoSimulation>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "LogCategories", skip_serializing_if = "Option::is_none")]
    pub log_categories: Option<LogCategories>,
    #[serde(rename = "DefaultExperiment", skip_serializing_if = "Option::is_none")]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `@variableNamingConvention` (the schema's default is `flat`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum VariableNamingConvention {
    Flat,
    Structured,
}

/// The `ModelExchange` element (`fmi3ModelExchange`, capability flags).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    pub provides_adjoint_derivatives: bool,
    #[serde(rename = "@providesPerElementDependencies")]
    pub provides_per_element_dependencies: bool,
    #[serde(rename = "@needsCompletedIntegratorStep")]
    pub needs_completed_integrator_step: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    pub provides_evaluate_discrete_states: bool,
}

/// The `CoSimulation` element (`fmi3CoSimulation`, capability flags).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    pub provides_adjoint_derivatives: bool,
    #[serde(rename = "@providesPerElementDependencies")]
    pub provides_per_element_dependencies: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(
        rename = "@fixedInternalStepSize",
        skip_serializing_if = "Option::is_none"
    )]
    pub fixed_internal_step_size: Option<f64>,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub max_output_derivative_order: u32,
    #[serde(rename = "@recommendedIntermediateInputSmoothness")]
    pub recommended_intermediate_input_smoothness: i32,
    #[serde(rename = "@providesIntermediateUpdate")]
    pub provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    pub might_return_early_from_do_step: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    pub can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode")]
    pub has_event_mode: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    pub provides_evaluate_discrete_states: bool,
}

/// `DefaultExperiment`; every attribute is optional in FMI 3.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", skip_serializing_if = "Option::is_none")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@tolerance", skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    #[serde(rename = "@stepSize", skip_serializing_if = "Option::is_none")]
    pub step_size: Option<f64>,
}

/// `ModelVariables`: the variables, each written as its type element (`Float64`, `Int32`,
/// `Boolean`). The schema requires at least one.
///
/// FMI 3 requires the independent variable (time) to be declared here explicitly, as a
/// [`Float64`] with `causality = Independent` (variability continuous, no `initial`, no
/// `start`). Nothing adds it implicitly: the caller must include it.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct ModelVariables {
    #[serde(rename = "$value")]
    pub variables: Vec<Variable>,
}

/// One variable; the variant is the element name.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Variable {
    Float64(Float64),
    Int32(Int32),
    Boolean(Boolean),
}

impl Variable {
    /// The variable's `valueReference`.
    pub fn value_reference(&self) -> u32 {
        match self {
            Variable::Float64(v) => v.value_reference,
            Variable::Int32(v) => v.value_reference,
            Variable::Boolean(v) => v.value_reference,
        }
    }
}

/// A scalar `Float64` variable (no `declaredType`, no `quantity`).
///
/// The independent variable (time) is one of these, with `causality = Independent`;
/// FMI 3 requires it to be declared and the caller must add it to [`ModelVariables`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Float64 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@causality")]
    pub causality: Causality,
    #[serde(rename = "@variability")]
    pub variability: Variability,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    /// Only for inputs.
    #[serde(
        rename = "@canHandleMultipleSetPerTimeInstant",
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    /// Co-simulation only: whether the variable can be accessed in Intermediate Update Mode.
    #[serde(
        rename = "@intermediateUpdate",
        skip_serializing_if = "Option::is_none"
    )]
    pub intermediate_update: Option<bool>,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    pub display_unit: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
    pub nominal: Option<f64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<f64>,
    /// On a state derivative: the value reference of the state it is the derivative of
    /// (FMI 3 uses value references here, not FMI 2's 1-based indices).
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    pub derivative: Option<u32>,
}

/// A scalar `Int32` variable.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Int32 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@causality")]
    pub causality: Causality,
    #[serde(rename = "@variability")]
    pub variability: Variability,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

/// A scalar `Boolean` variable.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Boolean {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@causality")]
    pub causality: Causality,
    #[serde(rename = "@variability")]
    pub variability: Variability,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

/// `ModelStructure`, its elements in the order the schema demands (`ClockedState`, between
/// `ContinuousStateDerivative` and `InitialUnknown`, is not used).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct ModelStructure {
    #[serde(rename = "Output", skip_serializing_if = "Vec::is_empty")]
    pub outputs: Vec<Unknown>,
    #[serde(
        rename = "ContinuousStateDerivative",
        skip_serializing_if = "Vec::is_empty"
    )]
    pub continuous_state_derivatives: Vec<Unknown>,
    #[serde(rename = "InitialUnknown", skip_serializing_if = "Vec::is_empty")]
    pub initial_unknowns: Vec<Unknown>,
    #[serde(rename = "EventIndicator", skip_serializing_if = "Vec::is_empty")]
    pub event_indicators: Vec<Unknown>,
}

/// An unknown (`fmi3Unknown`), by value reference, with what it depends on.
///
/// `dependencies`: None means it may depend on everything; Some(empty) means on nothing
/// (written as `dependencies=""`). `dependencies_kind`, if given, must have one entry per
/// dependency, and requires `dependencies`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Unknown {
    pub value_reference: u32,
    pub dependencies: Option<Vec<u32>>,
    pub dependencies_kind: Option<Vec<DependencyKind>>,
}

/// One entry of `@dependenciesKind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum DependencyKind {
    Dependent,
    Constant,
    Fixed,
    Tunable,
    Discrete,
}

impl DependencyKind {
    /// The list item's value.
    pub const fn as_str(self) -> &'static str {
        match self {
            DependencyKind::Dependent => "dependent",
            DependencyKind::Constant => "constant",
            DependencyKind::Fixed => "fixed",
            DependencyKind::Tunable => "tunable",
            DependencyKind::Discrete => "discrete",
        }
    }
}

impl Serialize for Unknown {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("Unknown", 3)?;
        st.serialize_field("@valueReference", &self.value_reference)?;
        if let Some(deps) = &self.dependencies {
            let list: Vec<String> = deps.iter().map(u32::to_string).collect();
            st.serialize_field("@dependencies", &list.join(" "))?;
        }
        if let Some(kinds) = &self.dependencies_kind {
            let list: Vec<&str> = kinds.iter().map(|k| k.as_str()).collect();
            st.serialize_field("@dependenciesKind", &list.join(" "))?;
        }
        st.end()
    }
}

impl FmiModelDescription {
    /// The document as XML, with declaration and indentation.
    pub fn to_xml(&self) -> Result<String, quick_xml::SeError> {
        crate::xml_document(self)
    }
}
