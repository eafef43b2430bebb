//! Creepages from wheelset and rail kinematics (paper Eq. 6, with the lateral, yaw and spin terms written out).
//!
//! Track frame x forward, y left, z up; wheel side s = +1 (left) or −1 (right). The wheelset spins at Ω about its axle,
//! which is yawed by ψ, so its angular velocity is ω = (φ̇ − Ωψ, Ω, ψ̇) (small angles). The contact point sits at
//! r_c = (0, y_c, −r) from the wheelset centre (y_c its lateral offset, ≈ s·b0; r the rolling radius there). The wheel
//! material velocity there is v_w = (V, ẏ, ż) + ω × r_c, the rail's v_r = (0, v_ry, v_rz), and with the contact normal
//! n = (0, −s·sin δ, cos δ) (δ the contact angle, positive towards the flange) and the in-plane lateral direction
//! t = (0, cos δ, s·sin δ):
//!
//! ξx = (v_w − v_r)_x / V,  ξy = (v_w − v_r)·t / V,  ξsp = ω·n / V = (ψ̇·cos δ − s·Ω·sin δ) / V.
//!
//! For a centred, unyawed wheelset rolling freely (Ω = V/r) all three vanish; the classical linear forms
//! ξx = (V − Ωr − y_c·ψ̇)/V and ξy = (ẏ + r·φ̇)/(V) − ψ (for δ = 0) follow.

use crate::error::WheelRailError;

/// Which wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Side {
    /// Left wheel (+y).
    Left,
    /// Right wheel (−y).
    Right,
}

impl Side {
    /// +1 for left, −1 for right.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
}

/// Wheelset motion relative to the undeformed track.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct WheelsetMotion {
    /// Running speed V [m/s] (≥ 0; creepages are relative to max(V, [`CREEP_REFERENCE_SPEED`])).
    pub speed: f64,
    /// Rolling angular velocity Ω about the axle [rad/s].
    pub spin: f64,
    /// Lateral velocity ẏ [m/s].
    pub lateral_rate: f64,
    /// Vertical velocity ż [m/s].
    pub vertical_rate: f64,
    /// Roll rate φ̇ [rad/s].
    pub roll_rate: f64,
    /// Yaw angle ψ [rad].
    pub yaw: f64,
    /// Yaw rate ψ̇ [rad/s].
    pub yaw_rate: f64,
}

/// Where one wheel touches its rail.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactPoint {
    /// Which wheel.
    pub side: Side,
    /// Lateral offset of the contact point from the wheelset centre [m] (≈ ±b0).
    pub lateral_offset: f64,
    /// Rolling radius at the contact point [m].
    pub rolling_radius: f64,
    /// Contact angle δ [rad], positive towards the flange.
    pub contact_angle: f64,
}

/// Creepages ξx, ξy [1] and spin ξsp [1/m] in the contact plane.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Creepages {
    /// Longitudinal.
    pub longitudinal: f64,
    /// Lateral, in the contact plane.
    pub lateral: f64,
    /// Spin.
    pub spin: f64,
}

/// The speed below which creepages are taken relative to this speed instead of the running speed [m/s]: the
/// slip velocities divided by max(V, 0.1 m/s). Rolling-contact theory (Kalker) needs V ≫ the slip velocities and
/// says nothing at standstill; the floor keeps a standing or crawling wheelset finite (zero slip gives zero creep
/// forces, as at rest), so that a host that starts its inputs at zero (FMPy's SSP runner sets every connector to 0
/// before the first step) gets a step instead of an error. An engineering choice, no source; above it nothing
/// changes.
pub const CREEP_REFERENCE_SPEED: f64 = 0.1;

/// The creepages of one contact; `rail_velocity` is the rail's (lateral, vertical) velocity at the contact [m/s].
/// The slip velocities are divided by max(V, [`CREEP_REFERENCE_SPEED`]).
#[inline]
pub fn creepages(m: &WheelsetMotion, c: &ContactPoint, rail_velocity: (f64, f64)) -> Result<Creepages, WheelRailError> {
    creepages_at(m, c, rail_velocity, c.contact_angle.sin_cos())
}

