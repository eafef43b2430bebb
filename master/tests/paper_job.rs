//! The main job end to end through the binary: `master paper` on the packaged coarse Model-C system (a few steps)
//! writes the CSV with the figures' columns and every figure as SVG and PNG, and says where; a missing system is
//! named with the command that builds it. Needs `cargo xtask dist` (the FMUs and systems under dist/).

use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

#[test]
fn the_paper_job_writes_the_csv_and_every_figure_and_says_where() {
    let system = root().join("dist/systems/model_c_coarse.ssp");
    assert!(system.exists(), "{} is missing: run `cargo xtask dist` first", system.display());
    let tmp = tempfile::Builder::new().prefix("master-paper-job-").tempdir().unwrap();
    let out = tmp.path().join("out"); // not there yet: the job creates it
    let run = Command::new(env!("CARGO_BIN_EXE_master"))
        .args(["paper", system.to_str().unwrap(), "--stop-time", "0.003", "--output", out.to_str().unwrap()])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&run.stderr));
    assert!(stdout.contains("30 steps, 0.003 s simulated"), "{stdout}");
    assert!(stdout.contains(&format!("results in {}", out.display())), "{stdout}");
    for f in &master::paper::FIGURES {
        for ext in ["svg", "png"] {
            let path = out.join(format!("{}.{ext}", f.stem));
            assert!(stdout.contains(&path.display().to_string()), "{} not reported:\n{stdout}", path.display());
            assert!(std::fs::metadata(&path).unwrap().len() > 1000, "{} is empty", path.display());
        }
        assert!(stdout.contains(f.title), "{stdout}");
    }
    let csv = std::fs::read_to_string(out.join("run.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for f in &master::paper::FIGURES {
        for s in f.series {
            assert!(header.contains(&format!("{} [{}]", s.column, f.unit)), "{} missing in {header}", s.column);
        }
    }
    assert!(header.contains("track.wheelset4.right.in_contact [1]"), "{header}");
    assert_eq!(csv.lines().count(), 32, "header, t = 0 and 30 steps");
}

#[test]
fn a_missing_system_is_named_with_the_command_that_writes_it() {
    let run = Command::new(env!("CARGO_BIN_EXE_master")).args(["paper", "no/such/system.ssp"]).output().unwrap();
    assert!(!run.status.success());
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(stderr.contains("no/such/system.ssp") && stderr.contains("cargo xtask dist"), "{stderr}");
}
