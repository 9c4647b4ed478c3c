#!/usr/bin/env bash
# System packages the build needs beyond the Rust toolchain and Python 3.11:
#   libclang, for bindgen in fmi-sys (used by the `fmi` importer crate in the master and tests;
#   the FMUs themselves need nothing).
# Installs with apt-get when run as root, otherwise says what to install. Quiet when all is there.
set -euo pipefail

have_libclang() {
    [ -n "${LIBCLANG_PATH:-}" ] && return 0
    ldconfig -p 2>/dev/null | grep -q 'libclang[-.0-9]*\.so' && return 0
    compgen -G '/usr/lib/llvm-*/lib/libclang*.so*' >/dev/null 2>&1
}

if ! have_libclang; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "setup-system: installing libclang-dev (needed by bindgen for the fmi crate)" >&2
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq >/dev/null
        apt-get install -y -qq libclang-dev >/dev/null
    else
        echo "setup-system: error: libclang is missing (bindgen needs it to build the fmi crate)." >&2
        echo "  Debian/Ubuntu: sudo apt-get install libclang-dev   (or set LIBCLANG_PATH)" >&2
        exit 1
    fi
    have_libclang || { echo "setup-system: error: libclang still not found after installing libclang-dev" >&2; exit 1; }
fi
