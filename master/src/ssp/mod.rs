//! SSP 1.0 system structure files (Modelica Association, *System Structure and Parameterization* 1.0, 2019): the
//! system a run couples, read from a `.ssp` archive or an unpacked directory holding `SystemStructure.ssd`.
//!
//! What is read (the parse step of parse → resolve → loop; names are resolved to value references later, once):
//! - the system's components (`ssd:Component`: name, `source` URI of the FMU inside the package, `type`), each with its
//!   connectors (`ssd:Connector`: name, kind, type `ssc:Real`/`Integer`/`Boolean`/`String`/`Enumeration`, unit);
//! - the system's own connectors and its connections (`ssd:Connection`, with an `ssc:LinearTransformation`
//!   y = factor·x + offset where given; other transformations are refused by name);
//! - parameter bindings on the system and on components (`ssd:ParameterBinding`: inline `ssv:ParameterSet` or a
//!   `source` `.ssv` file in the package, with `prefix`), in document order, a later value overriding an earlier;
//! - `ssd:DefaultExperiment` (startTime, stopTime).
//!
//! Nested systems (`ssd:System` among a system's elements) are flattened once, after parsing, as FMPy's
//! `simulate_ssp` does: every component of a subsystem becomes a component of the run named by its path
//! (`train.vehicle` for component `vehicle` of subsystem `train`), its parameter bindings keep their place in the
//! order, and every connection that ends at a component input is traced back through the subsystems' connectors to
//! the output that feeds it, the linear transformations along the way composed (y = f₂·(f₁·x + o₁) + o₂ =
//! f₂f₁·x + (f₂o₁ + o₂)). The top system's own connectors stay: an input there is fed by nothing the master drives
//! (the inputs behind it keep their start values), an output is recorded under `system.connector`. A subsystem
//! connector fed by nothing leaves the inputs behind it unconnected; one fed twice, a loop of connectors, or a
//! connection naming an element or system connector that does not exist is refused by name.
//!
//! Namespace prefixes are matched by local name, so any prefix bound to the SSP namespaces works; annotations and
//! graphical elements are skipped wherever the schema allows them.

use crate::error::MasterError;
use quick_xml::events::{BytesStart, Event};
use std::io::Read;
use std::path::{Path, PathBuf};

mod flatten;
use flatten::{Element, Nested};

/// The kind of a connector (SSP 1.0 §5.3.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConnectorKind {
    /// An input.
    Input,
    /// An output.
    Output,
    /// A parameter.
    Parameter,
    /// A calculated parameter.
    CalculatedParameter,
    /// Both (only for system connectors of physical connections).
    InOut,
}

/// The type of a connector or parameter value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    /// `ssc:Real`.
    Real,
    /// `ssc:Integer`.
    Integer,
    /// `ssc:Boolean`.
    Boolean,
    /// `ssc:String`.
    String,
    /// `ssc:Enumeration`.
    Enumeration,
}

/// A connector of a component or of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    /// Name (for a component: the FMU variable's name).
    pub name: String,
    /// Kind.
    pub kind: ConnectorKind,
    /// Type, when declared.
    pub value_type: Option<ValueType>,
    /// Unit, when declared.
    pub unit: Option<String>,
}

/// y = factor·x + offset on a connection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearTransformation {
    /// Factor [1].
    pub factor: f64,
    /// Offset, in the end connector's unit.
    pub offset: f64,
}

/// One connection: from `start_element.start_connector` to `end_element.end_connector`; an absent element is the
/// system itself.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// Start component (None: the system).
    pub start_element: Option<String>,
    /// Start connector.
    pub start_connector: String,
    /// End component (None: the system).
    pub end_element: Option<String>,
    /// End connector.
    pub end_connector: String,
    /// Transformation, when given.
    pub transformation: Option<LinearTransformation>,
}

/// A parameter value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A Real and its unit, when declared.
    Real(f64, Option<String>),
    /// An Integer.
    Integer(i64),
    /// A Boolean.
    Boolean(bool),
    /// A String.
    String(String),
    /// An enumeration literal's name.
    Enumeration(String),
}

