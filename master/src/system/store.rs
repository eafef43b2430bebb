//! The master's value store of one component's side (its outputs, or its inputs): the value references of each FMI
//! base type with their values, read from and written to the FMU in one call per type.

use crate::description::VariableInfo;
use crate::slave::{CallFailure, Slave};

/// The base type of a linked or recorded variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

pub(super) fn kind_of(v: &VariableInfo) -> Option<Kind> {
    match v.base_type.as_str() {
        "Real" => Some(Kind::Real),
        "Integer" | "Enumeration" => Some(Kind::Integer),
        "Boolean" => Some(Kind::Boolean),
        "String" => Some(Kind::String),
        _ => None,
    }
}

/// Values of one type with their value references.
#[derive(Debug, Default, Clone)]
pub(super) struct Store {
    pub(super) real: (Vec<u32>, Vec<f64>),
    pub(super) integer: (Vec<u32>, Vec<i32>),
    pub(super) boolean: (Vec<u32>, Vec<bool>),
    pub(super) string: (Vec<u32>, Vec<String>),
}

impl Store {
    /// Add `v` (once) and return its kind and index.
    pub(super) fn slot(&mut self, v: &VariableInfo, kind: Kind) -> (Kind, usize) {
        let vr = v.value_reference;
        let index = match kind {
            Kind::Real => push_unique(&mut self.real, vr, 0.0),
            Kind::Integer => push_unique(&mut self.integer, vr, 0),
            Kind::Boolean => push_unique(&mut self.boolean, vr, false),
            Kind::String => match self.string.0.iter().position(|&v| v == vr) {
                Some(i) => i,
                None => {
                    self.string.0.push(vr);
                    self.string.1.push(String::new());
                    self.string.0.len() - 1
                }
            },
        };
        (kind, index)
    }

    pub(super) fn read(&mut self, slave: &mut dyn Slave) -> Result<(), CallFailure> {
        if !self.real.0.is_empty() {
            slave.get_reals(&self.real.0, &mut self.real.1)?;
        }
        if !self.integer.0.is_empty() {
            slave.get_integers(&self.integer.0, &mut self.integer.1)?;
        }
        if !self.boolean.0.is_empty() {
            slave.get_booleans(&self.boolean.0, &mut self.boolean.1)?;
        }
        if !self.string.0.is_empty() {
            slave.get_strings(&self.string.0, &mut self.string.1)?;
        }
        Ok(())
    }

    pub(super) fn write(&self, slave: &mut dyn Slave) -> Result<(), CallFailure> {
        if !self.real.0.is_empty() {
            slave.set_reals(&self.real.0, &self.real.1)?;
        }
        if !self.integer.0.is_empty() {
            slave.set_integers(&self.integer.0, &self.integer.1)?;
        }
        if !self.boolean.0.is_empty() {
            slave.set_booleans(&self.boolean.0, &self.boolean.1)?;
        }
        if !self.string.0.is_empty() {
            slave.set_strings(&self.string.0, &self.string.1)?;
        }
        Ok(())
    }

    pub(super) fn value(&self, (kind, i): (Kind, usize)) -> f64 {
        match kind {
            Kind::Real => self.real.1[i],
            Kind::Integer => f64::from(self.integer.1[i]),
            Kind::Boolean => f64::from(u8::from(self.boolean.1[i])),
            Kind::String => f64::NAN,
        }
    }

    /// The value of `slot` as the CSV writes it.
    pub(super) fn text(&self, (kind, i): (Kind, usize)) -> String {
        match kind {
            Kind::String => self.string.1[i].clone(),
            other => crate::recorder::number(self.value((other, i))),
        }
    }
}

pub(super) fn push_unique<T: Copy>(list: &mut (Vec<u32>, Vec<T>), vr: u32, zero: T) -> usize {
    match list.0.iter().position(|&v| v == vr) {
        Some(i) => i,
        None => {
            list.0.push(vr);
            list.1.push(zero);
            list.0.len() - 1
        }
    }
}
