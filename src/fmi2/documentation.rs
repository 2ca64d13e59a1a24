//! The FMU's documentation/index.html: every variable of the model with its causality, type,
//! unit, default and valid range, from the variable table.

use super::model_description::{causality_attr, variability_attr};
use crate::model::variables::{self, Access, ModelKind};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The documentation page of `kind`.
pub fn index_html(kind: ModelKind) -> String {
    let mut rows = String::new();
    for v in variables::model_variables(kind) {
        let ty = match (v.access, v.enum_type) {
            (Access::Real { .. }, _) => "Real".to_string(),
            (Access::Integer { .. }, Some(e)) => {
                let items: Vec<String> = e
                    .items
                    .iter()
                    .map(|(val, name, _)| format!("{val} {name}"))
                    .collect();
                format!("Enumeration {} ({})", e.name, items.join(", "))
            }
            (Access::Integer { .. }, None) => "Integer".to_string(),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.value_reference,
            causality_attr(v.causality),
            variability_attr(v.variability),
            escape(&ty),
            escape(v.unit.unwrap_or("")),
            escape(&v.start_value().unwrap_or_default()),
            escape(&v.valid_text()),
            escape(v.description),
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{id}</title>\n\
<style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:0.2em 0.5em;text-align:left;vertical-align:top}}</style>\n\
</head>\n<body>\n<h1>{id}</h1>\n<p>{desc}</p>\n\
<p>FMI 2.0 Co-Simulation, GUID <code>{guid}</code>, bearing-fmu {version}. Parameters are fixed: set them before \
fmi2ExitInitializationMode; invalid values make fmi2ExitInitializationMode return fmi2Error with a message naming \
the variable and its valid range. Inputs are held over each communication step. Outputs are valid from \
fmi2ExitInitializationMode on (the static equilibrium at the start time).</p>\n\
<table>\n<tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>unit</th>\
<th>default</th><th>valid</th><th>description</th></tr>\n{rows}</table>\n</body>\n</html>\n",
        id = kind.identifier(),
        desc = escape(kind.description()),
        guid = kind.guid(),
        version = env!("CARGO_PKG_VERSION"),
    )
}

/// `#define VR_<NAME> <value reference>u` for every variable of both models (dots become
/// underscores): for C hosts that address variables by name.
pub fn c_value_references() -> String {
    let mut out = String::from(
        "/* Value references of the bearing-fmu variables (from the variable table). */\n",
    );
    let mut seen = std::collections::HashSet::new();
    for v in variables::VARIABLES {
        if seen.insert(v.name) {
            let name: String = v
                .name
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() {
                        c.to_ascii_uppercase()
                    } else {
                        '_'
                    }
                })
                .collect();
            out.push_str(&format!("#define VR_{name} {}u\n", v.value_reference));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_every_variable_with_its_default() {
        let html = index_html(ModelKind::RollingBearing);
        for v in variables::model_variables(ModelKind::RollingBearing) {
            assert!(
                html.contains(&format!("<code>{}</code>", v.name)),
                "{}",
                v.name
            );
        }
        assert!(html.contains("<td>157.07963267948966</td>"));
    }
}
