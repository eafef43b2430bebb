//! The master's algorithms and run loop on small slaves with closed-form answers, behind the master's own `Slave`
//! trait: a clock (y = t at the communication point) feeding an integrator (ẋ = u, u held over the step).
//!
//! Jacobi hands the integrator the clock's value at t_n, so after N steps x = h²·N(N−1)/2; Gauss–Seidel steps the
//! clock first and hands it t_{n+1}, so x = h²·N(N+1)/2. Slaves that return Discard (ending the simulation
//! themselves, or not) or Error at a set time end the run as FMI 2.0 says, keeping the rows before.

use master::algorithm::{Algorithm, gauss_seidel::GaussSeidel, jacobi::Jacobi};
use master::description::Description;
use master::slave::{CallFailure, Slave};
use master::ssp::SystemStructure;
use master::system::{Controls, RunSettings, System, run};
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

mod common;

const H: f64 = 1e-3;

fn description(name: &str) -> Description {
    Description::parse(&format!(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{name}" guid="{{{name}}}">
  <CoSimulation modelIdentifier="{name}" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0" unit="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real unit="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#
    ))
    .unwrap()
}

/// What a slave does at `fail_at` [s] (the step that would pass it).
#[derive(Clone, Copy, PartialEq)]
enum Failure {
    None,
    /// Discard, and `fmi2Terminated` true: the model ended itself.
    Terminates,
    /// Discard, not terminated.
    Discards,
    Error,
}

/// y = t (clock) or ẋ = u, y = x (integrator), explicit Euler with u held.
struct Mock {
    description: Description,
    integrator: bool,
    t: f64,
    x: f64,
    u: f64,
    fail_at: f64,
    failure: Failure,
    terminated: bool,
    /// Whether it can save and restore its state, and the state saved: (t, x, u).
    rollback: bool,
    saved: Option<(f64, f64, f64)>,
    /// Discard (not terminated) every step longer than this [s] (0: none).
    discard_longer_than: f64,
}

impl Mock {
    fn boxed(integrator: bool, failure: Failure, fail_at: f64) -> Box<dyn Slave> {
        Box::new(Self::new(integrator, failure, fail_at))
    }

    fn new(integrator: bool, failure: Failure, fail_at: f64) -> Self {
        let name = if integrator { "Integrator" } else { "Clock" };
        Self {
            description: description(name),
            integrator,
            t: 0.0,
            x: 0.0,
            u: 0.0,
            fail_at,
            failure,
            terminated: false,
            rollback: true,
            saved: None,
            discard_longer_than: 0.0,
        }
    }
}

impl Slave for Mock {
    fn description(&self) -> &Description {
        &self.description
    }
    fn enter_initialization(&mut self, start: f64, _stop: Option<f64>) -> Result<(), CallFailure> {
        self.t = start;
        Ok(())
    }
    fn exit_initialization(&mut self) -> Result<(), CallFailure> {
        Ok(())
    }
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallFailure> {
        for (vr, v) in vrs.iter().zip(values) {
            match vr {
                0 => self.u = *v,
                _ => return Err(CallFailure::new("fmi2SetReal", format!("vr {vr} is not an input"))),
            }
        }
        Ok(())
    }
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), CallFailure> {
        for (vr, v) in vrs.iter().zip(values) {
            *v = match vr {
                0 => self.u,
                _ if self.integrator => self.x,
                _ => self.t,
            };
        }
        Ok(())
    }
    fn can_save_state(&self) -> bool {
        self.rollback
    }
    fn save_state(&mut self) -> Result<(), CallFailure> {
        self.saved = Some((self.t, self.x, self.u));
        Ok(())
    }
    fn restore_state(&mut self) -> Result<(), CallFailure> {
        (self.t, self.x, self.u) = self.saved.ok_or_else(|| CallFailure::new("fmi2SetFMUstate", "none saved"))?;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallFailure> {
        if self.discard_longer_than > 0.0 && h > self.discard_longer_than {
            return Err(CallFailure { call: "fmi2DoStep", status: "Discard".into(), discard: true });
        }
        if self.failure != Failure::None && t + h > self.fail_at + 1e-12 {
            return Err(match self.failure {
                Failure::Terminates => {
                    self.terminated = true;
                    CallFailure { call: "fmi2DoStep", status: "Discard".into(), discard: true }
                }
                Failure::Discards => CallFailure { call: "fmi2DoStep", status: "Discard".into(), discard: true },
                _ => CallFailure::new("fmi2DoStep", "Error"),
            });
        }
        if self.integrator {
            self.x += h * self.u;
        }
        self.t = t + h;
        Ok(())
    }
    fn terminate(&mut self) -> Result<(), CallFailure> {
        Ok(())
    }
    fn terminated(&mut self) -> Result<bool, CallFailure> {
        Ok(self.terminated)
    }
    fn last_successful_time(&mut self) -> Result<f64, CallFailure> {
        Ok(self.t)
    }
}

