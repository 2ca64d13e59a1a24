//! Prints the benchmark table of `bearing diagnose` on every development recording
//! (../shared/data/recordings); `--write` puts it into docs/analysis-usage.md between its markers.
//!
//! Run: `cargo run --release --example diagnose_table [-- --write]`.

use bearing_fmu::analysis::recordings::{benchmark_table, default_dir, splice_table};

fn main() {
    let table = benchmark_table(&default_dir()).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    if std::env::args().any(|a| a == "--write") {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/analysis-usage.md");
        let doc = std::fs::read_to_string(path).expect("docs/analysis-usage.md");
        let new = splice_table(&doc, &table).unwrap_or_else(|e| {
            eprintln!("{path}: {e}");
            std::process::exit(2)
        });
        std::fs::write(path, new).expect("write docs/analysis-usage.md");
    } else {
        print!("{table}");
    }
}
