#!/usr/bin/env bash
# Runs every test: Rust unit and integration tests, the FMU checks and the Python-side tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-venv.sh
# cross targets, zig, mingw-w64, wine, qemu: the FMUs carry Windows, aarch64 and macOS binaries
bash scripts/setup-cross.sh
# Debian's chromium: tests/case_study.rs renders the case-study page in it (about 30 s to install)
bash scripts/setup-browser.sh
export BEARING_PYTHON="$PWD/venv/bin/python"
# the house style, checked first: formatting, lints on every target, documentation
cargo fmt --all --check
cargo clippy --release --workspace --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --workspace --quiet
cargo build --release --workspace --bins --examples
target/release/fmu_build
cargo test --release --workspace
# a bounded fuzz run (about 20 s per target) on the committed corpus: fuzz/README.md
FUZZ_SECONDS="${FUZZ_SECONDS:-20}" bash scripts/fuzz.sh
venv/bin/python -m pytest -q tests/python