/// The integrator listed first, so that Gauss–Seidel must reorder.
fn structure() -> SystemStructure {
    structure_from("")
}

/// [`structure`] with `experiment` after the system (a `DefaultExperiment`).
fn structure_from(experiment: &str) -> SystemStructure {
    common::system(
        "algorithms",
        &r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="t">
  <ssd:System name="clock_into_integrator">
    <ssd:Elements>
      <ssd:Component name="integrator" source="resources/Integrator.fmu"/>
      <ssd:Component name="clock" source="resources/Clock.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="clock" startConnector="y" endElement="integrator" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  {experiment}
</ssd:SystemStructureDescription>"#
            .replace("{experiment}", experiment),
    )
}

fn system(clock_failure: Failure, fail_at: f64) -> System {
    let members = vec![
        ("integrator".to_string(), Mock::boxed(true, Failure::None, 0.0)),
        ("clock".to_string(), Mock::boxed(false, clock_failure, fail_at)),
    ];
    let settings = RunSettings { record: vec!["integrator.y".into(), "clock.y".into()], ..Default::default() };
    System::from_members(&structure(), &settings, members).unwrap()
}

/// The CSV path `name` in a temporary directory that is removed when the returned guard drops.
fn output(name: &str) -> (tempfile::TempDir, PathBuf) {
    let tmp = tempfile::Builder::new().prefix("master-algorithms-").tempdir().unwrap();
    let path = tmp.path().join(format!("{name}.csv"));
    (tmp, path)
}

fn go(system: &mut System, algorithm: &mut dyn Algorithm, stop: f64, name: &str) -> Result<Vec<Vec<f64>>, String> {
    let flag = AtomicBool::new(false);
    let mut none = |_: u64, _: u64| {};
    let (_tmp, path) = output(name);
    let outcome = run(system, algorithm, stop, H, &path, Controls { progress: &mut none, stop: &flag });
    // A run refused before it starts writes no CSV.
    let rows = std::fs::read_to_string(&path)
        .unwrap_or_default()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    outcome.map(|_| rows).map_err(|e| e.to_string())
}

#[test]
fn jacobi_and_gauss_seidel_match_their_closed_forms() {
    let n = 100.0;
    let mut s = system(Failure::None, 0.0);
    let rows = go(&mut s, &mut Jacobi, 0.1, "jacobi").unwrap();
    let x = rows.last().unwrap()[1];
    assert!((x - H * H * n * (n - 1.0) / 2.0).abs() < 1e-15, "Jacobi: {x}");
    let mut s = system(Failure::None, 0.0);
    let mut gs = GaussSeidel::new(&s);
    assert_eq!(gs.order(), [1, 0], "the clock feeds the integrator, so it steps first");
    let rows = go(&mut s, &mut gs, 0.1, "gs").unwrap();
    let x = rows.last().unwrap()[1];
    assert!((x - H * H * n * (n + 1.0) / 2.0).abs() < 1e-15, "Gauss–Seidel: {x}");
    assert_eq!(rows.len(), 101);
    assert_eq!(rows[100][0], 0.1, "the last row is at the stop time exactly");
}

#[test]
fn a_slave_that_ends_the_simulation_ends_the_run_normally() {
    let mut s = system(Failure::Terminates, 0.0305);
    let rows = go(&mut s, &mut Jacobi, 0.1, "terminates").unwrap();
    // Steps to 0.030 succeed; the step from 0.030 would pass 0.0305.
    assert_eq!(rows.len(), 31);
    assert!((rows[30][0] - 0.03).abs() < 1e-15);
}

#[test]
fn discard_and_error_are_reported_with_the_component_and_the_time() {
    for (failure, expected) in [(Failure::Discards, "Discard"), (Failure::Error, "Error")] {
        let mut s = system(failure, 0.0305);
        let e = go(&mut s, &mut Jacobi, 0.1, "fails").unwrap_err();
        assert!(e.contains("fmi2DoStep failed at t = 0.03 s") && e.contains(&format!("clock: {expected}")), "{e}");
        assert!(e.contains("wrote 31 rows"), "{e}");
    }
}

