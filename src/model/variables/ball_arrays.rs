//! The per-ball outputs: one value per ball, FMI 3 arrays and the CLI's `--per-ball` columns.

use super::lookup::feedthrough_inputs;
use super::table::{BOTH, M, RAD};
use super::types::{Feedthrough, ModelKind, Models};
use crate::model::params::Inputs;
use crate::model::simulation::Simulation;
use Feedthrough::{JournalPosition as JOURNAL, None as NO_FEED};

/// A per-ball output: one value per ball, ball 1 first. FMI 3 exposes each as a 1-D array
/// variable whose dimension is [`BALL_COUNT`]; the CLI's `simulate --per-ball` writes it as the
/// columns `ball1.<column>` ... `ballN.<column>`. FMI 2 has no arrays and does not list them.
#[derive(Clone, Copy)]
pub struct BallArray {
    /// The FMI 3 array variable name, e.g. `ball.load`.
    pub name: &'static str,
    /// The CLI's column suffix: `ball<j>.<column>`.
    pub column: &'static str,
    /// The FMI 3 value reference.
    pub value_reference: u32,
    /// The SI unit of each element.
    pub unit: Option<&'static str>,
    /// The description written into modelDescription.xml.
    pub description: &'static str,
    /// The models that have this output.
    pub models: Models,
    /// The inputs the values depend on at the same instant.
    pub feedthrough: Feedthrough,
    /// The values at the communication time, from the simulation state and the inputs.
    pub values: fn(&Simulation, &Inputs) -> Vec<f64>,
}

/// The parameter that counts the balls: the dimension of every [`BallArray`] (an FMI 3
/// structural parameter).
pub const BALL_COUNT: &str = "bearing.n_balls";

/// The parameter that counts the rows: the second dimension of every [`BallArray`] (an FMI 3
/// structural parameter). Element `k·rows + r` is ball k of row r (both 0-based), FMI 3's
/// row-major order for the dimensions (`bearing.n_balls`, `bearing.rows`).
pub const ROW_COUNT: &str = "bearing.rows";

/// The per-ball outputs (value references in the outputs' range, after the scalar ones).
pub static BALL_ARRAYS: &[BallArray] = &[
    BallArray {
        name: "ball.load",
        column: "load",
        value_reference: 219,
        unit: Some("N"),
        description: "contact load Q_j of each ball",
        models: BOTH,
        feedthrough: JOURNAL,
        values: |sim, inputs| sim.ball_loads(inputs),
    },
    BallArray {
        name: "ball.deflection",
        column: "deflection",
        value_reference: 220,
        unit: M,
        description: "contact deflection delta_j of each ball (negative: the gap of an unloaded ball)",
        models: BOTH,
        feedthrough: JOURNAL,
        values: |sim, inputs| sim.ball_deflections(inputs),
    },
    BallArray {
        name: "ball.angle",
        column: "angle",
        value_reference: 221,
        unit: RAD,
        description: "angular position of each ball (cage angle plus its place in the cage), wrapped to [0, 2 pi)",
        models: BOTH,
        feedthrough: NO_FEED,
        values: |sim, _| sim.ball_angles(),
    },
];

/// The per-ball outputs of one model, in table order.
pub fn ball_arrays(kind: ModelKind) -> impl Iterator<Item = &'static BallArray> {
    BALL_ARRAYS.iter().filter(move |a| a.models.contains(kind))
}

/// The input names an array output depends on directly in the given model.
pub fn array_dependencies(kind: ModelKind, array: &BallArray) -> &'static [&'static str] {
    feedthrough_inputs(kind, array.feedthrough)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::variables::{Variable, by_name, by_value_reference};

    #[test]
    fn ball_arrays_share_no_name_or_value_reference_with_the_scalars() {
        for kind in ModelKind::ALL {
            for a in ball_arrays(kind) {
                assert!(
                    by_value_reference(kind, a.value_reference).is_none(),
                    "{}",
                    a.name
                );
                assert!(by_name(kind, a.name).is_none(), "{}", a.name);
            }
        }
        assert!(
            by_name(ModelKind::RollingBearing, BALL_COUNT).is_some_and(Variable::is_integer_typed)
        );
    }
}
