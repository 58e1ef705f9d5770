//! The modelDescription.xml (FMI 2.0) and the HTML documentation, both written from the
//! variable table so that they cannot disagree with what the FMU does.
//!
//! Plain string formatting: the document is small and its structure fixed by the standard.

use crate::fmu::instance::{Category, LOG_ALL, LOG_ALL_DESCRIPTION};
use crate::variables::{
    self, Binding, Causality, Enumeration, Initial, Kind, Variability, Variable, AERO_MODEL_TYPE,
    SOLVER_TYPE, VARIABLES,
};
use std::fmt::Write;

/// The model identifier: the name of the binary and the prefix-free C API it exports.
pub const MODEL_IDENTIFIER: &str = "AeroelasticWing";

/// One degree, in radians: the factor of the display units deg, deg/s, deg/s2.
const DEG_PER_RAD: f64 = 57.295_779_513_082_32;

/// A unit: name, SI base-unit exponents (kg, m, s, rad) and its display unit, if any.
struct Unit {
    name: &'static str,
    exponents: [(&'static str, i32); 4],
    display: Option<&'static str>,
}

const fn unit(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Unit {
    Unit {
        name,
        exponents: [("kg", kg), ("m", m), ("s", s), ("rad", rad)],
        display: None,
    }
}

const fn displayed(mut u: Unit, display: &'static str) -> Unit {
    u.display = Some(display);
    u
}

/// Every unit the table uses (a test checks that none is missing).
const UNITS: [Unit; 19] = [
    unit("m", 0, 1, 0, 0),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
    displayed(unit("rad", 0, 0, 0, 1), "deg"),
    displayed(unit("rad/s", 0, 0, -1, 1), "deg/s"),
    displayed(unit("rad/s2", 0, 0, -2, 1), "deg/s2"),
    unit("N", 1, 1, -2, 0),
    unit("N.m", 1, 2, -2, 0),
    unit("Hz", 0, 0, -1, 0),
    unit("s", 0, 0, 1, 0),
    unit("kg", 1, 0, 0, 0),
    unit("kg.m2", 1, 2, 0, 0),
    unit("N/m", 1, 0, -2, 0),
    unit("N.m/rad", 1, 2, -2, -1),
    unit("1/m2", 0, -2, 0, 0),
    unit("1/rad2", 0, 0, 0, -2),
    unit("kg/s", 1, 0, -1, 0),
    unit("kg.m2/s", 1, 2, -1, 0),
    unit("kg/m3", 1, -3, 0, 0),
];

/// The version of this crate, written into the modelDescription.
const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The FMI 2.0 co-simulation modelDescription.xml, exactly as packaged.
#[must_use]
pub fn model_description_fmi2() -> String {
    let mut xml = String::new();
    header(&mut xml);
    unit_definitions(&mut xml);
    type_definitions(&mut xml);
    log_categories(&mut xml);
    xml += "  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"0.001\"/>\n";
    model_variables(&mut xml);
    model_structure(&mut xml);
    xml += "</fmiModelDescription>\n";
    xml
}

fn header(xml: &mut String) {
    xml.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        xml,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{MODEL_IDENTIFIER}\"\n  \
         guid=\"{}\"\n  description=\"{}\"\n  author=\"AeroelasticWing contributors\"\n  \
         version=\"{VERSION}\"\n  copyright=\"AeroelasticWing contributors\"\n  \
         license=\"MIT OR Apache-2.0\"\n  generationTool=\"aeroelastic-wing {VERSION} (build-fmu)\"\n  \
         variableNamingConvention=\"flat\"\n  numberOfEventIndicators=\"0\">\n",
        variables::guid(),
        escape(DESCRIPTION),
    );
    let _ = writeln!(
        xml,
        "  <CoSimulation\n    modelIdentifier=\"{MODEL_IDENTIFIER}\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    canGetAndSetFMUstate=\"false\"\n    \
         canSerializeFMUstate=\"false\"\n    providesDirectionalDerivative=\"false\"/>"
    );
}

/// One sentence on what the model is.
const DESCRIPTION: &str = "Nonlinear pitch/plunge aeroelastic wing of O'Neil & Strganac (1998): \
    cubic springs, viscous and Coulomb damping, kinematic nonlinearities, Theodorsen aerodynamics";

fn unit_definitions(xml: &mut String) {
    xml.push_str("  <UnitDefinitions>\n");
    for u in &UNITS {
        let base: String = u
            .exponents
            .iter()
            .filter(|(_, e)| *e != 0)
            .map(|(k, e)| format!(" {k}=\"{e}\""))
            .collect();
        let _ = write!(
            xml,
            "    <Unit name=\"{}\">\n      <BaseUnit{base}/>\n",
            u.name
        );
        if let Some(d) = u.display {
            let _ = writeln!(
                xml,
                "      <DisplayUnit name=\"{d}\" factor=\"{DEG_PER_RAD}\"/>"
            );
        }
        xml.push_str("    </Unit>\n");
    }
    xml.push_str("  </UnitDefinitions>\n");
}

fn type_definitions(xml: &mut String) {
    xml.push_str("  <TypeDefinitions>\n");
    for e in [&SOLVER_TYPE, &AERO_MODEL_TYPE] {
        enumeration_type(xml, e);
    }
    xml.push_str("  </TypeDefinitions>\n");
}

fn enumeration_type(xml: &mut String, e: &Enumeration) {
    let _ = writeln!(
        xml,
        "    <SimpleType name=\"{}\" description=\"{}\">\n      <Enumeration>",
        e.name,
        escape(e.description)
    );
    for (name, value, description) in e.items {
        let _ = writeln!(
            xml,
            "        <Item name=\"{name}\" value=\"{value}\" description=\"{}\"/>",
            escape(description)
        );
    }
    xml.push_str("      </Enumeration>\n    </SimpleType>\n");
}

fn log_categories(xml: &mut String) {
    xml.push_str("  <LogCategories>\n");
    let categories = Category::ALL.iter().map(|c| (c.name(), c.description()));
    for (name, description) in categories.chain([(LOG_ALL, LOG_ALL_DESCRIPTION)]) {
        let _ = writeln!(
            xml,
            "    <Category name=\"{name}\" description=\"{description}\"/>"
        );
    }
    xml.push_str("  </LogCategories>\n");
}

fn model_variables(xml: &mut String) {
    xml.push_str("  <ModelVariables>\n");
    for (vr, v) in VARIABLES.iter().enumerate() {
        let _ = writeln!(xml, "    <!-- index {} -->", vr + 1);
        scalar_variable(xml, vr, v);
    }
    xml.push_str("  </ModelVariables>\n");
}

fn scalar_variable(xml: &mut String, vr: usize, v: &Variable) {
    let initial = match v.initial {
        Some(Initial::Exact) => " initial=\"exact\"",
        Some(Initial::Calculated) => " initial=\"calculated\"",
        None => "",
    };
    let _ = writeln!(
        xml,
        "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" description=\"{}\" \
         causality=\"{}\" variability=\"{}\"{initial}>",
        v.name,
        escape(v.description),
        v.causality.as_str(),
        variability_name(v.variability),
    );
    let _ = writeln!(xml, "      {}", type_element(v));
    xml.push_str("    </ScalarVariable>\n");
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Continuous => "continuous",
        Variability::Discrete => "discrete",
    }
}

fn type_element(v: &Variable) -> String {
    let mut attrs = String::new();
    let start = v.start();
    match v.kind {
        Kind::Real => {
            for (key, value) in [("unit", v.unit), ("displayUnit", v.display_unit)] {
                if let Some(value) = value {
                    let _ = write!(attrs, " {key}=\"{value}\"");
                }
            }
            for (key, value) in [("start", start), ("min", v.min), ("max", v.max)] {
                if let Some(value) = value {
                    let _ = write!(attrs, " {key}=\"{}\"", real_text(value));
                }
            }
            format!("<Real{attrs}/>")
        }
        Kind::Enumeration(e) => {
            let start = start.map_or(0, |s| s as i32);
            format!(
                "<Enumeration declaredType=\"{}\" start=\"{start}\"/>",
                e.name
            )
        }
        Kind::Boolean => {
            let start = start.is_some_and(|s| s != 0.0);
            format!("<Boolean start=\"{start}\"/>")
        }
    }
}

/// Shortest text that reads back as the same f64 (Rust's `Display` round-trips).
fn real_text(x: f64) -> String {
    format!("{x}")
}

/// 1-based indices (ModelStructure numbering) of the variables of one causality.
fn indices(causality: Causality) -> Vec<usize> {
    VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == causality)
        .map(|(i, _)| i + 1)
        .collect()
}

