//! Entry points of an instance's life: instantiate, free, set up, initialise,
//! terminate, reset, step.

use super::*; // the guard, the conversions and the imports of mod.rs

/// fmi2Instantiate. Returns NULL (after logging why, when a logger was
/// given) for anything but a Co-Simulation instance of exactly this FMU.
///
/// # Safety
/// Pointer arguments may be NULL; non-NULL ones must be what the standard says.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let callbacks = *functions;
        let name = c_str(instance_name).unwrap_or_default();
        let logger = Logger::new(callbacks, &name, M::table().log_categories, logging_on != 0);
        match check_instantiation::<M>(&name, fmu_type, guid, resource_location, &logger) {
            Err(message) => {
                logger.error(&format!("fmi2Instantiate: {message}"));
                std::ptr::null_mut()
            }
            Ok(resources) => match Instance::<M>::new(logger, resources) {
                Ok(inst) => {
                    let p = Box::into_raw(Box::new(inst));
                    lock(&INSTANCES).insert(p as usize, TypeId::of::<M>());
                    p as Fmi2Component
                }
                Err(e) => {
                    let logger = Logger::new(callbacks, &name, M::table().log_categories, true);
                    logger.error(&format!("fmi2Instantiate: {}", e.message));
                    std::ptr::null_mut()
                }
            },
        }
    }));
    outcome.unwrap_or(std::ptr::null_mut())
}

unsafe fn check_instantiation<M: Model>(
    name: &str,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    logger: &Logger,
) -> Result<Option<PathBuf>, String> {
    let table = M::table();
    if name.is_empty() {
        return Err("instanceName is NULL or empty".into());
    }
    if fmu_type != FMI2_COSIMULATION {
        return Err(format!(
            "{} is a Co-Simulation FMU only; fmuType {fmu_type} was requested",
            table.model_identifier
        ));
    }
    let guid = c_str(guid).ok_or("fmuGUID is NULL")?;
    if guid != table.guid {
        return Err(format!(
            "fmuGUID '{guid}' does not match this binary's '{}': the modelDescription.xml and the binary are from different versions",
            table.guid
        ));
    }
    match c_str(resource_location).filter(|s| !s.is_empty()) {
        None => Ok(None),
        Some(uri) => {
            let path = resource_path(&uri)?;
            if !path.is_dir() {
                logger.warning(&format!(
                    "fmi2Instantiate: resource folder '{}' does not exist; resource files are unavailable",
                    path.display()
                ));
                return Ok(None);
            }
            Ok(Some(path))
        }
    }
}

/// fmi2FreeInstance: frees the instance and every FMU state it created.
///
/// # Safety
/// `c` may be any pointer; only a registered instance is freed.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    if !is_live::<M>(c) {
        return;
    }
    lock(&INSTANCES).remove(&(c as usize));
    let owned: Vec<usize> = {
        let mut states = lock(&STATES);
        let owned: Vec<usize> = states
            .iter()
            .filter(|(_, (_, owner))| *owner == c as usize)
            .map(|(p, _)| *p)
            .collect();
        owned.iter().for_each(|p| {
            states.remove(p);
        });
        owned
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        for p in owned {
            drop(Box::from_raw(p as *mut Snapshot<M>));
        }
        drop(Box::from_raw(c as *mut Instance<M>));
    }));
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: size_t,
    categories: *const Fmi2String,
) -> c_int {
    with_instance::<M>(c, Function::SetDebugLogging, |inst| {
        let raw = slice(categories, n, "categories[]")?;
        let mut names = Vec::with_capacity(raw.len());
        for (i, p) in raw.iter().enumerate() {
            match c_str(*p) {
                Some(s) => names.push(s),
                None => return refuse(format!("categories[{i}] is NULL")),
            }
        }
        inst.set_debug_logging(on != 0, &names)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start: Fmi2Real,
    stop_defined: Fmi2Boolean,
    stop: Fmi2Real,
) -> c_int {
    with_instance::<M>(c, Function::SetupExperiment, |inst| {
        inst.setup_experiment(start, (stop_defined != 0).then_some(stop))
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::EnterInitializationMode, |i| {
        i.enter_initialization_mode()
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::ExitInitializationMode, |i| {
        i.exit_initialization_mode()
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::Terminate, |i| i.terminate())
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn reset<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::Reset, |i| i.reset())
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn do_step<M: Model>(c: Fmi2Component, t: f64, h: f64, _no_prior: Fmi2Boolean) -> c_int {
    with_instance::<M>(c, Function::DoStep, |inst| inst.do_step(t, h))
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> c_int {
    // Legal only while a step is in progress, which never happens here.
    with_instance::<M>(c, Function::CancelStep, |_| {
        refuse("no asynchronous step to cancel")
    })
}
