//! An SSP system made runnable: each component's FMU loaded, every name resolved to a value reference once, the
//! connections turned into typed links, the parameter values applied — then stepped by an [`crate::algorithm`] with a
//! fixed macro step, time counted from the step index (t_n = t0 + n·h), and recorded.
//!
//! The values flow through one store per component: after a component steps, its linked and recorded outputs are
//! read into its store; before it steps, its linked inputs are filled from the stores of their sources
//! (y = factor·x + offset for a Real link with a linear transformation) and set. What an algorithm decides is only
//! the order of those reads, sets and steps.

use crate::description::{Description, VariableInfo};
use crate::error::MasterError;
use crate::recorder::Recorder;
use crate::slave::{CallFailure, LoadedFmu, Slave};
use crate::ssp::{Component, SystemStructure, Value};
use std::io::Read;
use std::path::{Path, PathBuf};

/// The base type of a linked or recorded variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

fn kind_of(v: &VariableInfo) -> Option<Kind> {
    match v.base_type.as_str() {
        "Real" => Some(Kind::Real),
        "Integer" | "Enumeration" => Some(Kind::Integer),
        "Boolean" => Some(Kind::Boolean),
        "String" => Some(Kind::String),
        _ => None,
    }
}

/// Values of one type with their value references.
#[derive(Debug, Default, Clone)]
struct Store {
    real: (Vec<u32>, Vec<f64>),
    integer: (Vec<u32>, Vec<i32>),
    boolean: (Vec<u32>, Vec<bool>),
    string: (Vec<u32>, Vec<String>),
}

impl Store {
    /// Add `v` (once) and return its kind and index.
    fn slot(&mut self, v: &VariableInfo, kind: Kind) -> (Kind, usize) {
        let vr = v.value_reference;
        let index = match kind {
            Kind::Real => push_unique(&mut self.real, vr, 0.0),
            Kind::Integer => push_unique(&mut self.integer, vr, 0),
            Kind::Boolean => push_unique(&mut self.boolean, vr, false),
            Kind::String => match self.string.0.iter().position(|&v| v == vr) {
                Some(i) => i,
                None => {
                    self.string.0.push(vr);
                    self.string.1.push(String::new());
                    self.string.0.len() - 1
                }
            },
        };
        (kind, index)
    }

    fn read(&mut self, slave: &mut dyn Slave) -> Result<(), CallFailure> {
        if !self.real.0.is_empty() {
            slave.get_reals(&self.real.0, &mut self.real.1)?;
        }
        if !self.integer.0.is_empty() {
            slave.get_integers(&self.integer.0, &mut self.integer.1)?;
        }
        if !self.boolean.0.is_empty() {
            slave.get_booleans(&self.boolean.0, &mut self.boolean.1)?;
        }
        if !self.string.0.is_empty() {
            slave.get_strings(&self.string.0, &mut self.string.1)?;
        }
        Ok(())
    }

    fn write(&self, slave: &mut dyn Slave) -> Result<(), CallFailure> {
        if !self.real.0.is_empty() {
            slave.set_reals(&self.real.0, &self.real.1)?;
        }
        if !self.integer.0.is_empty() {
            slave.set_integers(&self.integer.0, &self.integer.1)?;
        }
        if !self.boolean.0.is_empty() {
            slave.set_booleans(&self.boolean.0, &self.boolean.1)?;
        }
        if !self.string.0.is_empty() {
            slave.set_strings(&self.string.0, &self.string.1)?;
        }
        Ok(())
    }

    fn value(&self, (kind, i): (Kind, usize)) -> f64 {
        match kind {
            Kind::Real => self.real.1[i],
            Kind::Integer => f64::from(self.integer.1[i]),
            Kind::Boolean => f64::from(u8::from(self.boolean.1[i])),
            Kind::String => f64::NAN,
        }
    }

