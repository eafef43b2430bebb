//! A system resolved against its components' model descriptions before any FMU is instantiated: every name to a
//! value reference, every connection checked and typed, every parameter value typed, the recorded columns chosen.

use super::RunSettings;
use super::links::{Link, algebraic_loops};
use super::package::system_error;
use super::store::{Kind, Store, kind_of};
use crate::description::{Description, VariableInfo};
use crate::error::MasterError;
use crate::slave::{CallFailure, Slave};
use crate::ssp::{SystemStructure, Value};

/// Apply one parameter value to a slave, typed by its model description.
pub(super) fn apply(slave: &mut dyn Slave, v: &VariableInfo, value: &Value, owner: &str) -> Result<(), String> {
    let vr = [v.value_reference];
    let mismatch = || format!("{owner}.{} is {}, the value {value:?} is not", v.name, v.base_type);
    let call = |r: Result<(), CallFailure>| {
        r.map_err(|f| format!("{} of {owner}.{} failed ({}; the FMU's log says why)", f.call, v.name, f.status))
    };
    match (v.base_type.as_str(), value) {
        ("Real", Value::Real(x, _)) => call(slave.set_reals(&vr, &[*x])),
        ("Real", Value::Integer(i)) => call(slave.set_reals(&vr, &[*i as f64])),
        ("Integer" | "Enumeration", Value::Integer(i)) => {
            let i = i32::try_from(*i).map_err(|_| format!("{owner}.{} = {i} does not fit an FMI Integer", v.name))?;
            call(slave.set_integers(&vr, &[i]))
        }
        ("Boolean", Value::Boolean(b)) => call(slave.set_booleans(&vr, &[*b])),
        ("String", Value::String(text)) => call(slave.set_strings(&vr, std::slice::from_ref(text))),
        _ => Err(mismatch()),
    }
}

/// A command-line value `text` for variable `v`, typed by the variable.
pub(super) fn parse_value(v: &VariableInfo, text: &str, owner: &str) -> Result<Value, String> {
    let bad = |what: &str| {
        format!("-p {owner}.{}={text}: {} is {}, so the value must be {what}", v.name, v.name, v.base_type)
    };
    Ok(match v.base_type.as_str() {
        "Real" => Value::Real(text.trim().parse().map_err(|_| bad("a number"))?, None),
        "Integer" | "Enumeration" => Value::Integer(text.trim().parse().map_err(|_| bad("an integer"))?),
        "Boolean" => Value::Boolean(match text.trim() {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => return Err(bad("true or false")),
        }),
        _ => Value::String(text.to_string()),
    })
}

/// Variable `name` of component `c`, or an error naming both.
pub(super) fn lookup<'a>(
    s: &SystemStructure,
    descriptions: &'a [(String, Description)],
    c: usize,
    name: &str,
) -> Result<&'a VariableInfo, MasterError> {
    let (component, d) = &descriptions[c];
    d.variable(name)
        .ok_or_else(|| system_error(s, format!("component {component} ({}) has no variable {name:?}", d.model_name)))
}

/// One recorded column: a component's output, or an output of the top system (an output it feeds, through the
/// connection's linear transformation y = factor·x + offset).
#[derive(Debug, Clone)]
pub(super) struct Column {
    pub(super) component: usize,
    pub(super) slot: (Kind, usize),
    /// `component.variable` or `system.connector`.
    pub(super) name: String,
    pub(super) unit: String,
    /// (factor, offset) of a top-system output's connection, None for a component's own output.
    pub(super) transformation: Option<(f64, f64)>,
}

/// The component whose name begins `text` followed by a dot, and the rest: `train.vehicle.wheelset1.Fz` is
/// component `train.vehicle` (of subsystem `train`), variable `wheelset1.Fz`. The longest such name wins.
pub fn split_component<'a>(names: &[(String, Description)], text: &'a str) -> Option<(usize, &'a str)> {
    names
        .iter()
        .enumerate()
        .filter_map(|(i, (n, _))| {
            text.strip_prefix(n.as_str()).and_then(|r| r.strip_prefix('.')).map(|r| (i, n.len(), r))
        })
        .max_by_key(|&(_, len, _)| len)
        .map(|(i, _, rest)| (i, rest))
}

/// A system resolved against its components' model descriptions, before any FMU is instantiated: what
/// [`System`] is built from and what `master check` reports.
pub struct Plan {
    pub(super) stores: Vec<(Store, Store)>,
    pub(super) links: Vec<Link>,
    pub(super) assignments: Vec<(usize, VariableInfo, Value)>,
    pub(super) columns: Vec<Column>,
    /// Inputs (`component.variable`) neither connected nor given a value: they keep their start values.
    pub unconnected: Vec<String>,
    /// The algebraic loops among the connections (`algebraic_loops`), from the declared output dependencies.
    pub algebraic_loops: Vec<String>,
}

