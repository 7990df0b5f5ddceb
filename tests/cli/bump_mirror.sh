#!/bin/sh
# bump_mirror.sh -- the bump effect under a mirroring model transform
# (scale (-1, 1, 1), as the earth scene uses): the relief must be the mirror
# image of the unmirrored one, not its inside-out twin.
#
# Without flipping images: on a lat/long sphere a mirror in x maps
# longitude u to 0.5 - u, and the "bumps" height field
# h = 0.5 + 0.5 sin(8 pi u) sin(8 pi v) has h(0.5 - u, v) = h(u + 1/8, v)
# (its u period is 1/4). So the mirrored bumpy sphere is the plain one
# turned by 45 degrees about y; turning the camera and the light by the same
# 45 degrees must give the same picture. Asserted:
#   (1) mirrored sphere, camera and light turned 45 degrees = plain sphere;
#   (2) control: the plain sphere with camera and light turned does NOT
#       match (the comparison sees the 45-degree turn).
# If the shader ignored the mirror (det < 0 reverses cross(N, T)), (1)
# fails: measured max 199/255, 21% of pixels above 8/255. Measured when
# correct (OSMesa/llvmpipe): max 23/255 at the pole, 0.01% above 8/255, the
# lat/long mesh's pole and silhouette rasterised from another side.
# Tolerance: at most 0.5% of pixels above 8/255, none above 48/255.
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
TOL="--warn 8/255 --fraction 0.005 --fail 48/255"

cat >"$tmp/sphere.json" <<'JSON'
{
  "camera": { "position": [0, 1, 8], "look_at": [0, 0, 0], "up": [0, 1, 0],
              "fov": 40, "near": 0.5, "far": 50 },
  "image": { "width": 256, "height": 256 },
  "ambient": [0.1, 0.1, 0.1],
  "lights": [ { "position": [-20, 10, 12], "color": [1, 1, 1] } ],
  "textures": { "bumps": { "generate": "bumps_normal" } },
  "materials": {
    "m": { "ambient": [1, 1, 1], "diffuse": [0.65, 0.65, 0.65],
           "specular": [0.25, 0.25, 0.25], "shininess": 16,
           "effect": { "name": "bump", "normal_map": "bumps" } }
  },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 2, "material": "m" } ]
}
JSON
# (0, 1, 8) and (-20, 10, 12) turned by 45 degrees about y (x' = x c + z s,
# z' = -x s + z c, c = s = sqrt(1/2)); 64 slices are 8 per 45 degrees, so
# the turned mesh has the same vertices.
turned="--set camera.position=[5.65685424949238,1,5.656854249492381]
--set lights.0.position=[-5.6568542494923815,10,22.62741699796952]"

render() {
    out=$1
    shift
    if ! "$bin" render "$tmp/sphere.json" -o "$out" "$@" 2>"$tmp/render.log"; then
        echo "bump_mirror: render failed: $(cat "$tmp/render.log")"
        exit 1
    fi
}
render "$tmp/plain.png"
# shellcheck disable=SC2086 # $turned is a list of options
render "$tmp/mirrored.png" --set "objects.0.scale=[-1,1,1]" $turned
# shellcheck disable=SC2086
render "$tmp/turned.png" $turned

failures=0
# check WANT(pass|fail) WHAT A B
check() {
    # shellcheck disable=SC2086 # $TOL is a list of options
    result=$("$bin" compare "$3" "$4" $TOL)
    rc=$?
    if [ "$rc" -gt 1 ]; then
        echo "bump_mirror: compare failed ($rc): $result"
        exit 1
    fi
    got=pass
    [ "$rc" -eq 1 ] && got=fail
    if [ "$got" = "$1" ]; then
        if [ "$1" = fail ]; then
            xfail "$2: the comparison fails, as it must: $result"
        else
            echo "ok   $2: expected $1: $result"
        fi
    else
        echo "FAIL $2: expected $1, got $got: $result"
        failures=$((failures + 1))
    fi
}
check pass "mirrored sphere, camera and light turned = plain" "$tmp/plain.png" "$tmp/mirrored.png"
check fail "control: plain sphere, camera and light turned = plain" "$tmp/plain.png" "$tmp/turned.png"
[ "$failures" -eq 0 ] || exit 1
echo "bump_mirror: a mirrored bump-mapped object shows the mirrored relief"
