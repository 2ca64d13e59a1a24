#!/usr/bin/env bash
# Installs what the FMUs' cross builds and their emulated runs need, idempotently:
#   - Rust targets (rustup): Windows GNU, aarch64 Linux, macOS x86_64 and aarch64;
#   - Debian packages: mingw-w64 (Windows linker and C compiler), wine64 (runs the Windows host),
#     qemu-user and the aarch64 cross gcc with its glibc (runs the aarch64 host), binutils for
#     reading symbol versions and import tables, and the libraries of the prebuilt importers
#     (fmusim: libxml2, libminizip1, libsundials-cvode6);
#   - PyPI: ziglang (zig, the linker that targets glibc 2.17), into ./venv;
#   - crates.io: cargo-zigbuild, into target/tools.
# Any tool that cannot be installed stops the script with one line naming it.
set -euo pipefail
cd "$(dirname "$0")/.."

fail() { echo "setup-cross: $*" >&2; exit 1; }
say() { echo "setup-cross: $*" >&2; }

# ---- Debian packages ----
need_apt=()
command -v x86_64-w64-mingw32-gcc >/dev/null || need_apt+=(gcc-mingw-w64-x86-64 binutils-mingw-w64-x86-64)
command -v wine64 >/dev/null || [ -x /usr/lib/wine/wine64 ] || need_apt+=(wine64)
command -v qemu-aarch64 >/dev/null || need_apt+=(qemu-user)
command -v aarch64-linux-gnu-gcc >/dev/null || need_apt+=(gcc-aarch64-linux-gnu libc6-dev-arm64-cross)
command -v unzip >/dev/null || need_apt+=(unzip)
# the libraries of the prebuilt third-party importers in ../shared/tools/fmi-importers (fmusim)
for pkg in libxml2 libminizip1 libsundials-cvode6; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need_apt+=("$pkg")
done
if [ ${#need_apt[@]} -gt 0 ]; then
  [ "$(id -u)" = 0 ] || command -v sudo >/dev/null || fail "need root (or sudo) to apt-get install ${need_apt[*]}"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  say "apt-get install ${need_apt[*]} (about a minute)"
  $SUDO apt-get update -qq || fail "apt-get update failed"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need_apt[@]}" >/dev/null \
    || fail "apt-get install ${need_apt[*]} failed"
fi
for tool in x86_64-w64-mingw32-gcc x86_64-w64-mingw32-objdump qemu-aarch64 aarch64-linux-gnu-gcc aarch64-linux-gnu-objdump objdump; do
  command -v "$tool" >/dev/null || fail "$tool is missing after the install"
done
command -v wine64 >/dev/null || [ -x /usr/lib/wine/wine64 ] || fail "wine64 is missing after the install"

# ---- Rust targets ----
targets=(x86_64-pc-windows-gnu aarch64-unknown-linux-gnu x86_64-apple-darwin aarch64-apple-darwin)
installed=$(rustup target list --installed)
for t in "${targets[@]}"; do
  if ! grep -qx "$t" <<<"$installed"; then
    say "rustup target add $t"
    rustup target add "$t" >/dev/null 2>&1 || fail "rustup target add $t failed"
  fi
done

# ---- zig (PyPI ziglang) in ./venv ----
[ -x venv/bin/python ] || python3 -m venv venv || fail "python3 -m venv failed (Debian: python3-venv)"
req=scripts/cross-requirements.txt
if ! cmp -s "$req" venv/.cross-requirements 2>/dev/null; then
  say "pip install -r $req"
  venv/bin/python -m pip install --quiet -r "$req" || fail "pip install -r $req failed"
  cp "$req" venv/.cross-requirements
fi
venv/bin/python -m ziglang version >/dev/null 2>&1 || fail "zig (python -m ziglang) does not run"

# ---- cargo-zigbuild (crates.io) ----
zigbuild_version=0.20.1
if ! target/tools/bin/cargo-zigbuild --version 2>/dev/null | grep -q "$zigbuild_version"; then
  say "cargo install cargo-zigbuild $zigbuild_version (about two minutes)"
  cargo install --quiet --locked --root target/tools --version "$zigbuild_version" cargo-zigbuild \
    || fail "cargo install cargo-zigbuild failed"
fi
say "ready: $(target/tools/bin/cargo-zigbuild --version), zig $(venv/bin/python -m ziglang version)"
