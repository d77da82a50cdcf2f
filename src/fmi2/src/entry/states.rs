//! Entry points of FMU states: get, set, free, serialise, deserialise.

use super::*; // the guard, the conversions and the imports of mod.rs

fn register_state<M: Model>(owner: Fmi2Component, s: Snapshot<M>) -> Fmi2FmuState {
    let p = Box::into_raw(Box::new(s)) as Fmi2FmuState;
    lock(&STATES).insert(p as usize, (TypeId::of::<M>(), owner as usize));
    p
}

/// Put `s` where `*slot` says: into the existing FMU state it points to, or
/// into a new one.
unsafe fn store_state<M: Model>(
    c: Fmi2Component,
    slot: *mut Fmi2FmuState,
    s: Snapshot<M>,
) -> OpResult {
    if slot.is_null() {
        return refuse("FMUstate is NULL");
    }
    let existing = *slot;
    if existing.is_null() {
        *slot = register_state::<M>(c, s);
    } else if is_our_state::<M>(existing) {
        *(existing as *mut Snapshot<M>) = s;
    } else {
        return refuse("*FMUstate is neither NULL nor an FMU state of this FMU");
    }
    Ok(Status::Ok)
}

unsafe fn snapshot_ref<'a, M: Model>(s: Fmi2FmuState) -> Result<&'a Snapshot<M>, ModelError> {
    if is_our_state::<M>(s) {
        Ok(&*(s as *const Snapshot<M>))
    } else {
        Err(ModelError::error(
            "FMUstate is not a live FMU state of this FMU",
        ))
    }
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, slot: *mut Fmi2FmuState) -> c_int {
    with_instance::<M>(c, Function::GetFmuState, |inst| {
        store_state::<M>(c, slot, inst.snapshot())
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, s: Fmi2FmuState) -> c_int {
    with_instance::<M>(c, Function::SetFmuState, |inst| {
        inst.restore(snapshot_ref::<M>(s)?)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, slot: *mut Fmi2FmuState) -> c_int {
    with_instance::<M>(c, Function::FreeFmuState, |_| {
        // The standard: "If a null pointer is provided, the call is ignored."
        if slot.is_null() {
            return Ok(Status::Ok);
        }
        let s = *slot;
        if s.is_null() {
            return Ok(Status::Ok);
        }
        if lock(&STATES).remove(&(s as usize)).is_none() {
            return refuse("*FMUstate is not a live FMU state of this FMU");
        }
        drop(Box::from_raw(s as *mut Snapshot<M>));
        *slot = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    s: Fmi2FmuState,
    size: *mut size_t,
) -> c_int {
    with_instance::<M>(c, Function::SerializedFmuStateSize, |_| {
        if size.is_null() {
            return refuse("size is NULL");
        }
        let bytes = fmu_state::serialize(snapshot_ref::<M>(s)?).map_err(ModelError::error)?;
        *size = bytes.len();
        Ok(Status::Ok)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    s: Fmi2FmuState,
    out: *mut Fmi2Byte,
    size: size_t,
) -> c_int {
    with_instance::<M>(c, Function::SerializeFmuState, |_| {
        let bytes = fmu_state::serialize(snapshot_ref::<M>(s)?).map_err(ModelError::error)?;
        if size != bytes.len() {
            return refuse(format!(
                "size {size} is not the {} bytes fmi2SerializedFMUstateSize reports",
                bytes.len()
            ));
        }
        let out = slice_mut(out as *mut u8, size, "serializedState[]")?;
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: size_t,
    slot: *mut Fmi2FmuState,
) -> c_int {
    with_instance::<M>(c, Function::DeSerializeFmuState, |inst| {
        let bytes = slice(bytes as *const u8, size, "serializedState[]")?;
        let s = fmu_state::deserialize::<M>(bytes).map_err(ModelError::error)?;
        inst.check_restored(&s)?;
        store_state::<M>(c, slot, s)
    })
}