fn index_of(name: &str) -> usize {
    VARIABLES
        .iter()
        .position(|v| v.name == name)
        .expect("a variable of the table")
        + 1
}

fn join(indices: &[usize]) -> String {
    indices
        .iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(" ")
}

/// Which inputs an output depends on directly at a communication point: the states none
/// (they are integrated), the accelerations and loads all three (they are solved from the
/// equations of motion with the current inputs).
fn output_dependencies(v: &Variable) -> Vec<usize> {
    match v.name {
        "y" | "alpha" | "y_dot" | "alpha_dot" => Vec::new(),
        _ => indices(Causality::Input),
    }
}

/// What an initial unknown depends on during initialization: a state only on its initial
/// value parameter; everything else is left without the attribute (FMI: "depends on all").
fn initial_dependencies(v: &Variable) -> Option<Vec<usize>> {
    let initial = match v.name {
        "y" => "y0",
        "alpha" => "alpha0",
        "y_dot" => "y_dot0",
        "alpha_dot" => "alpha_dot0",
        _ => return None,
    };
    Some(vec![index_of(initial)])
}

fn model_structure(xml: &mut String) {
    xml.push_str("  <ModelStructure>\n    <Outputs>\n");
    for i in indices(Causality::Output) {
        let deps = join(&output_dependencies(&VARIABLES[i - 1]));
        let _ = writeln!(
            xml,
            "      <Unknown index=\"{i}\" dependencies=\"{deps}\"/>"
        );
    }
    xml.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    let mut unknowns: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.initial == Some(Initial::Calculated))
        .map(|(i, _)| i + 1)
        .collect();
    unknowns.sort_unstable();
    for i in unknowns {
        match initial_dependencies(&VARIABLES[i - 1]) {
            Some(deps) => {
                let _ = writeln!(
                    xml,
                    "      <Unknown index=\"{i}\" dependencies=\"{}\"/>",
                    join(&deps)
                );
            }
            None => {
                let _ = writeln!(xml, "      <Unknown index=\"{i}\"/>");
            }
        }
    }
    xml.push_str("    </InitialUnknowns>\n  </ModelStructure>\n");
}

