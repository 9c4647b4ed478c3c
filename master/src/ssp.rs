//! SSP 1.0 archives (System Structure and Parameterization, `.ssp`) of the coupled system.
//!
//! [`write_ssp`] packs the plant and controller FMUs with an SSD per connection variant and one
//! parameter set (`.ssv`) per study case:
//!
//! ```text
//! SystemStructure.ssd        plant + ctrl, SPEC 4 connections (ctrl.v -> plant.v), binds case (d)
//! IdealActive.ssd            the same with ctrl.f_d -> plant.f_act (case (i))
//! IdealSemiActive.ssd        the same with ctrl.f_sa -> plant.f_act (case (j))
//! resources/IsolatedStructure.fmu, resources/MRDamperController.fmu
//! resources/case_a.ssv ... resources/case_j.ssv   system-level names: plant.damperModel, ctrl.forceLaw, ...
//! ```
//!
//! The ground acceleration enters through the system's input connector `ag` -> `plant.ag`.
//!
//! [`read_ssp`] parses an archive (the SSD, its parameter bindings, inline or in `.ssv` files)
//! into a [`SspSystem`], and [`run_ssp`] runs it with [`ClosedLoop`] in the order of SPEC
//! section 4. Only what that master can run is accepted: one flat system of two FMU components,
//! one system input connected to the plant's `ag`, plant <-> controller connections without
//! transformations, and parameter values of type Real, Integer or Boolean; anything else is
//! refused with a message rather than ignored.

use crate::cosim::{ClosedLoop, Connection, Fmu, Record, Value};
use crate::study::{recorded, Case, ALL_CASES};
use fmi::schema::fmi2::{Causality, Fmi2ModelDescription, ScalarVariable, ScalarVariableElement};
use roxmltree::Node;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

pub const SSD_DEFAULT: &str = "SystemStructure.ssd";
pub const SSD_IDEAL_ACTIVE: &str = "IdealActive.ssd";
pub const SSD_IDEAL_SEMI_ACTIVE: &str = "IdealSemiActive.ssd";
/// Component names in the SSD (also the prefixes of the parameter names in the `.ssv` files).
pub const PLANT: &str = "plant";
pub const CONTROLLER: &str = "ctrl";
pub const PLANT_SOURCE: &str = "resources/IsolatedStructure.fmu";
pub const CONTROLLER_SOURCE: &str = "resources/MRDamperController.fmu";
/// The system's name (and the archive's default file stem).
pub const SYSTEM_NAME: &str = "IsolatedBuilding";

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// The SSD of a case's connection variant (`ideal` = [`crate::study::CaseSetup::ideal_output`]).
pub fn ssd_for(ideal: Option<&str>) -> &'static str {
    match ideal {
        None => SSD_DEFAULT,
        Some("f_d") => SSD_IDEAL_ACTIVE,
        Some(_) => SSD_IDEAL_SEMI_ACTIVE,
    }
}

/// The archive entry of a case's parameter set.
pub fn ssv_for(case: Case) -> String {
    format!("resources/case_{}.ssv", case.letter())
}

/// What goes into the archive besides the FMUs' own defaults.
#[derive(Clone, Debug, Default)]
pub struct WriteOptions {
    pub plant_fmu: PathBuf,
    pub controller_fmu: PathBuf,
    /// Put into every case's parameter set before the case's own settings (like `--param`).
    pub plant_parameters: Vec<(String, Value)>,
    /// Likewise for the controller (like `--ctrl`).
    pub controller_parameters: Vec<(String, Value)>,
    /// DefaultExperiment stopTime [s].
    pub stop_time: f64,
}

/// What [`write_ssp`] wrote.
#[derive(Clone, Debug)]
pub struct Written {
    pub stories: usize,
    pub v_max: f64,
    pub entries: Vec<String>,
}

fn read_zip_entry(zip_path: &Path, entry: &str) -> Result<Vec<u8>, String> {
    let f = std::fs::File::open(zip_path)
        .map_err(|e| format!("cannot open {}: {e}", zip_path.display()))?;
    let mut z = zip::ZipArchive::new(f)
        .map_err(|e| format!("{} is not a zip archive: {e}", zip_path.display()))?;
    let mut file = z
        .by_name(entry)
        .map_err(|e| format!("{}: no entry {entry}: {e}", zip_path.display()))?;
    let mut buf = Vec::new();
    file.read_to_end(&mut buf)
        .map_err(|e| format!("{}: reading {entry}: {e}", zip_path.display()))?;
    Ok(buf)
}

