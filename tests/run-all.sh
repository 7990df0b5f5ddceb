#!/bin/sh
# run-all.sh -- `make test`: every cmocka runner, the snapshot checks of
# every scene, and the command-line tests in tests/cli/. Prints each
# runner's own summary and, last, one line "N passed, N failed".
# Usage: tests/run-all.sh BUILD_DIR
set -u
B=${1:-build}
export SCENE_BIN="$B/bin/scene"
export SCENE_BUILD="$B"
export SCENE_MODULE_DIR="$B/lib/scene/modules"
# No test may depend on, or fill, the user's texture cache (core/texcache.h):
# off, except where tests/cli/texture_cache.sh points it at its own folder.
export SCENE_TEXTURE_CACHE=off
# For the sanitizer build (make test SANITIZE=1): Mesa's own leaks are
# suppressed (tests/lsan.supp), suppression statistics would break the
# one-line message checks, and GCC 12's LSan crashes at exit in its TLS
# interceptor with llvmpipe's threads.
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
pass=0
fail=0
failed=""
run() {
    name=$1
    shift
    echo "=== $name"
    if "$@"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        failed="$failed $name"
        echo "--- FAILED: $name"
    fi
}
for t in "$B"/tests/test_*; do
    [ -x "$t" ] || continue
    run "unit $(basename "$t")" "$t"
done
run "snapshots" tests/snapshots.sh "$B"
for t in tests/cli/*.sh; do
    [ -f "$t" ] || continue
    # The shared opening each test sources, no test of its own.
    [ "$t" = tests/cli/prelude.sh ] && continue
    run "cli $(basename "$t" .sh)" sh "$t"
done
echo
[ -n "$failed" ] && echo "failed:$failed"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