    /// The value of `slot` as the CSV writes it.
    fn text(&self, (kind, i): (Kind, usize)) -> String {
        match kind {
            Kind::String => self.string.1[i].clone(),
            other => crate::recorder::number(self.value((other, i))),
        }
    }
}

fn push_unique<T: Copy>(list: &mut (Vec<u32>, Vec<T>), vr: u32, zero: T) -> usize {
    match list.0.iter().position(|&v| v == vr) {
        Some(i) => i,
        None => {
            list.0.push(vr);
            list.1.push(zero);
            list.0.len() - 1
        }
    }
}

/// One connection, resolved: from output slot `from` of component `source` to input slot `to` of component `target`.
#[derive(Debug, Clone)]
struct Link {
    source: usize,
    from: (Kind, usize),
    target: usize,
    to: (Kind, usize),
    factor: f64,
    offset: f64,
    /// The connected output (of `source`) and input (of `target`), for the dependency graph.
    output: VariableInfo,
    input: VariableInfo,
}

/// Whether link `b` continues link `a` algebraically: `a` feeds the component `b` leaves from, and `b`'s output
/// depends directly on `a`'s input (as declared in `<Outputs>`, or — undeclared — on every input).
fn feeds_through(a: &Link, b: &Link) -> bool {
    a.target == b.source && b.output.depends_on(a.input.value_reference)
}

/// The algebraic loops among `links`: cycles of connections in which each output depends directly on the input the
/// previous connection sets, so that no component's outputs are known before the others'. Each loop once, as its
/// chain of connections (`a.y → b.u, b.y → a.u`), component names from `names`.
fn algebraic_loops(links: &[Link], names: &[String]) -> Vec<String> {
    let n = links.len();
    let next: Vec<Vec<usize>> =
        (0..n).map(|a| (0..n).filter(|&b| feeds_through(&links[a], &links[b])).collect()).collect();
    let mut seen: Vec<Vec<usize>> = Vec::new();
    let mut loops = Vec::new();
    for start in 0..n {
        // Breadth-first from `start` to itself: the shortest cycle through it.
        let mut parent = vec![usize::MAX; n];
        let mut queue = std::collections::VecDeque::from([start]);
        let mut closed = None;
        while let Some(a) = queue.pop_front() {
            for &b in &next[a] {
                if b == start {
                    closed = Some(a);
                    break;
                }
                if parent[b] == usize::MAX {
                    parent[b] = a;
                    queue.push_back(b);
                }
            }
            if closed.is_some() {
                break;
            }
        }
        let Some(mut last) = closed else { continue };
        let mut cycle = vec![last];
        while last != start {
            last = parent[last];
            cycle.push(last);
        }
        cycle.reverse();
        let mut key = cycle.clone();
        key.sort_unstable();
        if seen.contains(&key) {
            continue;
        }
        seen.push(key);
        let chain: Vec<String> = cycle
            .iter()
            .map(|&l| {
                let l = &links[l];
                format!("{}.{} → {}.{}", names[l.source], l.output.name, names[l.target], l.input.name)
            })
            .collect();
        loops.push(chain.join(", "));
    }
    loops
}

/// The master's value stores at a saved point ([`System::save`]).
#[derive(Debug, Default, Clone)]
pub struct Snapshot(Vec<(Store, Store)>);

/// A component at run time.
pub struct Member {
    /// Instance name (the SSP component's).
    pub name: String,
    /// The FMU.
    pub slave: Box<dyn Slave>,
    outputs: Store,
    inputs: Store,
    /// Wall-clock time spent in its `fmi2DoStep` so far.
    pub step_time: std::time::Duration,
    /// Input extrapolation: u = y + α·(y − y_prev) on its Real inputs (0: none; [`RunSettings::extrapolate`]).
    extrapolation: f64,
    /// Its Real outputs at the communication point before the last (kept when a consumer extrapolates them), and
    /// whether they are set.
    previous: Vec<f64>,
    primed: bool,
    /// Whether a component it feeds extrapolates its inputs (then [`Self::previous`] is kept).
    extrapolated: bool,
}

