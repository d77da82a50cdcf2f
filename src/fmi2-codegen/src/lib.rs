//! Generates an FMU's Rust variable table from its modelDescription.xml, so
//! the XML stays the one source of truth: names, value references, types,
//! causality, variability, initial and start values all come from it.
//!
//! Also enforces the rules of the port contract that can be checked here:
//! every Real has a unit, names and value references are unique, declared
//! ranges hold their start values, and the GUID is derived from the
//! interface, so an interface change cannot keep an old GUID (see
//! [`interface_guid`]).
//!
//! The `min`, `max` and `nominal` attributes of Real and Integer variables
//! go into the table as each variable's `range`, so the models validate
//! their parameters against the very ranges every FMI tool reads.

pub mod xml;

use std::collections::BTreeMap;
use std::fmt::Write;

use xml::Element;

#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: &'static str,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub start: Option<String>,
    pub unit: String,
    pub slot: usize,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
}

#[derive(Debug)]
pub struct Description {
    pub model_name: String,
    pub model_identifier: String,
    pub guid: String,
    pub log_categories: Vec<String>,
    pub variables: Vec<Variable>,
}

fn required<'a>(e: &'a Element, key: &str) -> Result<&'a str, String> {
    e.attr(key)
        .ok_or_else(|| format!("line {}: <{}> has no '{key}' attribute", e.line, e.name))
}

pub fn read(text: &str) -> Result<Description, String> {
    let root = xml::parse(text)?;
    if root.name != "fmiModelDescription" {
        return Err(format!("the root element is <{}>, not <fmiModelDescription>", root.name));
    }
    if required(&root, "fmiVersion")? != "2.0" {
        return Err("fmiVersion must be \"2.0\"".into());
    }
    let cs = root.child("CoSimulation").ok_or("no <CoSimulation> element")?;
    let log_categories = root
        .child("LogCategories")
        .map(|l| l.children_named("Category").filter_map(|c| c.attr("name").map(String::from)).collect())
        .unwrap_or_default();
    let mv = root.child("ModelVariables").ok_or("no <ModelVariables> element")?;
    let mut variables = Vec::new();
    let mut slots: BTreeMap<&'static str, usize> = BTreeMap::new();
    for sv in mv.children_named("ScalarVariable") {
        let type_el = sv.children.first().ok_or_else(|| {
            format!("line {}: <ScalarVariable> has no type element", sv.line)
        })?;
        let ty: &'static str = match type_el.name.as_str() {
            "Real" => "Real",
            "Integer" | "Enumeration" => "Integer",
            "Boolean" => "Boolean",
            "String" => "String",
            other => return Err(format!("line {}: unknown type element <{other}>", type_el.line)),
        };
        let slot = slots.entry(ty).or_insert(0);
        let name = required(sv, "name")?.to_string();
        let (min, max, nominal) = range_attributes(type_el, ty, &name)?;
        let unit = type_el.attr("unit").unwrap_or("").to_string();
        if ty == "Real" && unit.is_empty() {
            return Err(format!(
                "line {}: Real variable '{name}' has no unit (every Real carries an SI unit; use unit=\"1\" when dimensionless)",
                sv.line
            ));
        }
        variables.push(Variable {
            vr: required(sv, "valueReference")?
                .parse()
                .map_err(|_| format!("line {}: valueReference of '{name}' is not a number", sv.line))?,
            name,
            ty,
            causality: sv.attr("causality").unwrap_or("local").to_string(),
            variability: sv.attr("variability").unwrap_or("continuous").to_string(),
            initial: sv.attr("initial").map(String::from),
            start: type_el.attr("start").map(String::from),
            unit,
            slot: *slot,
            min,
            max,
            nominal,
        });
        *slot += 1;
    }
    let d = Description {
        model_name: required(&root, "modelName")?.to_string(),
        model_identifier: required(cs, "modelIdentifier")?.to_string(),
        guid: required(&root, "guid")?.to_string(),
        log_categories,
        variables,
    };
    check_unique(&d)?;
    for v in &d.variables {
        check_start_in_range(v)?;
    }
    Ok(d)
}

type RangeAttributes = (Option<f64>, Option<f64>, Option<f64>);

