#!/bin/sh
# valgrind_foreign.sh -- make valgrind's answer to a library whose start-up
# code valgrind cannot run on this host (tools/valgrind-unit.sh's probe),
# forced on any host with tests/valgrind/foreign_init.c: a shared object
# whose initialiser executes an AVX-512 instruction, which valgrind 3.19
# never decodes.
#   1. Outside the tree (a foreign library): one note names the library,
#      the function and the instruction; the runner's oracle cases skip and
#      are counted; the run passes.
#   2. Inside the build tree (our own code): the run fails, with the probe's
#      log, and no runner is started.
#   3. A memcheck error of ours is still an error in that mode: a runner that
#      fails under it fails the run (the runner's own failing exit is kept).
# One runner (test_exr: the first that loads the image module, ~10 s under
# valgrind here) keeps the time small.
. "$(dirname "$0")/prelude.sh"
if ! command -v valgrind >/dev/null 2>&1; then
    echo "skip: valgrind_foreign: valgrind is not installed (tools/install-deps.sh installs it)"
    exit 0
fi
if [ "$(uname -m)" != x86_64 ]; then
    echo "skip: valgrind_foreign: the forcing library is written for x86-64, this is $(uname -m)"
    exit 0
fi
if nm "$bin" 2>/dev/null | grep -q __asan_init; then
    echo "skip: valgrind_foreign: $build is a sanitizer build (valgrind needs the plain one; make valgrind covers it)"
    exit 0
fi
lib=$build/tests/valgrind/libforeign_init.so
[ -f "$lib" ] || { bad "$lib is not built (make test builds it)"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scene-vgforeign.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
cp "$lib" "$tmp/libforeign_init.so"

# 1. foreign: the run passes, says why once, and counts the skipped cases.
VALGRIND_UNIT_OUT=$tmp/out1 VALGRIND_UNIT_PROBE_PRELOAD=$tmp/libforeign_init.so \
    tools/valgrind-unit.sh "$build" test_exr > "$tmp/run1" 2>&1
rc=$?
if [ "$rc" -eq 0 ]; then ok "a foreign library's refused start-up: the run passes"
else bad "a foreign library's refused start-up: exit $rc"; sed 's/^/    /' "$tmp/run1"; fi
notes=$(grep -c "^valgrind-unit: note: valgrind .* cannot run the start-up code of $tmp/libforeign_init.so: code with no symbol executes an AVX-512 (EVEX) instruction" "$tmp/run1")
if [ "$notes" -eq 1 ]; then ok "one note names the library, the function and the instruction"
else bad "the note ($notes matching lines):"; sed 's/^/    /' "$tmp/run1"; fi
if grep -q "^ok   test_exr: .*(2 skipped: the image module" "$tmp/run1" &&
   grep -q "^valgrind: 1 clean, 0 with errors; 2 cases skipped" "$tmp/run1"; then
    ok "test_exr's two oracle cases are skipped and counted, its other cases checked"
else bad "the skipped cases are not reported as expected:"; sed 's/^/    /' "$tmp/run1"; fi
if grep -q "skipped: the image module is unavailable here" "$tmp/out1/test_exr.out"; then
    ok "each skipped case prints the reason"
else bad "no reason in test_exr's own output"; fi

# 2. ours: the same instruction in the build tree fails the run before any runner.
VALGRIND_UNIT_OUT=$tmp/out2 VALGRIND_UNIT_PROBE_PRELOAD=$(pwd)/$lib \
    tools/valgrind-unit.sh "$build" test_exr > "$tmp/run2" 2>&1
rc=$?
if [ "$rc" -ne 0 ] && grep -q "^FAIL the image module does not load under valgrind" "$tmp/run2" &&
   ! grep -q "test_exr" "$tmp/run2"; then
    ok "the instruction in our own tree fails the run (exit $rc), no runner started"
else bad "the instruction in our own tree: exit $rc:"; sed 's/^/    /' "$tmp/run2"; fi

# 3. an error of ours still fails in the skipping mode: a runner that fails.
mkdir -p "$tmp/fake/tests/valgrind" "$tmp/fake/bin" "$tmp/fake/lib/scene"
cp "$build/tests/valgrind/dlopen_probe" "$tmp/fake/tests/valgrind/"
ln -s "$(pwd)/$build/lib/scene/modules" "$tmp/fake/lib/scene/modules"
cp "$bin" "$tmp/fake/bin/scene"
cat > "$tmp/fake/tests/test_leaky.c" <<'EOF'
#include <stdlib.h>
#include <string.h>
int main(void)
{
    char *lost = malloc(64); /* never freed: a definite leak */
    memset(lost, 1, 64);
    lost = NULL;
    return 0;
}
EOF
${CC:-cc} -g -o "$tmp/fake/tests/test_leaky" "$tmp/fake/tests/test_leaky.c"
VALGRIND_UNIT_OUT=$tmp/out3 VALGRIND_UNIT_PROBE_PRELOAD=$tmp/libforeign_init.so \
    tools/valgrind-unit.sh "$tmp/fake" test_leaky > "$tmp/run3" 2>&1
rc=$?
if [ "$rc" -ne 0 ] && grep -q "^FAIL test_leaky" "$tmp/run3" && grep -q "definitely lost" "$tmp/run3"; then
    ok "a leak of ours still fails the run while the image module is left out"
else bad "a leak under the skipping mode: exit $rc:"; sed 's/^/    /' "$tmp/run3"; fi

[ "$failures" -eq 0 ]
