#!/bin/sh
# frames_chunks.sh -- `scene render --frames A:B` renders any chunk of an
# animation the same way: frames 3..5 of one run over 0:5 and of another
# over 3:5 are byte-for-byte equal, and 0:7 split into chunks run by GNU
# parallel equals one run over 0:7. The animation must really move (frames
# differ), or the comparison would prove nothing. Run from the repository
# root (tests/run-all.sh sets SCENE_BIN).
#
# The parallel recipe, for users:
#   parallel --will-cite -j"$(nproc)" scene render scenes/pool.json \
#       --frames {} -o 'out/pool_%04d.png' ::: 0:59 60:119 120:179 180:239
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "frames_chunks: no $bin (run make)"; exit 1; }
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0}"
T=$(mktemp -d "${TMPDIR:-/tmp}/frames_chunks.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM

# The staff pool (its water is animated); else a small scene with waves.
scene=scenes/pool.json
if [ ! -f "$scene" ]; then
    scene=$T/water.json
    cat > "$scene" <<'EOF'
{
  "camera": { "position": [0, 3, 4], "look_at": [0, 0, 0] },
  "lights": [ { "position": [5, 5, 5] } ],
  "materials": { "w": { "diffuse": [0, 0.2, 0.3], "specular": [1, 1, 1], "shininess": 20 } },
  "objects": [ { "type": "water", "scale": [3, 0.4, 3], "resolution": [48, 48], "material": "w",
                 "waves": [ { "origin": [0.4, 0.5], "falloff": 2, "amplitude": 0.3,
                              "time_rate": -18.85, "frequency": 50.27 } ] } ]
}
EOF
fi
size=96x72
fail=0
bad() {
    echo "FAIL: $*"
    fail=$((fail + 1))
}
render() { # frames pattern
    "$bin" render "$scene" --size "$size" --fps 24 --frames "$1" -o "$2" 2>"$T/log" ||
        bad "render --frames $1: $(cat "$T/log")"
}

mkdir "$T/all" "$T/chunk"
render 0:5 "$T/all/f_%04d.png"
render 3:5 "$T/chunk/f_%04d.png"
# the chunk wrote exactly its three frames
listing=$(cd "$T/chunk" && ls | tr '\n' ' ')
[ "$listing" = "f_0003.png f_0004.png f_0005.png " ] ||
    bad "--frames 3:5 wrote '$listing', expected f_0003.png f_0004.png f_0005.png"
for f in 3 4 5; do
    name=$(printf 'f_%04d.png' "$f")
    if cmp -s "$T/all/$name" "$T/chunk/$name"; then
        echo "ok: frame $f of --frames 0:5 and of --frames 3:5 are identical"
    else
        bad "frame $f differs between --frames 0:5 and --frames 3:5"
    fi
done
# the animation moves: otherwise equal frames would prove nothing
if cmp -s "$T/all/f_0003.png" "$T/all/f_0005.png" || cmp -s "$T/all/f_0000.png" "$T/all/f_0003.png"
then
    bad "frames 0, 3 and 5 are not all different: the scene does not animate"
else
    echo "ok: frames 0, 3 and 5 differ (the water moves)"
fi

# GNU parallel: 0:7 in four chunks, two at a time, against one run over 0:7.
if command -v parallel >/dev/null 2>&1 && parallel --version 2>/dev/null | grep -q GNU; then
    mkdir "$T/one" "$T/par"
    render 0:7 "$T/one/f_%04d.png"
    if parallel --will-cite --halt now,fail=1 -j2 "$bin" render "$scene" --size "$size" \
           --fps 24 --frames {} -o "$T/par/f_%04d.png" ::: 0:1 2:3 4:5 6:7 2>"$T/log"; then
        same=0
        for f in 0 1 2 3 4 5 6 7; do
            name=$(printf 'f_%04d.png' "$f")
            if cmp -s "$T/one/$name" "$T/par/$name"; then
                same=$((same + 1))
            else
                bad "frame $f: the parallel chunk differs from the single run"
            fi
        done
        [ "$same" -eq 8 ] && echo "ok: 0:7 rendered by parallel in chunks 0:1 2:3 4:5 6:7 equals one run, all 8 frames"
    else
        bad "parallel: $(cat "$T/log")"
    fi
else
    echo "skip: GNU parallel is not installed (apt-get install parallel)"
fi

# tools/farm/chunks.sh, the arithmetic every farm script cuts frames with.
# chunks_is WHAT EXPECTED ARGS...: its output (lines joined by spaces) and
# exit status 0.
chunks_is() {
    what=$1 want=$2
    shift 2
    got=$(tools/farm/chunks.sh "$@" 2>"$T/log" | tr '\n' ' ')
    st=$?
    got=${got% }
    if [ "$got" = "$want" ] && [ ! -s "$T/log" ]; then
        echo "ok: chunks.sh $*: $what ($got)"
    else
        bad "chunks.sh $*: $what: expected '$want', got '$got' $(cat "$T/log")"
    fi
}
# chunks_refuses WHAT ARGS...: exit 2, one line on stderr, nothing on stdout.
chunks_refuses() {
    what=$1
    shift
    tools/farm/chunks.sh "$@" >"$T/out" 2>"$T/log"
    st=$?
    if [ "$st" -eq 2 ] && [ ! -s "$T/out" ] && [ "$(wc -l <"$T/log")" -eq 1 ]; then
        echo "ok: chunks.sh $* refused: $what ($(cat "$T/log"))"
    else
        bad "chunks.sh $*: $what: exit $st, stdout '$(cat "$T/out")', stderr '$(cat "$T/log")'"
    fi
}
chunks_is "four chunks of 0..9, every frame once" "0:1 2:4 5:6 7:9" 0:9 4
chunks_is "a leading zero is decimal, not octal" "8:8 9:9" 08:09 2
chunks_is "a leading zero in the index" "6:9" 0:9 3 02
chunks_is "more chunks than frames leaves the empty ones out" "0:0 1:1 2:2" 0:2 5
chunks_is "the last frame scene render accepts" "2147483646:2147483646 2147483647:2147483647" \
    2147483646:2147483647 2
chunks_is "the longest range scene render accepts" "500000:999999" 0:999999 2 1
chunks_refuses "2^63 overflows the shell's arithmetic" 0:9223372036854775808 2
chunks_refuses "2^63 chunks" 0:9 9223372036854775808
chunks_refuses "past the frame limit (INT_MAX)" 0:2147483648 2
chunks_refuses "more frames than scene render --frames takes" 0:1000000 2
chunks_refuses "a hexadecimal number" 0:0x10 2
chunks_refuses "a negative frame" -1:5 2
chunks_refuses "last before first" 5:4 1
chunks_refuses "no chunks" 0:9 0
chunks_refuses "an index past the last chunk" 0:9 2 2
chunks_refuses "no colon" 9 2

if [ "$fail" -ne 0 ]; then
    echo "frames_chunks: $fail check(s) failed"
    exit 1
fi
echo "frames_chunks: all checks passed ($scene)"