/// `min`, `max` and `nominal` of a type element: numbers, whole numbers for
/// an Integer or Enumeration, `min <= max`, and a finite `nominal > 0`.
fn range_attributes(e: &Element, ty: &str, name: &str) -> Result<RangeAttributes, String> {
    let number = |key: &str| -> Result<Option<f64>, String> {
        let Some(text) = e.attr(key) else { return Ok(None) };
        if ty != "Real" && ty != "Integer" {
            return Err(format!("line {}: '{name}' is a {ty}, which has no '{key}'", e.line));
        }
        let x: f64 = match ty {
            "Integer" => text.parse::<i32>().map(f64::from).map_err(|_| ()),
            _ => text.parse::<f64>().map_err(|_| ()),
        }
        .map_err(|_| format!("line {}: {key} of '{name}' is not a{} number: {text}", e.line, if ty == "Real" { "" } else { " whole" }))?;
        if !x.is_finite() {
            return Err(format!("line {}: {key} of '{name}' is not finite: {text}", e.line));
        }
        Ok(Some(x))
    };
    let (min, max, nominal) = (number("min")?, number("max")?, number("nominal")?);
    if let (Some(lo), Some(hi)) = (min, max) {
        if lo > hi {
            return Err(format!("line {}: '{name}' has min {lo} > max {hi}", e.line));
        }
    }
    if nominal.is_some_and(|x| x <= 0.0) {
        return Err(format!("line {}: nominal of '{name}' must be > 0", e.line));
    }
    Ok((min, max, nominal))
}

/// A start value outside its own range would be refused by the model and
/// by every tool that validates the modelDescription.
fn check_start_in_range(v: &Variable) -> Result<(), String> {
    let Some(start) = v.start.as_deref().and_then(|s| s.parse::<f64>().ok()) else { return Ok(()) };
    let below = v.min.is_some_and(|lo| start < lo);
    let above = v.max.is_some_and(|hi| start > hi);
    if below || above {
        return Err(format!(
            "start {start} of '{}' is outside its range [{}, {}]",
            v.name,
            v.min.map_or("-inf".into(), |x| x.to_string()),
            v.max.map_or("inf".into(), |x| x.to_string())
        ));
    }
    Ok(())
}

fn check_unique(d: &Description) -> Result<(), String> {
    let mut names = BTreeMap::new();
    let mut vrs = BTreeMap::new();
    for v in &d.variables {
        if let Some(other) = names.insert(v.name.as_str(), v.vr) {
            return Err(format!("variable name '{}' is used twice (vr {other} and {})", v.name, v.vr));
        }
        if let Some(other) = vrs.insert(v.vr, v.name.as_str()) {
            return Err(format!("valueReference {} is used by '{other}' and '{}'", v.vr, v.name));
        }
    }
    Ok(())
}

fn fnv1a64(seed: u64, bytes: &[u8]) -> u64 {
    let mut h = seed;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The GUID an interface must carry: a hash of every variable's name, value
/// reference, type, causality, variability and unit, plus the model
/// identifier. Start values, descriptions and ranges are not hashed: they
/// say what a variable defaults to and accepts, not how FMUs connect.
pub fn interface_guid(d: &Description) -> String {
    let mut text = d.model_identifier.clone();
    for v in &d.variables {
        let _ = writeln!(text, "{}|{}|{}|{}|{}|{}", v.name, v.vr, v.ty, v.causality, v.variability, v.unit);
    }
    let a = fnv1a64(0xcbf2_9ce4_8422_2325, text.as_bytes());
    let b = fnv1a64(0x8422_2325_cbf2_9ce4, text.as_bytes());
    format!(
        "{{{:08x}-{:04x}-4{:03x}-8{:03x}-{:012x}}}",
        (a >> 32) as u32,
        (a >> 16) as u16,
        (a & 0xfff) as u16,
        (b >> 52) as u16 & 0xfff,
        b & 0xffff_ffff_ffff
    )
}

/// Constant name of a variable: `wheel[2].Fz` belongs to the array `WHEEL_FZ`
/// at index 1; `body.az` is `BODY_AZ`.
fn constant_name(name: &str) -> Result<(String, Option<usize>), String> {
    let mut base = String::new();
    let mut index = None;
    let mut rest = name;
    while let Some(open) = rest.find('[') {
        let close = rest[open..].find(']').ok_or_else(|| format!("'{name}': unclosed '['"))? + open;
        let k: usize = rest[open + 1..close]
            .parse()
            .map_err(|_| format!("'{name}': array index is not a number"))?;
        if index.replace(k).is_some() {
            return Err(format!("'{name}': only one array index per name is supported"));
        }
        if k == 0 {
            return Err(format!("'{name}': array indices start at 1"));
        }
        base.push_str(&rest[..open]);
        rest = &rest[close + 1..];
    }
    base.push_str(rest);
    let c: String = base
        .chars()
        .map(|ch| if ch.is_ascii_alphanumeric() { ch.to_ascii_uppercase() } else { '_' })
        .collect();
    Ok((c, index))
}

fn handle_type(ty: &str) -> &'static str {
    match ty {
        "Real" => "RealVar",
        "Integer" => "IntVar",
        "Boolean" => "BoolVar",
        _ => "StrVar",
    }
}