/// A named parameter value.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Name with the binding's prefix applied (relative to the element the binding sits on).
    pub name: String,
    /// Value.
    pub value: Value,
}

/// A component: an FMU in the package.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Instance name.
    pub name: String,
    /// The FMU's URI relative to the package root (e.g. `resources/CRH3Vehicle.fmu`).
    pub source: String,
    /// Connectors.
    pub connectors: Vec<Connector>,
    /// Its parameter values, in binding order (names relative to the component).
    pub parameters: Vec<Parameter>,
}

/// The start and stop time the system proposes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    /// Start time [s].
    pub start_time: Option<f64>,
    /// Stop time [s].
    pub stop_time: Option<f64>,
}

/// A parsed system structure.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemStructure {
    /// Where it was read from: the `.ssp` archive or the directory.
    pub package: PathBuf,
    /// The system's name.
    pub name: String,
    /// The system's own connectors.
    pub connectors: Vec<Connector>,
    /// Components, those of subsystems named by their path (module documentation), in document order.
    pub components: Vec<Component>,
    /// Connections, traced through the subsystems' connectors: each ends at a component input or at one of the top
    /// system's outputs, and starts at a component output or at one of the top system's inputs.
    pub connections: Vec<Connection>,
    /// Parameter values bound on the system and its subsystems (names `component.variable`, components by path).
    pub parameters: Vec<Parameter>,
    /// The paths of the subsystems that were flattened (`train`, `train.bogies`), in document order.
    pub subsystems: Vec<String>,
    /// The default experiment.
    pub default_experiment: DefaultExperiment,
}

/// Where the package's files come from.
enum Package {
    Archive(zip::ZipArchive<std::fs::File>),
    Directory(PathBuf),
}

impl Package {
    fn open(path: &Path) -> Result<Self, MasterError> {
        let fail = |why: String| MasterError::System { file: path.display().to_string(), why };
        if path.is_dir() {
            return Ok(Package::Directory(path.to_path_buf()));
        }
        let file = std::fs::File::open(path).map_err(|e| fail(format!("cannot open: {e}")))?;
        let zip = zip::ZipArchive::new(file).map_err(|e| fail(format!("not a zip archive (an .ssp package): {e}")))?;
        Ok(Package::Archive(zip))
    }

    fn read(&mut self, package: &Path, member: &str) -> Result<String, MasterError> {
        let file = format!("{}!{member}", package.display());
        let fail = |why: String| MasterError::System { file: file.clone(), why };
        let mut text = String::new();
        match self {
            Package::Archive(zip) => {
                zip.by_name(member)
                    .map_err(|e| fail(format!("not in the package: {e}")))?
                    .read_to_string(&mut text)
                    .map_err(|e| fail(format!("unreadable: {e}")))?;
            }
            Package::Directory(dir) => {
                text = std::fs::read_to_string(dir.join(member)).map_err(|e| fail(format!("unreadable: {e}")))?;
            }
        }
        Ok(text)
    }
}

/// The value of attribute `key` of `e`, unescaped.
fn attribute(e: &BytesStart, key: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|err| format!("malformed attribute: {err}"))?;
        if a.key.local_name().as_ref() == key.as_bytes() {
            return a.unescape_value().map(|v| Some(v.into_owned())).map_err(|err| format!("attribute {key}: {err}"));
        }
    }
    Ok(None)
}

fn required(e: &BytesStart, key: &str) -> Result<String, String> {
    attribute(e, key)?.ok_or_else(|| format!("<{}> without the required attribute {key}", local(e)))
}

fn local(e: &BytesStart) -> String {
    String::from_utf8_lossy(e.local_name().as_ref()).into_owned()
}

fn number(e: &BytesStart, key: &str) -> Result<Option<f64>, String> {
    attribute(e, key)?
        .map(|v| v.trim().parse::<f64>().map_err(|_| format!("<{}> attribute {key} = {v:?} is not a number", local(e))))
        .transpose()
}

fn value_type(name: &[u8]) -> Option<ValueType> {
    Some(match name {
        b"Real" => ValueType::Real,
        b"Integer" => ValueType::Integer,
        b"Boolean" => ValueType::Boolean,
        b"String" => ValueType::String,
        b"Enumeration" => ValueType::Enumeration,
        _ => return None,
    })
}

