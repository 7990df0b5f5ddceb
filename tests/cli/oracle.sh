#!/bin/sh
# oracle.sh -- the renderer against an independent oracle: Mesa's own
# fixed-function pipeline drawing the same scene files
# (tests/oracle/README.md). `scene render` in the matching settings
# (quality.lighting=per_vertex, the same slices and stacks, msaa 0, the
# same filter) and `scene reference` must agree with it; the oracle itself
# must reproduce a sphere map on a mirror ball seen head-on. PSNR from the
# oracle's own helper (build/tests/png_psnr, libpng only), not from
# `scene compare`, so no code of the renderer takes part in the verdict.
# Also: the oracle refuses what is outside its subset, with one line.
set -u
B=${SCENE_BUILD:-build}
bin=${SCENE_BIN:-$B/bin/scene}
oracle=$B/tests/ffp_oracle
psnr=$B/tests/png_psnr
dir=tests/oracle/scenes
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

if [ ! -x "$oracle" ] || [ ! -x "$psnr" ]; then
    echo "oracle: $oracle or $psnr is not built (make test builds them)" >&2
    exit 1
fi

fail() {
    echo "oracle: $*" >&2
    failures=$((failures + 1))
}

# check LABEL MIN A B [png_psnr options]: the PSNR of A against B >= MIN dB.
check() {
    label=$1
    min=$2
    a=$3
    b=$4
    shift 4
    result=$("$psnr" "$a" "$b" --min "$min" "$@")
    rc=$?
    if [ "$rc" -eq 0 ]; then
        echo "oracle: $label: $result (floor $min dB)"
    elif [ "$rc" -eq 1 ]; then
        fail "$label: $result, below the floor of $min dB"
    else
        fail "$label: no comparison (png_psnr exit $rc)"
    fi
}

# draw NAME: the oracle's, the renderer's and the reference's pictures of
# tests/oracle/scenes/NAME.json into $tmp/NAME.{oracle,gl,ref}.png.
draw() {
    "$oracle" "$dir/$1.json" -o "$tmp/$1.oracle.png" || fail "$1: the oracle failed"
    "$bin" render "$dir/$1.json" -o "$tmp/$1.gl.png" || fail "$1: scene render failed"
}
reference() {
    "$bin" reference "$dir/$1.json" -o "$tmp/$1.ref.png" --samples "$2" ||
        fail "$1: scene reference failed"
}

# --- the oracle itself: the mirror-ball identity. A perfect mirror ball
# seen head-on by a nearly orthographic camera (fov = 2 asin(r/d), d = 1000 r)
# shows the sphere map itself: for n = (x, y, sqrt(1 - x^2 - y^2)) and the
# eye vector (0, 0, -1), GL_SPHERE_MAP's s = (x + 1)/2, t = (y + 1)/2.
# Measured on llvmpipe over the ball's disc: 46.4 dB (the inner half of the
# disc identical; the rest is texgen interpolated across the rim's grazing
# triangles); with the map uploaded top row first (t flipped) 23.2 dB,
# turned half a turn 22.5 dB. Outside the disc the map holds what the ball
# cannot show, so only the disc is compared.
draw mirror_ball
check "oracle: mirror ball vs its sphere map (GL_SPHERE_MAP identity, disc)" 40 \
    "$tmp/mirror_ball.oracle.png" scenes/textures/sky_spheremap.png --disc 1

# --- the renderer against the oracle
# Per-vertex lighting: the same vertices and the same GL 2.1 §2.14.1 terms
# give the same picture: measured (llvmpipe) earth 83.3 dB, textured
# 78.2 dB (86.9 before the renderer's lat/long sampler stopped at the
# two-row mip level, where the oracle keeps GL's full chain: three pixels
# at the globe's pole, 13/255), with phong's fixed-function conventions
# (branch i12-shading); before them (main) 26.8 and 33.1 dB,
# the specular added after the texture. The issue asks >= 40 dB; the floor
# is 60, which also catches the oracle drawn wrong on purpose: with
# GL_SEPARATE_SPECULAR_COLOR earth 19.8 / textured 28.3 dB, the light's own
# ambient set to its colour 42.1 / 32.8 dB, GL_NORMALIZE off (the scaled
# sphere) 83.4 / 41.3 dB, a local viewer 56.7 / 39.1 dB. The quads' other
# diagonal, a free choice of the tessellation, scores 53.2 / 56.3 dB: a
# change of the renderer's mesh must be mirrored in the oracle's
# (tests/oracle/oracle_draw.c, sphere_vertex).
for s in earth textured; do
    draw $s
    check "$s: scene render (per_vertex) vs oracle" 60 "$tmp/$s.gl.png" "$tmp/$s.oracle.png"
done
# Mirrors: the renderer reflects per pixel, texgen per vertex and
# interpolates (s, t) or (s, t, r) linearly, so the floors are measured.
# The cube map (world space, the pool's quaternion camera): 62.4 dB; the
# oracle with its faces uploaded bottom row first scores 20.0 dB, looked up
# in eye space (no texture matrix) 25.3 dB.
draw cubemap_mirror
check "cubemap_mirror: cubemap r0_override 1 vs GL_REFLECTION_MAP" 50 \
    "$tmp/cubemap_mirror.gl.png" "$tmp/cubemap_mirror.oracle.png"
