//! The variable table as FMI 3 sees it: each row's FMI 3 type, the per-ball arrays, the
//! structural parameter that dimensions them, and the independent variable `time` that FMI 3
//! requires (value reference 0, which the table leaves free).

use crate::model::variables::{
    self, Access, BALL_COUNT, BallArray, Causality, ModelKind, ROW_COUNT, Variable,
};

/// The value reference of `time`.
pub const TIME_VALUE_REFERENCE: u32 = 0;
/// The description of `time` in modelDescription.xml.
pub const TIME_DESCRIPTION: &str = "simulation time";

/// The FMI 3 type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi3Type {
    /// Every Real of the table.
    Float64,
    /// The integer parameters and outputs that are neither enumerations nor structural.
    Int32,
    /// The structural parameters (FMI 3 dimensions arrays by UInt64 variables).
    UInt64,
    /// Read and written through fmi3GetInt64/fmi3SetInt64.
    Enumeration,
}

impl Fmi3Type {
    /// The element name in modelDescription.xml and the type in the function names.
    pub fn name(self) -> &'static str {
        match self {
            Fmi3Type::Float64 => "Float64",
            Fmi3Type::Int32 => "Int32",
            Fmi3Type::UInt64 => "UInt64",
            Fmi3Type::Enumeration => "Enumeration (fmi3GetInt64/fmi3SetInt64)",
        }
    }
}

/// Whether `v` is a structural parameter: the ball count or the row count, which dimension the
/// per-ball arrays.
pub fn is_structural(v: &Variable) -> bool {
    v.name == BALL_COUNT || v.name == ROW_COUNT
}

/// The FMI 3 type of a row of the table: Real → Float64, an enumeration → Enumeration, the
/// ball and row counts → UInt64, any other integer → Int32.
pub fn type_of(v: &Variable) -> Fmi3Type {
    match (v.access, v.enum_type) {
        (Access::Real { .. }, _) => Fmi3Type::Float64,
        (Access::Integer { .. }, Some(_)) => Fmi3Type::Enumeration,
        (Access::Integer { .. }, None) if is_structural(v) => Fmi3Type::UInt64,
        (Access::Integer { .. }, None) => Fmi3Type::Int32,
    }
}

/// What a value reference of an FMI 3 instance names.
#[derive(Clone, Copy)]
pub enum Target {
    /// The independent variable `time` (value reference 0).
    Time,
    /// A row of the variable table.
    Scalar(&'static Variable),
    /// A per-ball array (Float64, one element per ball).
    Array(&'static BallArray),
}

impl Target {
    /// The variable's name, for messages.
    pub fn name(&self) -> &'static str {
        match self {
            Target::Time => "time",
            Target::Scalar(v) => v.name,
            Target::Array(a) => a.name,
        }
    }

    /// The type its getter and setter must have.
    pub fn fmi3_type(&self) -> Fmi3Type {
        match self {
            Target::Time | Target::Array(_) => Fmi3Type::Float64,
            Target::Scalar(v) => type_of(v),
        }
    }
}

/// What value reference `vr` names in `kind`, or `None`.
pub fn target(kind: ModelKind, vr: u32) -> Option<Target> {
    if vr == TIME_VALUE_REFERENCE {
        return Some(Target::Time);
    }
    if let Some(v) = variables::by_value_reference(kind, vr) {
        return Some(Target::Scalar(v));
    }
    variables::ball_arrays(kind)
        .find(|a| a.value_reference == vr)
        .map(Target::Array)
}

/// The value references of the inputs `t` depends on directly (sorted).
pub fn dependency_references(kind: ModelKind, t: Target) -> Vec<u32> {
    let names = match t {
        Target::Time => &[][..],
        Target::Scalar(v) if v.causality == Causality::Output => {
            variables::direct_dependencies(kind, v)
        }
        Target::Scalar(_) => &[][..],
        Target::Array(a) => variables::array_dependencies(kind, a),
    };
    let mut vrs: Vec<u32> = names
        .iter()
        .filter_map(|n| variables::by_name(kind, n))
        .map(|v| v.value_reference)
        .collect();
    vrs.sort_unstable();
    vrs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_reference_names_one_variable_and_time_is_free_in_the_table() {
        for kind in ModelKind::ALL {
            assert!(variables::by_value_reference(kind, TIME_VALUE_REFERENCE).is_none());
            for a in variables::ball_arrays(kind) {
                assert!(matches!(
                    target(kind, a.value_reference),
                    Some(Target::Array(_))
                ));
            }
        }
    }

    #[test]
    fn the_ball_and_row_counts_are_the_only_uint64_and_enumerations_are_not_int32() {
        for v in variables::VARIABLES {
            assert_eq!(
                type_of(v) == Fmi3Type::UInt64,
                v.name == BALL_COUNT || v.name == ROW_COUNT,
                "{}",
                v.name
            );
            if v.enum_type.is_some() {
                assert_eq!(type_of(v), Fmi3Type::Enumeration);
            }
        }
    }
}
