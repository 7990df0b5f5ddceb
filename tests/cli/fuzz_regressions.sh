#!/bin/sh
# fuzz_regressions.sh -- replay every saved fuzz input
# (tests/fuzz/regressions/<target>/*) through its fuzz target, built by the
# Makefile without libFuzzer (tests/fuzz/replay_main.c) into
# BUILD/fuzz-replay/, with AddressSanitizer and UBSan when the compiler has
# them (`make test` builds them; a missing one fails here, named). A crash,
# a sanitizer report or a broken contract (the target aborts) fails.
# Run from the repository root.
. "$(dirname "$0")/prelude.sh"
replay="$build/fuzz-replay"
T=$(mktemp -d "${TMPDIR:-/tmp}/fuzz_regressions.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# fuzz_model and fuzz_image read through the built modules.
export SCENE_MODULE_DIR="${SCENE_MODULE_DIR:-$root/$build/lib/scene/modules}"

# The build's probe left the sanitizer flags it used (none: an empty file).
if [ ! -f "$replay/sanitizers" ]; then
    echo "FAIL: $replay/sanitizers missing: the fuzz replay is not built (make test, or make fuzz-replay)"
    exit 1
fi
[ -s "$replay/sanitizers" ] || echo "note: the compiler has no working ASan/UBSan here; replaying without them"

fail=0
total=0
for dir in tests/fuzz/regressions/*/; do
    target=$(basename "$dir")
    [ -f "tests/fuzz/$target.c" ] || { echo "FAIL: no target tests/fuzz/$target.c for $dir"; fail=1; continue; }
    set -- "$dir"*
    [ -e "$1" ] || continue
    if [ ! -x "$replay/$target" ]; then
        echo "FAIL: $replay/$target not built (make test, or make fuzz-replay)"
        fail=1
        continue
    fi
    # All of a target's inputs in one process (replay_main.c runs each in
    # turn, as libFuzzer replays a corpus; a sanitizer report or an abort
    # for any of them fails the run, a leak is reported at its exit): five
    # processes instead of ~50, each ~65 ms of CPU for the sanitizer
    # runtime and the modules it loads. When it fails, each input is
    # replayed alone, to name the culprit and to show its own report.
    if "$replay/$target" "$@" >"$T/run.log" 2>&1; then
        for input in "$@"; do
            total=$((total + 1))
            echo "ok   $target ${input##*/}"
        done
        continue
    fi
    echo "FAIL $target: the $# inputs together:"
    sed 's/^/    | /' "$T/run.log" | head -n 30
    fail=1
    for input in "$@"; do
        total=$((total + 1))
        if "$replay/$target" "$input" >"$T/run.log" 2>&1; then
            echo "ok   $target ${input##*/} (alone)"
        else
            echo "FAIL $target $input (alone):"
            sed 's/^/    | /' "$T/run.log" | head -n 30
        fi
    done
done
if [ "$fail" -ne 0 ]; then
    echo "fuzz regressions: FAILED"
    exit 1
fi
echo "fuzz regressions: $total inputs replayed, all passed"
