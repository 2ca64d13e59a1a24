//! `bearing variables`: every model variable and output, from the variable table
//! (`src/model/variables/table.rs`, the source that also generates the model descriptions).

use crate::cli::{CliError, CliResult, print};
use crate::model::variables::{Causality, Models, VARIABLES, Variable};
use clap::Args;

/// List every parameter, input and output of the models: name, causality, unit, default, valid
/// range, model and description (the variable table that the FMUs and `--set` use).
#[derive(Args, Debug)]
pub struct VariablesArgs {
    /// Print JSON (an array of objects) instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Only the variables of this model: RollingBearing (what `simulate` runs) or BearingElement.
    #[arg(long, value_name = "MODEL")]
    pub model: Option<String>,
}

/// FMI's name of a causality.
fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn models(m: Models) -> &'static str {
    match m {
        Models::Both => "both",
        Models::Only(k) => k.identifier(),
    }
}

/// One row: name, causality, unit, default, valid range, model, description ("-" for none).
fn row(v: &Variable) -> [String; 7] {
    let or_dash = |s: String| if s.is_empty() { "-".to_string() } else { s };
    [
        v.name.to_string(),
        causality(v.causality).to_string(),
        or_dash(v.unit.unwrap_or("").to_string()),
        or_dash(v.start_value().unwrap_or_default()),
        or_dash(v.valid_text()),
        models(v.models).to_string(),
        v.description.to_string(),
    ]
}

/// The columns of a row: name, causality, unit, default, valid range, model, description.
pub const HEADER: [&str; 7] = [
    "name",
    "causality",
    "unit",
    "default",
    "valid",
    "model",
    "description",
];

/// The rows `bearing variables [--model MODEL]` lists (`None`: both models), each in the order
/// of [`HEADER`]; the Python package's `variables()` reads them here too.
pub fn rows(model: Option<&str>) -> CliResult<Vec<[String; 7]>> {
    let kind = match model {
        None => None,
        Some(m) => Some(
            crate::model::ModelKind::ALL
                .into_iter()
                .find(|k| k.identifier().eq_ignore_ascii_case(m))
                .ok_or_else(|| {
                    CliError::Usage(format!(
                        "--model {m:?}: expected RollingBearing or BearingElement"
                    ))
                })?,
        ),
    };
    Ok(VARIABLES
        .iter()
        .filter(|v| kind.is_none_or(|k| v.models.contains(k)))
        .map(row)
        .collect())
}

/// `bearing variables`: the variable table (one model or both) as a text table or JSON.
pub fn run(args: VariablesArgs) -> CliResult {
    let rows = rows(args.model.as_deref())?;
    if args.json {
        let list: Vec<serde_json::Value> = rows
            .iter()
            .map(|r| {
                serde_json::Value::Object(
                    HEADER
                        .iter()
                        .zip(r)
                        .map(|(h, x)| (h.to_string(), serde_json::Value::String(x.clone())))
                        .collect(),
                )
            })
            .collect();
        let text =
            serde_json::to_string_pretty(&list).map_err(|e| CliError::Usage(e.to_string()))?;
        return print(&(text + "\n"));
    }
    // columns padded to their widest cell, the description last and unpadded
    let mut width = [0usize; 7];
    for r in rows
        .iter()
        .map(|r| r.each_ref().map(String::as_str))
        .chain([HEADER])
    {
        for (w, cell) in width.iter_mut().zip(r) {
            *w = (*w).max(cell.chars().count());
        }
    }
    let mut text = String::new();
    for r in [HEADER.map(String::from)].iter().chain(&rows) {
        for (i, cell) in r.iter().enumerate() {
            if i == 6 {
                text += cell;
            } else {
                text += &format!("{cell:<w$}  ", w = width[i]);
            }
        }
        text = text.trim_end().to_string() + "\n";
    }
    text += &format!(
        "{} variables. Units are SI; --set takes a bare number in the unit shown (shaft.speed also 25Hz, 1500rpm, 157rad/s).\n",
        rows.len()
    );
    print(&text)
}