fn start_literal(v: &Variable) -> Result<String, String> {
    let Some(s) = &v.start else { return Ok("Start::None".into()) };
    Ok(match v.ty {
        "Real" => {
            let x: f64 = s.parse().map_err(|_| format!("start of '{}' is not a number: {s}", v.name))?;
            format!("Start::Real({x:?})")
        }
        "Integer" => {
            let x: i32 = s.parse().map_err(|_| format!("start of '{}' is not an integer: {s}", v.name))?;
            format!("Start::Integer({x})")
        }
        "Boolean" => match s.as_str() {
            "true" | "1" => "Start::Boolean(true)".into(),
            "false" | "0" => "Start::Boolean(false)".into(),
            _ => return Err(format!("start of '{}' is not a boolean: {s}", v.name)),
        },
        _ => format!("Start::String({s:?})"),
    })
}

fn range_literal(v: &Variable) -> String {
    if v.min.is_none() && v.max.is_none() && v.nominal.is_none() {
        return "::sft_fmi2::range::Range::NONE".into();
    }
    // `{:?}` writes the shortest text that reads back as the same double,
    // so a bound such as 5e-324 survives exactly.
    let opt = |x: Option<f64>| x.map_or("None".into(), |x| format!("Some({x:?})"));
    format!(
        "::sft_fmi2::range::Range {{ min: {}, max: {}, nominal: {} }}",
        opt(v.min),
        opt(v.max),
        opt(v.nominal)
    )
}

fn enum_variant(kind: &str, value: &str) -> Result<&'static str, String> {
    Ok(match (kind, value) {
        ("causality", "parameter") => "Causality::Parameter",
        ("causality", "calculatedParameter") => "Causality::CalculatedParameter",
        ("causality", "input") => "Causality::Input",
        ("causality", "output") => "Causality::Output",
        ("causality", "local") => "Causality::Local",
        ("causality", "independent") => "Causality::Independent",
        ("variability", "constant") => "Variability::Constant",
        ("variability", "fixed") => "Variability::Fixed",
        ("variability", "tunable") => "Variability::Tunable",
        ("variability", "discrete") => "Variability::Discrete",
        ("variability", "continuous") => "Variability::Continuous",
        ("initial", "exact") => "Initial::Exact",
        ("initial", "approx") => "Initial::Approx",
        ("initial", "calculated") => "Initial::Calculated",
        _ => return Err(format!("unknown {kind} '{value}'")),
    })
}

/// The Rust source of the variable table and the typed constants.
pub fn generate(d: &Description) -> Result<String, String> {
    let mut out = String::new();
    let count = |t: &str| d.variables.iter().filter(|v| v.ty == t).count();
    let max_vr = d.variables.iter().map(|v| v.vr).max().unwrap_or(0) as usize;
    let mut vr_index = vec![u32::MAX; max_vr + 1];
    for (i, v) in d.variables.iter().enumerate() {
        vr_index[v.vr as usize] = i as u32;
    }
    let _ = writeln!(out, "// Generated from the modelDescription by sft-fmi2-codegen. Do not edit.");
    let _ = writeln!(out, "use ::sft_fmi2::variables::*;");
    let _ = writeln!(out, "pub static TABLE: ModelTable = ModelTable {{");
    let _ = writeln!(out, "    model_identifier: {:?},", d.model_identifier);
    let _ = writeln!(out, "    model_name: {:?},", d.model_name);
    let _ = writeln!(out, "    guid: {:?},", d.guid);
    let _ = writeln!(out, "    log_categories: &{:?},", d.log_categories);
    let _ = writeln!(out, "    variables: &[");
    for v in &d.variables {
        let initial = match &v.initial {
            Some(i) => format!("Some({})", enum_variant("initial", i)?),
            None => "None".into(),
        };
        let _ = writeln!(
            out,
            "        VarSpec {{ name: {:?}, vr: {}, ty: VarType::{}, slot: {}, causality: {}, variability: {}, initial: {}, start: {}, unit: {:?}, range: {} }},",
            v.name,
            v.vr,
            v.ty,
            v.slot,
            enum_variant("causality", &v.causality)?,
            enum_variant("variability", &v.variability)?,
            initial,
            start_literal(v)?,
            v.unit,
            range_literal(v)
        );
    }
    let _ = writeln!(out, "    ],");
    let _ = writeln!(out, "    vr_index: &{:?},", vr_index);
    let _ = writeln!(out, "    n_real: {},", count("Real"));
    let _ = writeln!(out, "    n_integer: {},", count("Integer"));
    let _ = writeln!(out, "    n_boolean: {},", count("Boolean"));
    let _ = writeln!(out, "    n_string: {},", count("String"));
    let _ = writeln!(out, "}};");
    out.push_str(&constants(d)?);
    Ok(out)
}

