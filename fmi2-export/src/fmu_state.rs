//! FMU state: `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` and the serialized form.
//!
//! A saved state is a heap [`Snapshot`]: the model (cloned), the state-machine state, the time and the experiment, so a
//! run continued from it is bit-identical to the uninterrupted one. Its first field is a tag derived from the GUID, so a
//! state of another FMU (or a dangling pointer that happens to be readable) is refused rather than misread. The
//! serialized form is the tag (8 bytes, little endian) followed by the bincode encoding of the snapshot body.

use crate::{
    instance::{Failure, Instance, enter, reject},
    model::{CoSimulation, Experiment},
    state::{Call, State},
    types::*,
};

/// What a saved state holds besides the tag.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
#[serde(bound = "M: CoSimulation")]
pub struct SnapshotBody<M: CoSimulation> {
    state: State,
    time: f64,
    terminated: bool,
    experiment: Experiment,
    model: M,
}

/// A saved FMU state; `repr(C)` so the tag sits at offset 0 for every model type.
#[repr(C)]
pub struct Snapshot<M: CoSimulation> {
    tag: u64,
    body: SnapshotBody<M>,
}

/// The tag of model `M`'s states: the first 8 bytes of its GUID's UUID.
fn tag_of(guid: &str) -> u64 {
    let hex: String = guid.chars().filter(|c| c.is_ascii_hexdigit()).take(16).collect();
    u64::from_str_radix(&hex, 16).unwrap_or(0x5EED_F00D)
}

fn capture<M: CoSimulation>(inst: &Instance<M>) -> Snapshot<M> {
    Snapshot {
        tag: tag_of(&inst.guid),
        body: SnapshotBody {
            state: inst.state,
            time: inst.time,
            terminated: inst.terminated,
            experiment: inst.experiment,
            model: inst.model.clone(),
        },
    }
}

/// Borrow a snapshot pointer handed back by the master, refusing NULL and foreign states.
///
/// # Safety
/// `s` must be NULL or a pointer this layer returned as an `fmi2FMUstate` and not yet freed.
unsafe fn snapshot_ref<'a, M: CoSimulation>(
    inst: &Instance<M>,
    s: fmi2FMUstate,
) -> Result<&'a mut Snapshot<M>, Failure> {
    if s.is_null() {
        return reject("FMUstate is NULL");
    }
    // SAFETY: the caller guarantees `s` came from this layer; the tag is at offset 0 of every Snapshot (repr(C)).
    let tag = unsafe { *(s as *const u64) };
    if tag != tag_of(&inst.guid) {
        return reject("FMUstate does not belong to this FMU");
    }
    // SAFETY: the tag matches, so `s` is a Snapshot<M> allocated by Box in this layer.
    Ok(unsafe { &mut *(s as *mut Snapshot<M>) })
}

/// `fmi2GetFMUstate`: a new state, or the given one overwritten in place when `*state` is not NULL.
///
/// # Safety
/// `state` must be valid for reading and writing one pointer.
pub unsafe fn get_fmu_state<M: CoSimulation>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetFmuState, |inst| {
            if state.is_null() {
                return reject("FMUstate pointer is NULL");
            }
            let snap = capture(inst);
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                *snapshot_ref(inst, *state)? = snap;
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SetFMUstate`: restores model, time and state-machine state (also out of the error state).
///
/// # Safety
/// `state` must be a live state of this FMU.
pub unsafe fn set_fmu_state<M: CoSimulation>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SetFmuState, |inst| {
            let snap = snapshot_ref(inst, state)?;
            let mut b = snap.body.clone();
            b.model.restore(&inst.model);
            inst.state = b.state;
            inst.time = b.time;
            inst.terminated = b.terminated;
            inst.experiment = b.experiment;
            inst.model = b.model;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2FreeFMUstate`: frees the state and sets `*state` to NULL; a NULL `*state` is ignored.
///
/// # Safety
/// `state` must be valid for reading and writing one pointer.
pub unsafe fn free_fmu_state<M: CoSimulation>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::FreeFmuState, |inst| {
            if state.is_null() {
                return reject("FMUstate pointer is NULL");
            }
            if (*state).is_null() {
                return Ok(FMI2_OK);
            }
            let snap: *mut Snapshot<M> = snapshot_ref(inst, *state)?;
            drop(Box::from_raw(snap));
            *state = std::ptr::null_mut();
            Ok(FMI2_OK)
        })
    }
}

fn encode<M: CoSimulation>(snap: &Snapshot<M>) -> Result<Vec<u8>, Failure> {
    let mut bytes = snap.tag.to_le_bytes().to_vec();
    bincode::serialize_into(&mut bytes, &snap.body).map_err(|e| Failure::Rejected(format!("cannot serialize: {e}")))?;
    Ok(bytes)
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `state` must be a live state of this FMU; `size` valid for writing.
pub unsafe fn serialized_fmu_state_size<M: CoSimulation>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SerializedFmuStateSize, |inst| {
            if size.is_null() {
                return reject("size is NULL");
            }
            let snap = snapshot_ref(inst, state)?;
            *size = 8 + bincode::serialized_size(&snap.body).map_err(|e| Failure::Rejected(e.to_string()))? as usize;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `bytes` must be valid for writing `size` bytes.
pub unsafe fn serialize_fmu_state<M: CoSimulation>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SerializeFmuState, |inst| {
            if bytes.is_null() {
                return reject("serializedState is NULL");
            }
            let encoded = encode(snapshot_ref(inst, state)?)?;
            if encoded.len() > size {
                return reject(format!("buffer of {size} bytes is too small; {} bytes are needed", encoded.len()));
            }
            std::ptr::copy_nonoverlapping(encoded.as_ptr(), bytes as *mut u8, encoded.len());
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: a new state from bytes (written into `*state` in place when it is not NULL).
///
/// # Safety
/// `bytes` must be valid for reading `size` bytes; `state` for reading and writing one pointer.
pub unsafe fn deserialize_fmu_state<M: CoSimulation>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::DeserializeFmuState, |inst| {
            if bytes.is_null() || state.is_null() {
                return reject("serializedState or FMUstate is NULL");
            }
            let data = std::slice::from_raw_parts(bytes as *const u8, size);
            if size < 8 || u64::from_le_bytes(data[..8].try_into().unwrap_or_default()) != tag_of(&inst.guid) {
                return reject(format!("the {size} bytes are not a serialized state of this FMU"));
            }
            let body: SnapshotBody<M> = bincode::deserialize(&data[8..])
                .map_err(|e| Failure::Rejected(format!("corrupt serialized state: {e}")))?;
            let snap = Snapshot { tag: tag_of(&inst.guid), body };
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                *snapshot_ref(inst, *state)? = snap;
            }
            Ok(FMI2_OK)
        })
    }
}
