//! The modelDescription and the tunnel model agree in both directions:
//! every XML parameter is a field of TunnelParams and every field (but the
//! fixed profile resolution) is an XML parameter; the XML start values are
//! the model's defaults; every output and calculated parameter is written.

use std::collections::BTreeSet;

use sft_fmi2::instance::Instance;
use sft_fmi2::logger::Logger;
use sft_fmi2::variables::VarType;
use sft_fmi2::Model;
use sft_tunnel::fmu::{parameter_fields, start_parameters, TunnelFmu};
use sft_tunnel::TunnelParams;

#[test]
fn xml_parameters_and_model_fields_are_the_same_set() {
    let xml: BTreeSet<String> = parameter_fields().into_iter().collect();
    let defaults = serde_json::to_value(TunnelParams::default()).unwrap();
    let mut fields: BTreeSet<String> = defaults.as_object().unwrap().keys().cloned().collect();
    fields.remove("profile_n_points");
    let only_xml: Vec<_> = xml.difference(&fields).collect();
    let only_model: Vec<_> = fields.difference(&xml).collect();
    assert!(
        only_xml.is_empty(),
        "XML parameters without a model field: {only_xml:?}"
    );
    assert!(
        only_model.is_empty(),
        "model fields without an XML parameter: {only_model:?}"
    );
}

#[test]
fn xml_start_values_are_the_model_defaults() {
    let expected = TunnelParams {
        monitors_x: "0.25L,0.5L,0.75L".into(),
        ..Default::default()
    };
    assert_eq!(start_parameters().unwrap(), expected);
}

fn instance(resources: Option<std::path::PathBuf>) -> Instance<TunnelFmu> {
    Instance::new(
        Logger::detached("test", TunnelFmu::table().log_categories),
        resources,
    )
    .unwrap()
}

#[test]
fn every_output_and_calculated_parameter_is_written() {
    let mut inst = instance(None);
    let reals: Vec<_> = TunnelFmu::table()
        .variables
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .collect();
    let vrs: Vec<u32> = reals.iter().map(|v| v.vr).collect();
    let mut out = vec![0.0; vrs.len()];
    let unwritten = |out: &[f64]| -> Vec<&str> {
        reals
            .iter()
            .zip(out)
            .filter(|(_, x)| !x.is_finite())
            .map(|(v, _)| v.name)
            .collect()
    };
    inst.enter_initialization_mode().unwrap();
    inst.get_values(&vrs, &mut out).unwrap();
    assert_eq!(
        unwritten(&out),
        Vec::<&str>::new(),
        "in initialization mode"
    );
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 0.01).unwrap();
    inst.get_values(&vrs, &mut out).unwrap();
    assert_eq!(unwritten(&out), Vec::<&str>::new(), "after a step");
}

/// `cables.layout_json = "@thesis_layout.json"` reads the layout shipped in
/// the FMU's resources; written out, the thesis pattern gives the pattern's
/// static heave.
#[test]
fn a_cable_layout_file_in_the_resources_is_read() {
    let resources = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    let heave = |layout: i32, json: &str| -> Result<f64, String> {
        let mut inst = instance(Some(resources.clone()));
        let t = TunnelFmu::table();
        inst.set_values(&[t.by_name("cables.layout").unwrap().vr], &[layout])
            .unwrap();
        inst.set_values(
            &[t.by_name("cables.layout_json").unwrap().vr],
            &[json.to_string()],
        )
        .unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().map_err(|e| e.message)?;
        let mut out = [0.0];
        inst.get_values(&[t.by_name("static.heave_midspan").unwrap().vr], &mut out)
            .unwrap();
        Ok(out[0])
    };
    let pattern = heave(1, "").unwrap();
    let file = heave(2, "@thesis_layout.json").unwrap();
    assert!(
        (file - pattern).abs() < 1e-9 * pattern.abs(),
        "file {file} vs pattern {pattern}"
    );
    let missing = heave(2, "@no_such_file.json").unwrap_err();
    assert!(
        missing.contains("cables.layout_json") && missing.contains("no_such_file.json"),
        "{missing}"
    );
    let escape = heave(2, "@../Cargo.toml").unwrap_err();
    assert!(escape.contains("inside the FMU's resources"), "{escape}");
}
