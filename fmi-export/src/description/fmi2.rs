//! The FMI 2.0 co-simulation modelDescription.xml.

use super::{
    dependency_positions, escape, indices, initial_unknowns, real_text, units, LAYER_VERSION,
};
use crate::logging::{Category, LOG_ALL, LOG_ALL_DESCRIPTION};
use crate::model::FmuModel;
use crate::variables::{self, Causality, Enumeration, Initial, Kind, Variable};
use std::fmt::Write;

/// The FMI 2.0 co-simulation modelDescription.xml of `M`, exactly as packaged.
#[must_use]
pub fn model_description<M: FmuModel>() -> String {
    let mut xml = String::new();
    header::<M>(&mut xml);
    unit_definitions::<M>(&mut xml);
    type_definitions::<M>(&mut xml);
    log_categories::<M>(&mut xml);
    let (start, stop, step) = M::INFO.default_experiment;
    let _ = writeln!(
        xml,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        real_text(start),
        real_text(stop),
        real_text(step)
    );
    model_variables::<M>(&mut xml);
    model_structure::<M>(&mut xml);
    xml += "</fmiModelDescription>\n";
    xml
}

fn header<M: FmuModel>(xml: &mut String) {
    let info = M::INFO;
    let id = info.model_identifier;
    xml.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        xml,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{id}\"\n  \
         guid=\"{}\"\n  description=\"{}\"\n  author=\"AeroelasticWing contributors\"\n  \
         version=\"{}\"\n  copyright=\"AeroelasticWing contributors\"\n  \
         license=\"MIT OR Apache-2.0\"\n  generationTool=\"fmi-export {LAYER_VERSION}\"\n  \
         variableNamingConvention=\"flat\"\n  numberOfEventIndicators=\"0\">\n",
        variables::token::<M>(),
        escape(info.description),
        info.version,
    );
    let _ = writeln!(
        xml,
        "  <CoSimulation\n    modelIdentifier=\"{id}\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    canGetAndSetFMUstate=\"true\"\n    \
         canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"false\"/>"
    );
}

fn unit_definitions<M: FmuModel>(xml: &mut String) {
    let used = units::used::<M>();
    if used.is_empty() {
        return;
    }
    xml.push_str("  <UnitDefinitions>\n");
    for u in used {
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
        if let Some((d, factor)) = u.display {
            let _ = writeln!(
                xml,
                "      <DisplayUnit name=\"{d}\" factor=\"{}\"/>",
                real_text(factor)
            );
        }
        xml.push_str("    </Unit>\n");
    }
    xml.push_str("  </UnitDefinitions>\n");
}

fn type_definitions<M: FmuModel>(xml: &mut String) {
    let types = variables::enumerations::<M>();
    if types.is_empty() {
        return;
    }
    xml.push_str("  <TypeDefinitions>\n");
    for e in types {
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

fn log_categories<M: FmuModel>(xml: &mut String) {
    xml.push_str("  <LogCategories>\n");
    let categories = Category::ALL
        .iter()
        .map(|c| (c.name(), c.description(M::INFO.warnings)));
    for (name, description) in categories.chain([(LOG_ALL, LOG_ALL_DESCRIPTION.to_owned())]) {
        let _ = writeln!(
            xml,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(&description)
        );
    }
    xml.push_str("  </LogCategories>\n");
}

fn model_variables<M: FmuModel>(xml: &mut String) {
    xml.push_str("  <ModelVariables>\n");
    for (vr, v) in M::variables().iter().enumerate() {
        let _ = writeln!(xml, "    <!-- index {} -->", vr + 1);
        scalar_variable(xml, vr, v);
    }
    xml.push_str("  </ModelVariables>\n");
}

fn scalar_variable<M: FmuModel>(xml: &mut String, vr: usize, v: &Variable<M>) {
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
        v.variability.as_str(),
    );
    let _ = writeln!(xml, "      {}", type_element(v));
    xml.push_str("    </ScalarVariable>\n");
}

fn type_element<M: FmuModel>(v: &Variable<M>) -> String {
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
            let start = start.map_or(String::new(), |s| format!(" start=\"{}\"", s as i32));
            format!("<Enumeration declaredType=\"{}\"{start}/>", e.name)
        }
        Kind::Boolean => {
            let start = start.map_or(String::new(), |s| format!(" start=\"{}\"", s != 0.0));
            format!("<Boolean{start}/>")
        }
    }
}

fn join(positions: &[usize]) -> String {
    positions
        .iter()
        .map(|i| (i + 1).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn unknown(xml: &mut String, position: usize, deps: Option<Vec<usize>>) {
    let _ = match deps {
        Some(deps) => writeln!(
            xml,
            "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
            position + 1,
            join(&deps)
        ),
        None => writeln!(xml, "      <Unknown index=\"{}\"/>", position + 1),
    };
}

fn model_structure<M: FmuModel>(xml: &mut String) {
    xml.push_str("  <ModelStructure>\n    <Outputs>\n");
    for i in indices::<M>(Causality::Output) {
        unknown(
            xml,
            i,
            dependency_positions::<M>(M::variables()[i].dependencies),
        );
    }
    xml.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (i, v) in initial_unknowns::<M>() {
        unknown(xml, i, dependency_positions::<M>(v.initial_dependencies));
    }
    xml.push_str("    </InitialUnknowns>\n  </ModelStructure>\n");
}
