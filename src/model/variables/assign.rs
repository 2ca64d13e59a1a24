//! Setting a parameter or input from text, as the CLI's `--set` and the bearing files do.

use super::lookup::{by_name, model_variables};
use super::types::{Access, ModelKind, Values, settable};
use std::fmt;

/// Why a text cannot be assigned to a variable by name; the fields are what a caller (or a
/// test) acts on, `Display` the one wording.
#[derive(Debug, Clone, PartialEq)]
pub enum AssignError {
    /// No variable of that name in the model.
    Unknown {
        /// The name asked for.
        name: String,
        /// The model's identifier.
        model: &'static str,
        /// The names that can be set.
        settable: Vec<&'static str>,
    },
    /// An output (or calculated parameter): read, never set.
    NotSettable {
        /// The variable's name.
        name: String,
        /// The model's identifier.
        model: &'static str,
    },
    /// The text is not a number (or not an integer or item name, for an integer variable).
    NotANumber {
        /// The variable's name.
        variable: &'static str,
        /// The text given.
        text: String,
        /// Whether the variable takes an integer (or an enumeration item).
        integer: bool,
        /// The valid range, or the enumeration's items as `value=name` pairs.
        expected: String,
    },
}

impl fmt::Display for AssignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AssignError::Unknown {
                name,
                model,
                settable,
            } => write!(
                f,
                "unknown variable '{name}' for {model} (settable: {})",
                settable.join(", ")
            ),
            AssignError::NotSettable { name, model } => {
                write!(f, "'{name}' is an output of {model} and cannot be set")
            }
            AssignError::NotANumber {
                variable,
                text,
                integer: false,
                expected,
            } => write!(
                f,
                "{variable} = '{text}' is not a number (valid range {expected})"
            ),
            AssignError::NotANumber {
                variable,
                text,
                integer: true,
                expected,
            } => write!(f, "{variable} = '{text}' is not an integer ({expected})"),
        }
    }
}

impl std::error::Error for AssignError {}

/// Sets a parameter or input by name from text: a number, or an enumeration item's name
/// (e.g. `fault.location=outer_race`). The error names the variable and what it accepts.
pub fn assign(
    kind: ModelKind,
    values: &mut Values,
    name: &str,
    text: &str,
) -> Result<(), AssignError> {
    let var = by_name(kind, name).ok_or_else(|| AssignError::Unknown {
        name: name.to_string(),
        model: kind.identifier(),
        settable: model_variables(kind)
            .filter(|v| settable(v))
            .map(|v| v.name)
            .collect(),
    })?;
    if !settable(var) {
        return Err(AssignError::NotSettable {
            name: name.to_string(),
            model: kind.identifier(),
        });
    }
    let text = text.trim();
    match var.access {
        Access::Real { set: Some(set), .. } => {
            let x: f64 = text.parse().map_err(|_| AssignError::NotANumber {
                variable: var.name,
                text: text.to_string(),
                integer: false,
                expected: var.valid_text(),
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
                    AssignError::NotANumber {
                        variable: var.name,
                        text: text.to_string(),
                        integer: true,
                        expected: items.unwrap_or_else(|| var.valid_text()),
                    }
                })?,
            };
            set(values, x);
        }
        _ => unreachable!("settable variables have setters"),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assign_rig(name: &str, text: &str) -> Result<Values, AssignError> {
        let mut v = Values::default();
        assign(ModelKind::RollingBearing, &mut v, name, text).map(|()| v)
    }

    #[test]
    fn an_unknown_name_lists_what_can_be_set() {
        let Err(AssignError::Unknown { name, settable, .. }) = assign_rig("load.z", "1") else {
            panic!("load.z accepted")
        };
        assert_eq!(name, "load.z");
        assert!(settable.contains(&"load.y") && !settable.contains(&"sensor.ay"));
    }

    #[test]
    fn an_output_is_not_settable() {
        assert_eq!(
            assign_rig("sensor.ay", "1"),
            Err(AssignError::NotSettable {
                name: "sensor.ay".into(),
                model: "RollingBearing"
            })
        );
    }

    #[test]
    fn a_word_for_a_real_is_not_a_number_and_names_the_range() {
        let Err(AssignError::NotANumber {
            variable,
            integer,
            expected,
            ..
        }) = assign_rig("outer.mass", "heavy")
        else {
            panic!("accepted")
        };
        assert_eq!((variable, integer), ("outer.mass", false));
        assert_eq!(expected, "> 0");
    }

    #[test]
    fn an_enumeration_takes_its_item_name_or_number_and_lists_its_items_otherwise() {
        assert_eq!(
            assign_rig("fault.location", "inner_race")
                .unwrap()
                .params
                .fault_location,
            2
        );
        assert_eq!(
            assign_rig("fault.location", "3")
                .unwrap()
                .params
                .fault_location,
            3
        );
        let Err(AssignError::NotANumber {
            expected, integer, ..
        }) = assign_rig("fault.location", "cage")
        else {
            panic!("accepted")
        };
        assert!(integer);
        assert_eq!(expected, "0=none, 1=outer_race, 2=inner_race, 3=ball");
    }
}
