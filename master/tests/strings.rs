//! String variables in a system: connected String output → String input, recorded as text (quoted by the CSV
//! writer where needed), set as parameters; a text column is left out of the figures' table.

use master::description::Description;
use master::slave::{CallFailure, Slave};
use master::system::{Controls, RunSettings, System, run};
use std::sync::atomic::AtomicBool;

mod common;

/// `label` (String output) = "<prefix> <steps>"; `text` (String input) echoed to `echo` (String output) at each step.
struct Texts {
    description: Description,
    steps: u32,
    prefix: String,
    text: String,
    echo: String,
}

impl Texts {
    fn boxed() -> Box<dyn Slave> {
        Box::new(Self {
            description: Description::parse(
                r#"<fmiModelDescription fmiVersion="2.0" modelName="Texts" guid="{t}">
  <CoSimulation modelIdentifier="Texts"/>
  <ModelVariables>
    <ScalarVariable name="prefix" valueReference="0" causality="parameter" variability="fixed"><String start="step"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="1" causality="output"><String/></ScalarVariable>
    <ScalarVariable name="text" valueReference="2" causality="input"><String start=""/></ScalarVariable>
    <ScalarVariable name="echo" valueReference="3" causality="output"><String/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#,
            )
            .unwrap(),
            steps: 0,
            prefix: "step".into(),
            text: String::new(),
            echo: String::new(),
        })
    }
}

impl Slave for Texts {
    fn description(&self) -> &Description {
        &self.description
    }
    fn enter_initialization(&mut self, _: f64, _: Option<f64>) -> Result<(), CallFailure> {
        Ok(())
    }
    fn exit_initialization(&mut self) -> Result<(), CallFailure> {
        Ok(())
    }
    fn set_reals(&mut self, _: &[u32], _: &[f64]) -> Result<(), CallFailure> {
        Err(CallFailure::new("fmi2SetReal", "no reals"))
    }
    fn get_reals(&mut self, _: &[u32], _: &mut [f64]) -> Result<(), CallFailure> {
        Err(CallFailure::new("fmi2GetReal", "no reals"))
    }
    fn set_strings(&mut self, vrs: &[u32], values: &[String]) -> Result<(), CallFailure> {
        for (vr, v) in vrs.iter().zip(values) {
            match vr {
                0 => self.prefix = v.clone(),
                2 => self.text = v.clone(),
                _ => return Err(CallFailure::new("fmi2SetString", format!("vr {vr} cannot be set"))),
            }
        }
        Ok(())
    }
    fn get_strings(&mut self, vrs: &[u32], values: &mut [String]) -> Result<(), CallFailure> {
        for (vr, v) in vrs.iter().zip(values) {
            *v = match vr {
                0 => self.prefix.clone(),
                1 => format!("{} {}", self.prefix, self.steps),
                2 => self.text.clone(),
                _ => self.echo.clone(),
            };
        }
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64) -> Result<(), CallFailure> {
        self.steps += 1;
        self.echo = self.text.clone();
        Ok(())
    }
    fn terminate(&mut self) -> Result<(), CallFailure> {
        Ok(())
    }
    fn terminated(&mut self) -> Result<bool, CallFailure> {
        Ok(false)
    }
    fn last_successful_time(&mut self) -> Result<f64, CallFailure> {
        Ok(0.0)
    }
}

#[test]
fn string_outputs_feed_string_inputs_and_are_recorded_as_text() {
    let structure = common::system(
        "strings",
        r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="t">
  <ssd:System name="texts">
    <ssd:Elements>
      <ssd:Component name="a" source="resources/Texts.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="prefix"><ssv:String value="a, says"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" source="resources/Texts.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="label" endElement="b" endConnector="text"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>"#,
    );
    let dir = tempfile::Builder::new().prefix("master-test-strings-").tempdir().unwrap();
    let settings = RunSettings { record: vec!["a.label".into(), "b.echo".into()], ..Default::default() };
    let members = vec![("a".to_string(), Texts::boxed()), ("b".to_string(), Texts::boxed())];
    let mut system = System::from_members(&structure, &settings, members).unwrap();
    let out = dir.path().join("texts.csv");
    let flag = AtomicBool::new(false);
    let mut none = |_: u64, _: u64| {};
    run(
        &mut system,
        &mut master::algorithm::jacobi::Jacobi,
        0.003,
        1e-3,
        &out,
        Controls { progress: &mut none, stop: &flag },
    )
    .unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    // Jacobi: b echoes at each step the label a had at the point before.
    assert_eq!(
        text,
        "time [s],a.label [text],b.echo [text]\n0,\"a, says 0\",\n0.001,\"a, says 1\",\"a, says 0\"\n\
         0.002,\"a, says 2\",\"a, says 1\"\n0.003,\"a, says 3\",\"a, says 2\"\n"
    );
    let table = master::plot::Table::read(&out).unwrap();
    assert_eq!(table.time, vec![0.0, 0.001, 0.002, 0.003]);
    assert!(table.columns.is_empty(), "text columns are not plotted");
}
