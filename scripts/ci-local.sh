#!/usr/bin/env bash
# CI's conditions on a developer's machine, as closely as it allows, so that "green here" means
# "green on a fresh machine":
#   - a fresh clone of the committed HEAD in a temporary folder (what is not committed is not in it,
#     as in CI), with a read-only copy of ../shared beside it, as CI lays it out;
#   - no .venv and no target/: the Python environment and every build start from nothing;
#   - CI=true (a test that skips fails) and a bare environment (HOME, PATH, nothing else);
#   - the system-package checks of scripts/setup-system.sh run first and are listed; packages this
#     machine already has cannot be removed here, so their install step is exercised only by
#     tests/python/test_setup_system.py (fake directory layouts), which the run includes.
# Usage: scripts/ci-local.sh [--keep]   (--keep leaves the temporary folder for a look afterwards)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

keep=0
[ "${1:-}" = --keep ] && keep=1
[ -n "$(git status --porcelain)" ] && echo "ci-local: note: uncommitted changes are not tested (CI sees only commits)" >&2

work="$(mktemp -d /tmp/ci-local.XXXXXX)"
[ "$keep" = 1 ] || trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
git clone -q . "$work/main"
if [ -d ../shared ]; then
    cp -r ../shared "$work/shared"
    chmod -R a-w "$work/shared"
fi
echo "ci-local: clone of $(git rev-parse --short HEAD) in $work/main"
echo "ci-local: system packages as this machine has them (a fresh machine lacks some; the run installs them there):"
bash scripts/setup-system.sh --check test | sed 's/^/  /' || true

start=$(date +%s)
status=0
(cd "$work/main" && env -i HOME="$HOME" PATH="$PATH" CI=true bash .ci/run) || status=$?
echo "ci-local: .ci/run exited $status after $(( $(date +%s) - start )) s"
exit "$status"
