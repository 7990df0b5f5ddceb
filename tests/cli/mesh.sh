#!/bin/sh
# mesh.sh -- the object type "mesh" (models through model_assimp.so) on
# models this test writes itself with tools/modelgen.c:
#
# (1) sphere.obj, the lat/long sphere of docs/spec.md §2 at 48x24 with the
#     seed's uvs and normals, renders like the built-in sphere at the same
#     tessellation. Floor 45 dB. Measured (OSMesa/llvmpipe): 63.5 dB (one
#     silhouette pixel rasterised from another side). The mistakes it must
#     catch score far below: v flipped 22.0 dB, u shifted a quarter slice
#     26.2 dB, the sphere 1% larger 28.7 dB. The same OBJ without normals,
#     in smoothing group 1 (computed, angle-weighted) must pass the same
#     floor: measured 62.2 dB.
# (2) tangent.gltf, a quad whose TANGENT (+y) is not the one its uvs give
#     (+x), under a normal map of one normal tilted along T: it must draw as
#     the built-in quad whose u runs along +y (computed T = +y; measured
#     identical), and differ from the same glTF without TANGENT (computed
#     T = +x; measured 9.1 dB): asserted at most 2/255 apart, and below 20 dB.
# (3) mirror.gltf, two quads whose right one has u running backwards (the
#     layout of glTF's NormalTangentMirrorTest), under a normal map tilted
#     up and sideways, lit from straight above: the two halves, each seen by
#     a camera centred on it, must match (bumps lit from the same side).
#     Floor 40 dB; measured 52.7 dB with the file's tangents and with
#     computed ones (the seam vertices split, -v says so); the file with
#     w = +1 on the mirrored half (the handedness ignored) scores 3.6 dB,
#     and computed tangents without the seam split 27.8 dB.
# (5) a model's normal texture by role draws as the same file named
#     directly; a role its material lacks is one line.
# (6) a node's transform (see there).
# (4) -v says what was supplied and computed; a scene without a mesh does
#     not load the model module.
. "$(dirname "$0")/prelude.sh"
gen=$build/bin/modelgen
tmp=$(mktemp -d "${TMPDIR:-/tmp}/mesh.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
[ -x "$gen" ] || { echo "mesh: no $gen (run make)"; exit 1; }

die() { echo "mesh: $*"; exit 1; }
# render SCENE OUT [options] (-v kept in OUT.log) and psnr A B.
. "$(dirname "$0")/support/render.sh"
# above A B FLOOR WHAT / below A B CEILING WHAT
above() {
    p=$(psnr "$1" "$2")
    [ -n "$p" ] || die "cannot compare $1 and $2"
    if [ "$p" = inf ] || awk -v p="$p" -v f="$3" 'BEGIN { exit !(p >= f) }'; then
        ok "$4: $p dB >= $3"
    else
        bad "$4: $p dB, below the floor of $3 dB"
    fi
}
below() {
    p=$(psnr "$1" "$2")
    [ -n "$p" ] || die "cannot compare $1 and $2"
    if [ "$p" != inf ] && awk -v p="$p" -v f="$3" 'BEGIN { exit !(p < f) }'; then
        ok "$4: $p dB < $3"
    else
        bad "$4: $p dB, expected below $3 dB"
    fi
}
verbose_has() { # scene out text: a -v line of `render scene out`, with the command's prefix, says text
    grep -F "$3" "$tmp/$2.log" | grep -q '^scene render: ' &&
        ok "-v of $1 says: $3" || bad "-v of $1 does not say: scene render: ...$3"
}

# --- (1) the OBJ sphere against the built-in one
"$gen" sphere-obj "$tmp/sphere.obj" 48 24 && "$gen" sphere-obj "$tmp/flat.obj" 48 24 -flat ||
    die "modelgen sphere-obj failed"
# Without vn an OBJ is flat unless a smoothing group asks for smooth normals
# (the OBJ format's 's'; tests/cli/model_honesty.sh): in group 1 here, so
# the computed normals are the smooth, angle-weighted ones.
{ echo "s 1"; cat "$tmp/flat.obj"; } >"$tmp/flat_s1.obj" && mv "$tmp/flat_s1.obj" "$tmp/flat.obj" ||
    die "cannot put flat.obj in a smoothing group"
cat >"$tmp/sphere.json" <<'JSON'
{
  "camera": { "position": [0, 0.8, 3.2], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 45 },
  "image": { "width": 256, "height": 256 },
  "lights": [ { "position": [-4, 5, 6] } ],
  "textures": { "grid": { "generate": "uvgrid" } },
  "materials": { "m": { "ambient": [1, 1, 1], "diffuse": [0.8, 0.8, 0.8],
                        "specular": [0.5, 0.5, 0.5], "shininess": 24, "texture": "grid" } },
  "quality": { "sphere_slices": 48, "sphere_stacks": 24 },
  "objects": [ { "type": "sphere", "radius": 1, "material": "m" } ]
}
JSON
model='{ "type": "mesh", "file": "sphere.obj", "material": "m" }'
sed "s#{ \"type\": \"sphere\", \"radius\": 1, \"material\": \"m\" }#$model#" "$tmp/sphere.json" \
    >"$tmp/obj.json"
sed 's#sphere.obj#flat.obj#' "$tmp/obj.json" >"$tmp/flat.json"
render sphere.json builtin.png
render obj.json obj.png
render flat.json flat.png
above builtin.png obj.png 45 "OBJ sphere vs the built-in sphere"
above builtin.png flat.png 45 "OBJ sphere without normals (angle-weighted) vs the built-in sphere"
# The floor's own check: a sphere with v flipped must fall below it.
awk '$1 == "vt" { printf "vt %s %.9g\n", $2, 1 - $3; next } { print }' "$tmp/sphere.obj" \
    >"$tmp/vflip.obj"
sed 's#sphere.obj#vflip.obj#' "$tmp/obj.json" >"$tmp/vflip.json"
render vflip.json vflip.png
below builtin.png vflip.png 45 "control: the OBJ sphere with v flipped"
verbose_has obj.json obj.png "1225 vertices, 2304 triangles; normals supplied, uvs supplied, tangents not needed"
verbose_has flat.json flat.png "normals computed, uvs supplied"
verbose_has sphere.json builtin.png "model module not loaded"

# --- (2) supplied tangents are drawn, not computed ones
"$gen" tangent-gltf "$tmp/tangent.gltf" && "$gen" tilt-png "$tmp/tilt_t.png" 0.6 0 &&
    "$gen" tilt-png "$tmp/tilt_tb.png" 0.48 0.6 || die "modelgen failed"
sed 's/,"TANGENT":3//' "$tmp/tangent.gltf" >"$tmp/computed.gltf"
cat >"$tmp/tangent.json" <<'JSON'
{
  "camera": { "position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40 },
  "image": { "width": 64, "height": 64 },
  "ambient": [0.1, 0.1, 0.1],
  "lights": [ { "position": [0, 300, 200] } ],
  "textures": { "tilt": { "file": "tilt_t.png", "filter": "nearest" } },
  "materials": { "m": { "ambient": [1, 1, 1], "diffuse": [0.9, 0.9, 0.9],
                        "effect": { "name": "bump", "normal_map": "tilt" } } },
  "objects": [ { "type": "mesh", "file": "tangent.gltf", "material": "m" } ]
}
JSON
sed 's#tangent.gltf#computed.gltf#' "$tmp/tangent.json" >"$tmp/computed.json"
quad='{ "type": "quad", "corner": [1, -1, 0], "edge_u": [0, 2, 0], "edge_v": [-2, 0, 0], "material": "m" }'
sed "s#{ \"type\": \"mesh\", \"file\": \"tangent.gltf\", \"material\": \"m\" }#$quad#" \
    "$tmp/tangent.json" >"$tmp/quad_y.json"
render tangent.json tangent.png
render computed.json computed.png
render quad_y.json quad_y.png
if "$bin" compare "$tmp/quad_y.png" "$tmp/tangent.png" --warn 2/255 --fraction 0 >/dev/null; then
    ok "glTF with TANGENT +y = the built-in quad with u along +y"
else
    bad "glTF with TANGENT +y differs from the built-in quad with u along +y: $(psnr quad_y.png tangent.png) dB"
fi
below tangent.png computed.png 20 "the same glTF without TANGENT (computed +x) differs"
verbose_has tangent.json tangent.png "normals supplied, uvs supplied, tangents supplied"
verbose_has computed.json computed.png "tangents computed"

# --- (3) mirrored uv halves
# Each file seen by a camera centred on its left half (left_*.json) and on
# its right half (right_*.json). The pictures come from one batch (`scene
# render a.json b.json ... -o DIR/`: one process, the PPM decoded once, each
# scene drawn as a render of its own would), but for the one whose -v lines
# are checked (a batch's -v lines do not say which scene they are of).
mkdir "$tmp/halves" || die "cannot make $tmp/halves"
halves=""
for v in ok notangents badw; do
    arg=$v
    [ "$v" = ok ] && arg=""
    # shellcheck disable=SC2086 # no argument for the correct file
    "$gen" mirror-gltf "$tmp/mirror_$v.gltf" $arg || die "modelgen mirror-gltf failed"
    sed -e "s#tangent.gltf#mirror_$v.gltf#" -e 's#tilt_t.png#tilt_tb.png#' \
        -e 's#"position": \[0, 0, 3\], "look_at": \[0, 0, 0\]#"position": [-1, 0, 3], "look_at": [-1, 0, 0]#' \
        -e 's#"fov": 40#"fov": 30#' "$tmp/tangent.json" >"$tmp/left_$v.json"
    sed 's#"position": \[-1, 0, 3\], "look_at": \[-1, 0, 0\]#"position": [1, 0, 3], "look_at": [1, 0, 0]#' \
        "$tmp/left_$v.json" >"$tmp/right_$v.json"
    grep -q '"position": \[1, 0, 3\]' "$tmp/right_$v.json" || die "right_$v.json has not its camera"
    [ "$v" = notangents ] || halves="$halves $tmp/left_$v.json"
    halves="$halves $tmp/right_$v.json"
done
render left_notangents.json halves/left_notangents.png
# shellcheck disable=SC2086 # one word a scene (the folder has no blanks: mktemp's)
"$bin" render $halves -o "$tmp/halves/" -q 2>"$tmp/halves.log" ||
    die "render of the halves failed: $(cat "$tmp/halves.log")"
above halves/left_ok.png halves/right_ok.png 40 "mirrored halves, the file's tangents: lit alike"
above halves/left_notangents.png halves/right_notangents.png 40 "mirrored halves, computed tangents: lit alike"
below halves/left_badw.png halves/right_badw.png 40 "control: mirrored half with w = +1 (handedness ignored)"
verbose_has left_notangents.json halves/left_notangents.png "tangents computed (2 vertices split at mirror seams)"

# --- (5) a model's own texture named by role: the knot's material gives
# ../textures/bumps_normal.png as its normal texture; by role or by file,
# the picture is the same (and only -v tells them apart).
mkdir -p "$tmp/models" "$tmp/textures"
"$gen" knot-gltf "$tmp/models/knot.gltf" || die "modelgen knot-gltf failed"
cp "$root/scenes/textures/bumps_normal.png" "$tmp/textures/" || die "no scenes/textures (run make)"
cat >"$tmp/role.json" <<'JSON'
{
  "camera": { "position": [0, 0.5, 3.5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40 },
  "image": { "width": 96, "height": 96 },
  "lights": [ { "position": [-4, 5, 6] } ],
  "textures": { "n": { "model": "models/knot.gltf", "role": "normal" } },
  "materials": { "m": { "diffuse": [0.8, 0.6, 0.4], "specular": [0.3, 0.3, 0.3], "shininess": 20,
                        "effect": { "name": "bump", "normal_map": "n" } } },
  "objects": [ { "type": "mesh", "file": "models/knot.gltf", "material": "m" } ]
}
JSON
sed 's#{ "model": "models/knot.gltf", "role": "normal" }#"textures/bumps_normal.png"#' \
    "$tmp/role.json" >"$tmp/byfile.json"
render role.json role.png
render byfile.json byfile.png
above role.png byfile.png 99 "the knot's normal texture by role = by file"
verbose_has role.json role.png "texture n: normal of the model $tmp/models/knot.gltf (used)"
if "$bin" render "$tmp/role.json" -o "$tmp/x.png" --set textures.n.role=emissive 2>"$tmp/err.log"; then
    bad "a role the model's material lacks was accepted"
elif grep -q "models/knot.gltf: the model's material has no emissive texture" "$tmp/err.log"; then
    ok "a role the model's material lacks: $(cat "$tmp/err.log")"
else
    bad "a role the model's material lacks: $(cat "$tmp/err.log")"
fi

# --- (6) a node's transform is the model's: the knot mirrored, squashed and
# moved by its glTF node (scale (-1.3, 0.8, 1)) draws as the plain knot
# given the same transform by the scene (normals by the inverse transpose,
# triangles re-wound, the computed tangents' handedness), bump-mapped.
# Floor 40 dB. Measured 74.1 dB; normals moved by the node's matrix instead
# of its inverse transpose 13.1 dB; the node transform ignored 11.9 dB.
sed 's/"nodes":\[{"name":"model","mesh":0}\]/"nodes":[{"name":"model","mesh":0,"scale":[-1.3,0.8,1],"translation":[0.3,0,0]}]/' \
    "$tmp/models/knot.gltf" >"$tmp/models/knot_node.gltf"
grep -q '"translation":\[0.3,0,0\]' "$tmp/models/knot_node.gltf" || die "the knot's node was not rewritten"
sed -e 's#"file": "models/knot.gltf", "material": "m"#"file": "models/knot_node.gltf", "material": "m"#' \
    "$tmp/role.json" >"$tmp/node.json"
sed -e 's#"file": "models/knot.gltf", "material": "m"#"file": "models/knot.gltf", "material": "m", "position": [0.3, 0, 0], "scale": [-1.3, 0.8, 1]#' \
    "$tmp/role.json" >"$tmp/scaled.json"
render node.json node.png
render scaled.json scaled.png
render role.json plain.png --set 'objects.0.position=[0.3,0,0]'
above node.png scaled.png 40 "the knot mirrored by its node = mirrored by the scene"
below node.png plain.png 40 "control: the knot not mirrored"

[ "$failures" -eq 0 ] || exit 1
echo "mesh: models are drawn with their own attributes, computed ones where missing"
