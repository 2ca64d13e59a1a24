//! Generates the C header of the exported fmi2 functions into OUT_DIR (the library embeds it as
//! `fmi2::GENERATED_HEADER`; a test compares it with the checked-in include/bearing_fmu.h and
//! `cargo run -p fmu_build -- --write-generated` refreshes that copy). It reruns only when the
//! FMI layer or the cbindgen configuration changes: nothing here depends on git, so a commit
//! does not rebuild the library.

use std::env;
use std::path::PathBuf;

fn main() {
    let crate_dir = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let out = PathBuf::from(env::var("OUT_DIR").expect("OUT_DIR")).join("bearing_fmu.h");
    println!("cargo:rerun-if-changed=src/fmi2");
    println!("cargo:rerun-if-changed=cbindgen.toml");
    let config =
        cbindgen::Config::from_file(crate_dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_crate(&crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen could not generate the header");
    bindings.write_to_file(&out);
}
