//! The contact laws of the track's two interfaces, apart from any track: what [`super::forces`] states for the
//! isolation layer and the subgrade, per contact.
//!
//! - Normal penalty of a closed contact (gap g < 0) of stiffness k = k_n·A: force k·g on the upper side's z (−k·g on
//!   the lower side), normal force −k·g, stored energy ½k·g² ([`penalty`]).
//! - Coulomb friction by an elastic predictor and return mapping (Wriggers, *Computational Contact Mechanics*, 2006,
//!   §5.2): trial f_t = f_t,old + k_t·A·Δs with Δs the tangential relative displacement since the last step; if
//!   |f_t| > μ·f_n it is scaled back to the cone; an open contact (f_n ≤ 0) carries none. The dissipation of a step is
//!   the work of the mean force over it less the change of the stored energy |f_t|²/(2k_t A) ([`friction`]).
//! - The history of a contact: (f_t,x, f_t,y, s_x, s_y), [`HISTORY`] values.
//! - Which contacts act ([`ContactMode`]): by their gaps, all closed (the linearised operator), or a status given
//!   by the static solver.

/// History variables per contact.
pub const HISTORY: usize = 4;

/// The return mapping's stick test without a square root: |f_t|² < (1 − 4ε)·fl(cap²) implies fl(√|f_t|²) < cap, since
/// fl(cap²)·(1 − 4ε), rounded, stays below cap²·(1 − 2ε), whose root is below cap·(1 − ε), and the correctly rounded
/// square root adds at most ε/2 of relative error (ε = 2⁻⁵² the machine epsilon). So the fast test only takes
/// contacts that the test on |f_t| itself sticks, and the results are bitwise those of that test; contacts at the
/// cone within a few ulps, and caps whose square is not a normal number (where its rounding is coarser), go to it.
const STICK_MARGIN: f64 = 1.0 - 4.0 * f64::EPSILON;

/// Which contacts act.
#[derive(Debug, Clone, Copy)]
pub enum ContactMode<'a> {
    /// By their gaps (compression only).
    Actual,
    /// Every contact closed (the linearised operator).
    AllClosed,
    /// As given (isolation pairs, then support nodes), bilateral where closed — the static solver's inner problem.
    Frozen(&'a [bool]),
}

impl ContactMode<'_> {
    /// Whether contact `contact` (isolation pairs, then support nodes) at gap `gap` [m] acts.
    #[inline]
    pub fn acts(&self, contact: usize, gap: f64) -> bool {
        match self {
            ContactMode::Actual => gap < 0.0,
            ContactMode::AllClosed => true,
            ContactMode::Frozen(closed) => closed[contact],
        }
    }
}

/// A closed contact's normal penalty.
#[derive(Debug, Clone, Copy)]
pub struct Penalty {
    /// Force on the upper side's z, k·g [N] (the lower side gets its opposite).
    pub force: f64,
    /// The normal (compressive) force −k·g ≥ 0 [N] that caps the friction.
    pub normal: f64,
    /// Stored energy ½k·g² [J].
    pub energy: f64,
}

/// The normal penalty of a closed contact of stiffness `k` [N/m] at gap `g` [m] (g < 0 with the actual status; the
/// static solver's contact modes may hold a contact closed at any gap, and a normal force ≤ 0 then carries no
/// friction).
#[inline]
pub fn penalty(k: f64, g: f64) -> Penalty {
    Penalty { force: k * g, normal: -k * g, energy: 0.5 * k * g * g }
}