impl Member {
    fn new(name: String, slave: Box<dyn Slave>) -> Self {
        Self {
            name,
            slave,
            outputs: Store::default(),
            inputs: Store::default(),
            step_time: std::time::Duration::ZERO,
            extrapolation: 0.0,
            previous: Vec::new(),
            primed: false,
            extrapolated: false,
        }
    }
}

/// A resolved system, ready to step.
pub struct System {
    /// The components, in the system file's order.
    pub members: Vec<Member>,
    links: Vec<Link>,
    /// For each component, the indices of the links into it (resolved once; a step visits only its own).
    links_into: Vec<Vec<usize>>,
    /// Recorded columns.
    columns: Vec<Column>,
    /// Start time [s].
    pub start_time: f64,
    /// FMPy's conventions ([`RunSettings::fmpy_compatible`]).
    fmpy_compatible: bool,
}

/// Settings of a run that the command line may override.
#[derive(Debug, Clone, Default)]
pub struct RunSettings {
    /// Stop time [s] (default: the system's default experiment).
    pub stop_time: Option<f64>,
    /// Macro step [s].
    pub step_size: f64,
    /// Parameter values `component.variable` → value text, applied after the system's own.
    pub parameters: Vec<(String, String)>,
    /// Variables to record (`component.variable`); empty: every output of every component.
    pub record: Vec<String>,
    /// Run with FMPy's `simulate_ssp` conventions instead of the master's ([`run`]).
    pub fmpy_compatible: bool,
    /// Input extrapolation per receiving component (name, α): its Real inputs get u = y_n + α·(y_n − y_{n−1}) from
    /// the sources' last two communication points instead of y_n, so that an input held over the step is the
    /// predicted value α steps ahead — ½ for outputs sampled at the point (the step's midpoint), 1 for outputs that
    /// are means over the last step (the next step's mean). Jacobi only.
    pub extrapolate: Vec<(String, f64)>,
}

fn system_error(s: &SystemStructure, why: String) -> MasterError {
    MasterError::System { file: format!("{}!SystemStructure.ssd", s.package.display()), why }
}

/// The bytes of component `c`'s FMU from the package.
fn fmu_bytes(s: &SystemStructure, c: &Component) -> Result<Vec<u8>, MasterError> {
    let fail = |why: String| MasterError::System { file: format!("{}!{}", s.package.display(), c.source), why };
    if s.package.is_dir() {
        return std::fs::read(s.package.join(&c.source)).map_err(|e| fail(format!("unreadable: {e}")));
    }
    let file = std::fs::File::open(&s.package).map_err(|e| fail(format!("cannot open the package: {e}")))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| fail(format!("not a zip archive: {e}")))?;
    let mut member = zip.by_name(&c.source).map_err(|e| fail(format!("not in the package: {e}")))?;
    let mut bytes = Vec::new();
    member.read_to_end(&mut bytes).map_err(|e| fail(format!("unreadable: {e}")))?;
    Ok(bytes)
}

/// Where component `c`'s FMU is on disk: in a directory package, the file itself; in an archive, extracted into
/// `scratch`.
fn fmu_path(s: &SystemStructure, c: &Component, scratch: &Path) -> Result<PathBuf, MasterError> {
    if s.package.is_dir() {
        return Ok(s.package.join(&c.source));
    }
    let bytes = fmu_bytes(s, c)?;
    let fail = |why: String| MasterError::System { file: format!("{}!{}", s.package.display(), c.source), why };
    std::fs::create_dir_all(scratch).map_err(|e| fail(format!("cannot create {}: {e}", scratch.display())))?;
    let path = scratch.join(format!("{}.fmu", c.name));
    std::fs::write(&path, bytes).map_err(|e| fail(format!("cannot write {}: {e}", path.display())))?;
    Ok(path)
}