/// `pub mod vars`: one typed constant per scalar, one array per indexed name.
fn constants(d: &Description) -> Result<String, String> {
    let mut scalars: Vec<(String, &Variable)> = Vec::new();
    let mut arrays: BTreeMap<String, Vec<(usize, &Variable)>> = BTreeMap::new();
    for v in &d.variables {
        match constant_name(&v.name)? {
            (c, None) => scalars.push((c, v)),
            (c, Some(k)) => arrays.entry(c).or_default().push((k, v)),
        }
    }
    for (c, v) in &scalars {
        if arrays.contains_key(c) {
            return Err(format!("'{}' clashes with an array of the same name", v.name));
        }
    }
    for (c, items) in &mut arrays {
        items.sort_by_key(|(k, _)| *k);
        for (i, (k, v)) in items.iter().enumerate() {
            if *k != i + 1 {
                return Err(format!("array '{c}' is not numbered 1..n without gaps (at '{}')", v.name));
            }
            if v.ty != items[0].1.ty {
                return Err(format!("array '{c}' mixes types (at '{}')", v.name));
            }
        }
    }
    let mut out = String::from("#[allow(dead_code)]\npub mod vars {\n    use ::sft_fmi2::variables::*;\n");
    for (c, v) in &scalars {
        let _ = writeln!(out, "    /// `{}`\n    pub const {c}: {} = {}({});", v.name, handle_type(v.ty), handle_type(v.ty), v.slot);
    }
    for (c, items) in &arrays {
        let h = handle_type(items[0].1.ty);
        let elems: Vec<String> = items.iter().map(|(_, v)| format!("{h}({})", v.slot)).collect();
        let _ = writeln!(
            out,
            "    /// `{}` and the rest of its array\n    pub const {c}: [{h}; {}] = [{}];",
            items[0].1.name,
            items.len(),
            elems.join(", ")
        );
    }
    // The same constants as names, for messages that name a variable.
    out.push_str("}\n#[allow(dead_code)]\npub mod names {\n");
    for (c, v) in &scalars {
        let _ = writeln!(out, "    pub const {c}: &str = {:?};", v.name);
    }
    for (c, items) in &arrays {
        let elems: Vec<String> = items.iter().map(|(_, v)| format!("{:?}", v.name)).collect();
        let _ = writeln!(out, "    pub const {c}: [&str; {}] = [{}];", items.len(), elems.join(", "));
    }
    out.push_str("}\n");
    Ok(out)
}

