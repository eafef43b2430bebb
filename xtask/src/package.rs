//! Building and zipping FMUs.

use anyhow::{Context, Result, bail};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One FMU of the workspace: its crate, the library name cargo gives it, and its rendered model description.
pub struct FmuCrate {
    /// Cargo package name.
    pub package: &'static str,
    /// Library file stem cargo writes (`lib<stem>.so`).
    pub lib_stem: &'static str,
    /// modelIdentifier.
    pub model_identifier: &'static str,
    /// Renders modelDescription.xml.
    pub render: fn() -> String,
}

/// Every FMU of the workspace.
pub fn fmus() -> Vec<FmuCrate> {
    vec![
        FmuCrate {
            package: "vehicle-fmu",
            lib_stem: "crh3_vehicle",
            model_identifier: "CRH3Vehicle",
            render: fmi2_export::model_description::render::<crh3_vehicle::fmu::VehicleFmu>,
        },
        FmuCrate {
            package: "track-fmu",
            lib_stem: "slab_track",
            model_identifier: "SlabTrack",
            render: fmi2_export::model_description::render::<slab_track::fmu::SlabTrackFmu>,
        },
        FmuCrate {
            package: "light-track-fmu",
            lib_stem: "light_track",
            model_identifier: "LightTrack",
            render: fmi2_export::model_description::render::<light_track::fmu::LightTrackFmu>,
        },
        FmuCrate {
            package: "integrator-fmu",
            lib_stem: "integrator",
            model_identifier: "Integrator",
            render: fmi2_export::model_description::render::<integrator::fmu::IntegratorFmu>,
        },
    ]
}

/// The workspace root (parent of xtask/).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf).unwrap_or_default()
}

fn description_path(id: &str) -> PathBuf {
    root().join("modelDescription").join(id).join("modelDescription.xml")
}

/// Write or check the committed modelDescription.xml files.
pub fn model_descriptions(check: bool) -> Result<()> {
    for f in fmus() {
        let path = description_path(f.model_identifier);
        let xml = (f.render)();
        if check {
            let committed = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
            if committed != xml {
                bail!("{} is stale: run `cargo xtask model-descriptions`", path.display());
            }
        } else {
            std::fs::create_dir_all(path.parent().unwrap_or(Path::new(".")))?;
            std::fs::write(&path, xml).with_context(|| format!("writing {}", path.display()))?;
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}

/// Build every FMU library in the cargo profile `profile` (unless `build` is false: then the libraries a workspace
/// build left there are taken) and zip it with its model description into dist/.
pub fn dist(profile: &str, build: bool) -> Result<()> {
    model_descriptions(false)?;
    if build {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut command = Command::new(cargo);
        command.current_dir(root()).args(["build", "--profile", profile]);
        for f in fmus() {
            command.args(["-p", f.package]);
        }
        let status = command.status().context("running cargo build")?;
        if !status.success() {
            bail!("cargo build --profile {profile} failed");
        }
    }
    let target = std::env::var("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|_| root().join("target"));
    let dist = root().join("dist");
    std::fs::create_dir_all(&dist)?;
    for f in fmus() {
        let lib = target.join(profile_dir(profile)).join(format!("lib{}.so", f.lib_stem));
        let binary =
            std::fs::read(&lib).with_context(|| format!("reading {} (built in profile {profile}?)", lib.display()))?;
        let fmu = dist.join(format!("{}.fmu", f.model_identifier));
        write_fmu(&fmu, &(f.render)(), f.model_identifier, &binary)?;
        println!("wrote {} ({} kB)", fmu.display(), std::fs::metadata(&fmu)?.len() / 1024);
    }
    // The benchmarks read this and refuse FMUs of an unoptimised build (the test command packages the dev build).
    std::fs::write(dist.join(PROFILE_FILE), format!("{profile}\n"))?;
    crate::systems::write(&dist)
}

/// The file under dist/ naming the cargo profile its FMU libraries were built in.
pub const PROFILE_FILE: &str = "BUILD_PROFILE";

/// Zip an FMU: modelDescription.xml at the root, the library under binaries/linux64/.
fn write_fmu(path: &Path, description: &str, id: &str, binary: &[u8]) -> Result<()> {
    let file = std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(description.as_bytes())?;
    zip.add_directory("binaries/", options)?;
    zip.add_directory("binaries/linux64/", options)?;
    zip.start_file(format!("binaries/linux64/{id}.so"), options.unix_permissions(0o755))?;
    zip.write_all(binary)?;
    zip.add_directory("resources/", options)?;
    zip.finish()?;
    Ok(())
}

/// The folder under the target directory that cargo builds `profile` into: `debug` for the dev and test profiles,
/// `release` for release and bench, the profile's own name for a custom one.
fn profile_dir(profile: &str) -> &str {
    match profile {
        "dev" | "test" => "debug",
        "release" | "bench" => "release",
        custom => custom,
    }
}
