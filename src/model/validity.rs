//! Where the model stops describing a real bearing, so that absurd but finite inputs get a
//! clear error instead of silent garbage.
//!
//! Two things the model leaves out bound it:
//! - Hertz theory assumes small strains. Past a contact deflection of 1 % of the ball diameter
//!   (for the chapter's bearing a ball load of ≈ 3.1 kN, 170 times the 18 N of its 50 N load
//!   case) the strains are no longer small, the races have long since deformed plastically, and
//!   the load–deflection law means nothing.
//! - Ball centrifugal and gyroscopic forces are neglected. Past a speed factor n·d_m of
//!   1e6 mm/min (the limiting speed of an oil-lubricated deep-groove ball bearing) the centrifugal
//!   force of a ball is larger than the static load on it for any load the chapter considers.

use super::ModelKind;
use super::error::{ModelError, OutOfRange};
use super::params::Inputs;
use crate::bearing::contact::ContactLaw;
use crate::bearing::geometry::BearingGeometry;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Largest elastic contact deflection, as a fraction of the ball diameter.
pub const MAX_DEFLECTION_PER_BALL_DIAMETER: f64 = 0.01;
/// Largest speed factor n·d_m, in mm/min (shaft rpm × pitch diameter in mm).
pub const MAX_SPEED_FACTOR_MM_PER_MIN: f64 = 1.0e6;
/// Stribeck's ratio of the peak ball load to the mean, Q_max ≈ 5 F / Z: turns the ball-load
/// limit into a radial-load limit.
const STRIBECK_FACTOR: f64 = 5.0;

/// The speed limit in the words of the `shaft.speed` row of the variable table (the figures are
/// checked against the constants above by a test).
pub const SPEED_LIMIT: &str =
    "|shaft.speed| <= the n*d_m limit of 1e6 mm/min (3.04e3 rad/s for the chapter bearing)";
/// The load limit in the words of the `load.x` and `load.y` rows.
pub const LOAD_LIMIT: &str = "|(load.x, load.y)| <= the load at which the peak contact deflection \
     reaches 1 % of bearing.ball_diameter (7.4e3 N for the chapter bearing)";
/// The journal's limit in the words of the `journal.x` and `journal.y` rows.
pub const JOURNAL_LIMIT: &str =
    "the journal may not press into the housing by more than 1 % of bearing.ball_diameter";

/// The validity limits of one bearing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Limits {
    /// The largest contact deflection (m): 1 % of the ball diameter.
    pub max_deflection_m: f64,
    /// The ball load at that deflection, K δ_maxⁿ (N).
    pub max_ball_load_n: f64,
    /// The radial load whose peak ball load (Stribeck, Q_max ≈ 5 F / Z) reaches it (N): the
    /// limit on |(load.x, load.y)|.
    pub max_radial_load_n: f64,
    /// |shaft.speed| at the speed factor n·d_m of 1e6 mm/min (rad/s).
    pub max_shaft_speed_rad_s: f64,
}

impl Limits {
    /// The limits of the bearing with this geometry (of one row), `rows` rows of it, and this
    /// contact law: the radial load is shared by the balls of every row.
    pub fn new(geometry: &BearingGeometry, law: &ContactLaw, rows: usize) -> Limits {
        let max_deflection_m = MAX_DEFLECTION_PER_BALL_DIAMETER * geometry.ball_diameter_m;
        let max_ball_load_n = law.stiffness * max_deflection_m.powf(law.exponent);
        let pitch_mm = geometry.pitch_diameter_m * 1e3;
        Limits {
            max_deflection_m,
            max_ball_load_n,
            max_radial_load_n: (geometry.n_balls * rows) as f64 * max_ball_load_n / STRIBECK_FACTOR,
            max_shaft_speed_rad_s: MAX_SPEED_FACTOR_MM_PER_MIN / pitch_mm * 2.0 * PI / 60.0,
        }
    }

