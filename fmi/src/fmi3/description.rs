//! The FMI 3.0 model description of a model, written from its variable table. Value
//! references are those of FMI 2.0 (positions in the table); FMI 3.0 adds time, the
//! independent variable, right after the table, and then one Float64 local per event
//! indicator (FMI 3.0 declares event indicators as variables).

use model_description::fmi3::{
    CoSimulation, DefaultExperiment, DependencyKind, Float64, FmiModelDescription, Int32,
    ModelExchange, ModelStructure, ModelVariables, Unknown, Variable as Xml,
    VariableNamingConvention, FMI_VERSION,
};

use crate::variable::{position, state_index, VarKind, Variable};
use crate::{Causality, Model, Variability};

/// The description of model M; `generated` is the generation date and time (RFC 3339).
pub fn model_description<M: Model>(generated: &str) -> FmiModelDescription {
    let info = M::INFO;
    let (start, stop, tolerance, step) = info.default_experiment;
    FmiModelDescription {
        fmi_version: FMI_VERSION.into(),
        model_name: info.identifier.into(),
        instantiation_token: M::token().to_string(),
        description: Some(info.description.into()),
        author: Some(info.author.into()),
        version: Some(info.version.into()),
        license: Some(info.license.into()),
        generation_tool: Some(info.generation_tool.into()),
        generation_date_and_time: Some(generated.into()),
        variable_naming_convention: Some(VariableNamingConvention::Structured),
        model_exchange: info.model_exchange.then(|| ModelExchange {
            model_identifier: info.identifier.into(),
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: true,
            provides_adjoint_derivatives: true,
            needs_completed_integrator_step: M::NEEDS_COMPLETED_INTEGRATOR_STEP,
            ..ModelExchange::default()
        }),
        co_simulation: Some(CoSimulation {
            model_identifier: info.identifier.into(),
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: true,
            provides_adjoint_derivatives: true,
            can_handle_variable_communication_step_size: true,
            provides_intermediate_update: true,
            might_return_early_from_do_step: true,
            can_return_early_after_intermediate_update: true,
            has_event_mode: true,
            ..CoSimulation::default()
        }),
        unit_definitions: Some(crate::fmi2::description::units(
            M::variables().iter().map(|v| v.unit).chain(["s"]),
        )),
        log_categories: Some(crate::fmi2::description::log_categories()),
        default_experiment: Some(DefaultExperiment {
            start_time: Some(start),
            stop_time: Some(stop),
            tolerance: Some(tolerance),
            step_size: Some(step),
        }),
        model_variables: ModelVariables {
            variables: variables::<M>(),
        },
        model_structure: structure::<M>(),
    }
}

fn variables<M: Model>() -> Vec<Xml> {
    let n = M::variables().len() as u32;
    let mut all: Vec<Xml> = M::variables()
        .iter()
        .enumerate()
        .map(|(vr, v)| variable::<M>(vr as u32, v))
        .collect();
    all.push(Xml::Float64(Float64 {
        unit: Some("s".into()),
        ..float(
            "time",
            n,
            "simulation time, the independent variable",
            Causality::Independent,
            Variability::Continuous,
        )
    }));
    for (i, (name, description)) in M::INFO.event_indicators.iter().enumerate() {
        all.push(Xml::Float64(float(
            name,
            n + 1 + i as u32,
            description,
            Causality::Local,
            Variability::Continuous,
        )));
    }
    all
}

fn float(
    name: &str,
    vr: u32,
    description: &str,
    causality: Causality,
    variability: Variability,
) -> Float64 {
    Float64 {
        name: name.into(),
        value_reference: vr,
        description: Some(description.into()),
        causality,
        variability,
        initial: None,
        can_handle_multiple_set_per_time_instant: None,
        intermediate_update: None,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        start: None,
        derivative: None,
    }
}

fn variable<M: Model>(vr: u32, v: &Variable<M::Access>) -> Xml {
    let description = M::describe(vr);
    match v.kind {
        VarKind::Int32 => Xml::Int32(Int32 {
            name: v.name.into(),
            value_reference: vr,
            description: Some(description),
            causality: v.causality,
            variability: v.variability,
            initial: v.initial(),
            min: v.min.map(|m| m as i32),
            max: v.max.map(|m| m as i32),
            start: v.start.map(|s| s as i32),
        }),
        _ => Xml::Float64(Float64 {
            initial: v.initial(),
            unit: (!v.unit.is_empty()).then(|| v.unit.to_string()),
            display_unit: (v.unit == "rad").then(|| "deg".to_string()),
            min: v.min,
            max: v.max,
            nominal: state_index(M::states(), v.name).map(|i| M::states()[i].1),
            start: v.start,
            derivative: v.der.map(|s| reference::<M>(s)),
            ..float(v.name, vr, "", v.causality, v.variability)
        })
        .with_description(description),
    }
}

trait WithDescription {
    fn with_description(self, d: String) -> Self;
}

impl WithDescription for Xml {
    fn with_description(mut self, d: String) -> Self {
        if let Xml::Float64(f) = &mut self {
            f.description = Some(d);
        }
        self
    }
}

fn reference<M: Model>(name: &str) -> u32 {
    position(M::variables(), name).unwrap_or_else(|| panic!("no variable {name}")) as u32
}

fn unknown<M: Model>(vr: usize, v: &Variable<M::Access>) -> Unknown {
    let mut deps: Vec<u32> = v.depends.iter().map(|n| reference::<M>(n)).collect();
    deps.sort_unstable();
    Unknown {
        value_reference: vr as u32,
        dependencies_kind: Some(vec![DependencyKind::Dependent; deps.len()]),
        dependencies: Some(deps),
    }
}

fn structure<M: Model>() -> ModelStructure {
    let table = M::variables();
    let outputs: Vec<Unknown> = crate::variable::outputs(table)
        .map(|(i, v)| unknown::<M>(i, v))
        .collect();
    let derivatives: Vec<Unknown> = crate::variable::derivatives(table, M::states())
        .into_iter()
        .map(|(i, v)| unknown::<M>(i, v))
        .collect();
    // Outputs and derivatives calculated during initialization (states here are outputs).
    let mut initial: Vec<Unknown> = outputs.iter().chain(&derivatives).cloned().collect();
    initial.sort_by_key(|u| u.value_reference);
    initial.dedup_by_key(|u| u.value_reference);
    let first_indicator = table.len() as u32 + 1;
    ModelStructure {
        outputs,
        continuous_state_derivatives: derivatives,
        initial_unknowns: initial,
        event_indicators: (0..M::INFO.event_indicators.len() as u32)
            .map(|i| Unknown {
                value_reference: first_indicator + i,
                dependencies: None,
                dependencies_kind: None,
            })
            .collect(),
    }
}
