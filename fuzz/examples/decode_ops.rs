//! Prints the operations an fmi2_calls input decodes to (for reading crash artifacts):
//!
//!     cargo run --manifest-path fuzz/Cargo.toml --example decode_ops -- FILE...

use bearing_fmu_fuzz::ops::{Op, Reader};

fn main() {
    for path in std::env::args().skip(1) {
        let data = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        println!("{path}:");
        let mut r = Reader::new(&data);
        while let Some(op) = Op::decode(&mut r) {
            println!("  {op:?}");
        }
    }
}