fn zip_entry_text(zip_path: &Path, entry: &str) -> Result<String, String> {
    String::from_utf8(read_zip_entry(zip_path, entry)?)
        .map_err(|e| format!("{}: {entry} is not UTF-8: {e}", zip_path.display()))
}

/// The variables of the FMU at `fmu`, read with the `fmi` crate's modelDescription parser straight
/// from the archive (nothing is extracted).
fn model_variables(fmu: &Path) -> Result<Vec<ScalarVariable>, String> {
    let text = zip_entry_text(fmu, "modelDescription.xml")?;
    let md: Fmi2ModelDescription = text
        .parse()
        .map_err(|e| format!("{}: modelDescription.xml: {e}", fmu.display()))?;
    Ok(md.model_variables.variables)
}

/// The name of a variable's type element (Real, Integer, ...).
fn type_name(v: &ScalarVariable) -> &'static str {
    match v.elem {
        ScalarVariableElement::Real(_) => "Real",
        ScalarVariableElement::Integer(_) => "Integer",
        ScalarVariableElement::Boolean(_) => "Boolean",
        ScalarVariableElement::String => "String",
        ScalarVariableElement::Enumeration => "Enumeration",
    }
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

fn real_text(x: f64) -> Result<String, String> {
    if !x.is_finite() {
        return Err(format!("parameter value {x} is not finite"));
    }
    Ok(ryu::Buffer::new().format_finite(x).to_string())
}

/// Keep the last value of each name, at the position of its first appearance.
fn dedup(list: Vec<(String, Value)>) -> Vec<(String, Value)> {
    let mut out: Vec<(String, Value)> = Vec::new();
    for (n, v) in list {
        match out.iter_mut().find(|(m, _)| *m == n) {
            Some(e) => e.1 = v,
            None => out.push((n, v)),
        }
    }
    out
}

/// The `.ssv` text of a parameter set.
pub fn ssv_text(
    name: &str,
    description: &str,
    parameters: &[(String, Value)],
) -> Result<String, String> {
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" version=\"1.0\" name=\"{}\" description=\"{}\">\n  <ssv:Parameters>\n",
        xml_escape(name),
        xml_escape(description)
    ));
    for (n, v) in parameters {
        let value = match v {
            Value::Real(x) => format!(
                "<ssv:Real value=\"{}\"/>",
                real_text(*x).map_err(|e| format!("{n}: {e}"))?
            ),
            Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
            Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        };
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{}\">{value}</ssv:Parameter>\n",
            xml_escape(n)
        ));
    }
    s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    Ok(s)
}