/// The model description of every component, read from the package without instantiating anything.
pub fn descriptions(s: &SystemStructure) -> Result<Vec<(String, Description)>, MasterError> {
    s.components
        .iter()
        .map(|c| {
            let origin = PathBuf::from(format!("{}!{}", s.package.display(), c.source));
            Ok((c.name.clone(), Description::from_fmu_bytes(&fmu_bytes(s, c)?, &origin)?))
        })
        .collect()
}

/// `master check`: the system resolved against its components' descriptions; the inputs that keep their start
/// values are listed (not an error: every FMI input has one).
pub fn check(s: &SystemStructure, settings: &RunSettings) -> Result<String, MasterError> {
    let d = descriptions(s)?;
    let plan = Plan::resolve(s, settings, &d)?;
    let mut out = format!(
        "{}: {} components, {} connections, {} parameter values: every name, direction, type and unit agrees\n",
        s.package.display(),
        d.len(),
        plan.links(),
        plan.assignments()
    );
    if !plan.unconnected.is_empty() {
        out += &format!(
            "{} inputs are neither connected nor given a value and keep their start values:\n",
            plan.unconnected.len()
        );
        for name in &plan.unconnected {
            out += &format!("  {name}\n");
        }
    }
    if plan.algebraic_loops.is_empty() {
        out += "no algebraic loop (from the declared output dependencies)\n";
    } else {
        out += &format!(
            "{} algebraic loops (each output depends directly on the input before it; broken by a one-step delay):\n",
            plan.algebraic_loops.len()
        );
        for chain in &plan.algebraic_loops {
            out += &format!("  {chain}\n");
        }
    }
    Ok(out)
}

