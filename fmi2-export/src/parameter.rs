//! Parameter tables: one table gives each real parameter's FMI name, unit, default, accepted range and source, and
//! [`parameter_table!`](crate::parameter_table) generates from it the model's parameter struct (with its `Default`),
//! the table of [`RealParameter`]s through which the FMU reads, writes and checks each field, and the FMI variables.
//! Every FMU of the workspace describes its parameters this way.
//!
//! Ranges are inclusive and are exactly what the FMU declares as `min` and `max`: a quantity that must be positive has a
//! small positive floor instead of an open bound at zero, which `min` cannot express.

use crate::variable::Variable;

/// One real parameter of the parameter struct `P`.
pub struct RealParameter<P> {
    /// FMI name, e.g. `carbody.mass`.
    pub name: &'static str,
    /// SI unit (FMI unit name).
    pub unit: &'static str,
    /// Default value.
    pub default: f64,
    /// Lower bound (inclusive): the smallest value [`Self::check`] accepts, declared as `min`.
    pub min: f64,
    /// Upper bound (inclusive), declared as `max`.
    pub max: f64,
    /// Meaning and source (the field's doc comment).
    pub doc: &'static str,
    /// Read the field.
    pub get: fn(&P) -> f64,
    /// Write the field.
    pub set: fn(&mut P, f64),
}

// Manual impls: a derive would require `P: Clone`.
impl<P> Clone for RealParameter<P> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P> Copy for RealParameter<P> {}

impl<P> std::fmt::Debug for RealParameter<P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RealParameter")
            .field("name", &self.name)
            .field("unit", &self.unit)
            .field("default", &self.default)
            .field("min", &self.min)
            .field("max", &self.max)
            .finish()
    }
}

/// A parameter value outside its accepted range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("parameter {name} = {value} [{unit}] is invalid: it must be {range}")]
pub struct ParameterError {
    /// Parameter name as in the FMI variable table.
    pub name: String,
    /// The rejected value.
    pub value: f64,
    /// Unit of the value.
    pub unit: &'static str,
    /// The accepted range, in words.
    pub range: String,
}

impl<P> RealParameter<P> {
    /// Check `value` against [`Self::min`, `Self::max`], exactly the range the FMU declares.
    pub fn check(&self, value: f64) -> Result<(), ParameterError> {
        if value.is_finite() && value >= self.min && value <= self.max {
            return Ok(());
        }
        Err(ParameterError {
            name: self.name.to_string(),
            value,
            unit: self.unit,
            range: format!("finite, ≥ {} and ≤ {}", self.min, self.max),
        })
    }

    /// Check and set the field of `p`.
    pub fn apply(&self, p: &mut P, value: f64) -> Result<(), ParameterError> {
        self.check(value)?;
        (self.set)(p, value);
        Ok(())
    }

    /// The FMI variable: a fixed real parameter with the default as start and the range as min/max.
    pub fn variable(&self) -> Variable {
        Variable::real_parameter(self.name, self.unit, self.default, self.min, self.max, self.doc)
    }
}

/// One integer parameter of the parameter struct `P` (a choice or a count); its default is the struct's.
pub struct IntegerParameter<P> {
    /// FMI name.
    pub name: &'static str,
    /// Inclusive range, declared as `min` and `max`.
    pub range: (i32, i32),
    /// Meaning of each value and source.
    pub doc: &'static str,
    /// Read the field.
    pub get: fn(&P) -> i32,
    /// Write the field.
    pub set: fn(&mut P, i32),
}

impl<P> IntegerParameter<P> {
    /// Check `value` against the range.
    pub fn check(&self, value: i32) -> Result<(), ParameterError> {
        if value >= self.range.0 && value <= self.range.1 {
            return Ok(());
        }
        Err(ParameterError {
            name: self.name.to_string(),
            value: f64::from(value),
            unit: "1",
            range: format!("≥ {} and ≤ {}", self.range.0, self.range.1),
        })
    }

    /// Check and set the field of `p`.
    pub fn apply(&self, p: &mut P, value: i32) -> Result<(), ParameterError> {
        self.check(value)?;
        (self.set)(p, value);
        Ok(())
    }

    /// The FMI variable, started at the value in `defaults`.
    pub fn variable(&self, defaults: &P) -> Variable {
        Variable::integer_parameter(self.name, (self.get)(defaults), self.range.0, self.range.1, self.doc)
    }
}

/// Check every real of `p` against `reals` and every integer against `integers`.
pub fn check_every<P>(
    reals: &[RealParameter<P>],
    integers: &[IntegerParameter<P>],
    p: &P,
) -> Result<(), ParameterError> {
    check_all(reals, p)?;
    integers.iter().try_for_each(|s| s.check((s.get)(p)))
}

/// Check every parameter of `p` against `table`.
pub fn check_all<P>(table: &[RealParameter<P>], p: &P) -> Result<(), ParameterError> {
    table.iter().try_for_each(|s| s.check((s.get)(p)))
}

