//! Reading SSP 1.0 system structures: an unpacked directory and the same files as a `.ssp` archive give the same
//! system; connections with and without transformations, inline and `.ssv` parameter bindings with prefixes, the
//! default experiment, annotations skipped; nested systems flattened (components by path, connections traced through
//! the subsystems' connectors with their transformations composed); what cannot be run is refused by name.

use master::ssp::{ConnectorKind, LinearTransformation, SystemStructure, Value, ValueType};
use std::io::Write;
use std::path::{Path, PathBuf};

const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="coupled">
  <ssd:System name="vehicle_on_track">
    <ssd:Connectors>
      <ssd:Connector name="speed_in" kind="input"><ssc:Real unit="m/s"/></ssd:Connector>
    </ssd:Connectors>
    <ssd:ParameterBindings>
      <ssd:ParameterBinding>
        <ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="system">
            <ssv:Parameters>
              <ssv:Parameter name="track.variant"><ssv:Integer value="3"/></ssv:Parameter>
              <ssv:Parameter name="vehicle.speed"><ssv:Real value="83.33" unit="m/s"/></ssv:Parameter>
            </ssv:Parameters>
          </ssv:ParameterSet>
        </ssd:ParameterValues>
      </ssd:ParameterBinding>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="vehicle" source="resources/CRH3Vehicle.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="wheelset1.z" kind="output"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="wheelset1.Fz" kind="input"><ssc:Real unit="N"/>
            <ssd:ConnectorGeometry x="0" y="0.5"/></ssd:Connector>
          <ssd:Connector name="levelling" kind="parameter"><ssc:Boolean/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="resources/vehicle.ssv"/>
          <ssd:ParameterBinding prefix="initial.">
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="offsets">
                <ssv:Parameters>
                  <ssv:Parameter name="carbody.z"><ssv:Real value="0.01"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
        <ssd:ElementGeometry x1="0" y1="0" x2="1" y2="1"/>
      </ssd:Component>
      <ssd:Component name="track" source="resources/SlabTrack.fmu">
        <ssd:Connectors>
          <ssd:Connector name="wheelset1.z" kind="input"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="wheelset1.Fz" kind="output"><ssc:Real unit="N"/></ssd:Connector>
          <ssd:Connector name="irregularity.file" kind="parameter"><ssc:String/></ssd:Connector>
        </ssd:Connectors>
        <ssd:Annotations>
          <ssc:Annotation type="com.example.vendor"><anything inside="yes"><ssd:Connector name="not.a.connector" kind="bogus"/></anything></ssc:Annotation>
        </ssd:Annotations>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="vehicle" startConnector="wheelset1.z" endElement="track" endConnector="wheelset1.z"/>
      <ssd:Connection startElement="track" startConnector="wheelset1.Fz" endElement="vehicle" endConnector="wheelset1.Fz">
        <ssc:LinearTransformation factor="-1.0" offset="2.5"/>
      </ssd:Connection>
      <ssd:Connection startConnector="speed_in" endElement="vehicle" endConnector="speed"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="1.4"/>
</ssd:SystemStructureDescription>
"#;

const SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="vehicle">
  <ssv:Parameters>
    <ssv:Parameter name="levelling"><ssv:Boolean value="false"/></ssv:Parameter>
    <ssv:Parameter name="carbody.mass"><ssv:Real value="4.0e4" unit="kg"/></ssv:Parameter>
    <ssv:Parameter name="secondary.yaw_damper_curve"><ssv:Integer value="1"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;

/// A package directory `name` with its `resources` folder, inside a temporary directory that is removed when the
/// returned guard drops (keep it for the test's length).
fn scratch(name: &str) -> (tempfile::TempDir, PathBuf) {
    let tmp = tempfile::Builder::new().prefix("master-ssp-").tempdir().unwrap();
    let dir = tmp.path().join(name);
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    (tmp, dir)
}

fn write_package(dir: &Path, ssd: &str) {
    std::fs::write(dir.join("SystemStructure.ssd"), ssd).unwrap();
    std::fs::write(dir.join("resources/vehicle.ssv"), SSV).unwrap();
}

fn write_archive(path: &Path, ssd: &str) {
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("SystemStructure.ssd", options).unwrap();
    zip.write_all(ssd.as_bytes()).unwrap();
    zip.start_file("resources/vehicle.ssv", options).unwrap();
    zip.write_all(SSV.as_bytes()).unwrap();
    zip.finish().unwrap();
}