/// The SSD text of one connection variant: `to_plant` is the controller output driving the plant
/// ("v" into `v`, or "f_d" / "f_sa" into `f_act`), `binding` the bound `.ssv`.
fn ssd_text(
    plant: &[ScalarVariable],
    ctrl: &[ScalarVariable],
    stories: usize,
    to_plant: Option<&str>,
    binding: &str,
    stop_time: f64,
    description: &str,
) -> Result<String, String> {
    let (c_out, p_in) = match to_plant {
        None => ("v", "v"),
        Some(o) => (o, "f_act"),
    };
    let (to_ctrl, _) = crate::cosim::standard_connections(stories, None);
    let connector = |name: &str, kind: &str, ty: &str| {
        let ty = match ty {
            "Real" | "Integer" | "Boolean" | "String" => format!("<ssc:{ty}/>"),
            "Enumeration" => String::new(), // would need a name; the FMU's type applies
            _ => String::new(),
        };
        format!(
            "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{ty}</ssd:Connector>\n",
            xml_escape(name)
        )
    };
    let kind_of = |vars: &[ScalarVariable],
                   name: &str,
                   causality: Causality|
     -> Result<&'static str, String> {
        vars.iter()
            .find(|v| v.name == name && v.causality == causality)
            .map(type_name)
            .ok_or_else(|| format!("the FMU has no {causality} named \"{name}\""))
    };
    // Plant: inputs that are connected (FMPy requires every declared input to be connected),
    // every output (FMPy records declared connectors only).
    let mut p = String::new();
    p.push_str(&connector(
        "ag",
        "input",
        kind_of(plant, "ag", Causality::Input)?,
    ));
    p.push_str(&connector(
        p_in,
        "input",
        kind_of(plant, p_in, Causality::Input)?,
    ));
    for v in plant.iter().filter(|v| v.causality == Causality::Output) {
        p.push_str(&connector(&v.name, "output", type_name(v)));
    }
    let mut c = String::new();
    for cn in &to_ctrl {
        c.push_str(&connector(
            &cn.to,
            "input",
            kind_of(ctrl, &cn.to, Causality::Input)?,
        ));
    }
    for v in ctrl.iter().filter(|v| v.causality == Causality::Output) {
        c.push_str(&connector(&v.name, "output", type_name(v)));
    }
    kind_of(ctrl, c_out, Causality::Output)?;
    let mut conns = String::new();
    let conn = |se: Option<&str>, sc: &str, ee: &str, ec: &str| {
        let se = se
            .map(|e| format!(" startElement=\"{e}\""))
            .unwrap_or_default();
        format!("      <ssd:Connection{se} startConnector=\"{}\" endElement=\"{ee}\" endConnector=\"{}\"/>\n", xml_escape(sc), xml_escape(ec))
    };
    conns.push_str(&conn(None, "ag", PLANT, "ag"));
    for cn in &to_ctrl {
        conns.push_str(&conn(Some(PLANT), &cn.from, CONTROLLER, &cn.to));
    }
    conns.push_str(&conn(Some(CONTROLLER), c_out, PLANT, p_in));
    Ok(format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="{NS_SSC}" xmlns:ssd="{NS_SSD}" version="1.0" name="{SYSTEM_NAME}" generationTool="mr-isolation-fmu master (cosim)">
  <ssd:System name="{SYSTEM_NAME}" description="{}">
    <ssd:Connectors>
      <ssd:Connector name="ag" kind="input" description="ground acceleration [m/s2]"><ssc:Real/></ssd:Connector>
    </ssd:Connectors>
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="{binding}"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="{PLANT}" type="application/x-fmu-sharedlibrary" source="{PLANT_SOURCE}">
        <ssd:Connectors>
{p}        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="{CONTROLLER}" type="application/x-fmu-sharedlibrary" source="{CONTROLLER_SOURCE}">
        <ssd:Connectors>
{c}        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{conns}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{}"/>
</ssd:SystemStructureDescription>
"#,
        xml_escape(description),
        real_text(stop_time)?
    ))
}

