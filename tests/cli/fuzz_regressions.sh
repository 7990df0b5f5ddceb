#!/bin/sh
# fuzz_regressions.sh -- replay every saved fuzz input
# (tests/fuzz/regressions/<target>/*) through its fuzz target, built here
# without libFuzzer (tests/fuzz/replay_main.c) by the ordinary compiler,
# with AddressSanitizer and UBSan when the compiler has them. A crash, a
# sanitizer report or a broken contract (the target aborts) fails.
# Run from the repository root.
. "$(dirname "$0")/prelude.sh"
cc=${CC:-cc}
T=$(mktemp -d "${TMPDIR:-/tmp}/fuzz_regressions.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# fuzz_model and fuzz_image read through the built modules.
export SCENE_MODULE_DIR="${SCENE_MODULE_DIR:-$root/$build/lib/scene/modules}"

san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
echo 'int main(void) { return 0; }' > "$T/probe.c"
# shellcheck disable=SC2086
if ! $cc $san -o "$T/probe" "$T/probe.c" 2>/dev/null || ! "$T/probe"; then
    echo "note: $cc has no working ASan/UBSan here; replaying without them"
    san=""
fi
cflags="-std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -g -O1 -Wall -Wextra
        -Wno-unused-parameter -Icore $(pkg-config --cflags libfyaml libpng)"
. tests/fuzz/sources.sh
libs=$fuzz_libs
scene_src=$fuzz_scene_src

# Each distinct source is compiled once into $T/obj with the same flags and
# every target is linked from those objects: the targets share most of the
# core, and compiling it per target repeated about a hundred compiler runs.
mkdir "$T/obj" || exit 1
# object SOURCE: compile SOURCE once (later calls reuse the object); prints
# the object's path. The build log is kept for the caller's message.
object() {
    obj="$T/obj/$(echo "$1" | tr / _).o"
    if [ ! -f "$obj" ]; then
        # shellcheck disable=SC2086 # word lists on purpose
        $cc $cflags $san -c -o "$obj" "$1" 2>>"$T/build.log" || return 1
    fi
    echo "$obj"
}

fail=0
total=0
for dir in tests/fuzz/regressions/*/; do
    target=$(basename "$dir")
    [ -f "tests/fuzz/$target.c" ] || { echo "FAIL: no target tests/fuzz/$target.c for $dir"; fail=1; continue; }
    set -- "$dir"*
    [ -e "$1" ] || continue
    case $target in
    fuzz_descriptor) src="$scene_src $fuzz_plugin_src" ;;
    fuzz_image) src=$fuzz_image_src ;; # the module: SCENE_MODULE_DIR
    fuzz_png) src=$fuzz_image_src ;;
    fuzz_model) src=$fuzz_model_src ;; # the module: SCENE_MODULE_DIR
    *) src=$scene_src ;;
    esac
    : >"$T/build.log"
    objs=
    for file in "tests/fuzz/$target.c" tests/fuzz/replay_main.c $src; do
        o=$(object "$file") || { objs=; break; }
        objs="$objs $o"
    done
    # shellcheck disable=SC2086 # word lists on purpose
    if [ -z "$objs" ] || ! $cc $san -o "$T/$target" $objs $libs 2>>"$T/build.log"; then
        echo "FAIL: cannot build $target: $(head -n 5 "$T/build.log")"
        fail=1
        continue
    fi
    for input in "$@"; do
        total=$((total + 1))
        if "$T/$target" "$input" >"$T/run.log" 2>&1; then
            echo "ok   $target $(basename "$input")"
        else
            echo "FAIL $target $input:"
            sed 's/^/    | /' "$T/run.log" | head -n 30
            fail=1
        fi
    done
done
if [ "$fail" -ne 0 ]; then
    echo "fuzz regressions: FAILED"
    exit 1
fi
echo "fuzz regressions: $total inputs replayed, all passed"
