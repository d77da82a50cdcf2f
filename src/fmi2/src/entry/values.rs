//! Entry points that get and set variable values.

use super::*; // the guard, the conversions and the imports of mod.rs

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_real<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    out: *mut f64,
) -> c_int {
    with_instance::<M>(c, Function::GetReal, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(out, n, "value[]")?;
        inst.get_values(vrs, out)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_integer<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    out: *mut c_int,
) -> c_int {
    with_instance::<M>(c, Function::GetInteger, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(out, n, "value[]")?;
        inst.get_values(vrs, out)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    out: *mut c_int,
) -> c_int {
    with_instance::<M>(c, Function::GetBoolean, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(out, n, "value[]")?;
        let mut values = vec![false; vrs.len()];
        let status = inst.get_values(vrs, &mut values)?;
        for (o, v) in out.iter_mut().zip(values) {
            *o = if v { FMI2_TRUE } else { FMI2_FALSE };
        }
        Ok(status)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    out: *mut Fmi2String,
) -> c_int {
    with_instance::<M>(c, Function::GetString, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(out, n, "value[]")?;
        let ptrs = inst.get_string(vrs)?;
        out.copy_from_slice(&ptrs);
        Ok(Status::Ok)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_real<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    values: *const f64,
) -> c_int {
    with_instance::<M>(c, Function::SetReal, |inst| {
        inst.set_values(slice(vr, n, "vr[]")?, slice(values, n, "value[]")?)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_integer<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    values: *const c_int,
) -> c_int {
    with_instance::<M>(c, Function::SetInteger, |inst| {
        inst.set_values(slice(vr, n, "vr[]")?, slice(values, n, "value[]")?)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    values: *const c_int,
) -> c_int {
    with_instance::<M>(c, Function::SetBoolean, |inst| {
        let values: Vec<bool> = slice(values, n, "value[]")?
            .iter()
            .map(|v| *v != 0)
            .collect();
        inst.set_values(slice(vr, n, "vr[]")?, &values)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    values: *const Fmi2String,
) -> c_int {
    with_instance::<M>(c, Function::SetString, |inst| {
        let raw = slice(values, n, "value[]")?;
        let mut strings = Vec::with_capacity(n);
        for (i, p) in raw.iter().enumerate() {
            match c_str(*p) {
                Some(s) => strings.push(s),
                None => return refuse(format!("value[{i}] is NULL")),
            }
        }
        inst.set_values(slice(vr, n, "vr[]")?, &strings)
    })
}