/// Write the archive `out` from the packed FMUs: the three SSD variants, both FMUs and the
/// parameter sets of the ten study cases (each: `opts`' parameters, then the case's settings of
/// [`Case::setup`]).
pub fn write_ssp(out: &Path, opts: &WriteOptions) -> Result<Written, String> {
    let plant = model_variables(&opts.plant_fmu)?;
    let ctrl = model_variables(&opts.controller_fmu)?;
    let stories = (1..)
        .take_while(|i| {
            plant
                .iter()
                .any(|v| v.name == format!("x[{i}]") && v.causality == Causality::Output)
        })
        .count();
    if stories == 0 {
        return Err(format!(
            "{} has no outputs x[1], x[2], ...: not an IsolatedStructure FMU",
            opts.plant_fmu.display()
        ));
    }
    let v_max = match opts
        .controller_parameters
        .iter()
        .rev()
        .find(|(k, _)| k == "vMax")
    {
        Some((_, Value::Real(x))) => *x,
        Some((_, Value::Integer(i))) => *i as f64,
        _ => ctrl
            .iter()
            .find(|v| v.name == "vMax")
            .and_then(|v| match &v.elem {
                ScalarVariableElement::Real(r) => r.start,
                _ => None,
            })
            .unwrap_or(1.25),
    };
    let mut files: Vec<(String, Vec<u8>, bool)> = Vec::new();
    let variants = [
        (
            None,
            SSD_DEFAULT,
            Case::D,
            "SPEC 4 connections, ctrl.v -> plant.v",
        ),
        (
            Some("f_d"),
            SSD_IDEAL_ACTIVE,
            Case::I,
            "ideal active, ctrl.f_d -> plant.f_act",
        ),
        (
            Some("f_sa"),
            SSD_IDEAL_SEMI_ACTIVE,
            Case::J,
            "ideal semi-active, ctrl.f_sa -> plant.f_act",
        ),
    ];
    for (ideal, name, case, what) in variants {
        let d = format!("Base-isolated {stories}-story shear building with an MR damper and its controller ({what}); ground acceleration into the system input ag");
        let text = ssd_text(
            &plant,
            &ctrl,
            stories,
            ideal,
            &ssv_for(case),
            opts.stop_time,
            &d,
        )
        .map_err(|e| format!("{name}: {e}"))?;
        files.push((name.to_string(), text.into_bytes(), true));
    }
    for (src, entry) in [
        (&opts.plant_fmu, PLANT_SOURCE),
        (&opts.controller_fmu, CONTROLLER_SOURCE),
    ] {
        let bytes =
            std::fs::read(src).map_err(|e| format!("cannot read {}: {e}", src.display()))?;
        files.push((entry.to_string(), bytes, false));
    }
    for case in ALL_CASES {
        let setup = case.setup(v_max);
        let mut ps: Vec<(String, Value)> = Vec::new();
        ps.extend(
            opts.plant_parameters
                .iter()
                .map(|(n, v)| (format!("{PLANT}.{n}"), *v)),
        );
        ps.extend(
            setup
                .plant
                .iter()
                .map(|(n, v)| (format!("{PLANT}.{n}"), *v)),
        );
        ps.extend(
            opts.controller_parameters
                .iter()
                .map(|(n, v)| (format!("{CONTROLLER}.{n}"), *v)),
        );
        ps.extend(
            setup
                .controller
                .iter()
                .map(|(n, v)| (format!("{CONTROLLER}.{n}"), *v)),
        );
        let ps = dedup(ps);
        let desc = format!(
            "case ({}): {}; run with {}",
            case.letter(),
            case.label(),
            ssd_for(setup.ideal_output)
        );
        files.push((
            ssv_for(case),
            ssv_text(&format!("case_{}", case.letter()), &desc, &ps)?.into_bytes(),
            true,
        ));
    }
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let tmp = out.with_extension("ssp.part");
    let io = |e: &dyn std::fmt::Display| format!("writing {}: {e}", tmp.display());
    {
        let f = std::fs::File::create(&tmp).map_err(|e| io(&e))?;
        let mut z = zip::ZipWriter::new(f);
        for (name, bytes, deflate) in &files {
            let method = if *deflate {
                zip::CompressionMethod::Deflated
            } else {
                zip::CompressionMethod::Stored
            };
            let o = zip::write::SimpleFileOptions::default()
                .compression_method(method)
                .unix_permissions(0o644);
            z.start_file(name.as_str(), o).map_err(|e| io(&e))?;
            z.write_all(bytes).map_err(|e| io(&e))?;
        }
        z.finish().map_err(|e| io(&e))?;
    }
    std::fs::rename(&tmp, out)
        .map_err(|e| format!("cannot move {} to {}: {e}", tmp.display(), out.display()))?;
    Ok(Written {
        stories,
        v_max,
        entries: files.into_iter().map(|f| f.0).collect(),
    })
}

/// A connection of the SSD between two components (system connections are in [`SspSystem::inputs`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SspConnection {
    pub from_element: String,
    pub from: String,
    pub to_element: String,
    pub to: String,
}

/// A component of the SSD.
#[derive(Clone, Debug, PartialEq)]
pub struct SspComponent {
    pub name: String,
    /// The archive entry of its FMU.
    pub source: String,
    /// (connector name, kind) as declared.
    pub connectors: Vec<(String, String)>,
}

/// One parsed system: what [`run_ssp`] needs.
#[derive(Clone, Debug, PartialEq)]
pub struct SspSystem {
    /// The SSD entry it was read from.
    pub ssd: String,
    pub name: String,
    pub components: Vec<SspComponent>,
    /// System input connector -> (component, connector).
    pub inputs: Vec<(String, String, String)>,
    pub connections: Vec<SspConnection>,
    /// (component, variable, value) in the order to apply (later wins).
    pub parameters: Vec<(String, String, Value)>,
    /// Where the parameters came from (archive entries, or "inline").
    pub parameter_sources: Vec<String>,
    /// DefaultExperiment (startTime, stopTime), if given.
    pub default_experiment: (Option<f64>, Option<f64>),
}

fn elems<'a, 'i>(
    n: Node<'a, 'i>,
    ns: &'static str,
    name: &'static str,
) -> impl Iterator<Item = Node<'a, 'i>> {
    n.children().filter(move |c| {
        c.is_element() && c.tag_name().name() == name && c.tag_name().namespace() == Some(ns)
    })
}

