//! `documentation/index.html`: what the model is and a table of its variables.

use super::{escape, real_text};
use crate::model::TandemModel;
use crate::variables::{Binding, Kind, Variable};

/// The documentation page of `M`.
#[must_use]
pub fn documentation<M: TandemModel>() -> String {
    let info = M::INFO;
    let id = info.model_identifier;
    // The head on one line: it is the same for every FMU but its name, and each page stands
    // alone (no shared stylesheet to ship beside it).
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px}}</style>\
         </head>\n<body>\n<h1>{id} {}</h1>\n<p>{}.</p>\n{}\n",
        info.version,
        escape(info.description),
        info.documentation
    );
    html += "<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>value reference</th>\
             <th>causality</th><th>type</th><th>unit</th><th>start</th><th>min</th><th>max</th>\
             <th>description</th></tr>\n";
    for (vr, v) in M::variables().iter().enumerate() {
        html += &row(vr, v);
    }
    html += "</table>\n</body>\n</html>\n";
    html
}

fn row<M: TandemModel>(vr: usize, v: &Variable<M>) -> String {
    let kind = match v.kind {
        Kind::Real => "Real".to_owned(),
        Kind::Enumeration(e) => format!("Enumeration {}", e.name),
        Kind::Boolean => "Boolean".to_owned(),
        Kind::String => "String".to_owned(),
    };
    let opt = |x: Option<f64>| x.map_or(String::new(), real_text);
    let unit = match (v.unit, v.display_unit) {
        (Some(u), Some(d)) => format!("{u} (display {d})"),
        (Some(u), None) => u.to_owned(),
        _ => String::new(),
    };
    let start = match v.binding {
        Binding::Parameter { .. } | Binding::Input { .. } => opt(v.start()),
        Binding::Text { .. } => format!("\"{}\"", escape(&v.start_text().unwrap_or_default())),
        Binding::Output(_) | Binding::Calculated(_) | Binding::Local(_) => "calculated".to_owned(),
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
