//! `modelDescription.xml` rendered from the model's variable table and [`crate::ModelInfo`] (FMI 2.0 §2.2).
//!
//! What validators check is generated here in one place: `<UnitDefinitions>` with every unit used, `<LogCategories>`,
//! `<DefaultExperiment>`, `<CoSimulation>` capability flags matching what the layer implements, `<Outputs>` listing each
//! output once with its direct input dependencies, and `<InitialUnknowns>` listing the outputs and calculated parameters
//! whose initial value is calculated or approximate, in ascending index order.

use crate::{
    model::CoSimulation,
    variable::{Causality, Initial, Kind, Variable},
};
use quick_xml::escape::escape;
use std::fmt::Write;

/// A real number as xs:double, exactly round-tripping.
fn real(x: f64) -> String {
    format!("{x:?}")
}

fn variable_xml(out: &mut String, v: &Variable) {
    let _ = write!(
        out,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        escape(v.name.as_str()),
        v.value_reference,
        escape(v.description.as_str()),
        v.causality.as_str(),
        v.variability.as_str()
    );
    if let Some(init) = v.initial {
        let _ = write!(out, " initial=\"{}\"", init.as_str());
    }
    out.push_str(">\n      ");
    match &v.kind {
        Kind::Real { unit, start, min, max } => {
            let _ = write!(out, "<Real unit=\"{}\"", escape(*unit));
            if let Some(m) = min {
                let _ = write!(out, " min=\"{}\"", real(*m));
            }
            if let Some(m) = max {
                let _ = write!(out, " max=\"{}\"", real(*m));
            }
            if let Some(s) = start {
                let _ = write!(out, " start=\"{}\"", real(*s));
            }
            out.push_str("/>");
        }
        Kind::Integer { start, min, max } => {
            out.push_str("<Integer");
            if let Some(m) = min {
                let _ = write!(out, " min=\"{m}\"");
            }
            if let Some(m) = max {
                let _ = write!(out, " max=\"{m}\"");
            }
            if let Some(s) = start {
                let _ = write!(out, " start=\"{s}\"");
            }
            out.push_str("/>");
        }
        Kind::Boolean { start } => {
            out.push_str("<Boolean");
            if let Some(s) = start {
                let _ = write!(out, " start=\"{s}\"");
            }
            out.push_str("/>");
        }
        Kind::String { start } => {
            out.push_str("<String");
            if let Some(s) = start {
                let _ = write!(out, " start=\"{}\"", escape(s.as_str()));
            }
            out.push_str("/>");
        }
    }
    out.push_str("\n    </ScalarVariable>\n");
}

/// Everything below the root element's attributes; hashed into the GUID.
pub fn render_body<M: CoSimulation>() -> String {
    let info = M::info();
    let vars = M::variables();
    let mut out = String::with_capacity(256 * vars.len());
    let _ = writeln!(
        out,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" \
canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" \
canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" \
canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
        escape(info.model_identifier)
    );
    out.push_str("  <UnitDefinitions>\n");
    for unit in crate::unit::UNITS {
        if !vars.iter().any(|v| matches!(&v.kind, Kind::Real { unit: u, .. } if *u == unit.name)) {
            continue;
        }
        let _ = write!(out, "    <Unit name=\"{}\"><BaseUnit", escape(unit.name));
        for (exp, name) in [(unit.kg, "kg"), (unit.m, "m"), (unit.s, "s"), (unit.rad, "rad")] {
            if exp != 0 {
                let _ = write!(out, " {name}=\"{exp}\"");
            }
        }
        out.push_str("/></Unit>\n");
    }
    out.push_str("  </UnitDefinitions>\n  <LogCategories>\n");
    for (name, description) in crate::instance::LOG_CATEGORIES {
        let _ = writeln!(out, "    <Category name=\"{name}\" description=\"{}\"/>", escape(*description));
    }
    let _ = writeln!(
        out,
        "  </LogCategories>\n  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>\n  <ModelVariables>",
        real(info.default_start_time),
        real(info.default_stop_time),
        real(info.default_step_size)
    );
    for v in vars {
        variable_xml(&mut out, v);
    }
    out.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        let deps: Vec<String> = v.dependencies.iter().map(|d| (d.input + 1).to_string()).collect();
        let _ = write!(out, "      <Unknown index=\"{}\" dependencies=\"{}\"", v.value_reference + 1, deps.join(" "));
        if !v.dependencies.is_empty() {
            let kinds: Vec<&str> = v.dependencies.iter().map(|d| d.kind.as_str()).collect();
            let _ = write!(out, " dependenciesKind=\"{}\"", kinds.join(" "));
        }
        out.push_str("/>\n");
    }
    out.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for v in vars.iter().filter(|v| {
        matches!(v.causality, Causality::Output | Causality::CalculatedParameter)
            && matches!(v.initial, Some(Initial::Calculated) | Some(Initial::Approx))
    }) {
        // Without a dependencies attribute the unknown may depend on every known (parameters and inputs), which is
        // the truth for outputs computed from the static equilibrium.
        let _ = writeln!(out, "      <Unknown index=\"{}\"/>", v.value_reference + 1);
    }
    out.push_str("    </InitialUnknowns>\n  </ModelStructure>\n");
    out
}

/// The complete modelDescription.xml of model `M`.
pub fn render<M: CoSimulation>() -> String {
    let info = M::info();
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" \
description=\"{}\" author=\"{}\" version=\"{}\" generationTool=\"fmi2-export {}\" variableNamingConvention=\"structured\" \
numberOfEventIndicators=\"0\">\n{}</fmiModelDescription>\n",
        escape(info.model_name),
        crate::api::guid::<M>(),
        escape(info.description),
        escape(info.author),
        escape(info.version),
        env!("CARGO_PKG_VERSION"),
        render_body::<M>()
    )
}