fn elem<'a, 'i>(n: Node<'a, 'i>, ns: &'static str, name: &'static str) -> Option<Node<'a, 'i>> {
    elems(n, ns, name).next()
}

fn req<'a>(n: Node<'a, '_>, attr: &str, what: &str) -> Result<&'a str, String> {
    n.attribute(attr).ok_or_else(|| {
        format!(
            "{what} <{}> lacks the attribute {attr}",
            n.tag_name().name()
        )
    })
}

/// (name, value) of a ParameterSet element.
fn parameter_set(set: Node, what: &str) -> Result<Vec<(String, Value)>, String> {
    if set.tag_name().name() != "ParameterSet" || set.tag_name().namespace() != Some(NS_SSV) {
        return Err(format!("{what}: not an ssv:ParameterSet"));
    }
    let mut out = Vec::new();
    let Some(ps) = elem(set, NS_SSV, "Parameters") else {
        return Ok(out);
    };
    for p in elems(ps, NS_SSV, "Parameter") {
        let name = req(p, "name", what)?;
        let ty = p
            .children()
            .find(|c| c.is_element())
            .ok_or_else(|| format!("{what}: parameter {name} has no value"))?;
        let text = req(ty, "value", what)?.trim();
        let bad = |t: &str| format!("{what}: parameter {name}: \"{text}\" is not a valid {t}");
        let v = match ty.tag_name().name() {
            "Real" => Value::Real(text.parse::<f64>().map_err(|_| bad("Real"))?),
            "Integer" => Value::Integer(text.parse::<i32>().map_err(|_| bad("Integer"))?),
            "Boolean" => Value::Boolean(match text {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("Boolean")),
            }),
            t => return Err(format!("{what}: parameter {name} is of type {t}, which this master cannot set (Real, Integer, Boolean only)")),
        };
        out.push((name.to_string(), v));
    }
    Ok(out)
}

fn ssv_from_archive(ssp: &Path, entry: &str) -> Result<Vec<(String, Value)>, String> {
    let text = zip_entry_text(ssp, entry)?;
    let doc = roxmltree::Document::parse(&text)
        .map_err(|e| format!("{}: {entry}: {e}", ssp.display()))?;
    parameter_set(doc.root_element(), &format!("{}: {entry}", ssp.display()))
}

/// The parameters of the ParameterBindings of `el` (names with the binding's prefix prepended).
fn bindings(
    ssp: &Path,
    ssd: &str,
    el: Node,
    sources: &mut Vec<String>,
) -> Result<Vec<(String, Value)>, String> {
    let what = format!("{}: {ssd}", ssp.display());
    let mut out = Vec::new();
    let Some(bs) = elem(el, NS_SSD, "ParameterBindings") else {
        return Ok(out);
    };
    for b in elems(bs, NS_SSD, "ParameterBinding") {
        if elem(b, NS_SSD, "ParameterMapping").is_some() {
            return Err(format!("{what}: ParameterMapping is not supported"));
        }
        if b.attribute("sourceBase").is_some_and(|s| s != "SSD") {
            return Err(format!(
                "{what}: ParameterBinding sourceBase=\"component\" is not supported"
            ));
        }
        let prefix = b.attribute("prefix").unwrap_or("");
        let set = match b.attribute("source") {
            Some(src) => {
                // Relative to the SSD, which sits at the archive root.
                let entry = src.trim_start_matches("./");
                if entry.contains("://") || entry.starts_with('/') {
                    return Err(format!(
                        "{what}: parameter source {src} is not inside the archive"
                    ));
                }
                sources.push(entry.to_string());
                ssv_from_archive(ssp, entry)?
            }
            None => {
                let pv = elem(b, NS_SSD, "ParameterValues").ok_or_else(|| {
                    format!("{what}: a ParameterBinding without source needs ParameterValues")
                })?;
                let set = pv
                    .children()
                    .find(|c| c.is_element())
                    .ok_or_else(|| format!("{what}: empty ParameterValues"))?;
                sources.push("inline".into());
                parameter_set(set, &what)?
            }
        };
        out.extend(set.into_iter().map(|(n, v)| (format!("{prefix}{n}"), v)));
    }
    Ok(out)
}