/// For build scripts: read `xml_path`, check the GUID, and write the
/// generated table to `$OUT_DIR/model_description.rs`.
pub fn build(xml_path: &str) {
    println!("cargo:rerun-if-changed={xml_path}");
    let text = std::fs::read_to_string(xml_path)
        .unwrap_or_else(|e| panic!("cannot read {xml_path}: {e}"));
    let d = read(&text).unwrap_or_else(|e| panic!("{xml_path}: {e}"));
    let expected = interface_guid(&d);
    if d.guid != expected {
        panic!(
            "{xml_path}: the guid does not match the interface it describes.\n\
             The variables changed, so the port contract changed: set guid=\"{expected}\" \
             and note the change in the README's changelog."
        );
    }
    let code = generate(&d).unwrap_or_else(|e| panic!("{xml_path}: {e}"));
    let out = std::path::Path::new(&std::env::var("OUT_DIR").expect("OUT_DIR")).join("model_description.rs");
    std::fs::write(&out, code).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="T" guid="{x}">
  <CoSimulation modelIdentifier="T"/>
  <LogCategories><Category name="logStatusError"/></LogCategories>
  <ModelVariables>
    <ScalarVariable name="speed" valueReference="0" causality="parameter" variability="fixed" initial="exact"><Real start="100" unit="m/s"/></ScalarVariable>
    <ScalarVariable name="wheel[2].Fz" valueReference="2" causality="output"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="wheel[1].Fz" valueReference="1" causality="output"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="model" valueReference="3" causality="parameter" variability="fixed"><Enumeration declaredType="E" start="4"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn generates_scalars_and_arrays_in_index_order() {
        let d = read(XML).unwrap();
        let code = generate(&d).unwrap();
        assert!(code.contains("pub const SPEED: RealVar = RealVar(0);"));
        assert!(code.contains("pub const WHEEL_FZ: [RealVar; 2] = [RealVar(2), RealVar(1)];"));
        assert!(code.contains("pub const MODEL: IntVar = IntVar(0);"));
        assert!(code.contains("Start::Real(100.0)"));
    }

    #[test]
    fn guid_changes_with_the_interface() {
        let a = interface_guid(&read(XML).unwrap());
        let b = interface_guid(&read(&XML.replace("unit=\"N\"/></ScalarVariable>\n    <ScalarVariable name=\"wheel[1]", "unit=\"kN\"/></ScalarVariable>\n    <ScalarVariable name=\"wheel[1]")).unwrap());
        assert_ne!(a, b);
        assert_eq!(a.len(), 38);
    }

    #[test]
    fn ranges_reach_the_table_exactly() {
        let xml = XML
            .replace("<Real start=\"100\" unit=\"m/s\"/>", "<Real start=\"100\" unit=\"m/s\" min=\"5e-324\" max=\"400\" nominal=\"50\"/>")
            .replace("declaredType=\"E\" start=\"4\"", "declaredType=\"E\" start=\"4\" min=\"1\" max=\"4\"");
        let code = generate(&read(&xml).unwrap()).unwrap();
        assert!(code.contains("Range { min: Some(5e-324), max: Some(400.0), nominal: Some(50.0) }"), "{code}");
        assert!(code.contains("Range { min: Some(1.0), max: Some(4.0), nominal: None }"), "{code}");
        assert!(code.contains("unit: \"N\", range: ::sft_fmi2::range::Range::NONE"), "{code}");
        assert_eq!("5e-324".parse::<f64>().unwrap(), f64::from_bits(1));
    }

    #[test]
    fn names_mirror_the_handles() {
        let code = generate(&read(XML).unwrap()).unwrap();
        assert!(code.contains("pub const SPEED: &str = \"speed\";"), "{code}");
        assert!(code.contains("pub const WHEEL_FZ: [&str; 2] = [\"wheel[1].Fz\", \"wheel[2].Fz\"];"), "{code}");
    }

    #[test]
    fn refuses_bad_ranges() {
        let with = |attrs: &str| read(&XML.replace("<Real start=\"100\" unit=\"m/s\"/>", &format!("<Real start=\"100\" unit=\"m/s\" {attrs}/>")));
        assert!(with("min=\"200\"").unwrap_err().contains("start 100 of 'speed' is outside its range [200, inf]"));
        assert!(with("max=\"50\"").unwrap_err().contains("outside its range [-inf, 50]"));
        assert!(with("min=\"2\" max=\"1\"").unwrap_err().contains("min 2 > max 1"));
        assert!(with("min=\"abc\"").unwrap_err().contains("min of 'speed' is not a number"));
        assert!(with("max=\"inf\"").unwrap_err().contains("not finite"));
        assert!(with("nominal=\"0\"").unwrap_err().contains("nominal of 'speed' must be > 0"));
        let int = XML.replace("declaredType=\"E\" start=\"4\"", "declaredType=\"E\" start=\"4\" max=\"4.5\"");
        assert!(read(&int).unwrap_err().contains("max of 'model' is not a whole number"));
        let boolean = XML.replace("<Real unit=\"N\"/></ScalarVariable>\n    <ScalarVariable name=\"wheel[1]", "<Real unit=\"N\"/></ScalarVariable>\n    <ScalarVariable name=\"flag\" valueReference=\"9\"><Boolean min=\"0\"/></ScalarVariable>\n    <ScalarVariable name=\"wheel[1]");
        assert!(read(&boolean).unwrap_err().contains("'flag' is a Boolean, which has no 'min'"));
    }

    #[test]
    fn ranges_do_not_change_the_guid() {
        let ranged = XML.replace("<Real start=\"100\" unit=\"m/s\"/>", "<Real start=\"100\" unit=\"m/s\" min=\"0\" max=\"400\"/>");
        assert_eq!(interface_guid(&read(XML).unwrap()), interface_guid(&read(&ranged).unwrap()));
    }

    #[test]
    fn refuses_a_real_without_unit_and_duplicate_references() {
        let no_unit = XML.replace("<Real start=\"100\" unit=\"m/s\"/>", "<Real start=\"100\"/>");
        assert!(read(&no_unit).unwrap_err().contains("has no unit"));
        let dup = XML.replace("valueReference=\"3\"", "valueReference=\"0\"");
        assert!(read(&dup).unwrap_err().contains("valueReference 0"));
    }
}
