#!/bin/sh
# valgrind-unit.sh -- every cmocka runner (BUILD/tests/test_*) under
# valgrind's memcheck with full leak checking: any invalid access, use of
# uninitialised memory or definite/possible leak of ours fails; what is not
# ours (the dynamic loader's TLS blocks for OpenImageIO and the libraries it
# loads) is suppressed by tests/valgrind.supp. Prints each runner's result
# and a summary.
#
# The image module's probe. Valgrind emulates the CPU it runs on, and only
# the instructions that CPU advertises: on a VM whose CPU flags lack rdtscp,
# libhwy's static initialiser (hwy::platform::TimerResolution, reached
# through OpenImageIO's JPEG-XL support) executes RDTSCP (0F 01 F9) while
# the image module is being dlopen'ed, valgrind 3.19 raises SIGILL, and the
# runner dies inside a library's start-up code before any line of ours is
# reached. So before the runners, BUILD/tests/valgrind/dlopen_probe loads
# the image module under valgrind (--tool=none: the decoder is the same for
# every tool). When that fails on an unrecognised instruction, the first
# frame is read:
#   - in a shared object outside this tree (a system library): the host
#     cannot run that library under valgrind. One line says so (the library,
#     the function, the bytes, the CPU flag), and the runners run with the
#     image module unavailable: SCENE_TEST_IMAGE_MODULE_SKIP holds the
#     reason, so that the cases that use OpenImageIO as an oracle skip
#     (tests/unit/oiio_oracle.c: a cmocka skip, counted and printed per
#     runner), and SCENE_MODULE_DIR names a folder with every module but the
#     image module, so that the core takes its module-missing path. Every
#     other case, and every line of ours they reach, is still checked; the
#     skipped cases ran natively in make test. A runner that still reaches
#     the instruction fails as before: nothing is hidden.
#   - anywhere else (our own code, a file:line frame, no frame): the run
#     fails with the probe's log.
#
# Usage: tools/valgrind-unit.sh [BUILD_DIR] [RUNNER...]
#   BUILD_DIR  default build; not a sanitizer build (valgrind and
#              AddressSanitizer do not mix)
#   RUNNER     only these runners (test_exr, ...); default every one
# Environment:
#   VALGRIND_UNIT_PROBE_PRELOAD  a shared object the probe loads before the
#       image module (tests/cli/valgrind_foreign.sh forces the
#       foreign-instruction path with one)
#   VALGRIND_UNIT_OUT  the folder for the logs (default BUILD_DIR/valgrind)
set -u
cd "$(dirname "$0")/.." || exit 1
B=${1:-build}
[ $# -gt 0 ] && shift
if ! command -v valgrind >/dev/null 2>&1; then
    echo "valgrind-unit: valgrind is not installed (apt-get install valgrind)" >&2
    exit 1
fi
if [ "$B" = build-sanitize ] || nm "$B/bin/scene" 2>/dev/null | grep -q __asan_init; then
    echo "valgrind-unit: $B is a sanitizer build; use the plain one" >&2
    exit 1
fi
out=${VALGRIND_UNIT_OUT:-$B/valgrind}
mkdir -p "$out"
SCENE_TEST_BIN="$(pwd)/$B/bin/scene"
export SCENE_TEST_BIN
export SCENE_MODULE_DIR="$B/lib/scene/modules"
# Runners that render or cache textures keep out of ~/.cache (ours and
# Mesa's shader cache).
cache=$(mktemp -d "${TMPDIR:-/tmp}/scene-valgrind.XXXXXX") || exit 1
trap 'rm -rf "$cache"' EXIT
export SCENE_TEXTURE_CACHE="$cache/textures"
export MESA_SHADER_CACHE_DIR="$cache/mesa-shaders"
export XDG_CACHE_HOME="$cache/xdg-cache"
# And no Mesa shader disk cache at all under valgrind: a cold cache makes
# Mesa write its blobs from a thread of its own, through zstd, whose
# deliberate reads of uninitialised hash-table memory (and Mesa's own
# check request on the blob) memcheck reports by the thousand, none of it
# ours. A warm cache (the user's ~/.cache, as before) hid it, which made
# the result depend on what the machine had run before.
export MESA_SHADER_CACHE_DISABLE=true MESA_GLSL_CACHE_DISABLE=true

# foreign_frame LOG: prints "OBJECT|FUNCTION|BYTES" when LOG shows valgrind
# refusing an instruction whose first frame is in a shared object outside
# this tree, and fails otherwise (no refused instruction, or one in a frame
# with source lines, in the build tree or in the repository).
foreign_frame() {
    grep -q "Unrecognised instruction at address" "$1" || return 1
    bytes=$(sed -n 's/^vex amd64->IR: unhandled instruction bytes: //p' "$1" | head -n 1)
    frame=$(sed -n '/Unrecognised instruction at address/{n;p;q;}' "$1")
    # "==PID==    at 0xADDR: FUNCTION (in /path/to/object)"
    obj=$(printf '%s\n' "$frame" | sed -n 's/.*(in \(\/[^)]*\))$/\1/p')
    [ -n "$obj" ] || return 1
    func=$(printf '%s\n' "$frame" | sed -n 's/^==[0-9]*== *at 0x[0-9A-Fa-f]*: \(.*\) (in \/[^)]*)$/\1/p')
    here=$(pwd -P)
    case $(readlink -f "$obj") in "$here"/*) return 1 ;; esac
    printf '%s|%s|%s\n' "$obj" "${func:-?}" "$bytes"
}

# describe_instruction BYTES: what the refused instruction is and the CPU
# flag valgrind wants listed before it decodes it, for the ones known here
# ("MNEMONIC (HEX)|FLAG"); unknown bytes print "|".
describe_instruction() {
    case $1 in
    "0xF 0x1 0xF9"*) echo "RDTSCP (0F 01 F9)|rdtscp" ;;
    "0x62 "*) echo "an AVX-512 (EVEX) instruction, which valgrind does not implement|" ;;
    *) echo "|" ;;
    esac
}

probe=$B/tests/valgrind/dlopen_probe
if [ ! -x "$probe" ]; then
    echo "valgrind-unit: $probe is missing (make valgrind builds it)" >&2
    exit 1
fi
probe_log="$out/probe.log"
# shellcheck disable=SC2086 # the preload is one path or none
if valgrind --tool=none --log-file="$probe_log" "$probe" ${VALGRIND_UNIT_PROBE_PRELOAD:-} \
       "$SCENE_MODULE_DIR/image_oiio.so" > "$out/probe.out" 2>&1; then
    :
elif found=$(foreign_frame "$probe_log"); then
    obj=${found%%|*}; rest=${found#*|}; func=${rest%%|*}; bytes=${rest#*|}
    [ "$func" = "???" ] && func="code with no symbol"
    what=$(describe_instruction "$bytes")
    insn=${what%%|*}; flag=${what#*|}
    [ -n "$insn" ] || insn="bytes ${bytes:-?}, which valgrind does not decode"
    if [ -z "$flag" ]; then
        host=""
    elif grep -qw "$flag" /proc/cpuinfo 2>/dev/null; then
        host=", although this CPU lists $flag"
    else
        host=", which valgrind decodes only where the CPU lists $flag: this one does not"
    fi
    reason="valgrind $(valgrind --version | sed 's/^valgrind-//') cannot run the start-up code of $obj: $func executes $insn$host"
    echo "valgrind-unit: note: $reason; so the image module is left out of this run (the cases that use it as an oracle skip, the core runs without it; they ran natively in make test and under AddressSanitizer in make test SANITIZE=1)"
    SCENE_TEST_IMAGE_MODULE_SKIP=$reason
    export SCENE_TEST_IMAGE_MODULE_SKIP
    # Every module but the image module, so that the core takes its
    # module-missing path instead of loading OpenImageIO.
    mkdir -p "$cache/modules"
    for m in "$SCENE_MODULE_DIR"/*.so; do
        case $m in
        */image_oiio.so) ;;
        /*) ln -s "$m" "$cache/modules/" ;;
        *) ln -s "$(pwd)/$m" "$cache/modules/" ;;
        esac
    done
    SCENE_MODULE_DIR="$cache/modules"
else
    echo "FAIL the image module does not load under valgrind (log: $probe_log):"
    grep -E "unhandled instruction|Unrecognised|^==[0-9]*== *(at|by) |dlopen_probe:" \
        "$probe_log" "$out/probe.out" | head -n 12 | sed 's/^/    /'
    exit 1
fi

if [ $# -gt 0 ]; then
    runners=""
    for r in "$@"; do
        [ -x "$B/tests/$r" ] || { echo "valgrind-unit: no runner $B/tests/$r" >&2; exit 2; }
        runners="$runners $B/tests/$r"
    done
else
    runners=$(ls "$B"/tests/test_* 2>/dev/null)
fi
pass=0
fail=0
skipped=0
failed=""
for t in $runners; do
    if [ ! -f "$t" ] || [ ! -x "$t" ]; then continue; fi
    case $t in *.d) continue ;; esac
    name=$(basename "$t")
    log="$out/$name.log"
    # --errors-for-leak-kinds: definite and possible leaks are errors;
    # still-reachable memory (caches held until exit) is not.
    if valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,possible \
           --errors-for-leak-kinds=definite,possible --error-exitcode=1 \
           --track-origins=yes --keep-debuginfo=yes --suppressions=tests/valgrind.supp \
           --gen-suppressions=all --log-file="$log" "$t" > "$out/$name.out" 2>&1; then
        summary=$(grep -E "ERROR SUMMARY" "$log" | tail -n 1 | sed 's/^==[0-9]*== //')
        # Skips for the image module print its reason (oiio_oracle.c);
        # a runner's own skips (root, say) are counted apart.
        skips=$(sed -n 's/^\[  SKIPPED \] \([0-9]*\) test(s).*/\1/p' "$out/$name.out" | tail -n 1)
        module_skips=$(grep -c "^skipped: the image module is unavailable here" "$out/$name.out")
        own_skips=$(( ${skips:-0} - module_skips ))
        note=""
        [ "$module_skips" -gt 0 ] && note=" ($module_skips skipped: the image module, see the note above)"
        [ "$own_skips" -gt 0 ] && note="$note ($own_skips skipped by the runner itself)"
        skipped=$((skipped + module_skips))
        echo "ok   $name: $(grep -E '\[  PASSED  \]' "$out/$name.out" | tail -n 1)$note $summary"
        pass=$((pass + 1))
    else
        echo "FAIL $name (log: $log):"
        grep -E "ERROR SUMMARY|definitely lost|possibly lost|Invalid|uninitialised|Unrecognised|FAILED" \
            "$log" "$out/$name.out" | head -n 20 | sed 's/^/    /'
        fail=$((fail + 1))
        failed="$failed $name"
    fi
done
echo "valgrind: $pass clean, $fail with errors${failed:+ ($failed )}${SCENE_TEST_IMAGE_MODULE_SKIP:+; $skipped cases skipped (the image module cannot run under valgrind here)}"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