/// Return mapping of one contact: `normal` the normal force (≤ 0: open), `s` the tangential relative displacement,
/// `k` the tangential stiffness, `mu` the friction coefficient; updates `h` and returns (force, stored, dissipated).
#[inline]
pub fn friction(h: &mut [f64], normal: f64, s: [f64; 2], k: f64, mu: f64) -> ([f64; 2], f64, f64) {
    let old = [h[0], h[1]];
    let step = [s[0] - h[2], s[1] - h[3]];
    let trial = [old[0] + k * step[0], old[1] + k * step[1]];
    h[2] = s[0];
    h[3] = s[1];
    let force = if normal <= 0.0 {
        [0.0; 2]
    } else {
        let size_squared = trial[0] * trial[0] + trial[1] * trial[1];
        let cap = mu * normal;
        let cap_squared = cap * cap;
        if cap_squared >= f64::MIN_POSITIVE && size_squared < STICK_MARGIN * cap_squared {
            // Sticking, told without the square root (STICK_MARGIN): the test on |f_t| would stick it too.
            trial
        } else {
            let size = size_squared.sqrt();
            if size > cap {
                let scale = cap / size;
                [trial[0] * scale, trial[1] * scale]
            } else {
                trial
            }
        }
    };
    h[0] = force[0];
    h[1] = force[1];
    let compliance = 0.5 / k;
    let energy = |f: [f64; 2]| (f[0] * f[0] + f[1] * f[1]) * compliance;
    // Work of the mean force over the step less the change of the stored energy: the slip work, and the stored
    // energy released when a falling normal force shrinks the cone or the contact opens.
    let work = 0.5 * ((old[0] + force[0]) * step[0] + (old[1] + force[1]) * step[1]);
    (force, energy(force), work - (energy(force) - energy(old)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cone test on |f_t| itself (the return mapping before the fast stick test).
    fn cone_with_root(trial: [f64; 2], cap: f64) -> [f64; 2] {
        let size = (trial[0] * trial[0] + trial[1] * trial[1]).sqrt();
        if size > cap {
            let scale = cap / size;
            [trial[0] * scale, trial[1] * scale]
        } else {
            trial
        }
    }

    /// The fast stick test gives bitwise the forces of the test on |f_t|: on trial forces spread over 2⁻³⁰…2³⁰ times
    /// the cap, and on trial forces within a few ulps of the cone, where the two tests could part.
    #[test]
    fn the_fast_stick_test_is_bitwise_the_cone_test() {
        // A xorshift sequence: reproducible, no dependency.
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (k, mu) = (1e9, 0.5);
        for case in 0..200_000 {
            let normal = 1e4 * (1.0 + next());
            let cap = mu * normal;
            let angle = std::f64::consts::TAU * next();
            let size = if case % 2 == 0 {
                cap * 2f64.powf(60.0 * next() - 30.0)
            } else {
                // Within ±8 ulps of the cap.
                let ulps = (16.0 * next()).floor() - 8.0;
                cap * (1.0 + ulps * f64::EPSILON)
            };
            let trial = [size * angle.cos(), size * angle.sin()];
            // History with zero force and slip: the trial force is k·s.
            let mut h = [0.0; 4];
            let (force, _, _) = friction(&mut h, normal, [trial[0] / k, trial[1] / k], k, mu);
            let expected = cone_with_root([k * (trial[0] / k), k * (trial[1] / k)], cap);
            assert_eq!(force.map(f64::to_bits), expected.map(f64::to_bits), "case {case}: trial {trial:?}, cap {cap}");
        }
    }

    /// The return mapping sticks inside the cone (no dissipation), slides on it with the dissipation of the slip, and
    /// releases an open contact, dissipating what its spring stored.
    #[test]
    fn friction_sticks_slides_and_releases() {
        let mut h = [0.0; 4];
        let (f, stored, d) = friction(&mut h, 100.0, [1e-3, 0.0], 1e4, 0.5);
        assert_eq!((f, d), ([10.0, 0.0], 0.0));
        assert!((stored - 10.0 * 10.0 / 2e4).abs() < 1e-15);
        let (f, _, d) = friction(&mut h, 100.0, [1e-2, 0.0], 1e4, 0.5);
        assert!((f[0] - 50.0).abs() < 1e-12 && f[1] == 0.0, "{f:?}");
        // mean force (10 + 50)/2 over 9e-3 less the stored change (50² − 10²)/2e4
        assert!((d - (30.0 * 9e-3 - (2500.0 - 100.0) / 2e4)).abs() < 1e-12, "{d}");
        let (f, stored, d) = friction(&mut h, -1.0, [1e-2, 0.0], 1e4, 0.5);
        assert_eq!((f, stored), ([0.0; 2], 0.0));
        assert!((d - 2500.0 / 2e4).abs() < 1e-12, "opening releases the stored energy: {d}");
        assert_eq!(h[..2], [0.0, 0.0]);
    }

    /// The penalty's force, normal force and energy of a closed contact; the modes' view of which contacts act.
    #[test]
    fn penalty_and_modes() {
        let p = penalty(2e8, -1e-4);
        assert_eq!((p.force, p.normal), (-2e4, 2e4));
        assert!((p.energy - 0.5 * 2e8 * 1e-8).abs() < 1e-12);
        assert!(ContactMode::Actual.acts(0, -1e-9) && !ContactMode::Actual.acts(0, 0.0));
        assert!(ContactMode::AllClosed.acts(3, 1.0));
        let status = [true, false];
        assert!(ContactMode::Frozen(&status).acts(0, 1.0) && !ContactMode::Frozen(&status).acts(1, -1.0));
    }
}
