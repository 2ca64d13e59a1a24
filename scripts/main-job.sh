#!/usr/bin/env bash
# The main job: build both FMUs and the CLI, then run the chapter's case study.
# Results: target/fmu/*.fmu and target/case-study/index.html (with report.md, summary.json, PNGs).
set -euo pipefail
cd "$(dirname "$0")/.."
# cross targets, zig and mingw-w64: the FMUs carry Linux (glibc 2.17), Windows, aarch64 and macOS binaries
bash scripts/setup-cross.sh
cargo build --release --workspace --bins --examples
target/release/fmu_build
target/release/bearing case-study --out target/case-study
echo "FMUs: target/fmu/RollingBearing.fmu target/fmu/BearingElement.fmu"
echo "Case study: target/case-study/index.html"
