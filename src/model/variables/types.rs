//! The types of the variable table: the two models, a variable's causality, variability,
//! enumeration type, accessor and feedthrough, and the values an instance holds by name.

use super::Range;
use crate::model::params::{Inputs, OutputGroups, Outputs, Params};

/// Which of the two models a variable belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ModelKind {
    /// The 6-DOF bearing rig: load and speed in, vibration out.
    RollingBearing,
    /// The bearing as a force element for a host rotor model: journal motion in, bearing force out.
    BearingElement,
}

impl ModelKind {
    /// Both models, RollingBearing first.
    pub const ALL: [ModelKind; 2] = [ModelKind::RollingBearing, ModelKind::BearingElement];

    /// The model's name: its FMI `modelIdentifier` (and model name), as the CLI and messages spell it.
    pub fn identifier(self) -> &'static str {
        match self {
            ModelKind::RollingBearing => "RollingBearing",
            ModelKind::BearingElement => "BearingElement",
        }
    }

    /// The one-paragraph description written into modelDescription.xml.
    pub fn description(self) -> &'static str {
        match self {
            ModelKind::RollingBearing => {
                "Non-linear 6-DOF rolling-element bearing rig: shaft and inner race, housing and outer race, 15 kHz resonator; Hertzian ball contacts, slip, localized spalls. Load and speed in, vibration out."
            }
            ModelKind::BearingElement => {
                "The same bearing as a force element for a host rotor model: journal motion in, bearing force out; housing and resonator simulated inside."
            }
        }
    }

    /// The GUID fmi2Instantiate checks (fixed: it identifies the model's interface, not a build).
    pub fn guid(self) -> &'static str {
        match self {
            ModelKind::RollingBearing => "{8c4e0f4a-3b9e-4c61-9d52-6a1f2b7e0c01}",
            ModelKind::BearingElement => "{8c4e0f4a-3b9e-4c61-9d52-6a1f2b7e0c02}",
        }
    }

    /// The model whose [`guid`](Self::guid) is `guid`, if any.
    pub fn from_guid(guid: &str) -> Option<ModelKind> {
        ModelKind::ALL.into_iter().find(|k| k.guid() == guid)
    }

    /// The model a host's GUID (FMI 2) or instantiation token (FMI 3, the same string) names,
    /// or the message that lists what this library serves; `what` names the argument.
    pub fn from_token(token: &str, what: &str) -> Result<ModelKind, String> {
        ModelKind::from_guid(token).ok_or_else(|| {
            let known: Vec<String> = ModelKind::ALL
                .iter()
                .map(|k| format!("{} {}", k.identifier(), k.guid()))
                .collect();
            format!(
                "unknown {what} {token} (this library serves {})",
                known.join(", ")
            )
        })
    }
}

/// A variable's FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// A parameter the user sets (`parameter`).
    Parameter,
    /// A value computed from the parameters (`calculatedParameter`).
    CalculatedParameter,
    /// An input (`input`).
    Input,
    /// An output (`output`).
    Output,
}

/// A variable's FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Set only before initialization ends (`fixed`).
    Fixed,
    /// May also be set while stepping (`tunable`).
    Tunable,
    /// Changes only at communication points (`discrete`).
    Discrete,
    /// Changes continuously in time (`continuous`).
    Continuous,
}

/// An FMI enumeration type: its name and (value, item name, description) triples.
#[derive(Debug)]
pub struct EnumType {
    /// The type name, e.g. `FaultLocation`.
    pub name: &'static str,
    /// The items as (value, item name, description).
    pub items: &'static [(i32, &'static str, &'static str)],
}

/// All values a model instance holds by name: parameters, inputs, and the outputs last computed.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Values {
    /// The parameters.
    pub params: Params,
    /// The inputs.
    pub inputs: Inputs,
    /// The outputs last computed.
    pub outputs: Outputs,
}

