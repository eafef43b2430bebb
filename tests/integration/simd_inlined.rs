//! The packaged FMUs' libraries call no AVX or AVX-512 intrinsic out of line.
//!
//! An intrinsic (`core::arch`'s `_mm256_fmadd_pd`, …) is inlined only into code compiled with its target feature. A
//! closure written in a generic function and called from a `#[target_feature]` function is compiled without the
//! feature unless it is inlined first, so each of its vector operations becomes a call (what that cost the vehicle's
//! step: `docs/vehicle-step.md`). Such a call leaves the intrinsic as a function of its own in the library, which is
//! what this test looks for. The crates with hand-written SIMD paths
//! (vehicle, track solver, wheel–rail) are optimised in every profile, so the FMUs of the test build show it too.
//! SSE intrinsics are not checked: dependencies call some out of line in unoptimised builds, and no SIMD path of
//! ours uses them.

use object::{Object, ObjectSymbol};
use std::io::Read;
use system_tests::packaged_fmu;

/// The out-of-line 256- and 512-bit intrinsics in FMU `id`'s Linux library.
fn out_of_line_intrinsics(id: &str) -> Vec<String> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(packaged_fmu(id)).unwrap()).unwrap();
    let mut library = Vec::new();
    archive
        .by_name(&format!("binaries/linux64/{id}.so"))
        .unwrap_or_else(|e| panic!("{id}.fmu has no Linux library: {e}"))
        .read_to_end(&mut library)
        .unwrap();
    let file = object::File::parse(&*library).unwrap_or_else(|e| panic!("{id}'s library is not an object file: {e}"));
    let mut found: Vec<String> = file
        .symbols()
        .chain(file.dynamic_symbols())
        .filter(|s| s.is_definition())
        .filter_map(|s| s.name().ok().map(str::to_owned))
        .filter(|n| n.contains("core_arch") && (n.contains("_mm256_") || n.contains("_mm512_")))
        .collect();
    found.sort();
    found.dedup();
    found
}

#[test]
fn no_fmu_calls_a_vector_intrinsic_out_of_line() {
    for id in ["CRH3Vehicle", "SlabTrack", "LightTrack", "Integrator"] {
        let found = out_of_line_intrinsics(id);
        assert!(
            found.is_empty(),
            "{id}'s library calls {} AVX/AVX-512 intrinsics out of line (a closure on a #[target_feature] path that is \
not #[inline(always)]?): {found:?}",
            found.len()
        );
    }
}
