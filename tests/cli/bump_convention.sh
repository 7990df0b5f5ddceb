#!/bin/sh
# bump_convention.sh -- the bump effect's normal-map convention, by numbers:
# a flat plane carrying the generated map "bumps_normal" (the exact normals
# of h(u,v) = 0.5 + 0.5 sin(2 pi 4 u) sin(2 pi 4 v), core/image/texgen.c), drawn
# with the bump effect, must match the same plane shaded with the analytic
# normals by the test effect tests/effects/bump_analytic (normal computed
# from uv, frame given by hand, lit in eye space: it shares neither the
# tangent attribute nor the tangent-space transform). The light grazes the
# plane (about 13 degrees up), so every slope shows; a wrong convention
# turns lit slopes dark. Asserted:
#   (1) tests/scenes/bump_plane_bumps.json (u along +x, v along -z, w = +1)
#       matches the reference; with flip_green it does not;
#   (2) tests/scenes/bump_plane_mirrored.json (uv_scale [-1, 1]: u along -x,
#       so the handedness w = -1) matches its reference; with flip_green it
#       does not. Ignoring w on this plane gives exactly the flip_green
#       picture (B = cross(N, T) is then -dP/dv), so (2) fails if the
#       handedness is dropped;
#   (3) strength 2 matches the reference with doubled slopes, and strength
#       1 does not (the comparison sees a factor 2 in the slopes);
#   (4) strength 0 is the flat surface: it matches the phong effect, even
#       with a normal map whose texels are no normals at all (bumps_height:
#       greys, many of them decoding to z <= 0 or to the zero vector);
#   (5) such texels and |xy| > 1 (strength 4, the checker's (1, 0, 0)) render
#       finite pixels (--check-finite).
# Tolerance (measured with OSMesa/llvmpipe at 512x512: max 4-6/255, none
# above 8/255; a wrong convention: max ~180/255, ~45% above 8/255): at most
# 1% of pixels may differ by more than 8/255 and none by more than 32/255.
# The residue is the 8-bit quantisation of the map and bilinear/trilinear
# filtering of its texels against the exact normal.
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
TOL="--warn 8/255 --fraction 0.01 --fail 32/255"

# The reference effect lives outside effects/, so the Makefile does not
# build it: build it here, its GLSL beside it.
mkdir "$tmp/bump_analytic"
cp tests/effects/bump_analytic/bump_analytic.vert tests/effects/bump_analytic/bump_analytic.frag \
    "$tmp/bump_analytic/"
# -Icore/image: texgen.h, for the generator's constants.
if ! cc -shared -fPIC -fvisibility=hidden -Icore -Icore/image -o "$tmp/bump_analytic/bump_analytic.so" \
    tests/effects/bump_analytic/bump_analytic.c -Wl,-z,defs; then
    echo "bump_convention: cannot build tests/effects/bump_analytic"
    exit 1
fi

# render SCENE OUT [--set ...]: stop the test when a render fails (a
# failed render must not count as a failed comparison).
render() {
    scene=$1
    out=$2
    shift 2
    if ! "$bin" render "$scene" -o "$out" --effects "$tmp" "$@" 2>"$tmp/render.log"; then
        echo "bump_convention: render of $scene failed: $(cat "$tmp/render.log")"
        exit 1
    fi
}

# expect pass|fail WHAT REFERENCE ACTUAL [thresholds]
expect() {
    want=$1
    what=$2
    ref=$3
    act=$4
    shift 4
    tol=${*:-$TOL}
    # shellcheck disable=SC2086 # $tol is a list of options
    result=$("$bin" compare "$ref" "$act" $tol)
    rc=$?
    if [ "$rc" -gt 1 ]; then
        echo "bump_convention: compare failed ($rc): $result"
        exit 1
    fi
    got=pass
    [ "$rc" -eq 1 ] && got=fail
    if [ "$got" = "$want" ]; then
        if [ "$want" = fail ]; then
            xfail "$what: the comparison fails, as it must: $result"
        else
            echo "ok   $what: expected $want: $result"
        fi
    else
        echo "FAIL $what: expected $want, got $got: $result"
        failures=$((failures + 1))
    fi
}

analytic() { # along_u [strength]
    echo "materials.plane.effect={name: bump_analytic, along_u: $1, along_v: [0, 0, -1], strength: ${2:-1}}"
}
flipped="materials.plane.effect={name: bump, normal_map: bumps, flip_green: true}"

