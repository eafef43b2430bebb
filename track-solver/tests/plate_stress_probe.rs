//! The plate-stress probe at the crest ([`track_solver::track::paper_probes`]): it reads the same element and face
//! as the paper's Figure 8 profile ([`SlabTrack::profiles`]), and the Model-C preload over a 10 mm heave bends the
//! plate at the crest far more than gravity alone does on flat ground.

use track_solver::track::paper_probes::PaperProbes;
use track_solver::track::run::RunControls;
use track_solver::track::variants::Variant;
use track_solver::track::{TrackModel, TrackParameters};
use wheel_rail::heave::CosineHeave;

#[test]
fn the_plate_stress_at_the_crest_is_the_profile_value_there_and_the_heave_bends_the_plate() {
    let p = TrackParameters { length: 2.0 * 11.34, ..Default::default() };
    let crest = 11.34 + 2.8;
    let heave = CosineHeave::new(0.010, 5.0, crest).unwrap();
    let mut stresses = Vec::new();
    for (variant, shape) in [(Variant::NoFrost, None), (Variant::ModelC, Some(&heave))] {
        let shape = shape.map(|h| h as &dyn wheel_rail::heave::HeaveShape);
        let (model, state) = TrackModel::build(&p, variant, shape, 0.0, RunControls::default()).unwrap();
        let track = model.track();
        let probes = PaperProbes::new(track, crest, state.displacement());
        let sigma = probes.plate_stress(track, state.displacement());
        let profile = track.profiles(state.displacement());
        let nearest = (0..profile.plate_x.len())
            .min_by(|&a, &b| (profile.plate_x[a] - crest).abs().total_cmp(&(profile.plate_x[b] - crest).abs()))
            .unwrap();
        assert_eq!(sigma.to_bits(), profile.plate_stress[nearest].to_bits(), "{variant:?}");
        assert!((profile.plate_x[nearest] - crest).abs() < 0.5, "an element over the crest");
        println!("{variant:?}: plate top-surface stress at the crest {sigma:e} Pa");
        stresses.push(sigma);
    }
    assert!(stresses[1].abs() > 1e5 && stresses[1].abs() > 10.0 * stresses[0].abs(), "{stresses:?}");
}
