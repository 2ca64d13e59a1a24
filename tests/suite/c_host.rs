//! Compiles the C host (tests/c_host/host.c, see `fmu_host::build_c_host`), runs it on the
//! freshly built cdylib, and checks that the header also compiles as C++ and that a drifted signature does not.

use crate::fmu_host;

use bearing_fmu::model::ModelKind;
use fmu_host::{build_c_host, cdylib_path, fmi2_headers, repo_root};
use std::path::Path;
use std::process::Command;

fn run(cmd: &mut Command) -> std::process::Output {
    cmd.output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"))
}

#[test]
fn c_host_runs_every_check() {
    let dir = tempfile::tempdir().unwrap();
    let exe = build_c_host("host.c", dir.path());
    let out = run(Command::new(&exe)
        .arg(cdylib_path())
        .arg(ModelKind::RollingBearing.guid())
        .arg(ModelKind::BearingElement.guid()));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "C host failed ({:?}):\n{stdout}\n{stderr}",
        out.status
    );
    assert!(stdout.contains(" 0 failed"), "{stdout}");
    let checks: usize = stdout
        .split_whitespace()
        .nth(1)
        .and_then(|n| n.parse().ok())
        .expect("check count");
    assert!(checks > 300, "{stdout}");
}

fn header_compiles(compiler: &str, lang_args: &[&str], header: &Path) -> std::process::Output {
    let dir = tempfile::tempdir().unwrap();
    let tu = dir.path().join("tu.c");
    std::fs::write(
        &tu,
        format!(
            "#include \"{}\"\nint bearing_fmu_header_check;\n",
            header.display()
        ),
    )
    .unwrap();
    run(Command::new(compiler)
        .args(lang_args)
        .args(["-Wall", "-Wextra", "-Werror", "-pedantic", "-fsyntax-only"])
        .arg("-I")
        .arg(fmi2_headers())
        .arg(&tu))
}

#[test]
fn header_compiles_as_c99_and_cpp_with_the_official_headers() {
    let header = repo_root().join("include/bearing_fmu.h");
    for (compiler, args) in [
        ("gcc", &["-x", "c", "-std=c99"][..]),
        ("g++", &["-x", "c++", "-std=c++11"][..]),
    ] {
        let out = header_compiles(compiler, args, &header);
        assert!(
            out.status.success(),
            "{compiler}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn a_signature_that_drifts_from_the_standard_does_not_compile() {
    let text = std::fs::read_to_string(repo_root().join("include/bearing_fmu.h")).unwrap();
    let drifted = text.replace(
        "fmi2Real communicationStepSize",
        "float communicationStepSize",
    );
    assert_ne!(drifted, text, "the header declares fmi2DoStep");
    let dir = tempfile::tempdir().unwrap();
    let header = dir.path().join("bearing_fmu.h");
    std::fs::write(&header, drifted).unwrap();
    for (compiler, args) in [
        ("gcc", &["-x", "c", "-std=c99"][..]),
        ("g++", &["-x", "c++", "-std=c++11"][..]),
    ] {
        let out = header_compiles(compiler, args, &header);
        assert!(
            !out.status.success(),
            "{compiler} accepted a drifted fmi2DoStep"
        );
        assert!(String::from_utf8_lossy(&out.stderr).contains("fmi2DoStep"));
    }
}
