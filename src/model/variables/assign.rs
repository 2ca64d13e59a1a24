//! Setting a parameter or input from text, as the CLI's `--set` and the bearing files do.

use super::lookup::{by_name, model_variables};
use super::types::{Access, ModelKind, Values, settable};

/// Sets a parameter or input by name from text: a number, or an enumeration item's name
/// (e.g. `fault.location=outer_race`). The error names the variable and what it accepts.
pub fn assign(kind: ModelKind, values: &mut Values, name: &str, text: &str) -> Result<(), String> {
    let var = by_name(kind, name).ok_or_else(|| {
        let known: Vec<&str> = model_variables(kind)
            .filter(|v| settable(v))
            .map(|v| v.name)
            .collect();
        format!(
            "unknown variable '{name}' for {} (settable: {})",
            kind.identifier(),
            known.join(", ")
        )
    })?;
    if !settable(var) {
        return Err(format!(
            "'{name}' is an output of {} and cannot be set",
            kind.identifier()
        ));
    }
    let text = text.trim();
    match var.access {
        Access::Real { set: Some(set), .. } => {
            let x: f64 = text.parse().map_err(|_| {
                format!(
                    "{name} = '{text}' is not a number (valid range {})",
                    var.valid_text()
                )
            })?;
            set(values, x);
        }
        Access::Integer { set: Some(set), .. } => {
            let by_item = var.enum_type.and_then(|e| {
                e.items
                    .iter()
                    .find(|(_, item, _)| *item == text)
                    .map(|(v, _, _)| *v)
            });
            let x = match by_item {
                Some(v) => v,
                None => text.parse::<i32>().map_err(|_| {
                    let items = var.enum_type.map(|e| {
                        e.items
                            .iter()
                            .map(|(v, n, _)| format!("{v}={n}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    });
                    format!(
                        "{name} = '{text}' is not an integer ({})",
                        items.unwrap_or_else(|| var.valid_text())
                    )
                })?,
            };
            set(values, x);
        }
        _ => unreachable!("settable variables have setters"),
    }
    Ok(())
}