    /// The inputs the model uses must be finite and within the limits. `housing` is where the
    /// outer race is now (BearingElement: the journal is checked against it).
    pub fn check_inputs(
        &self,
        kind: ModelKind,
        inputs: &Inputs,
        housing: (f64, f64),
        clearance_m: f64,
    ) -> Result<(), ModelError> {
        check_finite(kind, inputs)?;
        let speed = inputs.shaft_speed_rad_s;
        if speed.abs() > self.max_shaft_speed_rad_s {
            return Err(OutOfRange::new(
                "shaft.speed",
                format!("{speed:?} rad/s"),
                format!("|shaft.speed| <= {:.5e} rad/s", self.max_shaft_speed_rad_s),
            )
            .because(format!(
                "speed factor n*d_m <= {MAX_SPEED_FACTOR_MM_PER_MIN:e} mm/min; beyond it the ball \
                 centrifugal and gyroscopic forces this model neglects dominate"
            ))
            .into());
        }
        match kind {
            ModelKind::RollingBearing => {
                // Squares, not hypot: this runs at every fmi2DoStep.
                let (fx, fy) = (inputs.load_x_n, inputs.load_y_n);
                if fx * fx + fy * fy > self.max_radial_load_n * self.max_radial_load_n {
                    return Err(OutOfRange::new(
                        "load (load.x, load.y)",
                        format!("({:?}, {:?}) N", inputs.load_x_n, inputs.load_y_n),
                        format!("|load| <= {:.5e} N", self.max_radial_load_n),
                    )
                    .because(format!(
                        "the peak ball load would exceed {:.5e} N, where the contact deflection \
                         reaches {} of bearing.ball_diameter and Hertz theory no longer applies",
                        self.max_ball_load_n,
                        percent(MAX_DEFLECTION_PER_BALL_DIAMETER),
                    ))
                    .into());
                }
            }
            ModelKind::BearingElement => {
                let rel = (
                    inputs.journal_x_m - housing.0,
                    inputs.journal_y_m - housing.1,
                );
                if beyond(rel, clearance_m + self.max_deflection_m) {
                    return Err(ModelError::JournalBeyondReach {
                        journal_m: (inputs.journal_x_m, inputs.journal_y_m),
                        housing_m: housing,
                        deflection_m: rel.0.hypot(rel.1) - clearance_m,
                        limit_m: self.max_deflection_m,
                        limit_per_ball_diameter: MAX_DEFLECTION_PER_BALL_DIAMETER,
                    });
                }
            }
        }
        Ok(())
    }

    /// The state after a step: the inner race may not have gone further into the outer race than
    /// the deflection limit. |r_inner − r_outer| − g bounds every ball's deflection from above
    /// (a spall only takes deflection away), so this is cheap and never misses an overload.
    pub fn check_deflection(
        &self,
        t: f64,
        inner: (f64, f64),
        outer: (f64, f64),
        clearance_m: f64,
    ) -> Result<(), ModelError> {
        let rel = (inner.0 - outer.0, inner.1 - outer.1);
        if !beyond(rel, clearance_m + self.max_deflection_m) {
            return Ok(());
        }
        Err(ModelError::DeflectionLimit {
            time_s: t,
            deflection_m: rel.0.hypot(rel.1) - clearance_m,
            limit_m: self.max_deflection_m,
            limit_per_ball_diameter: MAX_DEFLECTION_PER_BALL_DIAMETER,
        })
    }
}

/// |rel| > reach, or no finite answer (NaN counts as beyond), without a square root: both
/// checks run at every fmi2DoStep.
fn beyond(rel: (f64, f64), reach: f64) -> bool {
    let r2 = rel.0 * rel.0 + rel.1 * rel.1;
    r2.is_nan() || r2 > reach * reach
}

fn percent(fraction: f64) -> String {
    format!("{} %", fraction * 100.0)
}

