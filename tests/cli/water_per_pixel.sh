#!/bin/sh
# water_per_pixel.sh -- quality.water_normals = per_pixel (core/glsl/water.glsl):
# the fragment shader moves each pixel's point along its eye ray onto the
# true height field (quality.water_refine Newton steps from the mesh facet)
# and shades it with the field's exact normal. Checked on a close view of
# the staff pool's waves (tests/scenes/fresnel_water.json, analytic sky):
#   - it converges to what per-vertex normals converge to: per-pixel on a
#     fine mesh against per-vertex analytic normals on a finer one;
#   - on a coarse mesh it is much closer to that converged picture than
#     per-vertex normals on the same mesh, and the Newton steps help;
#   - both checks can fail: a copy of water.glsl with the gradient's sign
#     flipped, or with the refinement walking the wrong way, is caught;
#   - it changes nothing on objects that are not water (the earth renders
#     byte-identically with either setting).
# Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
unset SCENE_EFFECT_PATH
[ -x "$bin" ] || { echo "water_per_pixel: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/water_per_pixel.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM

scene=tests/scenes/fresnel_water.json
env_set="--set quality.environment=analytic"

# render NAME [options...]: the close-up into $T/NAME.png
render() {
    out=$1
    shift
    "$bin" render "$scene" -o "$T/$out.png" $env_set "$@" 2>"$T/$out.err" ||
        { bad "render $out: $(cat "$T/$out.err")"; return 1; }
}

# psnr A B: the PSNR in dB of B against A (inf when identical), as a number
psnr() {
    "$bin" compare "$T/$1.png" "$T/$2.png" 2>&1 |
        sed -n 's/.*PSNR \([0-9.]*\|inf\) dB.*/\1/p' | sed 's/inf/999/'
}

# at_least A B DB WHAT: PSNR(A, B) >= DB
at_least() {
    p=$(psnr "$1" "$2")
    if [ -n "$p" ] && awk "BEGIN { exit !($p >= $3) }"; then
        ok "$4: $p dB >= $3 dB"
    else
        bad "$4: ${p:-no PSNR} dB, want >= $3 dB"
    fi
}

# The converged picture, two ways: per-vertex analytic normals on a very
# fine mesh, and per-pixel normals (4 Newton steps) on a fine one.
render vertex960 --set quality.water_resolution=960 --set quality.water_normals=analytic
render pixel480 --set quality.water_resolution=480 --set quality.water_normals=per_pixel \
    --set quality.water_refine=4
at_least vertex960 pixel480 40 "per-pixel (480 cells) converges to per-vertex (960 cells)"

# Coarse meshes: per-pixel against per-vertex on the same 30 cells.
render vertex30 --set quality.water_resolution=30 --set quality.water_normals=analytic
render pixel30 --set quality.water_resolution=30 --set quality.water_normals=per_pixel \
    --set quality.water_refine=1
render pixel30_flat --set quality.water_resolution=30 --set quality.water_normals=per_pixel \
    --set quality.water_refine=0
p_vertex=$(psnr pixel480 vertex30)
p_pixel=$(psnr pixel480 pixel30)
p_flat=$(psnr pixel480 pixel30_flat)
if awk "BEGIN { exit !($p_pixel >= $p_vertex + 3) }"; then
    ok "30 cells: per-pixel $p_pixel dB beats per-vertex $p_vertex dB by 3 dB or more"
else
    bad "30 cells: per-pixel $p_pixel dB, per-vertex $p_vertex dB (want +3 dB)"
fi
if awk "BEGIN { exit !($p_pixel > $p_flat) }"; then
    ok "30 cells: one Newton step ($p_pixel dB) beats none ($p_flat dB)"
else
    bad "30 cells: one Newton step $p_pixel dB, none $p_flat dB"
fi

# Broken copies of water.glsl, found first in a copied fresnel effect's own
# folder (--effects), must be caught by the convergence check.
broken() {
    name=$1
    expr=$2
    mkdir -p "$T/fx_$name/fresnel"
    cp build/lib/scene/effects/fresnel/* "$T/fx_$name/fresnel/"
    sed "$expr" build/lib/scene/glsl/water.glsl > "$T/fx_$name/fresnel/water.glsl"
    if cmp -s build/lib/scene/glsl/water.glsl "$T/fx_$name/fresnel/water.glsl"; then
        bad "broken $name: the edit did not apply"
        return
    fi
    render "broken_$name" --effects "$T/fx_$name" --set quality.water_resolution=480 \
        --set quality.water_normals=per_pixel --set quality.water_refine=4 || return
    p=$(psnr vertex960 "broken_$name")
    if awk "BEGIN { exit !($p < 40) }"; then
        xfail "broken $name is caught: $p dB < 40 dB"
    else
        bad "broken $name is not caught: $p dB"
    fi
}
broken gradient_sign 's/return normal_matrix \* vec3(-hg.y, 1.0, -hg.z);/return normal_matrix * vec3(hg.y, 1.0, hg.z);/'
broken newton_direction 's/t -= clamp(step, -max_step, max_step);/t += clamp(step, -max_step, max_step);/'

# Not water: no change at all.
"$bin" render scenes/earth.json -o "$T/earth_pixel.png" --set quality.water_normals=per_pixel \
    2>/dev/null &&
    "$bin" render scenes/earth.json -o "$T/earth_vertex.png" \
        --set quality.water_normals=analytic 2>/dev/null
if cmp -s "$T/earth_pixel.png" "$T/earth_vertex.png"; then
    ok "the earth (no water) is byte-identical with per-pixel and per-vertex water normals"
else
    bad "the earth changed with quality.water_normals"
fi

if [ "$failures" -ne 0 ]; then
    echo "water_per_pixel: $failures check(s) failed"
    exit 1
fi
echo "water_per_pixel: all checks passed"
