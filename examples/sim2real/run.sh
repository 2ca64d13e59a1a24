#!/usr/bin/env bash
# The sim-to-real benchmark in full (docs/sim2real.md): every set-up of the development
# recordings, every variant the built `bearing` supports. Writes out/sim2real/results.md,
# results.json and confusion.png. Needs target/release/bearing (cargo build --release) and a
# Python with NumPy, SciPy, scikit-learn and Matplotlib (bash scripts/setup-venv.sh makes ./venv).
#   bash examples/sim2real/run.sh [--jobs N] [more benchmark.py options]
set -euo pipefail
cd "$(dirname "$0")/../.."
PY=${PYTHON:-venv/bin/python}
[ -x "$PY" ] || PY=python3
exec "$PY" examples/sim2real/benchmark.py --full --jobs "${JOBS:-2}" "$@"
