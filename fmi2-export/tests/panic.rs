//! A model that panics on request: the layer must turn the panic into fmi2Fatal, log it, keep the host process alive
//! and refuse further calls on that instance.

use fmi2_export::{
    CallError, CoSimulation, Experiment, InstanceContext, ModelInfo, Variable, testing, types::*, variable::number,
};
use std::ffi::CString;
use std::sync::OnceLock;

#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct Fragile {
    trigger: f64,
    x: f64,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Fragile",
    model_identifier: "Fragile",
    description: "panics when trigger > 0",
    author: "tests",
    version: "1",
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_step_size: 0.1,
};

impl CoSimulation for Fragile {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn variables() -> &'static [Variable] {
        static V: OnceLock<Vec<Variable>> = OnceLock::new();
        V.get_or_init(|| {
            number(vec![
                Variable::real_input("trigger", "1", "panic when > 0"),
                Variable::real_output("x", "1", "state"),
            ])
        })
    }
    fn instantiate(_: &InstanceContext) -> Result<Self, CallError> {
        Ok(Self { trigger: 0.0, x: 0.0 })
    }
    fn get_real(&mut self, vr: u32) -> Result<f64, CallError> {
        Ok(if vr == 0 { self.trigger } else { self.x })
    }
    fn set_real(&mut self, _vr: u32, value: f64) -> Result<(), CallError> {
        self.trigger = value;
        Ok(())
    }
    fn exit_initialization(&mut self, _: &Experiment) -> Result<(), CallError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), CallError> {
        if self.trigger > 0.0 {
            let v: Vec<f64> = Vec::new();
            self.x = v[self.trigger as usize]; // index out of bounds: a genuine bug-like panic
        }
        self.x += h;
        Ok(())
    }
}

fmi2_export::export_fmi2!(Fragile);

#[test]
fn a_panic_becomes_fatal_and_the_process_survives() {
    let book = testing::LogBook::default();
    let callbacks = testing::callbacks(&book);
    let name = CString::new("fragile").unwrap();
    let guid = CString::new(fmi2_export::api::guid::<Fragile>()).unwrap();
    // SAFETY: valid arguments; the book outlives the instances.
    unsafe {
        let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
        let other =
            fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
        for i in [c, other] {
            assert_eq!(fmi2SetupExperiment(i, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
            assert_eq!(fmi2EnterInitializationMode(i), FMI2_OK);
            assert_eq!(fmi2ExitInitializationMode(i), FMI2_OK);
        }
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, FMI2_TRUE), FMI2_OK);
        let vr = 0u32;
        assert_eq!(fmi2SetReal(c, &vr, 1, &1.0), FMI2_OK);
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, FMI2_TRUE), FMI2_FATAL);
        let fatal = book.entries().into_iter().find(|e| e.status == FMI2_FATAL).expect("a fatal message");
        assert!(fatal.message.contains("panic") && fatal.message.contains("fmi2DoStep"), "{}", fatal.message);
        assert_eq!(fatal.category, "logStatusFatal");
        // The instance is unusable now, and says so.
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, FMI2_TRUE), FMI2_ERROR);
        assert!(book.errors().last().unwrap().contains("state Fatal"));
        // This process, and the other instance, carry on.
        assert_eq!(fmi2DoStep(other, 0.0, 0.1, FMI2_TRUE), FMI2_OK);
        fmi2FreeInstance(other);
    }
}

#[test]
fn the_model_description_lists_units_outputs_and_initial_unknowns() {
    let xml = fmi2_export::model_description::render::<Fragile>();
    assert!(xml.contains("<Unit name=\"1\">"));
    assert!(xml.contains("<Unknown index=\"2\" dependencies=\"\"/>"), "{xml}");
    assert!(xml.contains("<InitialUnknowns>\n      <Unknown index=\"2\"/>"), "{xml}");
    assert!(xml.contains("canGetAndSetFMUstate=\"true\"") && xml.contains("canSerializeFMUstate=\"true\""));
    assert!(fmi2_export::variable::check_table(Fragile::variables()).is_empty());
}
