#!/usr/bin/env bash
# Creates ./venv with the Python packages the tests use (idempotent; re-installs when the
# requirements change).
set -euo pipefail
cd "$(dirname "$0")/.."
req=tests/python/requirements.txt
stamp=venv/.requirements
if [ ! -x venv/bin/python ]; then
  python3 -m venv venv
fi
if ! cmp -s "$req" "$stamp" 2>/dev/null; then
  venv/bin/python -m pip install --quiet --upgrade pip
  venv/bin/python -m pip install --quiet -r "$req"
  cp "$req" "$stamp"
fi