#[test]
fn a_directory_and_its_archive_read_as_the_same_system() {
    let (_tmp, dir) = scratch("both");
    write_package(&dir, SSD);
    let archive = dir.with_extension("ssp");
    write_archive(&archive, SSD);
    let from_dir = SystemStructure::read(&dir).unwrap();
    let mut from_zip = SystemStructure::read(&archive).unwrap();
    from_zip.package = from_dir.package.clone();
    assert_eq!(from_dir, from_zip);

    let s = from_dir;
    assert_eq!(s.name, "vehicle_on_track");
    assert_eq!(s.default_experiment.start_time, Some(0.0));
    assert_eq!(s.default_experiment.stop_time, Some(1.4));
    assert_eq!(s.connectors.len(), 1);
    assert_eq!(s.connectors[0].unit.as_deref(), Some("m/s"));
    let names: Vec<&str> = s.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["vehicle", "track"]);
    let vehicle = s.component("vehicle").unwrap();
    assert_eq!(vehicle.source, "resources/CRH3Vehicle.fmu");
    assert_eq!(vehicle.connectors.len(), 3);
    assert_eq!(vehicle.connectors[1].name, "wheelset1.Fz");
    assert_eq!(vehicle.connectors[1].kind, ConnectorKind::Input);
    assert_eq!(vehicle.connectors[1].value_type, Some(ValueType::Real));
    assert_eq!(vehicle.connectors[1].unit.as_deref(), Some("N"));
    assert_eq!(vehicle.connectors[2].value_type, Some(ValueType::Boolean));
    // The vendor annotation's look-alike connector is not one.
    let track = s.component("track").unwrap();
    assert_eq!(track.connectors.len(), 3, "{:?}", track.connectors);
    assert_eq!(track.connectors[2].value_type, Some(ValueType::String));

    assert_eq!(s.connections.len(), 3);
    assert_eq!(s.connections[0].transformation, None);
    assert_eq!(s.connections[1].transformation, Some(LinearTransformation { factor: -1.0, offset: 2.5 }));
    assert_eq!(s.connections[2].start_element, None);
    assert_eq!(s.connections[2].end_element.as_deref(), Some("vehicle"));
}

#[test]
fn parameter_bindings_reach_their_components_in_order_with_prefixes() {
    let (_tmp, dir) = scratch("params");
    write_package(&dir, SSD);
    let s = SystemStructure::read(&dir).unwrap();
    let vehicle = s.parameters_of("vehicle");
    let pairs: Vec<(&str, &Value)> = vehicle.iter().map(|p| (p.name.as_str(), &p.value)).collect();
    assert_eq!(
        pairs,
        [
            ("speed", &Value::Real(83.33, Some("m/s".into()))),
            ("levelling", &Value::Boolean(false)),
            ("carbody.mass", &Value::Real(4.0e4, Some("kg".into()))),
            ("secondary.yaw_damper_curve", &Value::Integer(1)),
            ("initial.carbody.z", &Value::Real(0.01, None)),
        ]
    );
    let track = s.parameters_of("track");
    assert_eq!(track.len(), 1);
    assert_eq!(track[0].name, "variant");
    assert_eq!(track[0].value, Value::Integer(3));
}

