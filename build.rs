//! Generates the C headers of the exported fmi2 and fmi3 functions into OUT_DIR (the library
//! embeds them as `fmi2::GENERATED_HEADER` and `fmi3::GENERATED_HEADER`; a test compares them
//! with the checked-in include/bearing_fmu.h and include/bearing_fmu3.h, and
//! `cargo run -p fmu_build -- --write-generated` refreshes those copies).

use std::env;
use std::path::PathBuf;

fn main() {
    let crate_dir = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let out_dir = PathBuf::from(env::var("OUT_DIR").expect("OUT_DIR"));
    for (source, config, header) in [
        ("src/fmi2/ffi.rs", "cbindgen.toml", "bearing_fmu.h"),
        ("src/fmi3/ffi.rs", "cbindgen-fmi3.toml", "bearing_fmu3.h"),
    ] {
        println!("cargo:rerun-if-changed={source}");
        println!("cargo:rerun-if-changed={config}");
        let config = cbindgen::Config::from_file(crate_dir.join(config)).expect(config);
        let bindings = cbindgen::Builder::new()
            .with_src(crate_dir.join(source))
            .with_config(config)
            .generate()
            .expect("cbindgen could not generate the header");
        bindings.write_to_file(out_dir.join(header));
    }
    git_describe();
}

/// `BEARING_GIT_DESCRIBE` for the case-study report's code version (empty outside a git checkout).
fn git_describe() {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let describe = git(&["describe", "--always", "--dirty", "--tags"]).unwrap_or_default();
    println!("cargo:rustc-env=BEARING_GIT_DESCRIBE={describe}");
    // Rebuild when HEAD moves (in a worktree HEAD lives in the worktree's git dir).
    if let Some(head) = git(&["rev-parse", "--git-path", "HEAD"]) {
        println!("cargo:rerun-if-changed={head}");
    }
    if let Some(reference) = git(&["symbolic-ref", "-q", "HEAD"])
        && let Some(path) = git(&["rev-parse", "--git-path", &reference])
    {
        println!("cargo:rerun-if-changed={path}");
    }
}