/// Generate a parameter struct, its `Default` and its table of [`RealParameter`]s from one list:
///
/// ```
/// fmi2_export::parameter_table! {
///     /// Parameters of a mass on a spring.
///     pub struct Oscillator;
///     table SPECS;
///     /// Mass [kg] (default 1).
///     mass: "mass" ["kg"] = 1.0, 1e-6, 1e6;
///     /// Stiffness [N/m] (default 100).
///     stiffness: "stiffness" ["N/m"] = 100.0, 0.0, 1e12;
///     extra {
///         /// Whether the spring is on.
///         spring_on: bool = true;
///     }
/// }
/// let p = Oscillator::default();
/// assert_eq!(SPECS[1].name, "stiffness");
/// assert!(SPECS[0].check(0.0).is_err() && p.spring_on);
/// ```
///
/// Each real field is `field: "fmi.name" ["unit"] = default, min, max;` under its doc comment, which becomes the
/// variable's description; `extra` lists the fields that are not real parameters (an integer or Boolean the model
/// describes itself), each with its type and default. The struct derives `Debug`, `Clone`, `PartialEq` and serde's
/// `Serialize`/`Deserialize` (the using crate depends on serde).
#[macro_export]
macro_rules! parameter_table {
    (
        $(#[doc = $sdoc:literal])*
        $vis:vis struct $name:ident;
        table $table:ident;
        $( $(#[doc = $doc:literal])+ $field:ident : $fmi:literal [$unit:literal] = $default:expr, $min:expr, $max:expr; )*
        extra {
            $( $(#[doc = $edoc:literal])+ $efield:ident : $ety:ty = $edefault:expr; )*
        }
    ) => {
        $(#[doc = $sdoc])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        $vis struct $name {
            $( $(#[doc = $doc])+ pub $field: f64, )*
            $( $(#[doc = $edoc])+ pub $efield: $ety, )*
        }

        impl Default for $name {
            fn default() -> Self {
                Self { $( $field: $default, )* $( $efield: $edefault, )* }
            }
        }

        /// Every real parameter, in FMI order.
        $vis const $table: &[$crate::parameter::RealParameter<$name>] = &[
            $( $crate::parameter::RealParameter {
                name: $fmi,
                unit: $unit,
                default: $default,
                min: $min,
                max: $max,
                doc: concat!($($doc),+).trim_ascii(),
                get: |p| p.$field,
                set: |p, v| p.$field = v,
            }, )*
        ];
    };
}

/// Check a table: names unique, defaults inside their ranges, ranges non-empty, docs trimmed and present; returns
/// every problem found.
pub fn check_table<P>(table: &[RealParameter<P>]) -> Vec<String> {
    let mut problems = Vec::new();
    for (i, s) in table.iter().enumerate() {
        if table[..i].iter().any(|o| o.name == s.name) {
            problems.push(format!("{}: name used twice", s.name));
        }
        if !(s.min <= s.default && s.default <= s.max) {
            problems.push(format!("{}: default {} outside [{}, {}]", s.name, s.default, s.min, s.max));
        }
        if s.doc.is_empty() || s.doc != s.doc.trim() {
            problems.push(format!("{}: description empty or not trimmed", s.name));
        }
        if s.check(s.min).is_err() || s.check(s.max).is_err() {
            problems.push(format!("{}: a declared bound is refused", s.name));
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    crate::parameter_table! {
        /// Test parameters.
        pub struct Plate;
        table TABLE;
        /// Depth [m] (default 0.1).
        depth: "plate.depth" ["m"] = 0.1, 0.01, 2.0;
        /// Modulus [Pa] (default 3e10).
        young: "plate.young" ["Pa"] = 3e10, 1.0, 1e12;
        extra {
            /// Label.
            label: i32 = 7;
        }
    }

    #[test]
    fn the_table_checks_applies_and_declares_exactly_its_ranges() {
        let mut p = Plate::default();
        assert_eq!((p.depth, p.young, p.label), (0.1, 3e10, 7));
        assert!(super::check_table(TABLE).is_empty());
        for s in TABLE {
            assert!(s.check(s.min).is_ok() && s.check(s.max).is_ok());
            assert!(s.check(s.min.next_down()).is_err() && s.check(s.max.next_up()).is_err());
        }
        TABLE[0].apply(&mut p, 0.3).unwrap();
        assert_eq!(p.depth, 0.3);
        let e = TABLE[1].apply(&mut p, -1.0).unwrap_err().to_string();
        assert!(e.contains("plate.young") && e.contains("-1") && e.contains("≥ 1"), "{e}");
        assert_eq!(p.young, 3e10, "a refused value is not applied");
        let v = TABLE[0].variable();
        assert_eq!(v.name, "plate.depth");
        assert_eq!(v.description, "Depth [m] (default 0.1).");
        assert!(super::check_all(TABLE, &p).is_ok());
    }
}