#[test]
fn what_cannot_be_run_is_refused_by_name() {
    let cases = [
        (
            SSD.replace(r#"<ssd:Component name="track" source="resources/SlabTrack.fmu">"#, r#"<ssd:Component name="track" source="resources/SlabTrack.fmu"><ssd:Elements><ssd:System name="inner"/></ssd:Elements>"#),
            "system \"inner\" inside component \"track\"",
        ),
        (SSD.replace(r#"factor="-1.0""#, r#"factor="minus one""#), "factor = \"minus one\" is not a number"),
        (SSD.replace(r#"kind="parameter"><ssc:Boolean/>"#, r#"kind="sideways"><ssc:Boolean/>"#), "connector kind \"sideways\""),
        (SSD.replace(r#"<ssv:Integer value="3"/>"#, r#"<ssv:Integer value="3.5"/>"#), "value = \"3.5\" is not an integer"),
        (
            SSD.replace(r#"source="resources/SlabTrack.fmu">"#, r#"source="resources/track.jar" type="application/java-archive">"#),
            "only FMUs",
        ),
        (SSD.replace("resources/vehicle.ssv", "resources/missing.ssv"), "missing.ssv: not in the package"),
        (SSD.replace(r#"startConnector="speed_in" "#, ""), "without the required attribute startConnector"),
    ];
    for (i, (ssd, expected)) in cases.iter().enumerate() {
        let (_tmp, dir) = scratch(&format!("bad{i}"));
        let archive = dir.with_extension("ssp");
        write_archive(&archive, ssd);
        let e = SystemStructure::read(&archive).unwrap_err().to_string();
        assert!(e.contains(expected), "case {i}: {e}");
        assert!(e.contains(".ssp!"), "case {i} names the package member: {e}");
    }
    let (_tmp, missing) = scratch("empty");
    let e = SystemStructure::read(&missing).unwrap_err().to_string();
    assert!(e.contains("SystemStructure.ssd") && e.contains("unreadable"), "{e}");
    let not_zip = missing.join("resources/vehicle.ssp");
    std::fs::write(&not_zip, "plain text").unwrap();
    let e = SystemStructure::read(&not_zip).unwrap_err().to_string();
    assert!(e.contains("not a zip archive"), "{e}");
}

#[test]
fn inspect_lists_components_parameters_and_connections() {
    let (_tmp, dir) = scratch("inspect");
    write_package(&dir, SSD);
    let text = master::inspect::system(&SystemStructure::read(&dir).unwrap());
    for expected in [
        "system \"vehicle_on_track\"",
        "default experiment: start 0 s, stop 1.4 s",
        "component vehicle ← resources/CRH3Vehicle.fmu",
        "  input wheelset1.Fz [N]",
        "  parameter carbody.mass = 40000 [kg]",
        "  parameter initial.carbody.z = 0.01",
        "  parameter levelling = false",
        "3 connections:",
        "  track.wheelset1.Fz → vehicle.wheelset1.Fz (× -1 + 2.5)",
        "  <system>.speed_in → vehicle.speed",
    ] {
        assert!(text.contains(expected), "{expected:?} missing from:\n{text}");
    }
}

/// A vehicle inside subsystem `train`, the track beside it: the wheelset's height leaves the train through its
/// connector `z` (× 2 + 1) and reaches the track × 3 − 4; the wheel force goes back in through `Fz` and out of the
/// top system through `F_out`.
const NESTED: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="nested">
  <ssd:System name="top">
    <ssd:Connectors>
      <ssd:Connector name="F_out" kind="output"><ssc:Real unit="kN"/></ssd:Connector>
    </ssd:Connectors>
    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="top"><ssv:Parameters>
        <ssv:Parameter name="train.vehicle.speed"><ssv:Real value="83.33" unit="m/s"/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet>
    </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:System name="train">
        <ssd:Connectors>
          <ssd:Connector name="z" kind="output"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="Fz" kind="input"><ssc:Real unit="N"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="train"><ssv:Parameters>
            <ssv:Parameter name="vehicle.levelling"><ssv:Boolean value="false"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
        <ssd:Elements>
          <ssd:Component name="vehicle" source="resources/CRH3Vehicle.fmu"/>
        </ssd:Elements>
        <ssd:Connections>
          <ssd:Connection startElement="vehicle" startConnector="wheelset1.z" endConnector="z">
            <ssc:LinearTransformation factor="2" offset="1"/>
          </ssd:Connection>
          <ssd:Connection startConnector="Fz" endElement="vehicle" endConnector="wheelset1.Fz"/>
        </ssd:Connections>
      </ssd:System>
      <ssd:Component name="track" source="resources/SlabTrack.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="train" startConnector="z" endElement="track" endConnector="wheelset1.z">
        <ssc:LinearTransformation factor="3" offset="-4"/>
      </ssd:Connection>
      <ssd:Connection startElement="track" startConnector="wheelset1.Fz" endElement="train" endConnector="Fz"/>
      <ssd:Connection startElement="track" startConnector="wheelset1.Fz" endConnector="F_out">
        <ssc:LinearTransformation factor="0.001"/>
      </ssd:Connection>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"#;

#[test]
fn a_nested_system_is_flattened_with_its_connections_traced_and_transformations_composed() {
    let (_tmp, dir) = scratch("nested");
    write_package(&dir, NESTED);
    let s = SystemStructure::read(&dir).unwrap();
    let names: Vec<&str> = s.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["train.vehicle", "track"]);
    assert_eq!(s.subsystems, ["train"]);
    let route = |c: &master::ssp::Connection| {
        format!(
            "{}.{} → {}.{}",
            c.start_element.as_deref().unwrap_or("<top>"),
            c.start_connector,
            c.end_element.as_deref().unwrap_or("<top>"),
            c.end_connector
        )
    };
    let routes: Vec<String> = s.connections.iter().map(route).collect();
    assert_eq!(
        routes,
        [
            "train.vehicle.wheelset1.z → track.wheelset1.z",
            "track.wheelset1.Fz → <top>.F_out",
            "track.wheelset1.Fz → train.vehicle.wheelset1.Fz"
        ],
        "in the order of their last connections, the top system's first"
    );
    // 3·(2x + 1) − 4 = 6x − 1.
    assert_eq!(s.connections[0].transformation, Some(LinearTransformation { factor: 6.0, offset: -1.0 }));
    assert_eq!(s.connections[1].transformation, Some(LinearTransformation { factor: 0.001, offset: 0.0 }));
    assert_eq!(s.connections[2].transformation, None);
    let outputs: Vec<&str> = s.system_outputs().map(|(k, _)| k.name.as_str()).collect();
    assert_eq!(outputs, ["F_out"]);
    let vehicle: Vec<(String, Value)> =
        s.parameters_of("train.vehicle").into_iter().map(|p| (p.name, p.value)).collect();
    assert_eq!(
        vehicle,
        [
            ("speed".to_string(), Value::Real(83.33, Some("m/s".into()))),
            ("levelling".to_string(), Value::Boolean(false))
        ]
    );
    let text = master::inspect::system(&s);
    assert!(text.contains("subsystems, flattened") && text.contains("system connector: output F_out [kN]"), "{text}");
}

#[test]
fn a_subsystem_connector_fed_by_nothing_leaves_its_inputs_unconnected() {
    let (_tmp, dir) = scratch("dangling");
    let ssd = NESTED.replace(
        r#"<ssd:Connection startElement="track" startConnector="wheelset1.Fz" endElement="train" endConnector="Fz"/>"#,
        "",
    );
    write_package(&dir, &ssd);
    let s = SystemStructure::read(&dir).unwrap();
    assert_eq!(s.connections.len(), 2);
    assert!(s.connections.iter().all(|c| c.end_connector != "wheelset1.Fz"), "{:?}", s.connections);
}

#[test]
fn broken_nested_wiring_is_refused_by_name() {
    let outer_fz =
        r#"<ssd:Connection startElement="track" startConnector="wheelset1.Fz" endElement="train" endConnector="Fz"/>"#;
    let inner_z = r#"<ssd:Connection startElement="vehicle" startConnector="wheelset1.z" endConnector="z">"#;
    let cases = [
        (
            NESTED.replace(outer_fz, &format!("{outer_fz}{}", outer_fz.replace("wheelset1.Fz", "wheelset2.Fz"))),
            "connector \"Fz\" of subsystem \"train\" is fed by 2 connections (from track.wheelset1.Fz, track.wheelset2.Fz)",
        ),
        (
            NESTED.replace(r#"endElement="train" endConnector="Fz""#, r#"endElement="bogie" endConnector="Fz""#),
            "no element \"bogie\"",
        ),
        (
            NESTED.replace(r#"endElement="train" endConnector="Fz""#, r#"endElement="train" endConnector="Fy""#),
            "system \"train\" declares no connector \"Fy\"",
        ),
        (
            // train.Fz ← train.z (outside) and train.z ← train.Fz (inside): a loop with no component in it.
            NESTED
                .replace(
                    outer_fz,
                    r#"<ssd:Connection startElement="train" startConnector="z" endElement="train" endConnector="Fz"/>"#,
                )
                .replace(inner_z, r#"<ssd:Connection startConnector="Fz" endConnector="z">"#),
            "run in a loop",
        ),
        (
            NESTED.replace(r#"<ssd:Component name="track""#, r#"<ssd:Component name="train""#),
            "two elements named \"train\"",
        ),
    ];
    for (i, (ssd, expected)) in cases.iter().enumerate() {
        let (_tmp, dir) = scratch(&format!("nested-bad{i}"));
        write_package(&dir, ssd);
        let e = SystemStructure::read(&dir).unwrap_err().to_string();
        assert!(e.contains(expected), "case {i}: {e}");
    }
}
