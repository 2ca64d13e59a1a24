#!/usr/bin/env bash
# Installs Debian's chromium, idempotently: tests/case_study.rs renders the case-study page in it
# headless (every image loads, no console error) and fails when it is missing.
# Measured on the 2-core machine: 30 s for apt-get update and the install (≈ 350 MB on disk).
set -euo pipefail

fail() { echo "setup-browser: $*" >&2; exit 1; }
say() { echo "setup-browser: $*" >&2; }

if ! command -v chromium >/dev/null; then
  [ "$(id -u)" = 0 ] || command -v sudo >/dev/null || fail "need root (or sudo) to apt-get install chromium"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  say "apt-get install chromium (about 30 s)"
  $SUDO apt-get update -qq || fail "apt-get update failed"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends chromium >/dev/null \
    || fail "apt-get install chromium failed"
fi
command -v chromium >/dev/null || fail "chromium is missing after the install"
say "ready: $(chromium --version 2>/dev/null || echo chromium)"
