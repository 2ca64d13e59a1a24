//! The enumeration types of the table's integer parameters.

use super::types::EnumType;

pub static OUTER_RACEWAY: EnumType = EnumType {
    name: "OuterRaceway",
    items: &[
        (1, "spherical", "self-aligning spherical outer raceway"),
        (2, "groove", "deep-groove outer raceway"),
    ],
};
pub static FAULT_LOCATION: EnumType = EnumType {
    name: "FaultLocation",
    items: &[
        (0, "none", "healthy bearing"),
        (1, "outer_race", "spall on the outer race"),
        (2, "inner_race", "spall on the inner race"),
        (3, "ball", "spall on one ball"),
    ],
};
pub static SPALL_PROFILE: EnumType = EnumType {
    name: "SpallProfile",
    items: &[
        (
            1,
            "rectangular",
            "full effective depth across the spall, sharp edges (the chapter)",
        ),
        (2, "ball_path", "depth follows the ball over the edges"),
    ],
};
pub static ENUM_TYPES: [&EnumType; 3] = [&OUTER_RACEWAY, &FAULT_LOCATION, &SPALL_PROFILE];
