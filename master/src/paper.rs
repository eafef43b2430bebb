//! The paper's coupled run as the main job: the CRH3 vehicle (component `vehicle`) over the slab track (component
//! `track`) from a system `cargo xtask dist` writes (`dist/systems/*.ssp`), recording the signals of the paper's
//! time-history figures and drawing them.
//!
//! The figures (Gao et al. 2020, §3.3) and the variables behind them:
//! - Figure 10, vertical wheel–rail force of the first wheelset: `track.wheelset1.left.Fz`, `.right.Fz` (the force
//!   averaged over the macro step, kN);
//! - Figure 12, vertical acceleration of the track slab at Position A (the slab end above the foundation-plate end
//!   over the heave): `track.positionA.az_step` (velocity change over the macro step ÷ h), drawn as its mean over
//!   the last [`SLAB_ACCELERATION_WINDOW`] (m/s²);
//! - Figure 13, plate–subgrade contact pressure at Position B (the largest over the contact-loss zone in each step):
//!   `track.positionB.pressure` (elastic) and `.pressure_damped` (dashpot included), kPa;
//! - Figure 14, vertical displacement of the slab at Position A: `track.positionA.z` (from the undeformed mesh, the
//!   heave's lift included) and `.z_running` (relative to the start of running), mm;
//! - Figure 15, vertical acceleration of the car body: `vehicle.carbody.az_centre`, `.az_front`, `.az_rear` (m/s²).
//!
//! The time axis is the run's: t = 0 is the start of settling, wheelset 1 reaches the heave crest at
//! (crest − x0)/V (`xtask/src/systems.rs`); the paper's time axis has another origin.

use crate::error::MasterError;
use crate::plot::{Drawn, Figure, Series, Table};
use crate::ssp::SystemStructure;
use std::path::Path;

/// The system the main job runs: Model-C, 5 m / 10 mm heave, 300 km/h, coarse mesh, 0.4 s settling + 1 s running.
pub const DEFAULT_SYSTEM: &str = "dist/systems/model_c_coarse.ssp";

/// Window of the box filter on the slab acceleration [s]. The paper does not say how its accelerations were sampled
/// or filtered; unfiltered, the contacts' clapping at the fine step dominates (docs/paper-run/), the 5 ms mean is what
/// a box-filtered accelerometer would read (the CSV keeps the unfiltered values).
pub const SLAB_ACCELERATION_WINDOW: f64 = 5e-3;

/// The paper's time-history figures (module documentation).
pub const FIGURES: [Figure; 5] = [
    Figure {
        stem: "wheel_force",
        title: "Vertical wheel-rail force, first wheelset (paper Fig. 10)",
        quantity: "vertical force",
        display_unit: "kN",
        unit: "N",
        scale: 1e-3,
        series: &[
            Series { column: "track.wheelset1.left.Fz", label: "left wheel", window: 0.0 },
            Series { column: "track.wheelset1.right.Fz", label: "right wheel", window: 0.0 },
        ],
    },
    Figure {
        stem: "slab_acceleration",
        title: "Vertical acceleration of the track slab at Position A (paper Fig. 12)",
        quantity: "acceleration",
        display_unit: "m/s²",
        unit: "m/s2",
        scale: 1.0,
        series: &[Series {
            column: "track.positionA.az_step",
            label: "mean over 5 ms (box filter)",
            window: SLAB_ACCELERATION_WINDOW,
        }],
    },
    Figure {
        stem: "plate_pressure",
        title: "Plate-subgrade contact pressure at Position B (paper Fig. 13)",
        quantity: "pressure",
        display_unit: "kPa",
        unit: "Pa",
        scale: 1e-3,
        series: &[
            Series {
                column: "track.positionB.pressure",
                label: "elastic, largest over the contact-loss zone",
                window: 0.0,
            },
            Series { column: "track.positionB.pressure_damped", label: "with the dashpot term", window: 0.0 },
        ],
    },
    Figure {
        stem: "slab_displacement",
        title: "Vertical displacement of the track slab at Position A (paper Fig. 14)",
        quantity: "displacement",
        display_unit: "mm",
        unit: "m",
        scale: 1e3,
        series: &[
            Series { column: "track.positionA.z", label: "from the undeformed track (heave included)", window: 0.0 },
            Series { column: "track.positionA.z_running", label: "relative to the start of running", window: 0.0 },
        ],
    },
    Figure {
        stem: "carbody_acceleration",
        title: "Vertical acceleration of the car body (paper Fig. 15)",
        quantity: "acceleration",
        display_unit: "m/s²",
        unit: "m/s2",
        scale: 1.0,
        series: &[
            Series { column: "vehicle.carbody.az_centre", label: "centre of gravity", window: 0.0 },
            Series { column: "vehicle.carbody.az_front", label: "above bogie 1", window: 0.0 },
            Series { column: "vehicle.carbody.az_rear", label: "above bogie 2", window: 0.0 },
        ],
    },
];