/// How a variable's value is read and (for parameters and inputs) written.
#[derive(Clone, Copy)]
pub enum Access {
    /// A Real (FMI 3 Float64) variable.
    Real {
        /// Reads the value.
        get: fn(&Values) -> f64,
        /// Writes the value; `None` for outputs and calculated parameters.
        set: Option<fn(&mut Values, f64)>,
    },
    /// An integer variable (FMI 3 Int32, or an enumeration's value).
    Integer {
        /// Reads the value.
        get: fn(&Values) -> i32,
        /// Writes the value; `None` for outputs and calculated parameters.
        set: Option<fn(&mut Values, i32)>,
    },
}

/// Which inputs an output depends on directly (at the same instant).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedthrough {
    /// None: the output depends on the state only.
    None,
    /// Characteristic frequencies follow the shaft speed at once.
    ShaftSpeed,
    /// In BearingElement the contact force follows the journal position at once.
    JournalPosition,
}

/// Models a variable belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Models {
    /// Both models.
    Both,
    /// Only the model named.
    Only(ModelKind),
}

impl Models {
    /// Whether `kind` is among these models.
    pub fn contains(self, kind: ModelKind) -> bool {
        match self {
            Models::Both => true,
            Models::Only(k) => k == kind,
        }
    }
}

/// One row of the variable table.
#[derive(Clone, Copy)]
pub struct Variable {
    /// The FMI variable name, e.g. `outer.mass`.
    pub name: &'static str,
    /// The FMI value reference (unique across types).
    pub value_reference: u32,
    /// Parameter, calculated parameter, input or output.
    pub causality: Causality,
    /// When the value may change.
    pub variability: Variability,
    /// The SI unit, `None` for a dimensionless or integer variable.
    pub unit: Option<&'static str>,
    /// The display unit written into modelDescription.xml, if any.
    pub display_unit: Option<&'static str>,
    /// The enumeration type of an integer variable that is one.
    pub enum_type: Option<&'static EnumType>,
    /// The description written into modelDescription.xml and the variable listing.
    pub description: &'static str,
    /// The valid range: checked by the configuration, quoted by error messages and the
    /// documentation, and `min`/`max` in modelDescription.xml (parameters and inputs).
    pub range: Range,
    /// The models that have this variable.
    pub models: Models,
    /// The inputs the value depends on at the same instant (outputs).
    pub feedthrough: Feedthrough,
    /// The output groups a read of this variable needs computed (none for parameters and
    /// inputs).
    pub needs: OutputGroups,
    /// How the value is read and written in [`Values`].
    pub access: Access,
}

impl Variable {
    /// The valid range in words: enumeration items by value and name, "any" for an integer
    /// without bounds, else the range ("" for outputs, which take no value).
    pub fn valid_text(&self) -> String {
        if !settable(self) {
            return String::new();
        }
        if let Some(e) = self.enum_type {
            return e
                .items
                .iter()
                .map(|(v, name, _)| format!("{v} {name}"))
                .collect::<Vec<_>>()
                .join(", ");
        }
        if self.is_integer_typed() && self.range == Range::FINITE {
            return "any".to_string();
        }
        self.range.text(self.name)
    }

    /// Whether the variable is Real (Float64 in FMI 3).
    pub fn is_real(&self) -> bool {
        matches!(self.access, Access::Real { .. })
    }

    /// Whether the value is an integer: an Integer (FMI 3 Int32) or an enumeration.
    pub fn is_integer_typed(&self) -> bool {
        matches!(self.access, Access::Integer { .. })
    }

    /// The start value as text (from the defaults; outputs and calculated parameters have none).
    pub fn start_value(&self) -> Option<String> {
        if matches!(
            self.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            return None;
        }
        let v = Values::default();
        Some(match self.access {
            Access::Real { get, .. } => format!("{:?}", get(&v)),
            Access::Integer { get, .. } => get(&v).to_string(),
        })
    }
}

/// Parameters and inputs can be set; outputs and calculated parameters cannot.
pub fn settable(v: &Variable) -> bool {
    matches!(v.causality, Causality::Parameter | Causality::Input)
}
