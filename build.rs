//! Generates the C headers of the exported fmi2 and fmi3 functions into OUT_DIR (the library
//! embeds them as `fmi2::GENERATED_HEADER` and `fmi3::GENERATED_HEADER`; a test compares them
//! with the checked-in include/bearing_fmu.h and include/bearing_fmu3.h, and
//! `cargo run -p fmu_build -- --write-generated` refreshes those copies). It reruns only when an
//! FMI layer or a cbindgen configuration changes: nothing here depends on git, so a commit does
//! not rebuild the library.

use std::env;
use std::path::PathBuf;

fn main() {
    // On Linux the library registers pthread_atfork handlers (src/fmu/registry.rs). Linked by
    // zig against glibc 2.17 (the packaged FMUs), they are registered without the library's DSO
    // handle, so dlclose does not remove them, and the host's next fork() calls into unmapped
    // memory: fmpy unloads an FMU after each simulation, and a later subprocess with a
    // preexec_fn crashed the host (tests/python/test_fmu_unload.py). -z nodelete keeps the
    // library mapped after dlclose, so the handlers stay valid; a reload reuses the mapping.
    if env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    }
    let crate_dir = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let out_dir = PathBuf::from(env::var("OUT_DIR").expect("OUT_DIR"));
    for (layer, config, header) in [
        ("src/fmi2", "cbindgen.toml", "bearing_fmu.h"),
        ("src/fmi3", "cbindgen-fmi3.toml", "bearing_fmu3.h"),
    ] {
        println!("cargo:rerun-if-changed={layer}");
        println!("cargo:rerun-if-changed={config}");
        let config = cbindgen::Config::from_file(crate_dir.join(config)).expect(config);
        // Only the layer's export file: each header declares one standard's functions.
        let bindings = cbindgen::Builder::new()
            .with_src(crate_dir.join(layer).join("ffi.rs"))
            .with_config(config)
            .generate()
            .expect("cbindgen could not generate the header");
        bindings.write_to_file(out_dir.join(header));
    }
}