/// What to run from an archive: `""` the default SSD with its own bindings; a case letter
/// (`"d"`) the SSD of that case's connection variant with `resources/case_d.ssv` in place of the
/// SSD's system-level bindings; `"NAME.ssd"` that SSD with its bindings; `"ENTRY.ssv"` the default
/// SSD with that parameter set in place of its system-level bindings.
pub fn read_ssp(ssp: &Path, selection: &str) -> Result<SspSystem, String> {
    let sel = selection.trim();
    let (ssd, replace): (String, Option<String>) = if sel.is_empty() {
        (SSD_DEFAULT.into(), None)
    } else if let Some(case) = (sel.len() == 1)
        .then(|| sel.chars().next().and_then(Case::from_letter))
        .flatten()
    {
        (
            ssd_for(case.setup(1.0).ideal_output).into(),
            Some(ssv_for(case)),
        )
    } else if sel.ends_with(".ssd") {
        (sel.into(), None)
    } else if sel.ends_with(".ssv") {
        (SSD_DEFAULT.into(), Some(sel.into()))
    } else {
        return Err(format!(
            "\"{sel}\" is not a case letter (a-j), an .ssd or an .ssv entry of the archive"
        ));
    };
    let text = zip_entry_text(ssp, &ssd)?;
    let what = format!("{}: {ssd}", ssp.display());
    let doc = roxmltree::Document::parse(&text).map_err(|e| format!("{what}: {e}"))?;
    let root = doc.root_element();
    if root.tag_name().name() != "SystemStructureDescription"
        || root.tag_name().namespace() != Some(NS_SSD)
    {
        return Err(format!(
            "{what}: the root element is not ssd:SystemStructureDescription"
        ));
    }
    if !req(root, "version", &what)?.starts_with("1.") {
        return Err(format!(
            "{what}: SSD version {} (this reader knows 1.x)",
            root.attribute("version").unwrap_or("")
        ));
    }
    let system = elem(root, NS_SSD, "System").ok_or_else(|| format!("{what}: no System"))?;
    let name = req(system, "name", &what)?.to_string();
    let connectors = |n: Node| -> Result<Vec<(String, String)>, String> {
        match elem(n, NS_SSD, "Connectors") {
            None => Ok(vec![]),
            Some(cs) => elems(cs, NS_SSD, "Connector")
                .map(|c| {
                    Ok((
                        req(c, "name", &what)?.to_string(),
                        req(c, "kind", &what)?.to_string(),
                    ))
                })
                .collect(),
        }
    };
    let sys_connectors = connectors(system)?;
    let mut sources = Vec::new();
    let mut component_params: Vec<(String, String, Value)> = Vec::new();
    let mut components = Vec::new();
    if let Some(els) = elem(system, NS_SSD, "Elements") {
        for e in els.children().filter(|c| c.is_element()) {
            match e.tag_name().name() {
                "Component" => {
                    let ty = e.attribute("type").unwrap_or("application/x-fmu-sharedlibrary");
                    if ty != "application/x-fmu-sharedlibrary" {
                        return Err(format!("{what}: component {} is of type {ty}, not an FMU", e.attribute("name").unwrap_or("?")));
                    }
                    let cname = req(e, "name", &what)?.to_string();
                    let source = req(e, "source", &what)?.trim_start_matches("./").to_string();
                    for (n, v) in bindings(ssp, &ssd, e, &mut sources)? {
                        component_params.push((cname.clone(), n, v));
                    }
                    components.push(SspComponent { name: cname, source, connectors: connectors(e)? });
                }
                other => return Err(format!("{what}: element <{other}> is not supported (one flat system of FMU components only)")),
            }
        }
    }
    // System-level bindings take precedence over component-level ones (SSP 1.0): applied last.
    let system_params = match &replace {
        Some(entry) => {
            sources.push(entry.clone());
            ssv_from_archive(ssp, entry)?
        }
        None => bindings(ssp, &ssd, system, &mut sources)?,
    };
    let mut parameters = component_params;
    for (n, v) in system_params {
        let comp = components
            .iter()
            .find(|c| n.len() > c.name.len() && n.starts_with(&c.name) && n.as_bytes()[c.name.len()] == b'.')
            .ok_or_else(|| format!("{what}: parameter \"{n}\" does not name a component's variable (COMPONENT.NAME)"))?;
        parameters.push((comp.name.clone(), n[comp.name.len() + 1..].to_string(), v));
    }
    let mut inputs = Vec::new();
    let mut connections = Vec::new();
    if let Some(cs) = elem(system, NS_SSD, "Connections") {
        for c in elems(cs, NS_SSD, "Connection") {
            if c.children()
                .any(|t| t.is_element() && t.tag_name().namespace() == Some(NS_SSC))
            {
                return Err(format!(
                    "{what}: connection transformations are not supported"
                ));
            }
            let (se, sc) = (
                c.attribute("startElement"),
                req(c, "startConnector", &what)?,
            );
            let (ee, ec) = (c.attribute("endElement"), req(c, "endConnector", &what)?);
            match (se, ee) {
                (None, Some(ee)) => inputs.push((sc.to_string(), ee.to_string(), ec.to_string())),
                (Some(se), Some(ee)) => connections.push(SspConnection {
                    from_element: se.into(),
                    from: sc.into(),
                    to_element: ee.into(),
                    to: ec.into(),
                }),
                _ => {
                    return Err(format!(
                        "{what}: connection {sc} -> {ec} to a system output is not supported"
                    ))
                }
            }
        }
    }
    for (sc, _, _) in &inputs {
        if !sys_connectors.iter().any(|(n, k)| n == sc && k == "input") {
            return Err(format!(
                "{what}: connection from \"{sc}\", which is not an input connector of the system"
            ));
        }
    }
    let de = elem(root, NS_SSD, "DefaultExperiment");
    let num = |a: &str| {
        de.and_then(|d| d.attribute(a))
            .and_then(|s| s.trim().parse::<f64>().ok())
    };
    Ok(SspSystem {
        ssd,
        name,
        components,
        inputs,
        connections,
        parameters,
        parameter_sources: sources,
        default_experiment: (num("startTime"), num("stopTime")),
    })
}