/// FMPy's conventions (`--fmpy-compatible`): every connector starts at 0, so the integrator's first input is 0, not
/// the clock's t0; the time accumulates (t += h while t < stop); each row is stamped with its step's start and holds
/// the values after it; no row before the first step. Started at t0 = 1 s so that the first input tells them apart.
#[test]
fn fmpy_conventions_start_every_input_at_zero_and_stamp_rows_with_the_step_start() {
    let settings = |fmpy_compatible| RunSettings {
        record: vec!["integrator.y".into(), "clock.y".into()],
        fmpy_compatible,
        ..Default::default()
    };
    let structure = || structure_from(r#"<ssd:DefaultExperiment startTime="1"/>"#);
    let members = || {
        vec![
            ("integrator".to_string(), Mock::boxed(true, Failure::None, 0.0)),
            ("clock".to_string(), Mock::boxed(false, Failure::None, 0.0)),
        ]
    };
    let mut s = System::from_members(&structure(), &settings(true), members()).unwrap();
    let fmpy = go(&mut s, &mut Jacobi, 1.1, "fmpy").unwrap();
    // What FMPy's loop does, written out: the clock's connector holds 0, then the clock's time after each step.
    let (mut t, mut x, mut clock) = (1.0f64, 0.0f64, 0.0f64);
    let mut expected = Vec::new();
    while t < 1.1 {
        x += H * clock;
        clock = t + H;
        expected.push(vec![t, x, clock]);
        t += H;
    }
    assert_eq!(fmpy, expected, "rows as FMPy's simulate_ssp writes them");
    assert_eq!((fmpy[0][0], fmpy[0][1]), (1.0, 0.0), "first row: the first step's start, x after a zero input");
    let mut s = System::from_members(&structure(), &settings(false), members()).unwrap();
    let master = go(&mut s, &mut Jacobi, 1.1, "master").unwrap();
    assert_eq!(master[0], vec![1.0, 0.0, 1.0], "the master records the start");
    assert_eq!(master[1][0], 1.001);
    assert!((master[1][1] - H * 1.0).abs() < 1e-15, "the master's first input is the clock's output at t0");
    let mut s = System::from_members(&structure(), &settings(true), members()).unwrap();
    let mut gs = GaussSeidel::new(&s);
    let e = go(&mut s, &mut gs, 1.1, "fmpy_gs").unwrap_err();
    assert!(e.contains("FMPy's conventions") && e.contains("gauss-seidel"), "{e}");
}

/// Gauss–Seidel within a loop: the component that does not pass its inputs through (declared `dependencies=""`)
/// steps first, whatever the file's order; without declared dependencies the file's order stands.
#[test]
fn gauss_seidel_steps_first_the_component_of_a_loop_without_direct_feedthrough() {
    let with_structure = |name: &str, dependencies: Option<&str>| {
        let structure = dependencies.map_or(String::new(), |d| {
            format!(r#"<ModelStructure><Outputs><Unknown index="2" dependencies="{d}"/></Outputs></ModelStructure>"#)
        });
        Description::parse(&format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{name}" guid="{{{name}}}">
  <CoSimulation modelIdentifier="{name}"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0" unit="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real unit="1"/></ScalarVariable>
  </ModelVariables>
  {structure}
</fmiModelDescription>"#
        ))
        .unwrap()
    };
    let mock = |description: Description| -> Box<dyn Slave> {
        Box::new(Mock {
            description,
            integrator: true,
            t: 0.0,
            x: 0.0,
            u: 0.0,
            fail_at: 0.0,
            failure: Failure::None,
            terminated: false,
            rollback: true,
            saved: None,
            discard_longer_than: 0.0,
        })
    };
    let structure = common::system(
        "loop",
        r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="t">
  <ssd:System name="loop">
    <ssd:Elements>
      <ssd:Component name="feed" source="resources/Feed.fmu"/>
      <ssd:Component name="lag" source="resources/Lag.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="feed" startConnector="y" endElement="lag" endConnector="u"/>
      <ssd:Connection startElement="lag" startConnector="y" endElement="feed" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>"#,
    );
    let order = |feed: Option<&str>, lag: Option<&str>| {
        let members = vec![
            ("feed".to_string(), mock(with_structure("Feed", feed))),
            ("lag".to_string(), mock(with_structure("Lag", lag))),
        ];
        let s = System::from_members(&structure, &RunSettings::default(), members).unwrap();
        GaussSeidel::new(&s).order().to_vec()
    };
    assert_eq!(order(Some("1"), Some("")), [1, 0], "lag first: it does not pass feed's old value through");
    assert_eq!(order(Some(""), Some("1")), [0, 1]);
    assert_eq!(order(None, None), [0, 1], "nothing declared: the file's order");
}

/// The variable step (step doubling with rollback) on the clock feeding the integrator, x' = t: the error estimate
/// grows as the step squared, so a tighter tolerance takes more, shorter steps and lands nearer x(1) = 1/2; the
/// last row is at the stop time exactly; too long a first step is rejected and repeated; a Discard (not
/// terminated) shortens the step instead of ending the run; an FMU that cannot roll back is refused by name.
#[test]
fn the_variable_step_controls_the_coupling_error_with_rollback() {
    use master::algorithm::variable_step::VariableStep;
    let members = |discard_longer_than: f64, rollback: bool| {
        let clock = Mock { discard_longer_than, ..Mock::new(false, Failure::None, 0.0) };
        let integrator = Mock { rollback, ..Mock::new(true, Failure::None, 0.0) };
        let boxed = |m: Mock| -> Box<dyn Slave> { Box::new(m) };
        vec![("integrator".to_string(), boxed(integrator)), ("clock".to_string(), boxed(clock))]
    };
    let settings = RunSettings { record: vec!["integrator.y".into()], ..Default::default() };
    let run_with = |tolerance: f64, first: f64, discard: f64, name: &str| {
        let mut s = System::from_members(&structure(), &settings, members(discard, true)).unwrap();
        let mut v = VariableStep::new(&s, first, tolerance).unwrap();
        let flag = AtomicBool::new(false);
        let mut none = |_: u64, _: u64| {};
        let (_tmp, path) = output(name);
        let summary = run(&mut s, &mut v, 1.0, first, &path, Controls { progress: &mut none, stop: &flag }).unwrap();
        let rows: Vec<Vec<f64>> = std::fs::read_to_string(&path)
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        (summary, rows)
    };
    let (loose, loose_rows) = run_with(1e-1, 1e-3, 0.0, "variable_loose");
    let (tight, tight_rows) = run_with(1e-3, 1e-3, 0.0, "variable_tight");
    for rows in [&loose_rows, &tight_rows] {
        assert_eq!(rows.last().unwrap()[0], 1.0, "the last row is at the stop time");
        assert!(rows.windows(2).all(|w| w[1][0] > w[0][0]), "times increase");
    }
    assert!(tight.steps > loose.steps, "tighter tolerance, more steps: {} vs {}", tight.steps, loose.steps);
    let error = |rows: &Vec<Vec<f64>>| (rows.last().unwrap()[1] - 0.5).abs();
    assert!(error(&tight_rows) < error(&loose_rows), "{} vs {}", error(&tight_rows), error(&loose_rows));
    assert!(error(&tight_rows) < 0.01, "{}", error(&tight_rows));
    // A first step of 0.5 s cannot meet 1e-3: rejected, repeated shorter.
    let (long_first, _) = run_with(1e-3, 0.5, 0.0, "variable_long_first");
    assert!(long_first.rejected > 0, "{long_first}");
    assert!(long_first.to_string().contains("rejected and repeated"), "{long_first}");
    // The clock discards every step longer than 0.01 s: the run goes on in shorter steps.
    let (discarding, rows) = run_with(1e-1, 0.1, 0.01, "variable_discard");
    assert!(discarding.rejected > 0 && rows.last().unwrap()[0] == 1.0, "{discarding}");
    assert!(rows.windows(2).all(|w| w[1][0] - w[0][0] <= 0.01 + 1e-12));
    // An integrator without rollback.
    let s = System::from_members(&structure(), &settings, members(0.0, false)).unwrap();
    let e = VariableStep::new(&s, 1e-3, 1e-3).unwrap_err();
    assert!(e.contains("integrator") && e.contains("canGetAndSetFMUstate"), "{e}");
}

/// Input extrapolation under Jacobi: with α = ½ the integrator of the clock sees u_n = t_n + h/2 (the midpoint of
/// its step, from the clock's last two points; the first step has no slope yet, u_0 = t_0), so after N steps
/// x = h²(N² − 1)/2 instead of Jacobi's h²N(N − 1)/2 — next to the exact (Nh)²/2. Refused under Gauss–Seidel, and
/// for a component the system does not have.
#[test]
fn input_extrapolation_predicts_the_held_input_from_the_last_two_points() {
    let settings = |alpha: f64, component: &str| RunSettings {
        record: vec!["integrator.y".into()],
        extrapolate: vec![(component.to_string(), alpha)],
        ..Default::default()
    };
    let members = || {
        vec![
            ("integrator".to_string(), Mock::boxed(true, Failure::None, 0.0)),
            ("clock".to_string(), Mock::boxed(false, Failure::None, 0.0)),
        ]
    };
    let mut s = System::from_members(&structure(), &settings(0.5, "integrator"), members()).unwrap();
    let rows = go(&mut s, &mut Jacobi, 0.1, "extrapolated").unwrap();
    let n = 100.0;
    let x = rows.last().unwrap()[1];
    assert!((x - H * H * (n * n - 1.0) / 2.0).abs() < 1e-15, "extrapolated Jacobi: {x}");
    assert!((x - 0.005).abs() < 1e-6, "near the exact 0.1²/2: {x}");
    let mut s = System::from_members(&structure(), &settings(0.5, "integrator"), members()).unwrap();
    let mut gs = GaussSeidel::new(&s);
    assert!(go(&mut s, &mut gs, 0.1, "extrapolated_gs").unwrap_err().contains("input extrapolation"));
    let e = System::from_members(&structure(), &settings(0.5, "nobody"), members()).err().unwrap().to_string();
    assert!(e.contains("no component \"nobody\""), "{e}");
}

/// The clock inside subsystem `source`, its value doubled on the way out of it; the top system's output `x` is the
/// integrator's state × 0.5 + 1. The run is the flat one with u = 2·t: x = 2·h²·N(N−1)/2 under Jacobi.
#[test]
fn a_nested_system_runs_with_its_transformations_and_records_the_top_systems_outputs() {
    let structure = common::system(
        "nested",
        r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="t">
  <ssd:System name="top">
    <ssd:Connectors><ssd:Connector name="x" kind="output"><ssc:Real unit="1"/></ssd:Connector></ssd:Connectors>
    <ssd:Elements>
      <ssd:Component name="integrator" source="resources/Integrator.fmu"/>
      <ssd:System name="source">
        <ssd:Connectors><ssd:Connector name="y" kind="output"/></ssd:Connectors>
        <ssd:Elements><ssd:Component name="clock" source="resources/Clock.fmu"/></ssd:Elements>
        <ssd:Connections>
          <ssd:Connection startElement="clock" startConnector="y" endConnector="y">
            <ssc:LinearTransformation factor="2"/>
          </ssd:Connection>
        </ssd:Connections>
      </ssd:System>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="source" startConnector="y" endElement="integrator" endConnector="u"/>
      <ssd:Connection startElement="integrator" startConnector="y" endConnector="x">
        <ssc:LinearTransformation factor="0.5" offset="1"/>
      </ssd:Connection>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>"#,
    );
    let members = || {
        vec![
            ("integrator".to_string(), Mock::boxed(true, Failure::None, 0.0)),
            ("source.clock".to_string(), Mock::boxed(false, Failure::None, 0.0)),
        ]
    };
    let settings = RunSettings {
        record: vec!["source.clock.y".into(), "integrator.y".into(), "top.x".into()],
        ..Default::default()
    };
    let mut s = System::from_members(&structure, &settings, members()).unwrap();
    assert_eq!(
        s.header(),
        [
            ("source.clock.y".to_string(), "1".to_string()),
            ("integrator.y".into(), "1".into()),
            ("top.x".into(), "1".into())
        ]
    );
    let rows = go(&mut s, &mut Jacobi, 0.1, "nested").unwrap();
    let n = 100.0;
    let last = rows.last().unwrap();
    let x = 2.0 * H * H * n * (n - 1.0) / 2.0;
    assert!((last[2] - x).abs() < 1e-15, "integrator {} vs {x}", last[2]);
    assert_eq!(last[3], 0.5 * last[2] + 1.0, "the top system's output through its transformation");
    // Recorded by default: every component output, then the top system's outputs.
    let mut s = System::from_members(&structure, &RunSettings::default(), members()).unwrap();
    let names: Vec<String> = s.header().into_iter().map(|(n, _)| n).collect();
    assert_eq!(names, ["integrator.y", "source.clock.y", "top.x"]);
    let gs = GaussSeidel::new(&s);
    assert_eq!(gs.order(), [1, 0], "the clock feeds the integrator through the subsystem's connector");
    let rows = go(&mut s, &mut Jacobi, 0.1, "nested-default").unwrap();
    assert_eq!(rows.last().unwrap()[1], last[2]);
    let e = System::from_members(
        &structure,
        &RunSettings { record: vec!["source.y".into()], ..Default::default() },
        members(),
    )
    .err()
    .unwrap()
    .to_string();
    assert!(e.contains("record \"source.y\"") && e.contains("top.connector"), "{e}");
}
