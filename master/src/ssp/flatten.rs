//! Flattening a system with subsystems into the components and connections of one run ([`super`]'s module
//! documentation): components named by their path, parameter bindings prefixed with it, and every connection that
//! ends at a component input (or at an output of the top system) traced back through the subsystems' connectors to
//! what feeds it, with the linear transformations along the way composed.

use super::{Component, Connection, Connector, ConnectorKind, LinearTransformation, Parameter};
use std::collections::HashMap;

/// An element of a system as written.
#[derive(Debug)]
pub(super) enum Element {
    Component(Component),
    System(Nested),
}

/// A system as written, before flattening.
#[derive(Debug, Default)]
pub(super) struct Nested {
    pub name: String,
    pub connectors: Vec<Connector>,
    pub elements: Vec<Element>,
    pub connections: Vec<Connection>,
    pub parameters: Vec<Parameter>,
}

impl Nested {
    /// Number of components among the elements.
    pub fn component_count(&self) -> usize {
        self.elements.iter().filter(|e| matches!(e, Element::Component(_))).count()
    }

    /// The `i`-th component among the elements.
    pub fn component(&self, i: usize) -> &Component {
        self.elements
            .iter()
            .filter_map(|e| match e {
                Element::Component(c) => Some(c),
                Element::System(_) => None,
            })
            .nth(i)
            .expect("component index from the parser")
    }

    /// The `i`-th component among the elements, to fill in.
    pub fn component_mut(&mut self, i: usize) -> &mut Component {
        self.elements
            .iter_mut()
            .filter_map(|e| match e {
                Element::Component(c) => Some(c),
                Element::System(_) => None,
            })
            .nth(i)
            .expect("component index from the parser")
    }
}

/// The flattened system.
pub(super) struct Flat {
    pub name: String,
    pub connectors: Vec<Connector>,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub parameters: Vec<Parameter>,
    pub subsystems: Vec<String>,
}

/// One end of a connection as written: a component's connector, or a system's own connector (the system by its
/// path, "" for the top system).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum End {
    Component(String, String),
    System(String, String),
}

/// A connection as written, its ends resolved.
struct Edge {
    start: End,
    end: End,
    transformation: Option<LinearTransformation>,
}

/// Flatten the top system `top` (module documentation).
pub(super) fn flatten(top: Nested) -> Result<Flat, String> {
    let mut flat = Flat {
        name: top.name.clone(),
        connectors: top.connectors.clone(),
        components: Vec::new(),
        connections: Vec::new(),
        parameters: Vec::new(),
        subsystems: Vec::new(),
    };
    let mut edges = Vec::new();
    let mut declared: HashMap<String, Vec<(String, ConnectorKind)>> = HashMap::new();
    let top_name = top.name.clone();
    walk(top, "", &mut flat, &mut edges, &mut declared)?;
    let shown = |path: &str| if path.is_empty() { top_name.clone() } else { path.to_string() };
    for e in &edges {
        for end in [&e.start, &e.end] {
            if let End::System(path, connector) = end
                && !declared.get(path).is_some_and(|list| list.iter().any(|(n, _)| n == connector))
            {
                return Err(format!(
                    "connection {} → {}: system {:?} declares no connector {connector:?}",
                    describe(&e.start, &top_name),
                    describe(&e.end, &top_name),
                    shown(path)
                ));
            }
        }
    }
    let top_output = |end: &End| match end {
        End::System(path, connector) if path.is_empty() => {
            declared[""].iter().any(|(n, kind)| n == connector && *kind == ConnectorKind::Output)
        }
        _ => false,
    };
    let mut feeding: HashMap<&End, Vec<usize>> = HashMap::new();
    for (i, e) in edges.iter().enumerate() {
        if matches!(e.end, End::System(..)) {
            feeding.entry(&e.end).or_default().push(i);
        }
    }
    for e in &edges {
        if !(matches!(e.end, End::Component(..)) || top_output(&e.end)) {
            continue;
        }
        let mut total = e.transformation;
        let mut start = &e.start;
        let mut hops = 0;
        let source = loop {
            match start {
                End::Component(..) => break Some(start),
                End::System(path, _) if path.is_empty() => break Some(start),
                End::System(path, connector) => match feeding.get(start).map(Vec::as_slice) {
                    None | Some([]) => {
                        log::info!(
                            "connector {connector:?} of subsystem {path:?} is fed by nothing: {} keeps its start value",
                            describe(&e.end, &top_name)
                        );
                        break None;
                    }
                    Some([j]) => {
                        total = compose(total, edges[*j].transformation);
                        start = &edges[*j].start;
                        hops += 1;
                        if hops > edges.len() {
                            return Err(format!(
                                "the connections into {} run in a loop through the subsystems' connectors",
                                describe(&e.end, &top_name)
                            ));
                        }
                    }
                    Some(many) => {
                        return Err(format!(
                            "connector {connector:?} of subsystem {path:?} is fed by {} connections (from {})",
                            many.len(),
                            many.iter().map(|&j| describe(&edges[j].start, &top_name)).collect::<Vec<_>>().join(", ")
                        ));
                    }
                },
            }
        };
        let Some(source) = source else { continue };
        let (start_element, start_connector) = split(source);
        let (end_element, end_connector) = split(&e.end);
        if start_element.is_none() && end_element.is_none() {
            // The top system passing one of its inputs to one of its outputs: nothing for the master to do.
            continue;
        }
        flat.connections.push(Connection {
            start_element,
            start_connector,
            end_element,
            end_connector,
            transformation: total,
        });
    }
    Ok(flat)
}

