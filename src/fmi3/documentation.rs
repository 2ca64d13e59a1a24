//! The FMI 3 FMU's documentation/index.html: the shared page's table (src/fmu/documentation.rs)
//! with FMI 3's types and causalities, `time` and the per-ball arrays.

use super::variables::{Fmi3Type, TIME_DESCRIPTION, is_structural, type_of};
use crate::fmu::documentation::{Row, enumeration_text, page, row};
use crate::fmu::model_description::causality_attr;
use crate::model::variables::{self, BALL_COUNT, ModelKind, ROW_COUNT};

/// The documentation page of `kind`.
pub fn index_html(kind: ModelKind) -> String {
    let mut rows: Vec<Row> = vec![[
        "time".into(),
        "0".into(),
        "independent".into(),
        "continuous".into(),
        "Float64".into(),
        "s".into(),
        String::new(),
        String::new(),
        TIME_DESCRIPTION.into(),
    ]];
    for v in variables::model_variables(kind) {
        let ty = match (type_of(v), enumeration_text(v)) {
            (_, Some(e)) => format!("{e}, as Int64"),
            (t, None) => t.name().to_string(),
        };
        let causality = if is_structural(v) {
            "structuralParameter"
        } else {
            causality_attr(v.causality)
        };
        rows.push(row(v, ty, causality));
    }
    for a in variables::ball_arrays(kind) {
        rows.push([
            a.name.into(),
            a.value_reference.to_string(),
            "output".into(),
            "continuous".into(),
            format!("{}[{BALL_COUNT}][{ROW_COUNT}]", Fmi3Type::Float64.name()),
            a.unit.unwrap_or("").into(),
            String::new(),
            String::new(),
            a.description.into(),
        ]);
    }
    let intro = format!(
        "FMI 3.0 Co-Simulation, instantiation token <code>{token}</code> (the FMI 2 FMU's GUID), \
bearing-fmu {version}. The structural parameters {BALL_COUNT} and {ROW_COUNT} (UInt64) set the sizes of the \
per-ball arrays (balls × rows, row-major: element k·rows + r is ball k of row r); they can only be set in Configuration Mode (fmi3EnterConfigurationMode right after instantiation). The other \
parameters are fixed: set them before fmi3ExitInitializationMode; invalid values make \
fmi3ExitInitializationMode return fmi3Error with a message naming the variable and its valid range. \
Enumerations are read and written with fmi3GetInt64/fmi3SetInt64. Inputs are held over each communication \
step. Outputs are valid from fmi3ExitInitializationMode on (the static equilibrium at the start time).",
        token = kind.guid(),
        version = env!("CARGO_PKG_VERSION"),
    );
    page(kind, &intro, &rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_time_the_arrays_and_the_structural_parameter() {
        let html = index_html(ModelKind::BearingElement);
        assert!(html.contains("<tr><td><code>time</code></td><td>0</td><td>independent</td>"));
        assert!(html.contains("<td>Float64[bearing.n_balls][bearing.rows]</td>"));
        assert!(html.contains(
            "<tr><td><code>bearing.n_balls</code></td><td>1</td><td>structuralParameter</td><td>fixed</td><td>UInt64</td>"
        ));
    }
}
