#!/usr/bin/env bash
# The one build command: the CLI (target/release/bearing), fmu_build, the examples, and both FMUs
# (target/fmu/RollingBearing.fmu, target/fmu/BearingElement.fmu) for every platform.
#   bash scripts/build.sh                        # everything (the first time 15 to 30 minutes on 2 cores)
#   bash scripts/build.sh --platforms linux64    # FMUs with only some platforms (fmu_build's options)
# Every doc and script builds through this, so every build selects the same packages and features
# and running it again, or any `cargo build --release ...` of the README, rebuilds nothing.
# The FMU libraries are the library without the CLI (feature `cli` off) in cargo's `dist` profile,
# one per platform: that is their own build, done once and then kept (target/<triple>/dist).
set -euo pipefail
cd "$(dirname "$0")/.."
say() { echo "build: $*" >&2; }

# Rust targets, zig and cargo-zigbuild, mingw-w64: what the FMUs' other platforms need
bash scripts/setup-cross.sh
say "cargo build --release --workspace --bins --examples (the CLI, fmu_build, the examples)"
cargo build --release --workspace --bins --examples
say "packaging the FMUs: target/release/fmu_build $*"
target/release/fmu_build "$@"
say "done: target/release/bearing, target/fmu/RollingBearing.fmu, target/fmu/BearingElement.fmu"
