#!/usr/bin/env bash
# Creates ./venv with the Python packages of tests/python/requirements.txt (fmpy, NumPy, SciPy,
# PyWavelets, pytest, libcosimpy, ROSS, ...), without running any test. Idempotent: it installs
# again only when the requirements change. About 2 minutes the first time (ROSS and its
# dependencies), a second when nothing changed.
#   bash scripts/setup-venv.sh
set -euo pipefail
cd "$(dirname "$0")/.."
say() { echo "setup-venv: $*" >&2; }
req=tests/python/requirements.txt
stamp=venv/.requirements
if [ ! -x venv/bin/python ]; then
  say "python3 -m venv venv"
  python3 -m venv venv || { say "python3 -m venv failed (Debian: apt-get install python3-venv)"; exit 1; }
fi
if ! cmp -s "$req" "$stamp" 2>/dev/null; then
  say "pip install --upgrade pip"
  venv/bin/python -m pip install --quiet --upgrade pip
  say "pip install -r $req ($(grep -cv '^\s*\(#\|$\)' "$req") packages with their dependencies; about 2 minutes the first time)"
  # one line a package (pip's own "Collecting ..."), so a long download is not a silent minute
  if ! venv/bin/python -m pip install --progress-bar off -r "$req" \
      | { grep --line-buffered -E '^(Collecting|Successfully installed)' >&2 || true; }; then
    say "pip install -r $req failed"
    exit 1
  fi
  cp "$req" "$stamp"
fi
say "ready: venv/bin/python ($(venv/bin/python --version 2>&1)) with $req"
