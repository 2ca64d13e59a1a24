//! The enumeration types of the table's integer parameters, each item written once: its FMI
//! value, name and description, and what it means to the physics. The model description, the
//! documentation, `--set` and the validation read the items; the configuration turns a value
//! into the physics type with the conversion generated from the same lines.

use super::types::EnumType;
use crate::bearing::fault::{FaultLocation, SpallProfile};
use crate::bearing::geometry::{BearingType, OuterRaceway};
use crate::solver::Method;

/// `enumeration! { STATIC: Type, "FmiName", fn convert; value "item" "description" => meaning, ... }`:
/// the [`EnumType`] `STATIC` and `convert(value) -> Option<Type>`, from one list of items.
macro_rules! enumeration {
    (
        $(#[$doc:meta])*
        $static:ident: $ty:ty, $name:literal, fn $convert:ident;
        $($value:literal $item:literal $desc:literal => $means:expr,)+
    ) => {
        $(#[$doc])*
        pub static $static: EnumType = EnumType {
            name: $name,
            items: &[$(($value, $item, $desc)),+],
        };

        #[doc = concat!("What a value of [`", stringify!($static), "`] means to the physics (None: not one of its items).")]
        pub fn $convert(value: i32) -> Option<$ty> {
            match value {
                $($value => Some($means),)+
                _ => None,
            }
        }
    };
}

enumeration! {
    /// `bearing.outer_raceway`.
    OUTER_RACEWAY: OuterRaceway, "OuterRaceway", fn outer_raceway;
    1 "spherical" "self-aligning spherical outer raceway" => OuterRaceway::Spherical,
    2 "groove" "deep-groove outer raceway" => OuterRaceway::Groove,
}

enumeration! {
    /// `bearing.type`.
    BEARING_TYPE: BearingType, "BearingType", fn bearing_type;
    1 "deep_groove_ball" "ball bearing, point contact (Hertz, n = 3/2; outer raceway from bearing.outer_raceway)" => BearingType::Ball,
    2 "cylindrical_roller" "cylindrical roller bearing, line contact (Palmgren, n = 10/9; contact angle 0)" => BearingType::CylindricalRoller,
}

enumeration! {
    /// `fault.location`; a ball spall needs the (0-based) ball that carries it.
    FAULT_LOCATION: fn(usize) -> FaultLocation, "FaultLocation", fn fault_location;
    0 "none" "healthy bearing" => |_| FaultLocation::None,
    1 "outer_race" "spall on the outer race" => |_| FaultLocation::OuterRace,
    2 "inner_race" "spall on the inner race" => |_| FaultLocation::InnerRace,
    3 "ball" "spall on one ball" => FaultLocation::Ball,
}

enumeration! {
    /// `fault.profile`.
    SPALL_PROFILE: SpallProfile, "SpallProfile", fn spall_profile;
    1 "rectangular" "full effective depth across the spall, sharp edges (the chapter)" => SpallProfile::Rectangular,
    2 "ball_path" "depth follows the ball over the edges" => SpallProfile::BallPath,
}

enumeration! {
    /// `solver.method`.
    SOLVER_METHOD: Method, "SolverMethod", fn solver_method;
    1 "dopri5" "Dormand-Prince 5(4) under the step cap solver.max_step" => Method::DormandPrince,
    2 "exponential" "exponential Runge-Kutta (ETDRK4): springs and dampers exact, no step cap (docs/model.md section 7)" => Method::Exponential,
}

/// Every enumeration type of the table, in the order the model descriptions declare them.
pub static ENUM_TYPES: [&EnumType; 5] = [
    &OUTER_RACEWAY,
    &FAULT_LOCATION,
    &SPALL_PROFILE,
    &BEARING_TYPE,
    &SOLVER_METHOD,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_item_converts_and_nothing_else_does() {
        for (v, ..) in OUTER_RACEWAY.items {
            assert!(outer_raceway(*v).is_some());
        }
        for (v, ..) in SPALL_PROFILE.items {
            assert!(spall_profile(*v).is_some());
        }
        assert_eq!(
            fault_location(3).map(|at| at(4)),
            Some(FaultLocation::Ball(4))
        );
        assert_eq!(fault_location(0).map(|at| at(4)), Some(FaultLocation::None));
        assert!(outer_raceway(0).is_none() && fault_location(4).is_none());
        assert!(spall_profile(3).is_none());
        for (v, ..) in BEARING_TYPE.items {
            assert!(bearing_type(*v).is_some());
        }
        assert!(bearing_type(0).is_none() && bearing_type(3).is_none());
    }
}