impl Plan {
    /// Resolve the system against the components' model descriptions (one per component, in order): every name to
    /// a value reference, every connection checked and typed, every parameter value typed.
    pub fn resolve(
        s: &SystemStructure,
        settings: &RunSettings,
        descriptions: &[(String, Description)],
    ) -> Result<Self, MasterError> {
        let mut stores: Vec<(Store, Store)> = vec![(Store::default(), Store::default()); descriptions.len()];
        let fail = |why: String| system_error(s, why);
        let index_of = |name: &str| descriptions.iter().position(|(n, _)| n == name);
        let variable = |c: usize, name: &str| lookup(s, descriptions, c, name);
        // Connections: both ends on components, kinds and units agreeing.
        let mut links = Vec::new();
        // Outputs of the top system: (component, its output, connector, transformation).
        let mut system_outputs = Vec::new();
        for conn in &s.connections {
            let (se, ee) = match (&conn.start_element, &conn.end_element) {
                (Some(se), Some(ee)) => (se, ee),
                (None, _) => {
                    // A top-system input: nothing the master drives feeds it.
                    log::info!(
                        "{}.{} is fed by the system input {:?}, which nothing drives: it keeps its start value",
                        conn.end_element.as_deref().unwrap_or_default(),
                        conn.end_connector,
                        conn.start_connector
                    );
                    continue;
                }
                (Some(se), None) => {
                    let source =
                        index_of(se).ok_or_else(|| fail(format!("connection from unknown component {se:?}")))?;
                    let from = variable(source, &conn.start_connector)?;
                    if from.causality != "output" || kind_of(from).is_none() {
                        return Err(fail(format!(
                            "system output {}.{}: its source {se}.{} is a {} {}, not an output the master records",
                            s.name, conn.end_connector, from.name, from.causality, from.base_type
                        )));
                    }
                    system_outputs.push((source, from.clone(), conn.end_connector.clone(), conn.transformation));
                    continue;
                }
            };
            let source = index_of(se).ok_or_else(|| fail(format!("connection from unknown component {se:?}")))?;
            let target = index_of(ee).ok_or_else(|| fail(format!("connection to unknown component {ee:?}")))?;
            let from = variable(source, &conn.start_connector)?;
            let to = variable(target, &conn.end_connector)?;
            let what = format!("connection {se}.{} → {ee}.{}", conn.start_connector, conn.end_connector);
            if !matches!(from.causality.as_str(), "output") {
                return Err(fail(format!(
                    "{what}: the start {se}.{} has causality {}, not output",
                    from.name, from.causality
                )));
            }
            if to.causality != "input" {
                return Err(fail(format!(
                    "{what}: the end {ee}.{} has causality {}, not input",
                    to.name, to.causality
                )));
            }
            let (Some(kf), Some(kt)) = (kind_of(from), kind_of(to)) else {
                return Err(fail(format!("{what}: {} → {} values cannot be connected", from.base_type, to.base_type)));
            };
            if kf != kt {
                return Err(fail(format!("{what}: a {} output cannot feed a {} input", from.base_type, to.base_type)));
            }
            let (factor, offset) = match conn.transformation {
                Some(t) if kf != Kind::Real => {
                    return Err(fail(format!(
                        "{what}: a linear transformation (factor {}, offset {}) needs Real ends, not {}",
                        t.factor, t.offset, from.base_type
                    )));
                }
                Some(t) => (t.factor, t.offset),
                None => (1.0, 0.0),
            };
            if conn.transformation.is_none() && from.unit != to.unit && from.unit != "1" && to.unit != "1" {
                return Err(fail(format!(
                    "{what}: unit {} → {} (give a linear transformation to convert)",
                    from.unit, to.unit
                )));
            }
            let from_slot = stores[source].0.slot(from, kf);
            let to_slot = stores[target].1.slot(to, kt);
            if links.iter().any(|l: &Link| l.target == target && l.to == to_slot) {
                return Err(fail(format!("{what}: {ee}.{} is already connected", to.name)));
            }
            links.push(Link {
                source,
                from: from_slot,
                target,
                to: to_slot,
                factor,
                offset,
                output: from.clone(),
                input: to.clone(),
            });
        }
        let no_component = |name: &str| {
            let guess = name.split('.').next().unwrap_or(name);
            let known: Vec<&str> = descriptions.iter().map(|(c, _)| c.as_str()).collect();
            format!("the system has no component {guess:?} (its components: {})", known.join(", "))
        };
        // Parameters: the system's bindings, the components' own, then the command line's.
        let mut assignments = Vec::new();
        for (c, (name, _)) in descriptions.iter().enumerate() {
            for p in s.parameters_of(name) {
                let v = variable(c, &p.name)?;
                assignments.push((c, v.clone(), p.value));
            }
        }
        for (name, text) in &settings.parameters {
            let (c, var) = split_component(descriptions, name).ok_or_else(|| {
                fail(format!("-p {name}={text}: {}; name a parameter as component.variable", no_component(name)))
            })?;
            let component = &descriptions[c].0;
            let v = variable(c, var)?;
            let value = parse_value(v, text, component).map_err(&fail)?;
            assignments.push((c, v.clone(), value));
        }
        // Recorded columns.
        let mut columns = Vec::new();
        let add = |columns: &mut Vec<Column>,
                   stores: &mut Vec<(Store, Store)>,
                   c: usize,
                   v: &VariableInfo|
         -> Result<(), MasterError> {
            let kind = kind_of(v).ok_or_else(|| {
                fail(format!(
                    "{}.{} is a {}; Real, Integer, Boolean and String variables are recorded",
                    descriptions[c].0, v.name, v.base_type
                ))
            })?;
            let slot = stores[c].0.slot(v, kind);
            // A text column has no unit; its header says what it holds.
            let unit = if kind == Kind::String { "text".to_string() } else { v.unit.clone() };
            columns.push(Column {
                component: c,
                slot,
                name: format!("{}.{}", descriptions[c].0, v.name),
                unit,
                transformation: None,
            });
            Ok(())
        };
        // A top-system output: recorded as `system.connector`, in the connector's declared unit (else its source's),
        // through its connection's transformation.
        let add_system_output = |columns: &mut Vec<Column>, stores: &mut Vec<(Store, Store)>, i: usize| {
            let (c, v, connector, t): &(usize, VariableInfo, String, Option<crate::ssp::LinearTransformation>) =
                &system_outputs[i];
            let kind = kind_of(v).unwrap_or(Kind::Real);
            let slot = stores[*c].0.slot(v, kind);
            let declared = s.connectors.iter().find(|k| &k.name == connector).and_then(|k| k.unit.clone());
            let unit =
                if kind == Kind::String { "text".to_string() } else { declared.unwrap_or_else(|| v.unit.clone()) };
            columns.push(Column {
                component: *c,
                slot,
                name: format!("{}.{connector}", s.name),
                unit,
                transformation: t.filter(|_| kind == Kind::Real).map(|t| (t.factor, t.offset)),
            });
        };
        if settings.record.is_empty() {
            for (c, (_, d)) in descriptions.iter().enumerate() {
                for v in d.variables.iter().filter(|v| v.causality == "output" && kind_of(v).is_some()) {
                    add(&mut columns, &mut stores, c, v)?;
                }
            }
            for i in 0..system_outputs.len() {
                add_system_output(&mut columns, &mut stores, i);
            }
        } else {
            for name in &settings.record {
                let output = system_outputs.iter().position(|(_, _, k, _)| format!("{}.{k}", s.name) == *name);
                if let Some(i) = output {
                    add_system_output(&mut columns, &mut stores, i);
                    continue;
                }
                let (c, var) = split_component(descriptions, name).ok_or_else(|| {
                    fail(format!(
                        "record {name:?}: {}; name a component's variable (component.variable) or an output of the \
                         system ({}.connector)",
                        no_component(name),
                        s.name
                    ))
                })?;
                let v = variable(c, var)?;
                add(&mut columns, &mut stores, c, v)?;
            }
        }
        // Inputs neither connected nor given a value.
        let mut unconnected = Vec::new();
        for (c, (name, d)) in descriptions.iter().enumerate() {
            for v in d.variables.iter().filter(|v| v.causality == "input") {
                let connected = kind_of(v).is_some_and(|k| {
                    let vr = v.value_reference;
                    match k {
                        Kind::Real => stores[c].1.real.0.contains(&vr),
                        Kind::Integer => stores[c].1.integer.0.contains(&vr),
                        Kind::Boolean => stores[c].1.boolean.0.contains(&vr),
                        Kind::String => stores[c].1.string.0.contains(&vr),
                    }
                });
                let given = assignments.iter().any(|(a, p, _)| *a == c && p.name == v.name);
                if !connected && !given {
                    unconnected.push(format!("{name}.{}", v.name));
                }
            }
        }
        let names: Vec<String> = descriptions.iter().map(|(n, _)| n.clone()).collect();
        let algebraic_loops = algebraic_loops(&links, &names);
        Ok(Self { stores, links, assignments, columns, unconnected, algebraic_loops })
    }

    /// Number of connections.
    pub fn links(&self) -> usize {
        self.links.len()
    }

    /// Number of parameter values applied.
    pub fn assignments(&self) -> usize {
        self.assignments.len()
    }
}
