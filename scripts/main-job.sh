#!/usr/bin/env bash
# The main job: build both FMUs and the CLI (scripts/build.sh), then run the chapter's case study.
# Results: target/fmu/*.fmu and target/case-study/index.html (with report.md, summary.json, PNGs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
target/release/bearing case-study --out target/case-study
echo "FMUs: target/fmu/RollingBearing.fmu target/fmu/BearingElement.fmu"
echo "Case study: target/case-study/index.html"