/// The value of a typed parameter element (`ssv:Real value=… unit=…` and the others).
fn parameter_value(e: &BytesStart, t: ValueType) -> Result<Value, String> {
    let v = required(e, "value")?;
    let bad = |what: &str| format!("<{}> value = {v:?} is not {what}", local(e));
    Ok(match t {
        ValueType::Real => Value::Real(v.trim().parse().map_err(|_| bad("a number"))?, attribute(e, "unit")?),
        ValueType::Integer => Value::Integer(v.trim().parse().map_err(|_| bad("an integer"))?),
        ValueType::Boolean => Value::Boolean(match v.trim() {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => return Err(bad("true or false")),
        }),
        ValueType::String => Value::String(v),
        ValueType::Enumeration => Value::Enumeration(v),
    })
}

/// Parse the parameters of an `ssv:ParameterSet` (a whole `.ssv` file or the inline element), prefixed.
fn parameter_set(xml: &str, prefix: &str) -> Result<Vec<Parameter>, String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    let mut current: Option<String> = None;
    loop {
        let event = reader.read_event().map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
        match event {
            Event::Start(e) | Event::Empty(e) => {
                let name = e.local_name();
                if name.as_ref() == b"Parameter" {
                    current = Some(required(&e, "name")?);
                } else if let (Some(t), Some(p)) = (value_type(name.as_ref()), current.as_ref()) {
                    out.push(Parameter { name: format!("{prefix}{p}"), value: parameter_value(&e, t)? });
                }
            }
            Event::End(e) if e.local_name().as_ref() == b"Parameter" => current = None,
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(out)
}

/// What the parser is inside of, in the innermost open system.
#[derive(Debug, PartialEq)]
enum Scope {
    System,
    Component(usize),
}

impl SystemStructure {
    /// Read `SystemStructure.ssd` (and the `.ssv` files it binds) from a `.ssp` archive or a directory.
    pub fn read(path: &Path) -> Result<Self, MasterError> {
        let mut package = Package::open(path)?;
        let ssd = package.read(path, "SystemStructure.ssd")?;
        let file = format!("{}!SystemStructure.ssd", path.display());
        Self::parse(&ssd, path, &mut |member| package.read(path, member))
            .map_err(|why| MasterError::System { file, why })?
    }

    /// The component called `name` (a subsystem's component by its path).
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// Every parameter value for component `name`: the system's bindings (`name.variable`) first, then the
    /// component's own, later values overriding earlier ones when applied in order.
    pub fn parameters_of(&self, name: &str) -> Vec<Parameter> {
        let prefix = format!("{name}.");
        let mut out: Vec<Parameter> = self
            .parameters
            .iter()
            .filter_map(|p| {
                p.name.strip_prefix(&prefix).map(|rest| Parameter { name: rest.to_string(), value: p.value.clone() })
            })
            .collect();
        if let Some(c) = self.component(name) {
            out.extend(c.parameters.iter().cloned());
        }
        out
    }

    /// The top system's output connectors and the connections that feed them: (connector, connection).
    pub fn system_outputs(&self) -> impl Iterator<Item = (&Connector, &Connection)> {
        self.connections.iter().filter(|c| c.end_element.is_none()).filter_map(|c| {
            self.connectors
                .iter()
                .find(|k| k.name == c.end_connector && k.kind == ConnectorKind::Output)
                .map(|k| (k, c))
        })
    }

    /// Parse the text of a `SystemStructure.ssd`; `resource` reads a member of the package (for `.ssv` files).
    fn parse(
        xml: &str,
        package: &Path,
        resource: &mut dyn FnMut(&str) -> Result<String, MasterError>,
    ) -> Result<Result<Self, MasterError>, String> {
        let mut reader = quick_xml::Reader::from_str(xml);
        // The systems open at this point, innermost last, and the top one once it is closed.
        let mut open: Vec<Nested> = Vec::new();
        let mut top: Option<Nested> = None;
        let mut default_experiment = DefaultExperiment::default();
        let mut scope = Scope::System;
        let mut connector: Option<Connector> = None;
        let mut connection: Option<Connection> = None;
        // The prefix of the parameter binding being read, and an inline parameter set being collected: its start
        // offset in the text, the prefix and its element depth.
        let mut binding_prefix: Option<String> = None;
        let mut inline: Option<(usize, String, usize)> = None;
        // The depth of an `Annotations` element being skipped.
        let mut annotation: Option<usize> = None;
        let mut depth = 0usize;
        // A closed system goes into its parent's elements, or becomes the top system.
        let close = |open: &mut Vec<Nested>, top: &mut Option<Nested>| {
            if let Some(done) = open.pop() {
                match open.last_mut() {
                    Some(parent) => parent.elements.push(Element::System(done)),
                    None => *top = Some(done),
                }
            }
        };
        loop {
            let before = reader.buffer_position() as usize;
            let event =
                reader.read_event().map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
            let (e, empty) = match &event {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(e) => {
                    depth -= 1;
                    if let Some(at) = annotation {
                        if at == depth {
                            annotation = None;
                        }
                        continue;
                    }
                    match e.local_name().as_ref() {
                        b"System" => close(&mut open, &mut top),
                        b"Component" => scope = Scope::System,
                        b"Connector" => push_connector(&mut open, &scope, connector.take()),
                        b"Connection" => {
                            if let (Some(s), Some(c)) = (open.last_mut(), connection.take()) {
                                s.connections.push(c);
                            }
                        }
                        b"ParameterBinding" => binding_prefix = None,
                        b"ParameterSet" => {
                            if let Some((start, prefix, at_depth)) = inline.take() {
                                if at_depth == depth {
                                    let end = reader.buffer_position() as usize;
                                    let params = parameter_set(&xml[start..end], &prefix)?;
                                    push_parameters(&mut open, &scope, params);
                                } else {
                                    inline = Some((start, prefix, at_depth));
                                }
                            }
                        }
                        _ => {}
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            if !empty {
                depth += 1;
            }
            if inline.is_some() || annotation.is_some() {
                continue;
            }
            let name = e.local_name();
            if name.as_ref() == b"Annotations" {
                if !empty {
                    annotation = Some(depth - 1);
                }
                continue;
            }
            match name.as_ref() {
                b"System" => {
                    let name = attribute(&e, "name")?.unwrap_or_default();
                    if let (Scope::Component(i), Some(s)) = (&scope, open.last()) {
                        return Err(format!(
                            "system {name:?} inside component {:?}: a system can only be an element of a system",
                            s.component(*i).name
                        ));
                    }
                    if top.is_some() {
                        return Err(format!("a second top-level system {name:?}: a description holds one"));
                    }
                    open.push(Nested { name, ..Nested::default() });
                    if empty {
                        close(&mut open, &mut top);
                    }
                }
                b"Component" => {
                    let kind = attribute(&e, "type")?.unwrap_or_else(|| "application/x-fmu-sharedlibrary".into());
                    if kind != "application/x-fmu-sharedlibrary" {
                        return Err(format!(
                            "component {:?} has type {kind:?}: only FMUs (application/x-fmu-sharedlibrary) can be run",
                            attribute(&e, "name")?.unwrap_or_default()
                        ));
                    }
                    let Some(s) = open.last_mut() else {
                        return Err("<Component> outside a <System>".into());
                    };
                    s.elements.push(Element::Component(Component {
                        name: required(&e, "name")?,
                        source: required(&e, "source")?,
                        connectors: Vec::new(),
                        parameters: Vec::new(),
                    }));
                    if !empty {
                        scope = Scope::Component(s.component_count() - 1);
                    }
                }
                b"Connector" => {
                    let kind = match required(&e, "kind")?.as_str() {
                        "input" => ConnectorKind::Input,
                        "output" => ConnectorKind::Output,
                        "parameter" => ConnectorKind::Parameter,
                        "calculatedParameter" => ConnectorKind::CalculatedParameter,
                        "inout" => ConnectorKind::InOut,
                        other => return Err(format!("connector kind {other:?} is not an SSP 1.0 kind")),
                    };
                    let c = Connector { name: required(&e, "name")?, kind, value_type: None, unit: None };
                    if empty {
                        push_connector(&mut open, &scope, Some(c));
                    } else {
                        connector = Some(c);
                    }
                }
                tag if connector.is_some() && value_type(tag).is_some() => {
                    if let Some(c) = connector.as_mut() {
                        c.value_type = value_type(tag);
                        c.unit = attribute(&e, "unit")?;
                    }
                }
                b"Connection" => {
                    let c = Connection {
                        start_element: attribute(&e, "startElement")?,
                        start_connector: required(&e, "startConnector")?,
                        end_element: attribute(&e, "endElement")?,
                        end_connector: required(&e, "endConnector")?,
                        transformation: None,
                    };
                    match (empty, open.last_mut()) {
                        (true, Some(s)) => s.connections.push(c),
                        (true, None) => return Err("<Connection> outside a <System>".into()),
                        (false, _) => connection = Some(c),
                    }
                }
                b"LinearTransformation" => {
                    let t = LinearTransformation {
                        factor: number(&e, "factor")?.unwrap_or(1.0),
                        offset: number(&e, "offset")?.unwrap_or(0.0),
                    };
                    match connection.as_mut() {
                        Some(c) => c.transformation = Some(t),
                        None => return Err("<LinearTransformation> outside a <Connection>".into()),
                    }
                }
                tag @ (b"BooleanMappingTransformation"
                | b"IntegerMappingTransformation"
                | b"EnumerationMappingTransformation") => {
                    return Err(format!(
                        "<{}> on a connection is not supported (only LinearTransformation)",
                        String::from_utf8_lossy(tag)
                    ));
                }
                b"ParameterBinding" => {
                    let prefix = attribute(&e, "prefix")?.unwrap_or_default();
                    if let Some(source) = attribute(&e, "source")? {
                        if let Some(fragment) = source.strip_prefix('#') {
                            return Err(format!(
                                "parameter binding to {fragment:?} inside the document is not supported"
                            ));
                        }
                        let text = match resource(&source) {
                            Ok(t) => t,
                            Err(err) => return Ok(Err(err)),
                        };
                        match parameter_set(&text, &prefix) {
                            Ok(params) => push_parameters(&mut open, &scope, params),
                            Err(why) => {
                                return Ok(Err(MasterError::System {
                                    file: format!("{}!{source}", package.display()),
                                    why,
                                }));
                            }
                        }
                    }
                    if !empty {
                        // An inline set may follow inside ssd:ParameterValues.
                        binding_prefix = Some(prefix);
                    }
                }
                b"ParameterSet" => {
                    if !empty && let Some(prefix) = binding_prefix.clone() {
                        inline = Some((before, prefix, depth - 1));
                    }
                }
                b"DefaultExperiment" => {
                    default_experiment =
                        DefaultExperiment { start_time: number(&e, "startTime")?, stop_time: number(&e, "stopTime")? };
                }
                _ => {}
            }
        }
        let top = top.ok_or("no <ssd:System> in the system structure description")?;
        let flat = flatten::flatten(top)?;
        Ok(Ok(SystemStructure {
            package: package.to_path_buf(),
            name: flat.name,
            connectors: flat.connectors,
            components: flat.components,
            connections: flat.connections,
            parameters: flat.parameters,
            subsystems: flat.subsystems,
            default_experiment,
        }))
    }
}

/// A connector read in `scope` of the innermost open system.
fn push_connector(open: &mut [Nested], scope: &Scope, c: Option<Connector>) {
    let (Some(c), Some(s)) = (c, open.last_mut()) else { return };
    match scope {
        Scope::System => s.connectors.push(c),
        Scope::Component(i) => s.component_mut(*i).connectors.push(c),
    }
}

/// Parameter values bound in `scope` of the innermost open system.
fn push_parameters(open: &mut [Nested], scope: &Scope, params: Vec<Parameter>) {
    let Some(s) = open.last_mut() else { return };
    match scope {
        Scope::System => s.parameters.extend(params),
        Scope::Component(i) => s.component_mut(*i).parameters.extend(params),
    }
}