# The sphere map, looked up in eye space as GL_SPHERE_MAP and docs/spec.md
# §5 do: 47.3 dB, and the renderer's mirror ball against the map itself
# 47.7 dB; 20.6 and 10.1 dB while the renderer took the map's centre as the
# world's zenith. What is
# left is the rim, where per-pixel reflection and texgen's interpolation
# part; the floors sit 7 dB below.
draw spheremap_mirror
check "spheremap_mirror: fresnel r0_override 1 vs GL_SPHERE_MAP" 40 \
    "$tmp/spheremap_mirror.gl.png" "$tmp/spheremap_mirror.oracle.png"
check "mirror ball: fresnel r0_override 1 vs its sphere map (disc)" 40 \
    "$tmp/mirror_ball.gl.png" scenes/textures/sky_spheremap.png --disc 1

# --- the CPU reference against the oracle. The reference traces exact
# spheres per sample (2 x 2 here) with per-pixel lighting, the oracle draws
# a fine mesh (512 x 256) lit per vertex, aliased: they meet only where
# both follow the same conventions (texture orientation, the clamp before
# the texture, the sphere map's frame), so the floors are measured and
# lower. Earth 44.1 dB with the reference's GL_SINGLE_COLOR (i12-shading),
# 26.2 dB before; the cube mirror 35.4 dB, against 19.8 and 24.6 dB for the
# oracle's two cube-map mistakes above; the sphere-map mirror 36.0 dB in
# eye space (i12-spheremap), 20.3 dB with the world-fixed map frame.
"$oracle" "$dir/earth_fine.json" -o "$tmp/earth_fine.oracle.png" ||
    fail "earth_fine: the oracle failed"
reference earth_fine 2
check "earth: scene reference vs oracle (512 x 256)" 40 "$tmp/earth_fine.ref.png" \
    "$tmp/earth_fine.oracle.png"
reference spheremap_mirror 2
check "spheremap_mirror: scene reference vs oracle" 33 "$tmp/spheremap_mirror.ref.png" \
    "$tmp/spheremap_mirror.oracle.png"
reference cubemap_mirror 2
check "cubemap_mirror: scene reference vs oracle" 33 "$tmp/cubemap_mirror.ref.png" \
    "$tmp/cubemap_mirror.oracle.png"

# --- the oracle refuses what it would otherwise draw wrongly: one line
# naming file:line:col, a non-zero exit, no output file.
refuse() {
    name=$1
    expect=$2
    out="$tmp/refused.png"
    rm -f "$out"
    if "$oracle" "$tmp/$name.json" -o "$out" 2>"$tmp/$name.err"; then
        fail "refusal $name: accepted"
        return
    fi
    lines=$(wc -l <"$tmp/$name.err")
    if [ "$lines" -ne 1 ] || ! grep -q "^$tmp/$name.json:[0-9]*:[0-9]*: .*$expect" "$tmp/$name.err"; then
        fail "refusal $name: expected one line with '$expect', got: $(cat "$tmp/$name.err")"
    elif [ -e "$out" ]; then
        fail "refusal $name: wrote an output file"
    else
        echo "oracle: refuses $name: $(cat "$tmp/$name.err")"
    fi
}
base='"camera": { "position": [0, 0, 5] }, "materials": { "m": {} }'
printf '{ %s, "objects": [ { "type": "water", "material": "m" } ] }\n' "$base" >"$tmp/water.json"
refuse water "object type 'water'"
printf '{ %s, "objects": [], "quality": { "lighting": "per_pixel" } }\n' "$base" \
    >"$tmp/per_pixel.json"
refuse per_pixel "per_vertex only"
printf '{ %s, "objects": [], "background": { "color": [1, 0, 0] } }\n' "$base" \
    >"$tmp/background.json"
refuse background "scene.background: outside"
printf '{ "camera": { "position": [0, 0, 5] }, "objects": [],\n  "materials": { "m": { "effect": { "name": "fresnel", "environment": "e", "r0_override": 0.5 } } } }\n' \
    >"$tmp/fresnel_mix.json"
refuse fresnel_mix "only 1"
printf '{ %s, "objects": [], "lights": [ { "position": [1, 1, 1] }, { "position": [2, 2, 2] } ] }\n' \
    "$base" >"$tmp/two_lights.json"
refuse two_lights "one light"
printf '{ %s, "objects": [], "quality": { "msaa": 4 } }\n' "$base" >"$tmp/msaa.json"
refuse msaa "quality.msaa"
printf '{ "camera": { "position": [0, 0, 5 } }\n' >"$tmp/syntax.json"
refuse syntax "mismatched"
printf '{ "camera": { "position": [0, 0, 5], "look_at": [0, 0, 5] }, "materials": {}, "objects": [] }\n' \
    >"$tmp/camera.json"
refuse camera "look_at must differ"
printf '{ "camera": { "position": [0, 0, 5] }, "textures": { "t": "missing.png" },\n  "materials": { "m": { "texture": "t" } },\n  "objects": [ { "type": "sphere", "radius": 1, "material": "m" } ] }\n' \
    >"$tmp/missing.json"
rm -f "$tmp/refused.png"
if "$oracle" "$tmp/missing.json" -o "$tmp/refused.png" 2>"$tmp/missing.err" ||
    [ "$(wc -l <"$tmp/missing.err")" -ne 1 ] || ! grep -q 'missing.png' "$tmp/missing.err" ||
    [ -e "$tmp/refused.png" ]; then
    fail "a missing texture: expected one line naming it, got: $(cat "$tmp/missing.err")"
else
    echo "oracle: refuses a missing texture: $(cat "$tmp/missing.err")"
fi

if [ "$failures" -ne 0 ]; then
    echo "oracle: $failures check(s) failed" >&2
    exit 1
fi
echo "oracle: all checks passed"
