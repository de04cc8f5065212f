//! The FMI 2.0 model description of a model, written from its variable table.

use model_description::{
    BaseUnit, Category, CoSimulation, DefaultExperiment, DisplayUnit, FmiModelDescription, Integer,
    LogCategories, ModelExchange, ModelStructure, ModelVariables, Real, ScalarVariable, Unit,
    UnitDefinitions, Unknown, Unknowns, VariableKind,
};

use crate::variable::{position, state_index, VarKind, Variable};
use crate::Model;

/// The description of model M; `generated` is the generation date and time (RFC 3339).
pub fn model_description<M: Model>(generated: &str) -> FmiModelDescription {
    let info = M::INFO;
    let (start, stop, tolerance, step) = info.default_experiment;
    FmiModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.identifier.into(),
        guid: M::token().to_string(),
        description: Some(info.description.into()),
        author: Some(info.author.into()),
        version: Some(info.version.into()),
        license: Some(info.license.into()),
        generation_tool: Some(info.generation_tool.into()),
        generation_date_and_time: Some(generated.into()),
        variable_naming_convention: "structured".into(),
        number_of_event_indicators: info.event_indicators.len() as u32,
        model_exchange: info.model_exchange.then(|| ModelExchange {
            model_identifier: info.identifier.into(),
            needs_execution_tool: false,
            completed_integrator_step_not_needed: !M::NEEDS_COMPLETED_INTEGRATOR_STEP,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: true,
        }),
        co_simulation: Some(CoSimulation {
            model_identifier: info.identifier.into(),
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: true,
        }),
        unit_definitions: Some(units(M::variables().iter().map(|v| v.unit))),
        log_categories: Some(log_categories()),
        default_experiment: Some(DefaultExperiment {
            start_time: start,
            stop_time: stop,
            tolerance,
            step_size: step,
        }),
        model_variables: ModelVariables {
            variables: M::variables()
                .iter()
                .enumerate()
                .map(|(vr, v)| scalar::<M>(vr, v))
                .collect(),
        },
        model_structure: structure::<M>(),
    }
}

/// The log categories of the generic layer.
pub fn log_categories() -> LogCategories {
    LogCategories {
        categories: crate::LOG_CATEGORIES
            .iter()
            .map(|(n, d)| Category {
                name: n.to_string(),
                description: d.to_string(),
            })
            .collect(),
    }
}

fn scalar<M: Model>(vr: usize, v: &Variable<M::Access>) -> ScalarVariable {
    let unit = (!v.unit.is_empty()).then(|| v.unit.to_string());
    let kind = match v.kind {
        VarKind::Int32 => VariableKind::Integer(Integer {
            min: v.min.map(|m| m as i32),
            max: v.max.map(|m| m as i32),
            start: v.start.map(|s| s as i32),
        }),
        VarKind::Boolean => VariableKind::Boolean(model_description::Boolean {
            start: v.start.map(|s| s != 0.0),
        }),
        _ => VariableKind::Real(Real {
            display_unit: (v.unit == "rad").then(|| "deg".to_string()),
            unit,
            min: v.min,
            max: v.max,
            start: v.start,
            nominal: state_index(M::states(), v.name).map(|i| M::states()[i].1),
            derivative: v.der.map(|s| index_of::<M>(s) as u32),
        }),
    };
    ScalarVariable {
        name: v.name.into(),
        value_reference: vr as u32,
        description: Some(M::describe(vr as u32)),
        causality: v.causality,
        variability: v.variability,
        initial: v.initial(),
        kind,
    }
}

/// Every unit named, with its SI exponents; angles display in degrees.
pub fn units<'a>(units: impl Iterator<Item = &'a str>) -> UnitDefinitions {
    let mut names: Vec<&str> = units.filter(|u| !u.is_empty()).collect();
    names.sort_unstable();
    names.dedup();
    UnitDefinitions {
        units: names
            .into_iter()
            .map(|n| Unit {
                name: n.into(),
                base: BaseUnit::parse(n)
                    .unwrap_or_else(|| panic!("unit {n} of the variable table is not parseable")),
                display: if n == "rad" {
                    vec![DisplayUnit {
                        name: "deg".into(),
                        factor: 180.0 / std::f64::consts::PI,
                        offset: 0.0,
                    }]
                } else {
                    vec![]
                },
            })
            .collect(),
    }
}

/// 1-based index of the variable called `name` in ModelVariables.
fn index_of<M: Model>(name: &str) -> usize {
    position(M::variables(), name).unwrap_or_else(|| panic!("no variable {name}")) + 1
}

fn unknown<M: Model>(i: usize, v: &Variable<M::Access>) -> Unknown {
    let mut deps: Vec<usize> = v.depends.iter().map(|n| index_of::<M>(n)).collect();
    deps.sort_unstable();
    Unknown {
        index: i + 1,
        dependencies: Some(deps),
        kind: Some("dependent"),
    }
}

fn structure<M: Model>() -> ModelStructure {
    let table = M::variables();
    let outputs: Vec<Unknown> = crate::variable::outputs(table)
        .map(|(i, v)| unknown::<M>(i, v))
        .collect();
    // In the order of the state vector.
    let derivatives: Vec<Unknown> = crate::variable::derivatives(table, M::states())
        .into_iter()
        .map(|(i, v)| unknown::<M>(i, v))
        .collect();
    // Outputs, states and derivatives that are calculated during initialization.
    let mut initial: Vec<usize> = outputs
        .iter()
        .chain(&derivatives)
        .map(|u| u.index)
        .collect();
    initial.sort_unstable();
    initial.dedup();
    ModelStructure {
        outputs: Unknowns { unknowns: outputs },
        derivatives: Unknowns {
            unknowns: derivatives,
        },
        initial_unknowns: Unknowns {
            unknowns: initial
                .into_iter()
                .map(|index| Unknown {
                    index,
                    dependencies: None,
                    kind: None,
                })
                .collect(),
        },
    }
}
