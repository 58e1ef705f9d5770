//! The value references a model has released, and the check that none of them moves.
//!
//! A value reference is part of an FMU's interface: masters, SSP files and users' saved
//! configurations store it. Once an FMU with a variable has been released, that variable keeps
//! its value reference in both FMI versions, and new variables only append to the table. Each
//! FMU crate keeps what it has released in a text file beside its modelDescription files
//! (`modelDescription/<model>/released-value-references.txt`) and checks its table against it
//! with [`check`] in a test.
//!
//! The format: one variable a line, its value reference and its name (`12 alpha_dot`); `#`
//! starts a comment, blank lines are ignored. FMI 3.0's independent variable `time` is listed
//! like the others, at [`TIME_VALUE_REFERENCE`].

use crate::model::TandemModel;
use crate::variables::{TIME, TIME_VALUE_REFERENCE};

/// One released variable: its value reference and name, and the line it was read from.
struct Released<'a> {
    line: usize,
    vr: u32,
    name: &'a str,
}

/// Checks the table of `M` against the released list `released` (the file's text): every
/// released variable still has its value reference, and every variable of the table is in the
/// list. Appending a variable therefore means appending its line to the file, which is the
/// decision to release it.
///
/// # Errors
/// Every problem found, one a line: a line that does not parse, a value reference or name
/// listed twice, a released variable that moved or is gone, a variable missing from the list
/// (with the line to append), a table so long that it reaches `time`'s value reference.
pub fn check<M: TandemModel>(released: &str) -> Result<(), String> {
    let mut problems = Vec::new();
    let mut entries: Vec<Released> = Vec::new();
    for (index, text) in released.lines().enumerate() {
        let line = index + 1;
        let text = text.split('#').next().unwrap_or("").trim();
        if text.is_empty() {
            continue;
        }
        let mut fields = text.split_whitespace();
        match (
            fields.next().map(str::parse::<u32>),
            fields.next(),
            fields.next(),
        ) {
            (Some(Ok(vr)), Some(name), None) => {
                if let Some(first) = entries.iter().find(|e| e.vr == vr || e.name == name) {
                    problems.push(format!(
                        "line {line}: `{vr} {name}` repeats the value reference or the name of \
                         line {}",
                        first.line
                    ));
                }
                entries.push(Released { line, vr, name });
            }
            _ => problems.push(format!(
                "line {line}: `{text}` is not `<value reference> <name>`"
            )),
        }
    }

    let table = M::variables();
    for entry in &entries {
        let now = if entry.name == TIME {
            Some(TIME_VALUE_REFERENCE)
        } else {
            table
                .iter()
                .position(|v| v.name == entry.name)
                .map(|i| i as u32)
        };
        match now {
            Some(vr) if vr == entry.vr => {}
            Some(vr) => problems.push(format!(
                "`{}` was released with value reference {} and now has {vr}: released value \
                 references must not move (append new variables at the end of the table)",
                entry.name, entry.vr
            )),
            None => problems.push(format!(
                "`{}` (value reference {}) was released and is gone from the table",
                entry.name, entry.vr
            )),
        }
    }
    let listed = |name: &str| entries.iter().any(|e| e.name == name);
    for (vr, v) in table.iter().enumerate() {
        if !listed(v.name) {
            problems.push(format!(
                "`{}` (value reference {vr}) is not in the released list: append the line \
                 `{vr} {}`",
                v.name, v.name
            ));
        }
    }
    if !listed(TIME) {
        problems.push(format!(
            "`{TIME}` is not in the released list: append the line `{TIME_VALUE_REFERENCE} {TIME}`"
        ));
    }
    if table.len() >= TIME_VALUE_REFERENCE as usize {
        problems.push(format!(
            "the table has {} variables and reaches `{TIME}`'s value reference \
             {TIME_VALUE_REFERENCE}",
            table.len()
        ));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("\n"))
    }
}
