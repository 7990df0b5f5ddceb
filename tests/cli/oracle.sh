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

# All the pictures are drawn up front, each program once for every scene
# (a process linking OSMesa costs about 0.15 s of CPU to start): the
# oracle's seven in one ffp_oracle run (SCENE -o OUT pairs, each drawn as if
# alone), the renderer's five in one batch (`scene render A.json ... -o
# DIR/`, each scene as a render of its own), into $tmp/NAME.{oracle,gl}.png.
# When a batch fails, its scenes are drawn alone to name the culprit.
mkdir "$tmp/gl" || exit 1
oracle_args=""
gl_scenes=""
for s in mirror_ball earth textured cubemap_mirror spheremap_mirror; do
    oracle_args="$oracle_args $dir/$s.json -o $tmp/$s.oracle.png"
    gl_scenes="$gl_scenes $dir/$s.json"
done
oracle_args="$oracle_args $dir/earth_fine.json -o $tmp/earth_fine.oracle.png"
# shellcheck disable=SC2086 # one word a path (mktemp's folder has no blanks)
if ! "$oracle" $oracle_args; then
    for s in mirror_ball earth textured cubemap_mirror spheremap_mirror earth_fine; do
        "$oracle" "$dir/$s.json" -o "$tmp/$s.oracle.png" || fail "$s: the oracle failed"
    done
fi
# shellcheck disable=SC2086 # as above
if ! "$bin" render $gl_scenes -q -o "$tmp/gl/"; then
    for s in mirror_ball earth textured cubemap_mirror spheremap_mirror; do
        "$bin" render "$dir/$s.json" -o "$tmp/gl/$s.png" || fail "$s: scene render failed"
    done
fi
for s in mirror_ball earth textured cubemap_mirror spheremap_mirror; do
    mv "$tmp/gl/$s.png" "$tmp/$s.gl.png" 2>/dev/null
done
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
    check "$s: scene render (per_vertex) vs oracle" 60 "$tmp/$s.gl.png" "$tmp/$s.oracle.png"
done
# Mirrors: the renderer reflects per pixel, texgen per vertex and
# interpolates (s, t) or (s, t, r) linearly, so the floors are measured.
# The cube map (world space, the pool's quaternion camera): 62.4 dB; the
# oracle with its faces uploaded bottom row first scores 20.0 dB, looked up
# in eye space (no texture matrix) 25.3 dB.
check "cubemap_mirror: cubemap r0_override 1 vs GL_REFLECTION_MAP" 50 \
    "$tmp/cubemap_mirror.gl.png" "$tmp/cubemap_mirror.oracle.png"
# The sphere map, looked up in eye space as GL_SPHERE_MAP and docs/spec.md
# §5 do: 47.3 dB, and the renderer's mirror ball against the map itself
# 47.7 dB; 20.6 and 10.1 dB while the renderer took the map's centre as the
# world's zenith. What is
# left is the rim, where per-pixel reflection and texgen's interpolation
# part; the floors sit 7 dB below.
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
# naming file:line:col, a non-zero exit, no output file. The scenes are
# written first and refused in one ffp_oracle run (each read as if alone,
# its message its own, the run's exit 1 when one is not written), then each
# one's line is found by its file name: exactly one line for each and no
# other, and no file for any. A run that cannot be told apart this way is
# repeated one scene at a time, for that scene's own exit and message.
# refusal NAME EXPECT: $tmp/NAME.json (written just before) is to be refused
# with a message holding EXPECT: a line "NAME EXPECT" of $tmp/refusals.
: >"$tmp/refusals"
refusal() { echo "$1 $2" >>"$tmp/refusals"; }
base='"camera": { "position": [0, 0, 5] }, "materials": { "m": {} }'
printf '{ %s, "objects": [ { "type": "water", "material": "m" } ] }\n' "$base" >"$tmp/water.json"
refusal water "object type 'water'"
printf '{ %s, "objects": [], "quality": { "lighting": "per_pixel" } }\n' "$base" \
    >"$tmp/per_pixel.json"
refusal per_pixel "per_vertex only"
printf '{ %s, "objects": [], "background": { "color": [1, 0, 0] } }\n' "$base" \
    >"$tmp/background.json"
