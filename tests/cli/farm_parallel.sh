#!/bin/sh
# farm_parallel.sh -- the GNU parallel recipe of tools/farm/ as users run
# it: tools/farm/parallel.sh renders frames 0..7 of the pool in four chunks,
# two jobs at a time, and every frame is byte-identical to one `scene
# render` over 0..7. Skips (with the reason) only where GNU parallel is
# missing; tools/install-deps.sh installs it.
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "farm_parallel: no $bin (run make)"; exit 1; }
if ! command -v parallel >/dev/null 2>&1 || ! parallel --version 2>/dev/null | grep -q GNU; then
    echo "skip: farm_parallel: GNU parallel is not installed (tools/install-deps.sh installs it)"
    exit 0
fi
T=$(mktemp -d "${TMPDIR:-/tmp}/farm_parallel.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
scene=scenes/pool.json
opts="--size 160x120 --fps 24"
mkdir "$T/one" "$T/farm" "$T/with space"
# shellcheck disable=SC2086
"$bin" render "$scene" --frames 0:7 -o "$T/one/pool_%04d.png" $opts 2>"$T/log" ||
    bad "scene render --frames 0:7: $(cat "$T/log")"
# shellcheck disable=SC2086
if tools/farm/parallel.sh -j 2 -n 4 -b "$bin" "$scene" 0:7 "$T/farm/pool_%04d.png" $opts \
       2>"$T/log"; then
    ok "tools/farm/parallel.sh -j 2 -n 4 rendered 0:7"
else
    bad "tools/farm/parallel.sh: $(cat "$T/log")"
fi
same=0
for f in 0 1 2 3 4 5 6 7; do
    name=$(printf 'pool_%04d.png' "$f")
    if cmp -s "$T/one/$name" "$T/farm/$name"; then
        same=$((same + 1))
    else
        bad "$name: the chunked frame differs from one process's (or is missing)"
    fi
done
[ "$same" -eq 8 ] && ok "all 8 frames of 4 chunks on 2 jobs are byte-identical to one process"
[ "$(ls "$T/farm" | wc -l)" -eq 8 ] || bad "the farm wrote $(ls "$T/farm" | wc -l) files, expected 8"
cmp -s "$T/one/pool_0000.png" "$T/one/pool_0007.png" &&
    bad "frames 0 and 7 are equal: the pool does not animate, the comparison proves nothing"
# An output path with a space reaches scene render as one argument.
# shellcheck disable=SC2086
if tools/farm/parallel.sh -j 2 -n 2 -b "$bin" "$scene" 6:7 "$T/with space/p_%04d.png" $opts \
       2>"$T/log" && cmp -s "$T/one/pool_0007.png" "$T/with space/p_0007.png"; then
    ok "an output path with a space works"
else
    bad "an output path with a space: $(cat "$T/log")"
fi
# A failing chunk fails the run.
if tools/farm/parallel.sh -j 2 -n 2 -b "$bin" "$T/missing.json" 0:1 "$T/farm/x_%04d.png" \
       2>"$T/log"; then
    bad "a scene that does not exist: parallel.sh exited 0"
else
    ok "a failing chunk makes parallel.sh fail"
fi
if [ "$failures" -ne 0 ]; then
    echo "farm_parallel: $failures check(s) failed"
    exit 1
fi
echo "farm_parallel: all checks passed"
