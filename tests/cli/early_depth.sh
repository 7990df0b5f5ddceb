#!/bin/sh
# early_depth.sh -- the knobs that exist for speed alone change no image:
# quality.early_depth (objects drawn nearest first) and each
# quality.depth_format render byte-identical frames to the default on the
# pool, the scenes where water and spheres hide bricks, and scenes with
# impostors, at 400x300. (Checked once at full size on every snapshot scene when
# the knobs were added; these are the ones where draw order matters most.)
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "early_depth: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/early_depth.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
for scene in scenes/pool.json tests/scenes/fresnel_water.json tests/scenes/impostor_mixed.json; do
    [ -f "$scene" ] || { bad "$scene is missing"; continue; }
    name=$(basename "$scene" .json)
    "$bin" render "$scene" --size 400x300 -o "$T/$name.png" 2>"$T/log" || { bad "$scene: $(cat "$T/log")"; continue; }
    for knob in early_depth=true depth_format=depth24_stencil8 depth_format=depth32f; do
        out="$T/$name.$knob.png"
        if ! "$bin" render "$scene" --size 400x300 -o "$out" --set "quality.$knob" 2>"$T/log"; then
            bad "$scene --set quality.$knob: $(cat "$T/log")"
        elif cmp -s "$T/$name.png" "$out"; then
            ok "$name: quality.$knob renders the same bytes as the default"
        else
            bad "$name: quality.$knob changes the image"
        fi
    done
done
if [ "$failures" -ne 0 ]; then
    echo "early_depth: $failures check(s) failed"
    exit 1
fi
echo "early_depth: all checks passed"