# (1) and (2): the convention and the handedness.
for plane in bumps mirrored; do
    scene=tests/scenes/bump_plane_$plane.json
    along_u="[1, 0, 0]"
    [ "$plane" = mirrored ] && along_u="[-1, 0, 0]"
    render "$scene" "$tmp/$plane.ref.png" --set "$(analytic "$along_u")"
    render "$scene" "$tmp/$plane.png"
    render "$scene" "$tmp/$plane.flip.png" --set "$flipped"
    expect pass "$plane: bump = analytic" "$tmp/$plane.ref.png" "$tmp/$plane.png"
    expect fail "$plane: bump with flip_green = analytic" "$tmp/$plane.ref.png" \
        "$tmp/$plane.flip.png"
done

# (3) strength scales the slopes.
scene=tests/scenes/bump_plane_bumps.json
render "$scene" "$tmp/s2.ref.png" --set "$(analytic "[1, 0, 0]" 2)"
render "$scene" "$tmp/s2.png" --set "materials.plane.effect={name: bump, normal_map: bumps, strength: 2}"
expect pass "strength 2 = analytic with slopes x2" "$tmp/s2.ref.png" "$tmp/s2.png"
expect fail "strength 1 = analytic with slopes x2" "$tmp/s2.ref.png" "$tmp/bumps.png"

# (4) strength 0 is flat Phong, whatever the map holds. Same maths in
# another space: only float rounding may differ.
flat_tol="--warn 2/255 --fraction 0.001 --fail 4/255"
render "$scene" "$tmp/phong.png" --set "materials.plane.effect=phong"
render "$scene" "$tmp/s0.png" --set "materials.plane.effect={name: bump, normal_map: bumps, strength: 0}"
render "$scene" "$tmp/s0grey.png" --set "textures.grey={generate: bumps_height}" \
    --set "materials.plane.effect={name: bump, normal_map: grey, strength: 0}"
expect pass "strength 0 = phong" "$tmp/phong.png" "$tmp/s0.png" "$flat_tol"
expect pass "strength 0 on a grey map = phong" "$tmp/phong.png" "$tmp/s0grey.png" "$flat_tol"
expect fail "strength 1 = phong" "$tmp/phong.png" "$tmp/bumps.png" "$flat_tol"

# (5) texels that are no unit normals stay finite. --check-finite looks at
# the float target itself, before any file is encoded, so the picture is
# written as PNG: any format would do. The six variants are copies of the
# scene with the map and the strength written in (what the --set of each
# would set), rendered as one batch (each scene drawn as if alone, every
# one checked); when the batch reports a non-finite pixel or fails, each is
# rendered alone to name it.
mkdir "$tmp/finite" "$tmp/finite_out" || exit 1
finite=""
for map in bumps_height checker; do
    for strength in 0 1 4; do
        sed -e "s|\"textures\": { \"bumps\": { \"generate\": \"bumps_normal\" } }|\"textures\": { \"bumps\": { \"generate\": \"bumps_normal\" }, \"odd\": { \"generate\": \"$map\" } }|" \
            -e "s|\"effect\": { \"name\": \"bump\", \"normal_map\": \"bumps\" }|\"effect\": { \"name\": \"bump\", \"normal_map\": \"odd\", \"strength\": $strength }|" \
            "$scene" >"$tmp/finite/${map}_$strength.json"
        finite="$finite $tmp/finite/${map}_$strength.json"
    done
done
# shellcheck disable=SC2086 # one word a scene (mktemp's folder has no blanks)
missing=$(grep -L '"odd": { "generate": "[a-z_]*" } }' $finite; grep -L '"normal_map": "odd", "strength": [014] }' $finite)
[ -z "$missing" ] || { echo "FAIL the finite checks' copies were not edited: $missing"; failures=$((failures + 1)); }
# shellcheck disable=SC2086
"$bin" render $finite -o "$tmp/finite_out/" --check-finite >"$tmp/finite.log" 2>&1
batch_rc=$?
for map in bumps_height checker; do
    for strength in 0 1 4; do
        f=$tmp/finite/${map}_$strength.json
        if [ "$batch_rc" -eq 0 ] && [ -s "$tmp/finite_out/${map}_$strength.png" ] ||
           "$bin" render "$f" -o "$tmp/finite.png" --check-finite >"$tmp/finite.log" 2>&1; then
            echo "ok   $map as a normal map, strength $strength: every pixel finite"
        else
            echo "FAIL $map as a normal map, strength $strength: $(cat "$tmp/finite.log")"
            failures=$((failures + 1))
        fi
    done
done

if [ "$failures" -ne 0 ]; then
    echo "bump_convention: $failures check(s) failed"
    exit 1
fi
echo "bump_convention: the bump effect reads OpenGL (green = +v) maps with the mesh's handedness"