static RUN_COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Run an archive (see [`read_ssp`] for `selection`) with [`ClosedLoop`] over the ground
/// acceleration samples `ag` at step `h` (SPEC 4 order). The component that the system input is
/// connected to (at its `ag`) is the plant, the other the controller. The record has the columns
/// of [`crate::study::recorded`] (those the FMUs have) and every other declared Real connector,
/// named `plant.NAME` and `ctrl.NAME`.
pub fn run_ssp(path: &Path, selection: &str, ag: &[f64], h: f64) -> Result<Record, String> {
    let sys = read_ssp(path, selection)?;
    let what = format!("{}: {}", path.display(), sys.ssd);
    if sys.components.len() != 2 {
        return Err(format!(
            "{what}: {} components; this master runs a plant and a controller",
            sys.components.len()
        ));
    }
    if sys.inputs.len() != 1 || sys.inputs[0].2 != "ag" {
        return Err(format!(
            "{what}: needs exactly one system input, connected to the plant's ag (found {:?})",
            sys.inputs
        ));
    }
    let plant_name = sys.inputs[0].1.clone();
    let pi = sys
        .components
        .iter()
        .position(|c| c.name == plant_name)
        .ok_or_else(|| {
            format!("{what}: the system input goes to \"{plant_name}\", which is not a component")
        })?;
    let (pc, cc) = (&sys.components[pi], &sys.components[1 - pi]);
    let mut to_ctrl = Vec::new();
    let mut to_plant = Vec::new();
    for c in &sys.connections {
        if c.from_element == pc.name && c.to_element == cc.name {
            to_ctrl.push(Connection::new(&c.from, &c.to));
        } else if c.from_element == cc.name && c.to_element == pc.name {
            to_plant.push(Connection::new(&c.from, &c.to));
        } else {
            return Err(format!(
                "{what}: connection {}.{} -> {}.{} is not between the plant and the controller",
                c.from_element, c.from, c.to_element, c.to
            ));
        }
    }
    // Extract the FMUs next to each other in a fresh directory, removed afterwards.
    let dir = std::env::temp_dir().join(format!(
        "ssp-run-{}-{}",
        std::process::id(),
        RUN_COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let result = (|| {
        let mut fmus = Vec::new();
        for (i, comp) in [pc, cc].into_iter().enumerate() {
            let file = dir.join(format!(
                "{i}-{}",
                Path::new(&comp.source)
                    .file_name()
                    .and_then(|s| s.to_str())
                    .unwrap_or("component.fmu")
            ));
            std::fs::write(&file, read_zip_entry(path, &comp.source)?)
                .map_err(|e| format!("cannot write {}: {e}", file.display()))?;
            let mut fmu = Fmu::load(&comp.name, &file)?;
            for (_, n, v) in sys.parameters.iter().filter(|p| p.0 == comp.name) {
                fmu.set_parameter(n, *v)
                    .map_err(|e| format!("{what}: parameter {}.{n}: {e}", comp.name))?;
            }
            fmus.push(fmu);
        }
        let ctrl = fmus.pop().unwrap();
        let plant = fmus.pop().unwrap();
        let (pr0, cr0) = recorded(plant.stories());
        let mut pr: Vec<String> = pr0.into_iter().filter(|s| plant.has(s)).collect();
        let mut cr: Vec<String> = cr0.into_iter().filter(|s| ctrl.has(s)).collect();
        let any = [Causality::Output, Causality::Input];
        for (list, fmu, comp) in [(&mut pr, &plant, pc), (&mut cr, &ctrl, cc)] {
            for (name, _) in &comp.connectors {
                if !list.contains(name) && fmu.real_vr(name, &any).is_ok() {
                    list.push(name.clone());
                }
            }
        }
        let mut lp = ClosedLoop::new(plant, ctrl, &to_ctrl, &to_plant)
            .map_err(|e| format!("{what}: {e}"))?;
        let prs: Vec<&str> = pr.iter().map(String::as_str).collect();
        let crs: Vec<&str> = cr.iter().map(String::as_str).collect();
        lp.run(ag, h, &prs, &crs, 1)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::{run_case, StudyConfig};

    fn fmu(name: &str) -> PathBuf {
        let p = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../target/fmu")
            .join(format!("{name}.fmu"));
        assert!(
            p.exists(),
            "{} is missing: run `cargo run --release -p packer` first",
            p.display()
        );
        p
    }

    #[test]
    fn parameter_set_round_trip() {
        let ps = vec![
            ("plant.damperModel".to_string(), Value::Integer(1)),
            ("plant.isolationLocked".into(), Value::Boolean(false)),
            ("ctrl.rho".into(), Value::Real(0.1)),
            ("ctrl.tiny".into(), Value::Real(1e-300)),
            ("a&b".into(), Value::Real(-36.2)),
        ];
        let text = ssv_text("s", "x < y", &ps).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        assert_eq!(parameter_set(doc.root_element(), "test").unwrap(), ps);
        assert!(ssv_text("s", "", &[("x".into(), Value::Real(f64::NAN))]).is_err());
    }

    #[test]
    fn archive_runs_like_the_study() {
        let (plant, ctrl) = (fmu("IsolatedStructure"), fmu("MRDamperController"));
        let out = std::env::temp_dir().join(format!("ssp-unit-{}.ssp", std::process::id()));
        let opts = WriteOptions {
            plant_fmu: plant.clone(),
            controller_fmu: ctrl.clone(),
            stop_time: 1.0,
            ..Default::default()
        };
        let w = write_ssp(&out, &opts).unwrap();
        assert_eq!(w.stories, 4);
        let sys = read_ssp(&out, "").unwrap();
        assert_eq!(sys.parameter_sources, vec![ssv_for(Case::D)]);
        assert_eq!(
            sys.inputs,
            vec![("ag".to_string(), PLANT.to_string(), "ag".to_string())]
        );
        assert_eq!(sys.connections.len(), 2 * 4 + 2);
        assert_eq!(read_ssp(&out, "i").unwrap().ssd, SSD_IDEAL_ACTIVE);
        assert!(read_ssp(&out, "z").is_err() && read_ssp(&out, "resources/none.ssv").is_err());
        let h = 1e-3;
        let ag: Vec<f64> = semiactive::excitation::BandLimitedRandom {
            seed: 7,
            rms: 0.5,
            duration: 0.3,
            dt: h,
            ..Default::default()
        }
        .samples();
        let cfg = StudyConfig {
            plant_fmu: plant,
            controller_fmu: ctrl,
            stories: 4,
            ag: ag.clone(),
            h,
            plant_parameters: vec![],
            controller_parameters: vec![],
            v_max: w.v_max,
        };
        for case in [Case::A, Case::D, Case::E, Case::J] {
            let (want, _) = run_case(&cfg, case).unwrap();
            let got = run_ssp(&out, &case.letter().to_string(), &ag, h).unwrap();
            assert_eq!(got.rows.len(), want.rows.len());
            for c in &want.columns {
                assert_eq!(
                    got.column(c),
                    want.column(c),
                    "case ({}) column {c}",
                    case.letter()
                );
            }
        }
        std::fs::remove_file(&out).unwrap();
    }
}
