#!/usr/bin/env bash
# Reliability checks through the FMI 2.0 C interface, under valgrind memcheck (the stand-in for
# AddressSanitizer, which needs a nightly Rust toolchain):
#   1. the call-sequence fuzzer (tests/fuzz-fmi, a dlopen of the packed .so files) over the plant,
#      controller and damper FMUs: random FMI 2.0 calls with random and illegal arguments in every
#      state, each outcome checked against the standard (status and logged message);
#   2. a closed-loop run of the master through the `fmi` crate (`cosim run`, 10 s at 1 kHz).
# Both run under `valgrind --error-exitcode=99 --leak-check=full`: an invalid read or write, a
# use of uninitialised memory, a bad free or a definite leak fails the script, and so does any
# call of the fuzzer that does not behave as the standard requires. scripts/valgrind/fmu.supp
# suppresses one documented block (the per-library panic hook, unreferenced after dlclose).
#
# Usage:
#   scripts/fuzz.sh                 short fixed-seed campaign (CI; well under 60 s under valgrind)
#                                   and the closed-loop memcheck
#   scripts/fuzz.sh --long N        campaign of N sequences under valgrind (about 7 sequences/s),
#                                   seed 2 unless --seed is given; then the closed-loop memcheck
#   scripts/fuzz.sh --long N --no-valgrind   the same campaign natively (about 700 sequences/s)
#   options: --seed S, --skip-cosim (fuzzer only), --ci (use the FMUs scripts/test.sh packed and
#            the ordinary release build instead of a debug-info build in target/fuzz), --extreme (also step
#            sizes 1e15..f64::MAX and inputs +-1e300, +-f64::MAX; see tests/fuzz-fmi/README.md)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

sequences=300
seed=1
ci=0
valgrind=1
cosim=1
extra=()
while [ $# -gt 0 ]; do
    case "$1" in
        --long) sequences="$2"; seed=2; shift 2 ;;
        --seed) seed_arg="$2"; shift 2 ;;
        --no-valgrind) valgrind=0; shift ;;
        --skip-cosim) cosim=0; shift ;;
        --extreme) extra+=(--extreme); shift ;;
        --ci) ci=1; shift ;;
        -h|--help) sed -n '2,23p' "$0"; exit 0 ;;
        *) echo "fuzz.sh: unknown argument $1" >&2; exit 2 ;;
    esac
done
seed="${seed_arg:-$seed}"

if [ "$valgrind" = 1 ] && ! command -v valgrind >/dev/null; then
    echo "fuzz.sh: valgrind is missing: run scripts/setup-system.sh test (it installs it)" >&2
    exit 2
fi

if [ "$ci" = 0 ]; then
    echo "== pack the FMUs"
    cargo run --release --quiet -p packer
fi

if [ "$ci" = 1 ]; then
    # CI: the ordinary release build (symbols, no line numbers), so nothing is compiled twice.
    echo "== build the fuzzer and the master (release)"
    cargo build --release --quiet -p fuzz-fmi -p master --bin fuzz-fmi --bin cosim
    bin=target/release
else
    echo "== build the fuzzer and the master (release, with debug info, in target/fuzz)"
    CARGO_PROFILE_RELEASE_DEBUG=true CARGO_PROFILE_RELEASE_STRIP=none \
        cargo build --release --quiet --target-dir target/fuzz -p fuzz-fmi -p master --bin fuzz-fmi --bin cosim
    bin=target/fuzz/release
fi

logs=target/fuzz/logs
mkdir -p "$logs"
VG=(valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite
    --show-leak-kinds=definite --keep-debuginfo=yes --suppressions=scripts/valgrind/fmu.supp)

# run LABEL LOG CMD...: run CMD (under valgrind unless --no-valgrind), print the summaries,
# fail on a non-zero status.
run() {
    local label="$1" log="$2"
    shift 2
    local status=0
    if [ "$valgrind" = 1 ]; then
        "${VG[@]}" --log-file="$log.valgrind" "$@" >"$log" 2>&1 || status=$?
        grep -E 'ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|suppressed:' "$log.valgrind" | sed 's/^==[0-9]*== /  valgrind: /' || true
    else
        "$@" >"$log" 2>&1 || status=$?
    fi
    if [ "$status" != 0 ]; then
        tail -n 40 "$log"
        [ "$valgrind" = 1 ] && grep -vE '^==[0-9]+== *$' "$log.valgrind" | head -n 80
        echo "FAIL: $label (exit status $status; logs: $log, $log.valgrind)" >&2
        exit 1
    fi
    echo "ok: $label"
}

echo "== fuzz: $sequences sequences, seed $seed$([ "$valgrind" = 1 ] && echo ', under valgrind memcheck')"
run "fuzz-fmi" "$logs/fuzz-seed$seed-$sequences.log" \
    "$bin"/fuzz-fmi --seed "$seed" --sequences "$sequences" --calls 60 ${extra[@]+"${extra[@]}"}
sed -n '1,2p' "$logs/fuzz-seed$seed-$sequences.log"

if [ "$cosim" = 1 ]; then
    echo "== closed loop through the fmi crate: cosim run --duration 10$([ "$valgrind" = 1 ] && echo ', under valgrind memcheck')"
    run "cosim run" "$logs/cosim-run.log" \
        "$bin"/cosim run --duration 10 --out target/fuzz/logs/cosim-run.csv
    tail -n 1 "$logs/cosim-run.log"
fi
