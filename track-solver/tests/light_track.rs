//! The light track's Winkler rails against closed forms and an independent FE beam (`track_solver::light`):
//! under static wheel loads the settled deflections are the beam-on-elastic-foundation superposition
//! w_i = Σ_j P_j·β/(2k)·η(β|x_i − x_j|) (Hetényi 1946), and a fine Hermite-beam model of the same rail on the same
//! foundation, solved statically, gives the same deflections under the wheels. Tolerance 0.5% (issue 19).

use track_solver::beam::BeamOnFoundation;
use track_solver::light::{LightRails, LightTrack, LightWorkspace, WinklerRail};
use track_solver::rail::RailLoad;
use track_solver::statics::solve;
use track_solver::wheels::{Rails, WheelId};

/// The CRH3's wheelset positions along one car (m).
const POSITIONS: [f64; 4] = [60.0, 57.5, 42.625, 40.125];
const LOAD: f64 = 70e3;

/// Settle `track` under LOAD on every wheel of its wheelsets at `positions` (1 s at h = 1e-4 s) and return the
/// deflections, rail 0 then rail 1.
fn settle(track: &LightTrack, positions: &[f64]) -> Vec<f64> {
    let mut state = track.start(0.0);
    let mut work = LightWorkspace::default();
    for _ in 0..10_000 {
        track
            .advance(&mut state, &mut work, positions, 1e-4, |_, f| {
                for (wheelset, &x) in positions.iter().enumerate() {
                    for rail in 0..2 {
                        let load = RailLoad { force: [0.0, 0.0, -LOAD], torque: 0.0 };
                        track.add_load(WheelId { wheelset, rail }, x, &load, f).unwrap();
                    }
                }
            })
            .unwrap();
    }
    assert!((state.time() - 1.0).abs() < 1e-12, "{}", state.time());
    state.displacement().to_vec()
}

#[test]
fn a_single_wheel_load_deflects_the_rail_by_p_beta_over_2k() {
    let rail = WinklerRail::default();
    let track = LightTrack::new(LightRails::Winkler(rail), (0.0, 100.0), 1, 1e-5).unwrap();
    let w = settle(&track, &[50.0]);
    let closed = -LOAD * rail.beta() / (2.0 * rail.stiffness);
    for (r, &wr) in w.iter().enumerate() {
        let error = (wr - closed).abs() / closed.abs();
        println!("rail {r}: {wr:e} m vs Pβ/2k = {closed:e} m ({error:.2e})");
        assert!(error < 5e-3);
    }
}

#[test]
fn four_wheelsets_superpose_as_the_closed_form_and_a_fine_fe_beam() {
    let rail = WinklerRail::default();
    let track = LightTrack::new(LightRails::Winkler(rail), (0.0, 100.0), 4, 1e-5).unwrap();
    let w = settle(&track, &POSITIONS);
    // The FE beam: 100 m of 0.05 m Hermite elements on the lumped foundation, statically.
    let dx = 0.05;
    let beam =
        BeamOnFoundation::new(2000, dx, rail.bending_stiffness, rail.mass_per_length, rail.stiffness, 0.0, false)
            .unwrap();
    let mut f = vec![0.0; 2 * beam.nodes];
    for &x in &POSITIONS {
        beam.add_point_load(x, -LOAD, &mut f);
    }
    let fe = solve(&beam, &f).unwrap();
    for (i, &x) in POSITIONS.iter().enumerate() {
        let closed: f64 = POSITIONS.iter().map(|&xj| -LOAD * rail.influence(x - xj)).sum();
        let beam_w = beam.deflection_at(&fe.displacement, x);
        for rail_index in 0..2 {
            let mine = w[rail_index * 4 + i];
            println!("wheelset {}: {mine:e} m, closed form {closed:e} m, FE beam {beam_w:e} m", i + 1);
            assert!((mine - closed).abs() < 5e-3 * closed.abs());
            assert!((mine - beam_w).abs() < 5e-3 * beam_w.abs());
        }
    }
}

#[test]
fn rigid_rails_have_no_unknowns_and_bad_input_is_named() {
    let track = LightTrack::new(LightRails::Rigid, (0.0, 10.0), 4, 1e-5).unwrap();
    assert_eq!(track.dofs(), 0);
    let mut state = track.start(0.5);
    let mut work = LightWorkspace::default();
    let mut calls = 0;
    let i = track.advance(&mut state, &mut work, &POSITIONS, 1e-4, |_, _| calls += 1).unwrap();
    assert_eq!((i.substeps, calls), (10, 10));
    assert_eq!(state.time(), 0.5 + 1e-4);
    let e = LightTrack::new(LightRails::Rigid, (0.0, -1.0), 4, 1e-5).unwrap_err().to_string();
    assert!(e.contains("light track end") && e.contains("-1"), "{e}");
    let bad = WinklerRail { stiffness: 0.0, ..WinklerRail::default() };
    let e = LightTrack::new(LightRails::Winkler(bad), (0.0, 10.0), 4, 1e-5).unwrap_err().to_string();
    assert!(e.contains("foundation stiffness"), "{e}");
}