/// What the main job records beside the figures' columns: every wheel's vertical and lateral force and contact flag,
/// the probes' locations and the deepest-gap pressure, the plate stress at the crest, the track's energy account and
/// the first wheelset's position.
fn extra_columns() -> Vec<String> {
    let mut names = Vec::new();
    for k in 1..=4 {
        for side in ["left", "right"] {
            for q in ["Fz", "Fy", "in_contact"] {
                names.push(format!("track.wheelset{k}.{side}.{q}"));
            }
        }
    }
    for n in [
        "positionA.az",
        "positionB.x",
        "positionB.time",
        "positionB.deepest_pressure",
        "plate.stress_crest",
        "energy.kinetic",
        "energy.stored",
        "energy.external_work",
        "energy.dissipated",
    ] {
        names.push(format!("track.{n}"));
    }
    names.extend(["vehicle.wheelset1.x", "vehicle.wheelset1.z", "vehicle.carbody.z"].map(String::from));
    names
}

/// The columns the main job records for `structure`: the figures' and [`extra_columns`], each once, those the
/// system's components do not have left out (a system with another track or vehicle records what it has).
pub fn record_list(structure: &SystemStructure) -> Result<Vec<String>, MasterError> {
    let descriptions = crate::system::descriptions(structure)?;
    let exists = |name: &str| {
        crate::system::split_component(&descriptions, name)
            .is_some_and(|(c, variable)| descriptions[c].1.variable(variable).is_some())
    };
    let mut names: Vec<String> = Vec::new();
    let wanted = FIGURES.iter().flat_map(|f| f.series.iter().map(|s| s.column.to_string())).chain(extra_columns());
    for n in wanted {
        if exists(&n) && !names.contains(&n) {
            names.push(n);
        }
    }
    Ok(names)
}

/// Draw every figure of [`FIGURES`] the CSV at `csv` has columns for into `dir`; returns each drawn figure with
/// what was written.
pub fn draw_figures(csv: &Path, dir: &Path) -> Result<Vec<(&'static Figure, Drawn)>, MasterError> {
    let table = Table::read(csv)?;
    let mut drawn = Vec::new();
    for f in &FIGURES {
        if let Some(d) = crate::plot::draw(f, &table, dir)? {
            drawn.push((f, d));
        }
    }
    Ok(drawn)
}

/// The figures as people read them: per figure its files, per line its largest and smallest value with their times.
pub fn describe(drawn: &[(&'static Figure, Drawn)]) -> String {
    let mut out = String::new();
    for (f, d) in drawn {
        let unit = f.display_unit;
        out += &format!("{}\n  {}\n  {}\n", f.title, d.files[0].display(), d.files[1].display());
        for e in &d.extremes {
            out += &format!(
                "  {}: max {:.4} {unit} at {:.4} s, min {:.4} {unit} at {:.4} s\n",
                e.label, e.max.0, e.max.1, e.min.0, e.min.1
            );
        }
    }
    out
}
