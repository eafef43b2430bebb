//! Are the declared output dependencies true? FMI 2.0 §2.2.8: an output whose value changes when an input is set, with
//! no `fmi2DoStep` between, depends on it directly and must list it in `<Outputs>`; `dependencies=""` promises that
//! it does not. Masters order Gauss–Seidel steps and detect algebraic loops from these lists, and no validator checks
//! them, so [`check_feedthrough`] does: after a step, it perturbs each input alone and compares every output, bit
//! for bit, with its value before.

use super::driver::{Driver, Value};
use crate::{Causality, CoSimulation, Kind, Variable};

/// What [`check_feedthrough`] found.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct FeedthroughReport {
    /// Outputs that moved when an input changed without a step, though they do not declare that input.
    pub undeclared: Vec<String>,
    /// Declared dependencies under which the output did not move (a dependency that is not true either).
    pub not_moving: Vec<String>,
    /// Outputs that did not return to their value when the input was set back.
    pub not_restored: Vec<String>,
}

impl FeedthroughReport {
    /// Whether every declared dependency is exactly what the model does.
    pub fn is_exact(&self) -> bool {
        self.undeclared.is_empty() && self.not_moving.is_empty() && self.not_restored.is_empty()
    }
}

/// A perturbed value of input `v` at `x`, inside its declared range.
fn perturbed(v: &Variable, x: &Value) -> Value {
    match (x, &v.kind) {
        (Value::Real(x), Kind::Real { min, max, .. }) => {
            let d = 0.25 * x.abs().max(1.0);
            if x + d <= max.unwrap_or(f64::INFINITY) {
                Value::Real(x + d)
            } else {
                Value::Real((x - d).max(min.unwrap_or(f64::NEG_INFINITY)))
            }
        }
        (Value::Integer(x), Kind::Integer { max, .. }) => {
            if x.checked_add(1).is_some_and(|y| y <= max.unwrap_or(i32::MAX)) {
                Value::Integer(x + 1)
            } else {
                Value::Integer(x - 1)
            }
        }
        (Value::Boolean(b), _) => Value::Boolean(!b),
        (other, _) => other.clone(),
    }
}

/// Instantiate model `M`, let `prepare` set start values (before initialisation), initialise at t = 0 and take one
/// step of `h`; then, for each Real, Integer and Boolean input in turn, set it to a perturbed value (a quarter of its
/// size, at least 0.25, inside its range; an Integer by one, a Boolean flipped), read every output, and set it back.
pub fn check_feedthrough<M: CoSimulation>(
    prepare: impl FnOnce(&Driver<M>) -> Result<(), String>,
    h: f64,
) -> Result<FeedthroughReport, String> {
    let d = Driver::<M>::instantiate("feedthrough")?;
    prepare(&d)?;
    d.initialise(0.0)?;
    d.step(0.0, h)?;
    let vars = M::variables();
    let readable = |v: &&Variable| !matches!(v.kind, Kind::String { .. });
    let outputs: Vec<&Variable> = vars.iter().filter(|v| v.causality == Causality::Output).filter(readable).collect();
    let inputs: Vec<&Variable> = vars.iter().filter(|v| v.causality == Causality::Input).filter(readable).collect();
    let read_all = || outputs.iter().map(|o| d.get(o.value_reference)).collect::<Result<Vec<_>, _>>();
    let before = read_all()?;
    let mut report = FeedthroughReport::default();
    for input in inputs {
        let x = d.get(input.value_reference)?;
        let y = perturbed(input, &x);
        d.set(input.value_reference, &y)?;
        let after = read_all()?;
        for ((o, a), b) in outputs.iter().zip(&before).zip(&after) {
            let declared = o.dependencies.iter().any(|dep| dep.input == input.value_reference);
            let moved = !a.same(b);
            if moved && !declared {
                report.undeclared.push(format!(
                    "{} moved from {a} to {b} when {} was set from {x} to {y} without a step, but does not declare it",
                    o.name, input.name
                ));
            }
            if declared && !moved {
                report.not_moving.push(format!(
                    "{} declares {} but stayed at {a} when it was set from {x} to {y}",
                    o.name, input.name
                ));
            }
        }
        d.set(input.value_reference, &x)?;
        for ((o, a), b) in outputs.iter().zip(&before).zip(read_all()?) {
            if !a.same(&b) {
                report
                    .not_restored
                    .push(format!("{} is {b}, not {a}, after {} was set back to {x}", o.name, input.name));
            }
        }
    }
    Ok(report)
}
