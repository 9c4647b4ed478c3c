//! modelDescription.xml generation and the content-derived GUID.
//!
//! Written with `format!` rather than an XML crate: the output is a fixed, flat schema, and the
//! only subtlety (escaping attribute text) is handled by [`escape`]. The FMU regenerates this text
//! at fmi2Instantiate to check the GUID it is given, so the generator lives inside the FMU binary.

use crate::variables::{
    Causality, EnumerationType, Initial, Unit, VarType, Variability, Variable, VariableTable, Vr,
};
use sha2::{Digest, Sha256};
use std::fmt::Write;

/// The FMI 2.0 log categories every FMU of this project declares. The status categories report
/// errors and warnings; the other two are debug categories switched by fmi2SetDebugLogging.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Calls that return fmi2Error or fmi2Fatal, with the reason (always logged)",
    ),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    (
        "logStatusDiscard",
        "Steps that return fmi2Discard, with the reason",
    ),
    (
        "logEvents",
        "State machine transitions and initialization results",
    ),
    ("logCalls", "Every FMI function call with its arguments"),
];

#[derive(Clone, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub tolerance: Option<f64>,
}

/// The FMU version and generation tool every FMU built with this layer declares.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
pub const GENERATION_TOOL: &str = concat!("mr-isolation-fmu packer ", env!("CARGO_PKG_VERSION"));

/// The default experiment of every FMU of this project: 10 s with the 1 ms communication step.
pub const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 10.0,
    step_size: 1e-3,
    tolerance: None,
};

/// Everything that goes into modelDescription.xml.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    pub model_name: String,
    pub model_identifier: &'static str,
    pub description: String,
    pub version: &'static str,
    pub generation_tool: &'static str,
    pub units: Vec<Unit>,
    pub default_experiment: DefaultExperiment,
    pub table: VariableTable,
}

impl ModelInfo {
    /// The description of the model `identifier` (also its name) with the variables of `table`,
    /// declaring the units they name and the enumeration types of the selectors it declared
    /// (those of Enumeration variables in the XML, every one on the documentation page), with the
    /// project's version, generation tool and [`DEFAULT_EXPERIMENT`].
    pub fn new(
        identifier: &'static str,
        description: impl Into<String>,
        table: VariableTable,
    ) -> Self {
        ModelInfo {
            model_name: identifier.to_string(),
            model_identifier: identifier,
            description: description.into(),
            version: VERSION,
            generation_tool: GENERATION_TOOL,
            units: table.used_units(),
            default_experiment: DEFAULT_EXPERIMENT,
            table,
        }
    }

    /// The enumeration types of the table's selectors.
    pub fn enumerations(&self) -> &[EnumerationType] {
        self.table.enumerations()
    }
}

pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// A GUID derived from the description's content: the first 128 bits of SHA-256 of the XML text
/// generated with an empty guid attribute, in the usual 8-4-4-4-12 form.
pub fn content_guid(info: &ModelInfo) -> String {
    let digest = Sha256::digest(render(info, "").as_bytes());
    let h: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// The complete modelDescription.xml text.
pub fn model_description_xml(info: &ModelInfo) -> String {
    render(info, &content_guid(info))
}

fn render(info: &ModelInfo, guid: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" version="{}" generationTool="{}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        escape(&info.model_name),
        guid,
        escape(&info.description),
        info.version,
        escape(info.generation_tool)
    );
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        info.model_identifier
    );

    let _ = writeln!(w, "  <UnitDefinitions>");
    for u in &info.units {
        let mut base = String::new();
        for (name, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("A", u.a)] {
            if e != 0 {
                let _ = write!(base, r#" {name}="{e}""#);
            }
        }
        let _ = writeln!(
            w,
            r#"    <Unit name="{}"><BaseUnit{base}/></Unit>"#,
            escape(u.name)
        );
    }
    let _ = writeln!(w, "  </UnitDefinitions>");

    // Only the enumeration types a variable declares: the others (a selector's choices kept for
    // the documentation page, its variable an Integer) have no place in the XML.
    let declared: Vec<&EnumerationType> = info
        .enumerations()
        .iter()
        .filter(|e| {
            info.table.vars.iter().any(
                |v| matches!(v.var_type, VarType::Enumeration { type_name } if type_name == e.name),
            )
        })
        .collect();
    if !declared.is_empty() {
        let _ = writeln!(w, "  <TypeDefinitions>");
        for e in declared {
            let _ = writeln!(
                w,
                r#"    <SimpleType name="{}" description="{}">"#,
                e.name,
                escape(e.description)
            );
            let _ = writeln!(w, "      <Enumeration>");
            for (name, value, desc) in &e.items {
                let _ = writeln!(
                    w,
                    r#"        <Item name="{name}" value="{value}" description="{}"/>"#,
                    escape(desc)
                );
            }
            let _ = writeln!(w, "      </Enumeration>");
            let _ = writeln!(w, "    </SimpleType>");
        }
        let _ = writeln!(w, "  </TypeDefinitions>");
    }

    let _ = writeln!(w, "  <LogCategories>");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            w,
            r#"    <Category name="{name}" description="{}"/>"#,
            escape(desc)
        );
    }
    let _ = writeln!(w, "  </LogCategories>");

    let d = &info.default_experiment;
    let tol = d
        .tolerance
        .map_or(String::new(), |t| format!(r#" tolerance="{t}""#));
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}"{tol} stepSize="{}"/>"#,
        d.start_time, d.stop_time, d.step_size
    );

    let _ = writeln!(w, "  <ModelVariables>");
    for (i, v) in info.table.vars.iter().enumerate() {
        let _ = writeln!(w, "    <!-- index {} -->", i + 1);
        let initial = v.initial.map_or(String::new(), |i| {
            format!(r#" initial="{}""#, initial_name(i))
        });
        let _ = writeln!(
            w,
            r#"    <ScalarVariable name="{}" valueReference="{i}" description="{}" causality="{}" variability="{}"{initial}>"#,
            escape(&v.name),
            escape(&v.description),
            causality_name(v.causality),
            variability_name(v.variability),
        );
        let mut attrs = String::new();
        match &v.var_type {
            VarType::Real { unit } => {
                if let Some(u) = unit {
                    let _ = write!(attrs, r#" unit="{}""#, escape(u));
                }
            }
            VarType::Enumeration { type_name } => {
                let _ = write!(attrs, r#" declaredType="{type_name}""#);
            }
            VarType::Integer | VarType::Boolean => {}
        }
        let is_int = matches!(v.var_type, VarType::Integer | VarType::Enumeration { .. });
        let num = |x: f64| {
            if is_int {
                format!("{}", x as i64)
            } else {
                format!("{x}")
            }
        };
        if !matches!(v.var_type, VarType::Boolean) {
            if let Some(lo) = v.min {
                let _ = write!(attrs, r#" min="{}""#, num(lo));
            }
            if let Some(hi) = v.max {
                let _ = write!(attrs, r#" max="{}""#, num(hi));
            }
        }
        if let Some(s) = v.start {
            let s = match v.var_type {
                VarType::Boolean => (if s != 0.0 { "true" } else { "false" }).to_string(),
                _ => num(s),
            };
            let _ = write!(attrs, r#" start="{s}""#);
        }
        let _ = writeln!(w, "      <{}{attrs}/>", v.var_type.name());
        let _ = writeln!(w, "    </ScalarVariable>");
    }
    let _ = writeln!(w, "  </ModelVariables>");

    // ModelStructure: 1-based indices. Outputs list their direct feedthrough inputs; initial
    // unknowns (outputs and calculated parameters) depend on every exact parameter and input.
    let index_list = |vrs: &mut dyn Iterator<Item = Vr>| {
        vrs.map(|vr| (vr.0 + 1).to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    // The variables that `keep` keeps, with their 0-based indices.
    let indexed_where = |keep: fn(&Variable) -> bool| -> Vec<(usize, &Variable)> {
        info.table
            .vars
            .iter()
            .enumerate()
            .filter(|(_, v)| keep(v))
            .collect()
    };
    let knowns: Vec<Vr> = indexed_where(|v| {
        v.causality == Causality::Input
            || (v.causality == Causality::Parameter && v.initial == Some(Initial::Exact))
    })
    .iter()
    .map(|(i, _)| Vr(*i as u32))
    .collect();
    let _ = writeln!(w, "  <ModelStructure>");
    let outputs = indexed_where(|v| v.causality == Causality::Output);
    if !outputs.is_empty() {
        let _ = writeln!(w, "    <Outputs>");
        for (i, v) in &outputs {
            let deps = v.dependencies.as_deref().unwrap_or(&[]);
            let _ = writeln!(
                w,
                r#"      <Unknown index="{}" dependencies="{}"/>"#,
                i + 1,
                index_list(&mut deps.iter().copied())
            );
        }
        let _ = writeln!(w, "    </Outputs>");
    }
    let initial_unknowns = indexed_where(|v| {
        (v.causality == Causality::Output && v.initial != Some(Initial::Exact))
            || v.causality == Causality::CalculatedParameter
    });
    if !initial_unknowns.is_empty() {
        let _ = writeln!(w, "    <InitialUnknowns>");
        for (i, _) in &initial_unknowns {
            let _ = writeln!(
                w,
                r#"      <Unknown index="{}" dependencies="{}"/>"#,
                i + 1,
                index_list(&mut knowns.iter().copied())
            );
        }
        let _ = writeln!(w, "    </InitialUnknowns>");
    }
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    x
}

/// documentation/index.html: the model's own introduction (HTML) followed by a table of every
/// variable with its causality, unit, start value, range and description, from the table.
pub fn documentation_html(info: &ModelInfo, intro_html: &str) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{0}</title>\
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}table{{border-collapse:collapse}}\
td,th{{border:1px solid #999;padding:2px 6px;text-align:left}}pre{{background:#f4f4f4;padding:.5em}}</style>\
</head><body>\n<h1>{0}</h1>\n<p>{1}</p>\n<p>GUID {2}, FMI 2.0 Co-Simulation, model identifier <code>{3}</code>.</p>\n{4}\n",
        escape(&info.model_name),
        escape(&info.description),
        content_guid(info),
        info.model_identifier,
        intro_html
    );
    for e in info.enumerations() {
        let _ = write!(
            h,
            "<h2>Choices {}</h2><p>{}</p><ul>",
            e.name,
            escape(e.description)
        );
        for (name, value, desc) in &e.items {
            let _ = write!(h, "<li><code>{value}</code> {name}: {}</li>", escape(desc));
        }
        h.push_str("</ul>\n");
    }
    h.push_str("<h2>Variables</h2>\n<table><tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n");
    for v in &info.table.vars {
        let unit = match &v.var_type {
            VarType::Real { unit: Some(u) } => escape(u),
            _ => String::new(),
        };
        let start = match (v.start, &v.var_type) {
            (Some(s), VarType::Boolean) => (if s != 0.0 { "true" } else { "false" }).to_string(),
            (Some(s), _) => format!("{s}"),
            (None, _) => String::new(),
        };
        let range = if v.min.is_some() || v.max.is_some() {
            v.range_text()
        } else {
            String::new()
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{unit}</td><td>{start}</td><td>{range}</td><td>{}</td></tr>",
            escape(&v.name),
            causality_name(v.causality),
            v.var_type.name(),
            escape(&v.description)
        );
    }
    h.push_str("</table>\n</body></html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    fn choices(name: &'static str) -> EnumerationType {
        EnumerationType {
            name,
            description: "Which one",
            items: vec![("low", 1, "The low one"), ("high", 3, "The high one")],
        }
    }

    #[test]
    fn a_selector_is_an_integer_whose_choices_the_table_records_for_the_documentation() {
        let mut t = VariableTable::new();
        let integer = t.choice_parameter("mode", choices("Mode"), 3, "Mode: 1 low, 3 high");
        let enumerated = t.enum_parameter("kind", choices("Kind"), 1, "Kind of it");
        let var = t.get(integer.0).unwrap();
        assert_eq!(var.var_type, VarType::Integer);
        assert_eq!(
            (var.start, var.min, var.max),
            (Some(3.0), Some(1.0), Some(3.0))
        );
        assert_eq!(t.get(enumerated.0).unwrap().min, Some(1.0));
        let info = ModelInfo::new("M", "A model", t);
        let names: Vec<&str> = info.enumerations().iter().map(|e| e.name).collect();
        assert_eq!(names, ["Mode", "Kind"]);
        // In the XML only the type an Enumeration variable declares; on the page both.
        let xml = model_description_xml(&info);
        assert!(xml.contains(r#"<SimpleType name="Kind""#), "{xml}");
        assert!(!xml.contains(r#"<SimpleType name="Mode""#), "{xml}");
        let page = documentation_html(&info, "");
        assert!(
            page.contains("Choices Mode") && page.contains("Choices Kind"),
            "{page}"
        );
        assert!(page.contains("<code>3</code> high: The high one"), "{page}");
    }
}
