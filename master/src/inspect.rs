//! `master inspect`: what an FMU or an SSP system offers, as text for people — an FMU's identity, co-simulation
//! capabilities and variables (causality, variability, type, unit, start); a system's components, connectors,
//! parameter values, connections and default experiment.

use crate::description::Description;
use crate::ssp::{ConnectorKind, SystemStructure, Value};
use std::fmt::Write;

/// The report on one FMU's model description.
pub fn fmu(d: &Description) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{} (FMI {}, guid {})", d.model_name, d.fmi_version, d.guid);
    if d.co_simulation.is_empty() {
        let _ = writeln!(out, "no co-simulation interface: this master cannot run it");
    } else {
        let _ = writeln!(out, "co-simulation:");
        for (k, v) in &d.co_simulation {
            let _ = writeln!(out, "  {k} = {v}");
        }
    }
    let _ = writeln!(out, "{} variables:", d.variables.len());
    let _ =
        writeln!(out, "  {:<40} {:<11} {:<11} {:<11} {:<8} start", "name", "causality", "variability", "type", "unit");
    for v in &d.variables {
        let start = v.start.map(crate::recorder::number).unwrap_or_default();
        let _ = writeln!(
            out,
            "  {:<40} {:<11} {:<11} {:<11} {:<8} {start}",
            v.name, v.causality, v.variability, v.base_type, v.unit
        );
    }
    out
}

fn value(v: &Value) -> String {
    match v {
        Value::Real(x, Some(u)) => format!("{} [{u}]", crate::recorder::number(*x)),
        Value::Real(x, None) => crate::recorder::number(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) | Value::Enumeration(s) => format!("{s:?}"),
    }
}

fn kind(k: ConnectorKind) -> &'static str {
    match k {
        ConnectorKind::Input => "input",
        ConnectorKind::Output => "output",
        ConnectorKind::Parameter => "parameter",
        ConnectorKind::CalculatedParameter => "calculatedParameter",
        ConnectorKind::InOut => "inout",
    }
}

/// The report on a system structure.
pub fn system(s: &SystemStructure) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "system {:?} in {}", s.name, s.package.display());
    let e = s.default_experiment;
    let time =
        |t: Option<f64>| t.map(|t| format!("{} s", crate::recorder::number(t))).unwrap_or_else(|| "not given".into());
    let _ = writeln!(out, "default experiment: start {}, stop {}", time(e.start_time), time(e.stop_time));
    if !s.subsystems.is_empty() {
        let _ = writeln!(
            out,
            "subsystems, flattened (components named by path, connections traced through them): {}",
            s.subsystems.join(", ")
        );
    }
    for k in &s.connectors {
        let unit = k.unit.as_deref().map(|u| format!(" [{u}]")).unwrap_or_default();
        let _ = writeln!(out, "system connector: {} {}{unit}", kind(k.kind), k.name);
    }
    for c in &s.components {
        let _ = writeln!(out, "component {} ← {}", c.name, c.source);
        for k in &c.connectors {
            let unit = k.unit.as_deref().map(|u| format!(" [{u}]")).unwrap_or_default();
            let _ = writeln!(out, "  {} {}{unit}", kind(k.kind), k.name);
        }
        for p in s.parameters_of(&c.name) {
            let _ = writeln!(out, "  parameter {} = {}", p.name, value(&p.value));
        }
    }
    let _ = writeln!(out, "{} connections:", s.connections.len());
    for c in &s.connections {
        let end = |e: &Option<String>, n: &str| format!("{}.{n}", e.as_deref().unwrap_or("<system>"));
        let t = c
            .transformation
            .map(|t| format!(" (× {} + {})", crate::recorder::number(t.factor), crate::recorder::number(t.offset)))
            .unwrap_or_default();
        let _ = writeln!(
            out,
            "  {} → {}{t}",
            end(&c.start_element, &c.start_connector),
            end(&c.end_element, &c.end_connector)
        );
    }
    out
}
