//! The chapter's cases (Table 3.2) and parameter presets, by name.

use super::params::Params;

/// A named fault case: location (FaultLocation value), width W and depth D in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The chapter's label (`healthy`, `OR1`…`OR3`, `IR1`…`IR3`, `BALL`): what `--case` takes.
    pub name: &'static str,
    /// The `fault.location` value (0 none, 1 outer race, 2 inner race, 3 ball).
    pub fault_location: i32,
    /// `fault.width` W (m).
    pub width_m: f64,
    /// `fault.depth` D (m).
    pub depth_m: f64,
}

/// Table 3.2 (W × D in mm): sizes 1, 2, 3 on each race, and the ball spall.
pub const CASES: [Case; 8] = [
    Case {
        name: "healthy",
        fault_location: 0,
        width_m: 1.0e-3,
        depth_m: 0.75e-3,
    },
    Case {
        name: "OR1",
        fault_location: 1,
        width_m: 0.5e-3,
        depth_m: 0.3e-3,
    },
    Case {
        name: "OR2",
        fault_location: 1,
        width_m: 0.75e-3,
        depth_m: 0.5e-3,
    },
    Case {
        name: "OR3",
        fault_location: 1,
        width_m: 1.0e-3,
        depth_m: 0.75e-3,
    },
    Case {
        name: "IR1",
        fault_location: 2,
        width_m: 0.5e-3,
        depth_m: 0.3e-3,
    },
    Case {
        name: "IR2",
        fault_location: 2,
        width_m: 0.75e-3,
        depth_m: 0.5e-3,
    },
    Case {
        name: "IR3",
        fault_location: 2,
        width_m: 1.0e-3,
        depth_m: 0.75e-3,
    },
    Case {
        name: "BALL",
        fault_location: 3,
        width_m: 0.5e-3,
        depth_m: 0.5e-3,
    },
];

/// The case called `name` (case-insensitive), or `None`.
pub fn case(name: &str) -> Option<&'static Case> {
    CASES.iter().find(|c| c.name.eq_ignore_ascii_case(name))
}

impl Case {
    /// Sets the fault's location, width and depth in `p`; the other fault parameters (angle,
    /// ball, profile) stay as they are.
    pub fn apply(&self, p: &mut Params) {
        p.fault_location = self.fault_location;
        p.fault_width_m = self.width_m;
        p.fault_depth_m = self.depth_m;
    }
}

/// The names [`preset`] knows (what `--preset` takes).
pub const PRESETS: [&str; 2] = ["default", "chapter"];

/// Parameters of a preset: `default` (docs/model.md §5) or `chapter` (the chapter's literal resonator
/// values 8.88e9 N/m and 9424.8 N·s/m, which put the resonance near 21 kHz on the housing).
pub fn preset(name: &str) -> Option<Params> {
    let mut p = Params::default();
    match name {
        "default" => {}
        "chapter" => {
            p.resonator.stiffness_n_per_m = 8.88e9;
            p.resonator.damping_ns_per_m = 9424.8;
        }
        _ => return None,
    }
    Some(p)
}
