//! The modelDescription.xml of each FMI version and the HTML documentation, all written from
//! the model's variable table so that they cannot disagree with what the FMU does.
//!
//! Plain string formatting: the documents are small and their structure fixed by the standard.

pub mod fmi2;
pub mod html;
pub mod units;

use crate::model::FmuModel;
use crate::variables::{Causality, Dependencies, Initial, Variable};

/// XML attribute escaping (also used for HTML text).
#[must_use]
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Shortest text that reads back as the same f64 (Rust's `Display` round-trips).
#[must_use]
pub fn real_text(x: f64) -> String {
    format!("{x}")
}

/// 1-based indices (FMI 2.0 ModelStructure numbering) of the variables of one causality.
pub(crate) fn indices<M: FmuModel>(causality: Causality) -> Vec<usize> {
    M::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == causality)
        .map(|(i, _)| i)
        .collect()
}

/// The 0-based positions a dependency list names; `None` for "not stated".
///
/// # Panics
/// A name that is not in the table (a mistake in the model's table, caught by its tests).
pub(crate) fn dependency_positions<M: FmuModel>(deps: Dependencies) -> Option<Vec<usize>> {
    match deps {
        Dependencies::All => None,
        Dependencies::Nothing => Some(Vec::new()),
        Dependencies::Inputs => Some(indices::<M>(Causality::Input)),
        Dependencies::Named(names) => Some(
            names
                .iter()
                .map(|name| {
                    M::variables()
                        .iter()
                        .position(|v| v.name == *name)
                        .unwrap_or_else(|| panic!("dependency {name} is not a variable"))
                })
                .collect(),
        ),
    }
}

/// The variables that are initial unknowns: everything calculated at initialization.
pub(crate) fn initial_unknowns<M: FmuModel>() -> impl Iterator<Item = (usize, &'static Variable<M>)>
{
    M::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.initial == Some(Initial::Calculated))
}

/// The version of this layer, for `generationTool`.
pub(crate) const LAYER_VERSION: &str = env!("CARGO_PKG_VERSION");

/// The files a model's FMUs are packaged from, by their name: `FMI2.xml` (the FMI 2.0
/// modelDescription) and `index.html` (the documentation).
#[must_use]
pub fn files<M: FmuModel>() -> Vec<(&'static str, String)> {
    vec![
        ("FMI2.xml", fmi2::model_description::<M>()),
        ("index.html", html::documentation::<M>()),
    ]
}

/// Writes [`files`] into `dir` (created if needed).
///
/// # Errors
/// The directory or a file cannot be written.
pub fn write_files<M: FmuModel>(dir: &std::path::Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    for (name, text) in files::<M>() {
        std::fs::write(dir.join(name), text)?;
    }
    Ok(())
}