/// Apply one parameter value to a slave, typed by its model description.
fn apply(slave: &mut dyn Slave, v: &VariableInfo, value: &Value, owner: &str) -> Result<(), String> {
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
fn parse_value(v: &VariableInfo, text: &str, owner: &str) -> Result<Value, String> {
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
fn lookup<'a>(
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
struct Column {
    component: usize,
    slot: (Kind, usize),
    /// `component.variable` or `system.connector`.
    name: String,
    unit: String,
    /// (factor, offset) of a top-system output's connection, None for a component's own output.
    transformation: Option<(f64, f64)>,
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
    stores: Vec<(Store, Store)>,
    links: Vec<Link>,
    assignments: Vec<(usize, VariableInfo, Value)>,
    columns: Vec<Column>,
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

impl System {
    /// Load every component of `s` (FMUs from the package, extracted into `scratch` when it is an archive), resolve
    /// the connections, apply the parameter values, and choose the recorded columns.
    pub fn load(s: &SystemStructure, settings: &RunSettings, scratch: &Path) -> Result<Self, MasterError> {
        let mut members = Vec::new();
        // One unpacked FMU and library for every component of the same source, where the FMU allows it.
        let mut loaded: std::collections::HashMap<&str, LoadedFmu> = std::collections::HashMap::new();
        for c in &s.components {
            let fmu = match loaded.get(c.source.as_str()) {
                Some(fmu) => fmu.clone(),
                None => {
                    let fmu = LoadedFmu::open(&fmu_path(s, c, scratch)?)?;
                    if fmu.shareable() {
                        loaded.insert(&c.source, fmu.clone());
                    }
                    fmu
                }
            };
            members.push(Member::new(c.name.clone(), Box::new(fmu.instantiate(&c.name)?)));
        }
        let boxed: Vec<(String, Description)> =
            members.iter().map(|m| (m.name.clone(), m.slave.description().clone())).collect();
        Self::assemble(s, settings, members, &boxed)
    }

    /// Build from already-loaded members (one per component, in order).
    pub fn from_members(
        s: &SystemStructure,
        settings: &RunSettings,
        members: Vec<(String, Box<dyn Slave>)>,
    ) -> Result<Self, MasterError> {
        let members: Vec<Member> = members.into_iter().map(|(name, slave)| Member::new(name, slave)).collect();
        let descriptions: Vec<(String, Description)> =
            members.iter().map(|m| (m.name.clone(), m.slave.description().clone())).collect();
        Self::assemble(s, settings, members, &descriptions)
    }

    fn assemble(
        s: &SystemStructure,
        settings: &RunSettings,
        mut members: Vec<Member>,
        descriptions: &[(String, Description)],
    ) -> Result<Self, MasterError> {
        let plan = Plan::resolve(s, settings, descriptions)?;
        for name in &plan.unconnected {
            log::info!("{name} is neither connected nor given a value: it keeps its start value");
        }
        for chain in &plan.algebraic_loops {
            log::warn!(
                "algebraic loop (each output depends directly on the input before it): {chain}; the master breaks it \
                 with a one-step delay (Jacobi) or at the Gauss–Seidel order"
            );
        }
        for (c, v, value) in &plan.assignments {
            let m = &mut members[*c];
            apply(m.slave.as_mut(), v, value, &m.name).map_err(|why| system_error(s, why))?;
        }
        for (m, (outputs, inputs)) in members.iter_mut().zip(plan.stores) {
            m.outputs = outputs;
            m.inputs = inputs;
        }
        for (name, alpha) in &settings.extrapolate {
            let m = members.iter_mut().find(|m| &m.name == name).ok_or_else(|| {
                system_error(s, format!("--extrapolate {name}={alpha}: the system has no component {name:?}"))
            })?;
            if !(alpha.is_finite() && *alpha >= 0.0) {
                return Err(system_error(s, format!("--extrapolate {name}={alpha}: α must be finite and ≥ 0")));
            }
            m.extrapolation = *alpha;
        }
        for l in &plan.links {
            if members[l.target].extrapolation != 0.0 {
                members[l.source].extrapolated = true;
            }
        }
        let links_into = (0..members.len())
            .map(|c| (0..plan.links.len()).filter(|&i| plan.links[i].target == c).collect())
            .collect();
        Ok(Self {
            members,
            links_into,
            links: plan.links,
            columns: plan.columns,
            start_time: s.default_experiment.start_time.unwrap_or(0.0),
            fmpy_compatible: settings.fmpy_compatible,
        })
    }

    /// The recorded columns' (name, unit) pairs.
    pub fn header(&self) -> Vec<(String, String)> {
        self.columns.iter().map(|c| (c.name.clone(), c.unit.clone())).collect()
    }

    /// The recorded values as the CSV writes them (numbers as [`crate::recorder::number`], String values as they
    /// are).
    pub fn row_text(&self, fields: &mut Vec<String>) {
        fields.clear();
        fields.extend(self.columns.iter().map(|c| {
            let outputs = &self.members[c.component].outputs;
            match c.transformation {
                Some((factor, offset)) => crate::recorder::number(factor * outputs.value(c.slot) + offset),
                None => outputs.text(c.slot),
            }
        }));
    }

    /// Fill component `c`'s linked inputs from the stores and set them.
    pub fn set_inputs(&mut self, c: usize) -> Result<(), CallFailure> {
        let alpha = self.members[c].extrapolation;
        for &i in &self.links_into[c] {
            let l = &self.links[i];
            let source = &self.members[l.source];
            let mut x = source.outputs.value(l.from);
            if let (Kind::Real, i) = l.from
                && alpha != 0.0
                && source.primed
            {
                x += alpha * (x - source.previous[i]);
            }
            if let ((Kind::String, from), (Kind::String, to)) = (l.from, l.to) {
                let text = self.members[l.source].outputs.string.1[from].clone();
                self.members[c].inputs.string.1[to] = text;
                continue;
            }
            let inputs = &mut self.members[c].inputs;
            match l.to {
                // FMPy applies no linear transformation.
                (Kind::Real, i) if self.fmpy_compatible => inputs.real.1[i] = x,
                (Kind::Real, i) => inputs.real.1[i] = l.factor * x + l.offset,
                (Kind::Integer, i) => inputs.integer.1[i] = x as i32,
                (Kind::Boolean, i) => inputs.boolean.1[i] = x != 0.0,
                (Kind::String, i) => inputs.string.1[i] = crate::recorder::number(x),
            }
        }
        let m = &mut self.members[c];
        m.inputs.write(m.slave.as_mut())
    }

    /// The Real outputs the master reads (linked or recorded), component by component: what the run exchanges and
    /// what it writes.
    pub fn observed(&self) -> Vec<f64> {
        self.members.iter().flat_map(|m| m.outputs.real.1.iter().copied()).collect()
    }

    /// The nominal value of each of [`Self::observed`]'s outputs (1 where the description gives none).
    pub fn observed_nominals(&self) -> Vec<f64> {
        self.members
            .iter()
            .flat_map(|m| {
                let d = m.slave.description();
                m.outputs.real.0.iter().map(move |vr| {
                    d.variables
                        .iter()
                        .find(|v| v.value_reference == *vr && v.base_type == "Real")
                        .map_or(1.0, |v| v.nominal)
                })
            })
            .collect()
    }

    /// Save every component's FMU state and the master's value stores (for [`Self::restore`]); on failure the
    /// component's index and the call.
    pub fn save(&mut self, snapshot: &mut Snapshot) -> Result<(), (usize, CallFailure)> {
        for (c, m) in self.members.iter_mut().enumerate() {
            m.slave.save_state().map_err(|f| (c, f))?;
        }
        snapshot.0 = self.members.iter().map(|m| (m.outputs.clone(), m.inputs.clone())).collect();
        Ok(())
    }

    /// Restore what [`Self::save`] saved last.
    pub fn restore(&mut self, snapshot: &Snapshot) -> Result<(), (usize, CallFailure)> {
        for (c, m) in self.members.iter_mut().enumerate() {
            m.slave.restore_state().map_err(|f| (c, f))?;
            if let Some((outputs, inputs)) = snapshot.0.get(c) {
                m.outputs.clone_from(outputs);
                m.inputs.clone_from(inputs);
            }
        }
        Ok(())
    }

    /// `fmi2DoStep` of component `c` from `t` by `h`, timed.
    pub fn step_member(&mut self, c: usize, t: f64, h: f64) -> Result<(), CallFailure> {
        let m = &mut self.members[c];
        let started = std::time::Instant::now();
        let outcome = m.slave.do_step(t, h);
        m.step_time += started.elapsed();
        outcome
    }

    /// Read component `c`'s linked and recorded outputs into its store.
    pub fn read_outputs(&mut self, c: usize) -> Result<(), CallFailure> {
        let m = &mut self.members[c];
        let extrapolated = m.extrapolated;
        if extrapolated && m.primed {
            m.previous.clone_from(&m.outputs.real.1);
        }
        m.outputs.read(m.slave.as_mut())?;
        // The first read (after initialisation) gives no slope yet: the previous values are the current ones.
        if extrapolated && !m.primed {
            m.previous.clone_from(&m.outputs.real.1);
            m.primed = true;
        }
        Ok(())
    }

    /// Component indices in Gauss–Seidel order: a component after the components that feed it, where the connection
    /// graph allows. Within a loop (the vehicle and the track feed each other) first a component whose outputs do
    /// not depend directly on what the loop's unplaced components feed it (declared output dependencies: it can
    /// step on their old values without passing them through), then the system file's order.
    pub fn gauss_seidel_order(&self) -> Vec<usize> {
        let n = self.members.len();
        let mut placed = vec![false; n];
        let mut order = Vec::with_capacity(n);
        while order.len() < n {
            let ready = (0..n)
                .find(|&c| !placed[c] && self.links.iter().all(|l| l.target != c || l.source == c || placed[l.source]));
            let no_feedthrough = |c: usize| {
                self.links
                    .iter()
                    .filter(|l| l.target == c && l.source != c && !placed[l.source])
                    .all(|into| self.links.iter().filter(|out| out.source == c).all(|out| !feeds_through(into, out)))
            };
            let next = ready
                .or_else(|| (0..n).find(|&c| !placed[c] && no_feedthrough(c)))
                .unwrap_or_else(|| (0..n).find(|&c| !placed[c]).unwrap_or(0));
            placed[next] = true;
            order.push(next);
        }
        order
    }
}

/// How a run reports progress and learns that it should stop early.
pub struct Controls<'a> {
    /// Called after every macro step with (steps done, steps in all).
    pub progress: &'a mut dyn FnMut(u64, u64),
    /// Set (e.g. by a Ctrl-C handler) to stop after the current step.
    pub stop: &'a std::sync::atomic::AtomicBool,
}

/// Run `system` from its start time to `stop` with macro step `h` under `algorithm`, recording into `output`.
/// On a failed FMI call — or when `controls.stop` is set — the rows recorded so far stay in the CSV, a file beside it
/// (`….csv.incomplete`) says why, and the error names the call, the component and the time.
pub fn run(
    system: &mut System,
    algorithm: &mut dyn crate::algorithm::Algorithm,
    stop: f64,
    h: f64,
    output: &Path,
    controls: Controls,
) -> Result<crate::algorithm::RunSummary, MasterError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(MasterError::InvalidValue { name: "step size", value: h, range: "finite and > 0 s" });
    }
    let t0 = system.start_time;
    if !(stop.is_finite() && stop > t0) {
        return Err(MasterError::InvalidValue {
            name: "stop time",
            value: stop,
            range: "finite and after the start time",
        });
    }
    let fmpy = system.fmpy_compatible;
    if system.members.iter().any(|m| m.extrapolation != 0.0) && algorithm.name() != "jacobi" {
        return Err(MasterError::Settings(format!(
            "input extrapolation predicts from the outputs of the last two communication points, as Jacobi hands \
             them on; the algorithm is {}",
            algorithm.name()
        )));
    }
    if fmpy && algorithm.name() != "jacobi" {
        return Err(MasterError::Settings(format!(
            "FMPy's conventions are those of its Jacobi loop (simulate_ssp); the algorithm is {}",
            algorithm.name()
        )));
    }
    // FMPy: `while time < stop_time: … time += step_size`, the time accumulated.
    let steps = if fmpy {
        let (mut n, mut t) = (0u64, t0);
        while t < stop {
            n += 1;
            t += h;
        }
        n
    } else {
        ((stop - t0) / h - 1e-9).ceil().max(1.0) as u64
    };
    let mut recorder = Recorder::create(output, &system.header())?;
    let incomplete = output.with_extension("csv.incomplete");
    let _ = std::fs::remove_file(&incomplete);
    let started = std::time::Instant::now();
    let fail = |recorder: &mut Recorder, who: &str, f: CallFailure, time: f64| {
        let written = format!("{} (incomplete: the run stopped here)", recorder.finish());
        let _ = std::fs::write(&incomplete, format!("{who}: {} failed at t = {time} s ({})\n", f.call, f.status));
        MasterError::Call { call: f.call, time, status: format!("{who}: {}", f.status), written }
    };
    // Initialise each component on its own start values and parameters; the links act from the first step on.
    for c in 0..system.members.len() {
        let who = system.members[c].name.clone();
        let m = &mut system.members[c];
        // FMPy calls fmi2SetupExperiment without a stop time.
        let stop_time = if fmpy { None } else { Some(stop) };
        let init = m.slave.enter_initialization(t0, stop_time).and_then(|_| m.slave.exit_initialization());
        init.map_err(|f| fail(&mut recorder, &who, f, t0))?;
    }
    // The links act from the first step on, with the outputs after initialisation; FMPy starts every connector at 0
    // instead and records no row before the first step.
    if !fmpy {
        for c in 0..system.members.len() {
            let who = system.members[c].name.clone();
            system.read_outputs(c).map_err(|f| fail(&mut recorder, &who, f, t0))?;
        }
    }
    let initialisation = started.elapsed().as_secs_f64();
    let mut row = Vec::new();
    if !fmpy {
        system.row_text(&mut row);
        recorder.record_fields(t0, &row)?;
    }
    let variable = !algorithm.fixed_step();
    let mut accumulated = t0;
    let mut rejected = 0u64;
    let mut n = 0u64;
    // Fixed step: `steps` steps. Variable step: until the stop time, each step as long as the algorithm takes it
    // (it is offered what is left), the last one ending at the stop time exactly.
    while if variable { accumulated < stop } else { n < steps } {
        // t_n = t0 + n·h from the step index; FMPy: the accumulated time, each row stamped with its step's start.
        let t = if fmpy || variable { accumulated } else { t0 + n as f64 * h };
        // FMPy hands every step the step size itself; the master the difference of the step's ends.
        let offered = if variable {
            stop - t
        } else if fmpy {
            h
        } else {
            (if n + 1 == steps { stop } else { t0 + (n + 1) as f64 * h }) - t
        };
        let taken = match algorithm.advance(system, t, offered) {
            Ok(a) => {
                rejected += a.rejected;
                a.taken
            }
            Err((c, f)) => {
                let who = system.members[c].name.clone();
                // A Discard from an FMU that has ended the simulation itself ends the run normally at the last
                // communication point every component reached.
                if f.discard && system.members[c].slave.terminated() == Ok(true) {
                    let at = system.members[c].slave.last_successful_time().unwrap_or(t);
                    for m in &mut system.members {
                        let _ = m.slave.terminate();
                    }
                    let wall = started.elapsed().as_secs_f64();
                    let per_component =
                        system.members.iter().map(|m| (m.name.clone(), m.step_time.as_secs_f64())).collect();
                    let written = format!("{} ({who} ended the simulation at t = {at} s)", recorder.finish());
                    return Ok(crate::algorithm::RunSummary {
                        steps: n,
                        rejected,
                        simulated: t - t0,
                        wall,
                        initialisation,
                        per_component,
                        written,
                    });
                }
                return Err(fail(&mut recorder, &who, f, t));
            }
        };
        let next = if fmpy {
            t + h
        } else if variable {
            if taken >= offered { stop } else { t + taken }
        } else if n + 1 == steps {
            stop
        } else {
            t0 + (n + 1) as f64 * h
        };
        let stamp = if fmpy { t } else { next };
        accumulated = next;
        n += 1;
        system.row_text(&mut row);
        recorder.record_fields(stamp, &row)?;
        let done = if variable { ((next - t0) / h).round() as u64 } else { n };
        (controls.progress)(done.min(steps), steps);
        let more = if variable { next < stop } else { n < steps };
        if controls.stop.load(std::sync::atomic::Ordering::Relaxed) && more {
            for m in &mut system.members {
                let _ = m.slave.terminate();
            }
            let written = format!("{} (incomplete: interrupted)", recorder.finish());
            let _ = std::fs::write(&incomplete, format!("interrupted at t = {next} s\n"));
            return Err(MasterError::Interrupted { time: next, written });
        }
    }
    for c in 0..system.members.len() {
        let who = system.members[c].name.clone();
        system.members[c].slave.terminate().map_err(|f| fail(&mut recorder, &who, f, stop))?;
    }
    let wall = started.elapsed().as_secs_f64();
    let per_component = system.members.iter().map(|m| (m.name.clone(), m.step_time.as_secs_f64())).collect();
    Ok(crate::algorithm::RunSummary {
        steps: n,
        rejected,
        simulated: if fmpy { accumulated - t0 } else { stop - t0 },
        wall,
        initialisation,
        per_component,
        written: recorder.finish(),
    })
}