refusal background "scene.background: outside"
printf '{ "camera": { "position": [0, 0, 5] }, "objects": [],\n  "materials": { "m": { "effect": { "name": "fresnel", "environment": "e", "r0_override": 0.5 } } } }\n' \
    >"$tmp/fresnel_mix.json"
refusal fresnel_mix "only 1"
printf '{ %s, "objects": [], "lights": [ { "position": [1, 1, 1] }, { "position": [2, 2, 2] } ] }\n' \
    "$base" >"$tmp/two_lights.json"
refusal two_lights "one light"
printf '{ %s, "objects": [], "quality": { "msaa": 4 } }\n' "$base" >"$tmp/msaa.json"
refusal msaa "quality.msaa"
printf '{ "camera": { "position": [0, 0, 5 } }\n' >"$tmp/syntax.json"
refusal syntax "mismatched"
printf '{ "camera": { "position": [0, 0, 5], "look_at": [0, 0, 5] }, "materials": {}, "objects": [] }\n' \
    >"$tmp/camera.json"
refusal camera "look_at must differ"
printf '{ "camera": { "position": [0, 0, 5] }, "textures": { "t": "missing.png" },\n  "materials": { "m": { "texture": "t" } },\n  "objects": [ { "type": "sphere", "radius": 1, "material": "m" } ] }\n' \
    >"$tmp/missing.json"

mkdir "$tmp/refused" || exit 1
args="$tmp/missing.json -o $tmp/refused/missing.png"
count=1
while read -r name expect; do
    args="$args $tmp/$name.json -o $tmp/refused/$name.png"
    count=$((count + 1))
done <"$tmp/refusals"
# shellcheck disable=SC2086 # one word a path (mktemp's folder has no blanks)
"$oracle" $args 2>"$tmp/refusals.err"
rc=$?
lines=$(wc -l <"$tmp/refusals.err")
written=$(ls "$tmp/refused")
alone=0
if [ "$rc" -ne 1 ] || [ "$lines" -ne "$count" ] || [ -n "$written" ]; then
    fail "the refusals together: exit $rc (want 1), $lines lines for $count scenes, written: ${written:-none}; alone:"
    alone=1
fi
# message NAME: the lines of the run's messages naming $tmp/NAME.json first
message() {
    msg=""
    n=0
    while IFS= read -r line; do
        case $line in "$tmp/$1.json:"*)
            msg=$line
            n=$((n + 1)) ;;
        esac
    done <"$tmp/refusals.err"
    [ "$n" -eq 1 ]
}
# alone NAME: the scene refused by a run of its own (after a failed batch)
alone() {
    if "$oracle" "$tmp/$1.json" -o "$tmp/refused/$1.png" 2>"$tmp/refusals.err"; then
        fail "refusal $1: accepted"
        return 1
    fi
    [ -e "$tmp/refused/$1.png" ] && fail "refusal $1: wrote an output file"
    [ "$(wc -l <"$tmp/refusals.err")" -eq 1 ] ||
        fail "refusal $1: more than one line: $(cat "$tmp/refusals.err")"
    return 0
}
while read -r name expect; do
    if [ "$alone" -eq 1 ]; then alone "$name" || continue; fi
    if ! message "$name"; then
        fail "refusal $name: expected one line naming $tmp/$name.json, got: $(cat "$tmp/refusals.err")"
        continue
    fi
    case $msg in
    "$tmp/$name.json:"[0-9]*:[0-9]*": "*"$expect"*)
        echo "oracle: refuses $name: $msg" ;;
    *) fail "refusal $name: expected one line with '$expect', got: $msg" ;;
    esac
done <"$tmp/refusals"
[ "$alone" -eq 1 ] && alone missing
n=0
msg=""
while IFS= read -r line; do
    case $line in *missing.png*) msg=$line; n=$((n + 1)) ;; esac
done <"$tmp/refusals.err"
if [ "$n" -ne 1 ]; then
    fail "a missing texture: expected one line naming it, got: $(cat "$tmp/refusals.err")"
else
    echo "oracle: refuses a missing texture: $msg"
fi

if [ "$failures" -ne 0 ]; then
    echo "oracle: $failures check(s) failed" >&2
    exit 1
fi
echo "oracle: all checks passed"
