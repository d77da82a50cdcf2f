//! Entry points of the capabilities this FMU declares false (derivatives) and of the
//! status queries.

use super::*; // the guard, the conversions and the imports of mod.rs

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_directional_derivative<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::GetDirectionalDerivative, |_| {
        refuse("not supported: this FMU declares providesDirectionalDerivative=\"false\"")
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_real_input_derivatives<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::SetRealInputDerivatives, |_| {
        refuse("not supported: this FMU declares canInterpolateInputs=\"false\"; it holds each input with the rate given in its paired input (interface.md)")
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_real_output_derivatives<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::GetRealOutputDerivatives, |_| {
        refuse("not supported: this FMU declares maxOutputDerivativeOrder=\"0\"")
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut c_int) -> c_int {
    with_instance::<M>(c, Function::GetStatus, |inst| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        match kind {
            FMI2_DO_STEP_STATUS => {
                *value = inst.last_step_status().as_c();
                Ok(Status::Ok)
            }
            _ => not_available(kind, "fmi2GetStatus"),
        }
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_real_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut f64) -> c_int {
    with_instance::<M>(c, Function::GetRealStatus, |inst| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        match kind {
            FMI2_LAST_SUCCESSFUL_TIME => {
                *value = inst.time();
                Ok(Status::Ok)
            }
            _ => not_available(kind, "fmi2GetRealStatus"),
        }
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_integer_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> c_int {
    with_instance::<M>(c, Function::GetIntegerStatus, |_| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        not_available(kind, "fmi2GetIntegerStatus")
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> c_int {
    with_instance::<M>(c, Function::GetBooleanStatus, |_| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        match kind {
            FMI2_TERMINATED => {
                // The slave never asks to end the simulation early.
                *value = FMI2_FALSE;
                Ok(Status::Ok)
            }
            _ => not_available(kind, "fmi2GetBooleanStatus"),
        }
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_string_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2String,
) -> c_int {
    with_instance::<M>(c, Function::GetStringStatus, |_| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        not_available(kind, "fmi2GetStringStatus")
    })
}

fn check_kind(kind: c_int) -> Result<(), ModelError> {
    if (FMI2_DO_STEP_STATUS..=FMI2_TERMINATED).contains(&kind) {
        Ok(())
    } else {
        Err(ModelError::error(format!(
            "fmi2StatusKind {kind} does not exist (0 to 3)"
        )))
    }
}

/// The standard's answer for a status this FMU does not provide: Discard.
fn not_available(kind: c_int, f: &str) -> OpResult {
    Err(ModelError {
        status: Status::Discard,
        message: format!(
            "status kind {kind} is not available through {f}: steps are never asynchronous"
        ),
    })
}
