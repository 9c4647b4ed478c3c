#!/usr/bin/env bash
# Every test of the project (what CI runs through .ci/run):
#   1. set-up, checked before anything is built: system packages (scripts/setup-system.sh) and the
#      project's Python environment (.venv, pinned requirements.txt)
#   2. pack the FMUs once (target/fmu/*.fmu); everything below uses these archives
#   3. cargo test for the workspace: physics, export layer through the C API, packed FMUs
#      loaded by the `fmi` crate and compared bit for bit, committed model descriptions current
#   4. clippy and rustdoc with warnings as errors; the release-only identification tests (one hour
#      of simulated time) and damper fits (semiactive/tests/characterize.rs: a generated record,
#      the NEES record, an on-off and a continuous-voltage record of a saturating damper); the
#      fixed-seed FMI call-sequence fuzzing campaign and a closed-loop run under valgrind memcheck
#   5. pytest: fmpy validate + fmutool -check on every FMU, fmpy simulate, the FMUs against an
#      independent SciPy reference, the controller design against SciPy/python-control
# With CI=true a test that skips is a failure (a missing record or tool must not pass unseen).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# Each phase's wall time, printed as a table when the script ends (passed or failed), so that a CI
# log shows where its minutes went.
phase_times=()
phase_name="set-up"
phase_start=$SECONDS
phase() {
    phase_times+=("$(printf '%6d s  %s' $((SECONDS - phase_start)) "$phase_name")")
    phase_name="$1"
    phase_start=$SECONDS
    echo "== $2"
}
report_times() {
    phase_times+=("$(printf '%6d s  %s' $((SECONDS - phase_start)) "$phase_name")")
    echo "== wall time by phase (total $SECONDS s)"
    printf '%s\n' "${phase_times[@]}"
}
trap report_times EXIT

bash scripts/setup-system.sh test
bash scripts/python-env.sh
PY=.venv/bin/python
mkdir -p target

phase pack "pack the FMUs"
cargo run --release --quiet -p packer

phase cargo-test "cargo test"
cargo test --workspace --quiet 2>&1 | tee target/cargo-test.log | grep -vE '^(running 0 tests|test result: ok\. 0 passed.*)$' | grep -v '^$'
rust_passed=$(grep -oE 'test result: ok\. [0-9]+ passed' target/cargo-test.log | awk '{s+=$4} END {print s+0}')
echo "cargo test: $rust_passed passed"

phase lints "lints: clippy and rustdoc with warnings as errors (both were clean when this gate was added)"
cargo clippy --workspace --all-targets --quiet -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet

phase release-tests "release-only tests (the ten-minute and one-hour identification runs, the damper fits of cosim fit, the derived defaults over the grid of isolation frequencies and damper sizes, and the 400 random structure files are too slow in a debug build; the ten-minute runs are #[ignore]d, so they run here only)"
{ cargo test --release --quiet -p semiactive --test identification --test characterize --test derived_defaults -- --include-ignored 2>&1 \
    && cargo test --release --quiet -p packer --test structure_files 2>&1; } | tee target/cargo-test-release.log | grep -E '^test result'

if grep -h '^SKIPPED' target/cargo-test.log target/cargo-test-release.log; then
    if [ "${CI:-}" = true ]; then
        echo "FAIL: the tests above skipped; in CI every test must run" >&2
        exit 1
    fi
    echo "note: the tests above skipped (each line says what is missing and how to get it)"
fi

phase fuzz "call-sequence fuzzing and a closed loop under valgrind memcheck (fixed seed)"
bash scripts/fuzz.sh --ci

phase pytest "pytest"
"$PY" -m pytest -q --durations=15 tests/python
