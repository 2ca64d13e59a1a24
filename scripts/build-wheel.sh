#!/usr/bin/env bash
# Builds the Python package python/bearing-fmu (PyO3 + maturin) as wheels in target/wheels/:
# abi3 (one wheel for CPython 3.9 and later), with the packaged FMUs of target/fmu/ inside
# (bearing_fmu.fmu_path()).
#   bash scripts/build-wheel.sh                    # x86_64 and aarch64: manylinux2014 (glibc 2.17, linked by zig)
#   bash scripts/build-wheel.sh x86_64             # only some: x86_64, aarch64, windows, host
# `host` is what CI tests (scripts/test.sh): the x86-64 wheel linked by the machine's own linker
# against its glibc (tag linux_x86_64, so it installs only on a glibc as new), built in
# target/release beside the CLI, so that after scripts/build.sh it recompiles only PyO3 and the
# crates whose features differ (about 3 CPU-minutes; docs/python.md). zig needs an explicit
# --target, and cargo builds an explicit target in target/<triple>/, from scratch (6 CPU-minutes).
# The FMUs come from scripts/build.sh (run here if target/fmu/ lacks them).
set -euo pipefail
cd "$(dirname "$0")/.."
say() { echo "build-wheel: $*" >&2; }
fail() { echo "build-wheel: $*" >&2; exit 1; }

targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(x86_64 aarch64)

fmus=(target/fmu/RollingBearing.fmu target/fmu/BearingElement.fmu
      target/fmu/fmi3/RollingBearing.fmu target/fmu/fmi3/BearingElement.fmu)
for f in "${fmus[@]}"; do
  if [ ! -f "$f" ]; then
    say "$f is missing: bash scripts/build.sh"
    bash scripts/build.sh
    break
  fi
done
# zig and the Rust targets (idempotent; a second when installed)
bash scripts/setup-cross.sh

# maturin (PyPI) in a build venv of its own, so that neither ./venv nor the test venv carry it
venv=target/wheel-venv
req=python/bearing-fmu/requirements-build.txt
[ -x "$venv/bin/python" ] || python3 -m venv "$venv" || fail "python3 -m venv failed (Debian: python3-venv)"
if ! cmp -s "$req" "$venv/.requirements" 2>/dev/null; then
  say "pip install -r $req"
  "$venv/bin/python" -m pip install --quiet -r "$req" || fail "pip install -r $req failed"
  cp "$req" "$venv/.requirements"
fi
# maturin --zig runs `python -m ziglang` from PATH
export PATH="$PWD/$venv/bin:$PATH"

# the FMUs as package data (python/bearing-fmu/python/bearing_fmu/fmu/ is not in git)
data=python/bearing-fmu/python/bearing_fmu/fmu
rm -rf "$data"
mkdir -p "$data/fmi3"
cp target/fmu/RollingBearing.fmu target/fmu/BearingElement.fmu "$data/"
cp target/fmu/fmi3/RollingBearing.fmu target/fmu/fmi3/BearingElement.fmu "$data/fmi3/"

mkdir -p target/wheels
for t in "${targets[@]}"; do
  case "$t" in
    x86_64) args=(--zig --compatibility manylinux2014 --target x86_64-unknown-linux-gnu) ;;
    aarch64) args=(--zig --compatibility manylinux2014 --target aarch64-unknown-linux-gnu) ;;
    # mingw-w64 links it; PyO3 needs no python3.lib (raw-dylib imports)
    windows) args=(--target x86_64-pc-windows-gnu) ;;
    host) args=(--compatibility linux) ;;
    *) fail "unknown target '$t' (valid: x86_64, aarch64, windows, host)" ;;
  esac
  say "maturin build --release ${args[*]}"
  # --strip: the release profile's line tables are 30 MB of the library
  maturin build --release --strip --manifest-path python/bearing-fmu/Cargo.toml --out target/wheels "${args[@]}"
done
say "done: $(ls target/wheels/*.whl | tr '\n' ' ')"