/// Collect the components, parameters and connections of `system` at `path` ("" for the top) into `flat`.
fn walk(
    system: Nested,
    path: &str,
    flat: &mut Flat,
    edges: &mut Vec<Edge>,
    declared: &mut HashMap<String, Vec<(String, ConnectorKind)>>,
) -> Result<(), String> {
    let prefix = if path.is_empty() { String::new() } else { format!("{path}.") };
    let shown = if path.is_empty() { system.name.clone() } else { path.to_string() };
    declared.insert(path.to_string(), system.connectors.iter().map(|k| (k.name.clone(), k.kind)).collect());
    let mut subsystem: HashMap<String, bool> = HashMap::new();
    for e in &system.elements {
        let (name, is_system) = match e {
            Element::Component(c) => (&c.name, false),
            Element::System(s) => (&s.name, true),
        };
        if subsystem.insert(name.clone(), is_system).is_some() {
            return Err(format!("system {shown:?} has two elements named {name:?}"));
        }
    }
    for p in system.parameters {
        flat.parameters.push(Parameter { name: format!("{prefix}{}", p.name), value: p.value });
    }
    for c in system.connections {
        let end = |element: &Option<String>, connector: &str| -> Result<End, String> {
            match element {
                None => Ok(End::System(path.to_string(), connector.to_string())),
                Some(e) => match subsystem.get(e) {
                    Some(false) => Ok(End::Component(format!("{prefix}{e}"), connector.to_string())),
                    Some(true) => Ok(End::System(format!("{prefix}{e}"), connector.to_string())),
                    None => Err(format!(
                        "connection {}.{} → {}.{} in system {shown:?}: it has no element {e:?}",
                        c.start_element.as_deref().unwrap_or("<system>"),
                        c.start_connector,
                        c.end_element.as_deref().unwrap_or("<system>"),
                        c.end_connector
                    )),
                },
            }
        };
        edges.push(Edge {
            start: end(&c.start_element, &c.start_connector)?,
            end: end(&c.end_element, &c.end_connector)?,
            transformation: c.transformation,
        });
    }
    for e in system.elements {
        match e {
            Element::Component(mut c) => {
                c.name = format!("{prefix}{}", c.name);
                flat.components.push(c);
            }
            Element::System(s) => {
                let inner = format!("{prefix}{}", s.name);
                flat.subsystems.push(inner.clone());
                walk(s, &inner, flat, edges, declared)?;
            }
        }
    }
    Ok(())
}

/// `outer` applied after `inner`: y = f_o·(f_i·x + o_i) + o_o; absent transformations are the identity.
fn compose(outer: Option<LinearTransformation>, inner: Option<LinearTransformation>) -> Option<LinearTransformation> {
    match (outer, inner) {
        (None, None) => None,
        (o, i) => {
            let o = o.unwrap_or(LinearTransformation { factor: 1.0, offset: 0.0 });
            let i = i.unwrap_or(LinearTransformation { factor: 1.0, offset: 0.0 });
            Some(LinearTransformation { factor: o.factor * i.factor, offset: o.factor * i.offset + o.offset })
        }
    }
}

/// An end as a connection's (element, connector): the top system's own connectors have no element.
fn split(end: &End) -> (Option<String>, String) {
    match end {
        End::Component(c, k) => (Some(c.clone()), k.clone()),
        End::System(_, k) => (None, k.clone()),
    }
}

/// An end as people read it: `component.connector`, `subsystem.connector`, or `top.connector`.
fn describe(end: &End, top: &str) -> String {
    match end {
        End::Component(c, k) => format!("{c}.{k}"),
        End::System(p, k) if p.is_empty() => format!("{top}.{k}"),
        End::System(p, k) => format!("{p}.{k}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composed_transformations_apply_the_inner_one_first() {
        let t = |factor, offset| Some(LinearTransformation { factor, offset });
        // x → 2x + 1 → 3(2x + 1) − 4 = 6x − 1.
        assert_eq!(compose(t(3.0, -4.0), t(2.0, 1.0)), t(6.0, -1.0));
        assert_eq!(compose(None, t(2.0, 1.0)), t(2.0, 1.0));
        assert_eq!(compose(t(2.0, 1.0), None), t(2.0, 1.0));
        assert_eq!(compose(None, None), None);
    }
}