/// [`creepages`] with the contact angle's (sin δ, cos δ) given, for a caller that needs them too.
#[inline]
pub fn creepages_at(
    m: &WheelsetMotion,
    c: &ContactPoint,
    rail_velocity: (f64, f64),
    (sin_d, cos_d): (f64, f64),
) -> Result<Creepages, WheelRailError> {
    if !(m.speed.is_finite() && m.speed >= 0.0) {
        return Err(WheelRailError::InvalidParameter {
            name: "running speed for creepages [m/s]",
            value: m.speed,
            range: "finite and ≥ 0 (the wheelset runs forwards)",
        });
    }
    let reference = m.speed.max(CREEP_REFERENCE_SPEED);
    let s = c.side.sign();
    let (yc, r) = (c.lateral_offset, c.rolling_radius);
    let wx = m.roll_rate - m.spin * m.yaw;
    let (wy, wz) = (m.spin, m.yaw_rate);
    // ω × r_c with r_c = (0, yc, −r)
    let cross = (wy * (-r) - wz * yc, -wx * (-r), wx * yc);
    let rel =
        (m.speed + cross.0, m.lateral_rate + cross.1 - rail_velocity.0, m.vertical_rate + cross.2 - rail_velocity.1);
    Ok(Creepages {
        longitudinal: rel.0 / reference,
        lateral: (rel.1 * cos_d + rel.2 * s * sin_d) / reference,
        spin: (wz * cos_d - s * wy * sin_d) / reference,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(side: Side, delta: f64) -> ContactPoint {
        ContactPoint { side, lateral_offset: side.sign() * 0.7465, rolling_radius: 0.46, contact_angle: delta }
    }

    #[test]
    fn free_rolling_on_a_cone_free_tread_gives_no_creep() {
        let m = WheelsetMotion { speed: 83.33, spin: 83.33 / 0.46, ..Default::default() };
        let c = creepages(&m, &point(Side::Left, 0.0), (0.0, 0.0)).unwrap();
        assert!(c.longitudinal.abs() < 1e-15 && c.lateral.abs() < 1e-15 && c.spin.abs() < 1e-15);
    }

    #[test]
    fn yaw_and_contact_angle_give_the_classical_terms() {
        let v = 83.33;
        let m = WheelsetMotion { speed: v, spin: v / 0.46, yaw: 1e-3, yaw_rate: 0.01, ..Default::default() };
        let c = creepages(&m, &point(Side::Left, 0.0), (0.0, 0.0)).unwrap();
        assert!((c.lateral + 1e-3).abs() < 1e-12, "ξy = −ψ: {}", c.lateral);
        assert!((c.longitudinal + 0.7465 * 0.01 / v).abs() < 1e-12, "ξx = −b0ψ̇/V");
        let m = WheelsetMotion { speed: v, spin: v / 0.46, ..Default::default() };
        let d = 0.05;
        let left = creepages(&m, &point(Side::Left, d), (0.0, 0.0)).unwrap();
        let right = creepages(&m, &point(Side::Right, d), (0.0, 0.0)).unwrap();
        assert!((left.spin + (v / 0.46) * d.sin() / v).abs() < 1e-12, "ξsp = −Ω sin δ / V on the left");
        assert!((left.spin + right.spin).abs() < 1e-12, "opposite on the right");
    }

    #[test]
    fn a_rail_moving_with_the_wheel_removes_the_lateral_creep() {
        let m = WheelsetMotion { speed: 50.0, spin: 50.0 / 0.46, lateral_rate: 0.2, ..Default::default() };
        let c = creepages(&m, &point(Side::Right, 0.0), (0.2, 0.0)).unwrap();
        assert!(c.lateral.abs() < 1e-15);
    }

    #[test]
    fn below_the_reference_speed_the_slip_velocities_are_divided_by_it() {
        // At rest: no slip, no creep (finite, not an error).
        let rest = creepages(&WheelsetMotion::default(), &point(Side::Right, 0.0), (0.0, 0.0)).unwrap();
        assert_eq!((rest.longitudinal, rest.lateral, rest.spin), (0.0, 0.0, 0.0));
        // A crawling wheelset sliding sideways at 1 mm/s: ξy = ẏ / 0.1 m/s at any speed below the floor.
        for speed in [0.0, 0.05, CREEP_REFERENCE_SPEED] {
            let m = WheelsetMotion { speed, spin: speed / 0.46, lateral_rate: 1e-3, ..Default::default() };
            let c = creepages(&m, &point(Side::Left, 0.0), (0.0, 0.0)).unwrap();
            assert!((c.lateral - 1e-3 / CREEP_REFERENCE_SPEED).abs() < 1e-15, "V = {speed}: {}", c.lateral);
        }
        // Above it the running speed, as before.
        let m = WheelsetMotion { speed: 0.2, spin: 0.2 / 0.46, lateral_rate: 1e-3, ..Default::default() };
        assert!((creepages(&m, &point(Side::Left, 0.0), (0.0, 0.0)).unwrap().lateral - 1e-3 / 0.2).abs() < 1e-15);
        // Backwards or not finite: refused, naming the speed.
        for bad in [-1.0, f64::NAN] {
            let m = WheelsetMotion { speed: bad, ..Default::default() };
            let e = creepages(&m, &point(Side::Left, 0.0), (0.0, 0.0)).unwrap_err().to_string();
            assert!(e.contains("running speed"), "{e}");
        }
    }
}
