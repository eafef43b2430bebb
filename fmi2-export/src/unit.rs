//! SI units used by the FMUs of this workspace, with their base-unit exponents for `<UnitDefinitions>`
//! (FMI 2.0 §2.2.2: kg, m, s, A, K, mol, cd, rad).

/// One unit: its name and exponents of kg, m, s and rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Unit name as used in `unit="…"`.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
}

const fn u(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Unit {
    Unit { name, kg, m, s, rad }
}

/// Every unit a variable may name.
pub const UNITS: &[Unit] = &[
    u("1", 0, 0, 0, 0),
    u("s", 0, 0, 1, 0),
    u("m", 0, 1, 0, 0),
    u("kg", 1, 0, 0, 0),
    u("rad", 0, 0, 0, 1),
    u("m/s", 0, 1, -1, 0),
    u("m/s2", 0, 1, -2, 0),
    u("rad/s", 0, 0, -1, 1),
    u("rad/s2", 0, 0, -2, 1),
    u("N", 1, 1, -2, 0),
    u("N.m", 1, 2, -2, 0),
    u("kg.m2", 1, 2, 0, 0),
    u("N/m", 1, 0, -2, 0),
    u("N.s/m", 1, 0, -1, 0),
    u("N.m/rad", 1, 2, -2, -1),
    u("Pa", 1, -1, -2, 0),
    u("N/m3", 1, -2, -2, 0),
    u("N.s/m3", 1, -2, -1, 0),
    u("J", 1, 2, -2, 0),
    u("1/m", 0, -1, 0, 0),
    u("1/s", 0, 0, -1, 0),
    u("kg/m3", 1, -3, 0, 0),
    u("kg/m", 1, -1, 0, 0),
    u("N.m2", 1, 3, -2, 0),
    u("N/m2", 1, -1, -2, 0),
    u("N.s/m2", 1, -1, -1, 0),
];

/// The unit with this name, if defined.
pub fn lookup(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}
