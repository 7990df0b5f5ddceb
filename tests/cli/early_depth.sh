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
scenes="scenes/pool.json tests/scenes/fresnel_water.json tests/scenes/impostor_mixed.json"
for scene in $scenes; do
    [ -f "$scene" ] || { bad "$scene is missing"; exit 1; }
done
# One batch per setting (the default, then each knob): DIR/<scene name>.png
# for every scene, in one process instead of one per scene. A batch renders
# each scene as a render of its own would (tests/cli/render_batch.sh), and
# every knob is compared with the default rendered the same way.
# batch DIR [OPTIONS]: the scenes into DIR/.
batch() {
    dir=$1
    shift
    mkdir -p "$dir"
    # shellcheck disable=SC2086 # the scene list is split on purpose
    "$bin" render $scenes --size 400x300 -q -o "$dir/" "$@" 2>"$T/log" ||
        bad "render ${*:-(the default)}: $(cat "$T/log")"
}
batch "$T/default"
for knob in early_depth=true depth_format=depth24_stencil8 depth_format=depth32f; do
    batch "$T/$knob" --set "quality.$knob"
    for scene in $scenes; do
        name=$(basename "$scene" .json)
        if [ ! -f "$T/default/$name.png" ] || [ ! -f "$T/$knob/$name.png" ]; then
            bad "$name: no image for the default or quality.$knob"
        elif cmp -s "$T/default/$name.png" "$T/$knob/$name.png"; then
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