/// Inputs the model uses must be finite (the unused ones are ignored, whatever they hold).
pub fn check_finite(kind: ModelKind, inputs: &Inputs) -> Result<(), ModelError> {
    // Called at every communication step: when every input is finite (the usual case) there
    // is nothing to look up; x·0 is 0 for finite x and NaN otherwise.
    let all = [
        inputs.shaft_speed_rad_s,
        inputs.load_x_n,
        inputs.load_y_n,
        inputs.journal_x_m,
        inputs.journal_y_m,
        inputs.journal_vx_m_s,
        inputs.journal_vy_m_s,
    ];
    if all.iter().map(|v| v * 0.0).sum::<f64>() == 0.0 {
        return Ok(());
    }
    let rig = kind == ModelKind::RollingBearing;
    let used = [
        ("shaft.speed", inputs.shaft_speed_rad_s, true),
        ("load.x", inputs.load_x_n, rig),
        ("load.y", inputs.load_y_n, rig),
        ("journal.x", inputs.journal_x_m, !rig),
        ("journal.y", inputs.journal_y_m, !rig),
        ("journal.vx", inputs.journal_vx_m_s, !rig),
        ("journal.vy", inputs.journal_vy_m_s, !rig),
    ];
    match used
        .iter()
        .find(|(_, v, is_used)| *is_used && !v.is_finite())
    {
        None => Ok(()),
        Some((name, v, _)) => Err(OutOfRange::new(*name, v.to_string(), "finite").into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default_limits() -> Limits {
        let law = ContactLaw {
            stiffness: 5.154e9,
            exponent: 1.5,
            clearance_m: 0.0,
        };
        Limits::new(&BearingGeometry::CHAPTER_1204, &law, 1)
    }

    #[test]
    fn default_bearing_limits_are_near_its_static_load_rating() {
        let l = default_limits();
        // 1 % of 7.12 mm; K·δ^1.5 with K = 5.154e9 N/m^1.5
        assert!((l.max_deflection_m - 71.2e-6).abs() < 1e-12);
        assert!(
            (l.max_ball_load_n - 3096.0).abs() < 5.0,
            "{}",
            l.max_ball_load_n
        );
        // 12 balls: 12·3096/5 ≈ 7.4 kN
        assert!((l.max_radial_load_n - 7431.0).abs() < 15.0);
        // 1e6 / 34.44 mm = 29 036 rpm
        assert!((l.max_shaft_speed_rad_s - 3040.6).abs() < 0.5);
    }

    /// The table's words for the limits quote these constants and the chapter bearing's figures.
    #[test]
    fn the_limit_texts_give_the_limits_figures() {
        let l = default_limits();
        let speed_factor = format!("{MAX_SPEED_FACTOR_MM_PER_MIN:e} mm/min");
        let speed = format!("{:.2e} rad/s", l.max_shaft_speed_rad_s);
        assert!(SPEED_LIMIT.contains(&speed_factor) && SPEED_LIMIT.contains(&speed));
        let deflection = format!(
            "{} of bearing.ball_diameter",
            percent(MAX_DEFLECTION_PER_BALL_DIAMETER)
        );
        let load = format!("({:.1e} N for the chapter bearing)", l.max_radial_load_n);
        assert!(
            LOAD_LIMIT.contains(&deflection) && LOAD_LIMIT.contains(&load),
            "{load}"
        );
        assert!(JOURNAL_LIMIT.contains(&deflection));
    }

    #[test]
    fn the_chapter_operating_point_is_far_inside_the_limits() {
        let l = default_limits();
        let inputs = Inputs::default();
        assert!(
            l.check_inputs(ModelKind::RollingBearing, &inputs, (0.0, 0.0), 0.0)
                .is_ok()
        );
        // δ_max = 2.31 µm under 50 N
        assert!(
            l.check_deflection(0.0, (0.0, 2.31e-6), (0.0, 0.0), 0.0)
                .is_ok()
        );
    }

    #[test]
    fn an_overspeed_names_shaft_speed_its_limit_and_why() {
        let l = default_limits();
        let inputs = Inputs {
            shaft_speed_rad_s: 4000.0,
            ..Inputs::default()
        };
        let err = l
            .check_inputs(ModelKind::RollingBearing, &inputs, (0.0, 0.0), 0.0)
            .unwrap_err();
        let ModelError::OutOfRange(e) = &err else {
            panic!("{err:?}")
        };
        assert_eq!(e.variable, "shaft.speed");
        assert_eq!(e.value, "4000.0 rad/s");
        assert!(
            e.valid.starts_with("|shaft.speed| <= 3.0406"),
            "{}",
            e.valid
        );
        assert!(e.reason.as_deref().unwrap().contains("speed factor"));
    }

    #[test]
    fn a_journal_past_the_deflection_limit_reports_its_deflection_and_the_limit() {
        let l = default_limits();
        let inputs = Inputs {
            journal_y_m: -1e-3,
            ..Inputs::default()
        };
        let err = l
            .check_inputs(ModelKind::BearingElement, &inputs, (0.0, 0.0), 0.0)
            .unwrap_err();
        let ModelError::JournalBeyondReach {
            deflection_m,
            limit_m,
            ..
        } = err
        else {
            panic!("{err:?}")
        };
        assert_eq!(deflection_m, 1e-3);
        assert!((limit_m - 71.2e-6).abs() < 1e-12);
    }

    #[test]
    fn only_the_inputs_a_model_uses_must_be_finite() {
        let nan_load = Inputs {
            load_y_n: f64::NAN,
            ..Inputs::default()
        };
        let err = check_finite(ModelKind::RollingBearing, &nan_load).unwrap_err();
        assert_eq!(err.variable(), Some("load.y"));
        // BearingElement has no load input: whatever it holds is ignored.
        assert!(check_finite(ModelKind::BearingElement, &nan_load).is_ok());
    }

    #[test]
    fn a_step_past_the_deflection_limit_says_when() {
        let l = default_limits();
        let err = l
            .check_deflection(0.25, (0.0, -1e-4), (0.0, 0.0), 0.0)
            .unwrap_err();
        assert!(
            matches!(err, ModelError::DeflectionLimit { time_s, .. } if time_s == 0.25),
            "{err:?}"
        );
    }
}
