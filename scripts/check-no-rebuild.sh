#!/usr/bin/env bash
# After scripts/build.sh and `cargo test --release --workspace`: the build commands the README
# and docs name share that one build, so each of them compiles nothing (a few seconds in all).
# A command that compiles means two commands select different features of some package (cargo's
# feature unification differs with and without the dev-dependencies and fmu_build's zip): see
# the feature pins in Cargo.toml, and compare `cargo tree -e features` of the two commands.
set -euo pipefail
cd "$(dirname "$0")/.."
commands=(
  "cargo build --release --bin bearing"
  "cargo build --release"
  "cargo build --release -p fmu_build"
  "cargo test --release --no-run"
  "cargo build --release --workspace --bins --examples"
)
for cmd in "${commands[@]}"; do
  if ! out=$($cmd 2>&1); then
    echo "$out" >&2
    exit 1
  fi
  if compiled=$(grep -E '^ *Compiling ' <<<"$out"); then
    echo "$compiled" >&2
    echo "'$cmd' recompiled the above after the CI build: the commands no longer share one build (scripts/check-no-rebuild.sh)" >&2
    exit 1
  fi
done
echo "the ${#commands[@]} build commands share one build: none compiled anything"
