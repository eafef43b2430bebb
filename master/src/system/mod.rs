//! An SSP system made runnable: each component's FMU loaded, every name resolved to a value reference once, the
//! connections turned into typed links, the parameter values applied — then stepped by an [`crate::algorithm`] with a
//! fixed macro step, time counted from the step index (t_n = t0 + n·h), and recorded.
//!
//! The values flow through one store per component: after a component steps, its linked and recorded outputs are
//! read into its store; before it steps, its linked inputs are filled from the stores of their sources
//! (y = factor·x + offset for a Real link with a linear transformation) and set. What an algorithm decides is only
//! the order of those reads, sets and steps.
//!
//! The parts: the value stores and the types they hold (`store`), the resolved connections and their algebraic
//! loops (`links`), the package's FMUs and `master check` (`package`), the resolution of names against the model
//! descriptions (`plan`), and the run loop ([`run()`]).

mod links;
mod package;
mod plan;
mod run;
mod store;

use crate::description::Description;
use crate::error::MasterError;
use crate::slave::{CallFailure, LoadedFmu, Slave};
use crate::ssp::SystemStructure;
use links::{Link, feeds_through};
use package::{fmu_path, system_error};
use plan::{Column, apply};
use std::path::Path;
use store::{Kind, Store};

pub use package::{check, descriptions};
pub use plan::{Plan, split_component};
pub use run::{Controls, run};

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
