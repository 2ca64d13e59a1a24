//! The checked-in generated files must equal what the code generates now:
//! include/bearing_fmu.h and include/bearing_fmu3.h (cbindgen, build.rs) and
//! modelDescription/*.xml, modelDescription/fmi3/*.xml (the variable table).
//! Refresh them with `cargo run -p fmu_build -- --write-generated`.

use bearing_fmu::fmi2::{GENERATED_HEADER, model_description};
use bearing_fmu::model::ModelKind;
use std::path::Path;

fn assert_fresh(rel: &str, generated: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    let checked_in =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    if checked_in != generated {
        let line = checked_in
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or_else(
                || {
                    format!(
                        "lengths {} vs {}",
                        checked_in.lines().count(),
                        generated.lines().count()
                    )
                },
                |i| format!("line {}", i + 1),
            );
        panic!(
            "{rel} is stale (first difference: {line}); run `cargo run -p fmu_build -- --write-generated`"
        );
    }
}

#[test]
fn c_header_is_fresh() {
    assert!(GENERATED_HEADER.contains("fmi2DoStep(fmi2Component c"));
    assert!(GENERATED_HEADER.contains("#include \"fmi2Functions.h\""));
    assert_fresh("include/bearing_fmu.h", GENERATED_HEADER);
}

#[test]
fn header_declares_every_function_and_no_stray_items() {
    for f in bearing_fmu::fmi2::machine::Function::ALL {
        assert!(
            GENERATED_HEADER.contains(&format!("{}(", f.name())),
            "{} missing",
            f.name()
        );
    }
    for stray in ["#define", "typedef", "static const", "DEFAULT_"] {
        let n = GENERATED_HEADER
            .lines()
            .filter(|l| l.contains(stray) && !l.contains("BEARING_FMU_H"))
            .count();
        assert_eq!(
            n, 0,
            "the header should declare functions only, found {stray}"
        );
    }
}

#[test]
fn model_descriptions_are_fresh() {
    for kind in ModelKind::ALL {
        assert_fresh(
            &model_description::checked_in_path(kind),
            &model_description::to_xml(kind).unwrap(),
        );
    }
}

#[test]
fn fmi3_c_header_is_fresh() {
    let header = bearing_fmu::fmi3::GENERATED_HEADER;
    assert!(header.contains("#include \"fmi3Functions.h\""));
    assert_fresh("include/bearing_fmu3.h", header);
}

#[test]
fn fmi3_header_declares_every_fmi3_function_and_no_fmi2_one() {
    let header = bearing_fmu::fmi3::GENERATED_HEADER;
    for f in bearing_fmu::fmi3::machine::Function::ALL {
        assert!(
            header.contains(&format!("{}(", f.name())),
            "{} missing",
            f.name()
        );
    }
    assert!(
        !header.contains("fmi2"),
        "FMI 2 functions belong in bearing_fmu.h"
    );
    assert!(
        !GENERATED_HEADER.contains("fmi3"),
        "FMI 3 functions belong in bearing_fmu3.h"
    );
}

#[test]
fn fmi3_model_descriptions_are_fresh() {
    use bearing_fmu::fmi3::model_description as fmi3;
    for kind in ModelKind::ALL {
        assert_fresh(&fmi3::checked_in_path(kind), &fmi3::to_xml(kind).unwrap());
    }
}