/// XML attribute escaping (also used for HTML text).
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `documentation/index.html`: what the model is and a table of its variables.
#[must_use]
pub fn documentation_html() -> String {
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{MODEL_IDENTIFIER}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px}}</style>\n\
         </head>\n<body>\n<h1>{MODEL_IDENTIFIER} {VERSION}</h1>\n<p>{}.</p>\n{}\n",
        escape(DESCRIPTION),
        DOC_INTRO
    );
    html += "<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>value reference</th>\
             <th>causality</th><th>type</th><th>unit</th><th>start</th><th>min</th><th>max</th>\
             <th>description</th></tr>\n";
    for (vr, v) in VARIABLES.iter().enumerate() {
        html += &documentation_row(vr, v);
    }
    html += "</table>\n</body>\n</html>\n";
    html
}

const DOC_INTRO: &str =
    "<p>A rigid wing section on a carriage that plunges (y, positive down) and \
a bearing that pitches (alpha, positive nose-up) about its elastic axis. Springs are cubic \
(K_y (y + xi y^3), K_alpha (alpha + zeta alpha^3)), damping is viscous plus Coulomb, the \
aerodynamics are Theodorsen's incompressible thin-airfoil theory (quasi-steady by default). \
Each communication step H is integrated in ceil(H / h_internal) equal substeps of the chosen \
fixed-step solver with the inputs held at their values at the start of the step.</p>\n\
<p>The defaults are the seed's wing with linear springs: at V_inf = 0 it shows a decaying free \
response. The paper's limit cycle (Fig. 8) needs xi = 0.09, zeta = 50 and the input V_inf = 15 \
m/s.</p>\n<p>Parameters take effect when set before fmi2ExitInitializationMode, where they are \
validated; f_alpha, f_y, V_flutter and f_flutter are computed there.</p>";

fn documentation_row(vr: usize, v: &Variable) -> String {
    let kind = match v.kind {
        Kind::Real => "Real".to_owned(),
        Kind::Enumeration(e) => format!("Enumeration {}", e.name),
        Kind::Boolean => "Boolean".to_owned(),
    };
    let opt = |x: Option<f64>| x.map_or(String::new(), real_text);
    let unit = match (v.unit, v.display_unit) {
        (Some(u), Some(d)) => format!("{u} (display {d})"),
        (Some(u), None) => u.to_owned(),
        _ => String::new(),
    };
    let start = match v.binding {
        Binding::Parameter { .. } | Binding::Input { .. } => opt(v.start()),
        Binding::Output(_) | Binding::Calculated(_) => "calculated".to_owned(),
    };
    format!(
        "<tr><td>{}</td><td>{vr}</td><td>{}</td><td>{kind}</td><td>{unit}</td><td>{start}</td>\
         <td>{}</td><td>{}</td><td>{}</td></tr>\n",
        v.name,
        v.causality.as_str(),
        opt(v.min),
        opt(v.max),
        escape(v.description)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_unit_used_is_declared() {
        for v in &VARIABLES {
            if let Some(u) = v.unit {
                let unit = UNITS.iter().find(|d| d.name == u);
                assert!(unit.is_some(), "unit {u} of {} is undeclared", v.name);
                if let Some(d) = v.display_unit {
                    assert_eq!(unit.and_then(|u| u.display), Some(d), "{}", v.name);
                }
            }
        }
    }

    #[test]
    fn every_output_and_calculated_parameter_is_an_initial_unknown() {
        let xml = model_description_fmi2();
        let initial = xml.split("<InitialUnknowns>").nth(1).unwrap();
        for v in VARIABLES.iter() {
            let listed = initial.contains(&format!("index=\"{}\"", index_of(v.name)));
            let expected = matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            );
            assert_eq!(listed, expected, "{}", v.name);
        }
    }

    #[test]
    fn description_carries_the_guid() {
        assert!(model_description_fmi2().contains(&variables::guid()));
    }
}
