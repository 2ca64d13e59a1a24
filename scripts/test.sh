#!/usr/bin/env bash
# Runs every test: Rust unit and integration tests, the FMU checks and the Python-side tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-venv.sh
export BEARING_PYTHON="$PWD/venv/bin/python"
# the house style, checked first: formatting, lints on every target, documentation
cargo fmt --all --check
cargo clippy --release --workspace --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --workspace --quiet
# the one build (scripts/build.sh: setup-cross.sh, the CLI, fmu_build, the examples, both FMUs)
bash scripts/build.sh
cargo test --release --workspace
# a bounded fuzz run (about 20 s per target) on the committed corpus: fuzz/README.md
FUZZ_SECONDS="${FUZZ_SECONDS:-20}" bash scripts/fuzz.sh
venv/bin/python -m pytest -q tests/python
