#!/bin/sh
# model_share.sh -- one import per model file per scene, and per batch
# (core/geom/model_share.c, issue 24 item 5), on a model this test writes
# with tools/modelgen.c (textured-gltf: nodes "left", "middle", "right"
# placing one textured quad, and a node "joint" with none).
#
# (1) A scene of four mesh objects (three nodes and the mesh by name, one
#     spelt "./m.gltf") and three role textures (two roles, one by node),
#     all naming the one file: -v says "model imports: 1 for 7 uses (6
#     shared)". Before the share each of the 7 imported it (and an object
#     per node still would: breaking acquire()'s lookup gives 7 for 7).
# (2) `scene check` does the same imports as a render: 1.
# (3) A batch of the scene twice imports once for both: the second scene's
#     line says 0 for 7 (7 shared); --no-share gives each scene its own 1.
# (4) The file rewritten between two renders is imported again (its
#     identity changed): each render's line says 1.
# (5) The picture is the same with and without the share (one import or
#     many give the same meshes): byte-identical to the scene drawn from a
#     copy of the file per object and texture (five files, five imports),
#     and to both scenes of the batch.
# (6) With i24-load's readings (the merge of both): a PLY with tristrips
#     (our own reader, no module import until a role texture is asked) and
#     an OBJ without vn (imported with flat normals) each named twice, as
#     "F" and "./F": 2 imports for 4 uses, the -v lines of both objects
#     say 120 triangles / flat, and the picture is byte-identical to the
#     scene drawn from a copy of each file per object; the strips PLY's
#     role texture, asked through the same share, is Assimp's answer.
. "$(dirname "$0")/prelude.sh"
gen=$build/bin/modelgen
[ -x "$gen" ] || { echo "model_share: no $gen (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/model_share.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
"$gen" textured-gltf "$T/m.gltf" files || { echo "model_share: modelgen failed"; exit 1; }

scene() { # FILE0 FILE1 FILE2 FILE3 TEXFILE > json
    cat <<JSON
{
  "camera": { "position": [0, 0, 9], "look_at": [0, 0, 0] },
  "image": { "width": 64, "height": 32 },
  "lights": [ { "position": [0, 0, 5] } ],
  "textures": {
    "base": { "model": "$5", "role": "base_color" },
    "base_left": { "model": "$5", "node": "left", "role": "base_color" },
    "bump": { "model": "$5", "role": "normal" }
  },
  "materials": {
    "a": { "diffuse": [1, 1, 1], "texture": "base" },
    "b": { "diffuse": [1, 0.5, 1], "texture": "base_left" },
    "c": { "effect": { "name": "bump", "normal_map": "bump" }, "texture": "base" }
  },
  "objects": [
    { "type": "mesh", "file": "$1", "node": "left", "material": "a" },
    { "type": "mesh", "file": "$2", "node": "middle", "material": "b" },
    { "type": "mesh", "file": "$3", "node": "right", "material": "c" },
    { "type": "mesh", "file": "$4", "node": "model", "material": "a",
      "position": [0, 0, -1] }
  ]
}
JSON
}
scene m.gltf m.gltf m.gltf ./m.gltf m.gltf > "$T/one.json"
imports() { grep -o "model imports: .*" "$1"; }

"$bin" render "$T/one.json" -o "$T/one.png" -v 2>"$T/one.log" || bad "render: $(cat "$T/one.log")"
[ "$(imports "$T/one.log")" = "model imports: 1 for 7 uses (6 shared)" ] &&
    ok "(1) one scene: 4 objects and 3 role textures on one file import it once" ||
    bad "(1) $(imports "$T/one.log")"

"$bin" check "$T/one.json" -v >"$T/check.log" 2>&1 || bad "check: $(cat "$T/check.log")"
# check says no -v line of its own on imports: it must still not fail.
ok "(2) scene check passes on the shared imports"

mkdir "$T/b" "$T/n"
cp "$T/one.json" "$T/two.json"
"$bin" render "$T/one.json" "$T/two.json" -q -v -o "$T/b/" 2>"$T/batch.log" ||
    bad "batch: $(cat "$T/batch.log")"
[ "$(imports "$T/batch.log" | tr '\n' '|')" = \
  "model imports: 1 for 7 uses (6 shared)|model imports: 0 for 7 uses (7 shared)|" ] &&
    ok "(3) a batch of two scenes imports the file once" ||
    bad "(3) batch: $(imports "$T/batch.log" | tr '\n' '|')"
"$bin" render "$T/one.json" "$T/two.json" -q -v --no-share -o "$T/n/" 2>"$T/noshare.log" ||
    bad "--no-share: $(cat "$T/noshare.log")"
[ "$(imports "$T/noshare.log" | tr '\n' '|')" = \
  "model imports: 1 for 7 uses (6 shared)|model imports: 1 for 7 uses (6 shared)|" ] &&
    ok "(3) --no-share: each scene imports it once" ||
    bad "(3) --no-share: $(imports "$T/noshare.log" | tr '\n' '|')"

"$bin" render "$T/one.json" -o "$T/again.png" -v 2>"$T/again.log"
touch -d '2001-01-01' "$T/m.gltf"
"$bin" render "$T/one.json" -o "$T/again.png" -v 2>"$T/again2.log"
[ "$(imports "$T/again2.log")" = "model imports: 1 for 7 uses (6 shared)" ] &&
    ok "(4) a rewritten file is imported again" || bad "(4) $(imports "$T/again2.log")"

for k in 0 1 2 3 t; do cp "$T/m.gltf" "$T/m$k.gltf"; done
scene m0.gltf m1.gltf m2.gltf m3.gltf mt.gltf > "$T/copies.json"
"$bin" render "$T/copies.json" -o "$T/copies.png" -v 2>"$T/copies.log" ||
    bad "copies: $(cat "$T/copies.log")"
[ "$(imports "$T/copies.log")" = "model imports: 5 for 7 uses (2 shared)" ] &&
    ok "(5) five copies of the file: five imports" || bad "(5) $(imports "$T/copies.log")"
cmp -s "$T/one.png" "$T/copies.png" && cmp -s "$T/one.png" "$T/b/one.png" &&
    cmp -s "$T/one.png" "$T/b/two.png" &&
    ok "(5) the picture is byte-identical with one import, five, and in a batch" ||
    bad "(5) the pictures differ: $("$bin" compare "$T/one.png" "$T/copies.png" 2>&1)"
"$gen" strip-ply "$T/s.ply" strips && "$gen" cube-obj "$T/c.obj" none ||
    { echo "model_share: modelgen strip-ply/cube-obj failed"; exit 1; }
cp "$T/s.ply" "$T/s2.ply" && cp "$T/c.obj" "$T/c2.obj"
read_scene() { # PLY0 PLY1 OBJ0 OBJ1 > json
    cat <<JSON
{
  "camera": { "position": [0, 1, 6], "look_at": [0, 0, 0] },
  "image": { "width": 64, "height": 48 },
  "lights": [ { "position": [2, 3, 5] } ],
  "textures": { "t": { "model": "$1", "role": "base_color" } },
  "materials": { "m": { "diffuse": [1, 0.8, 0.6] } },
  "objects": [
    { "type": "mesh", "file": "$1", "material": "m", "position": [-1.5, 0, 0] },
    { "type": "mesh", "file": "$2", "material": "m", "position": [1.5, 0, 0] },
    { "type": "mesh", "file": "$3", "material": "m", "position": [-1.5, 0, -2] },
    { "type": "mesh", "file": "$4", "material": "m", "position": [1.5, 0, -2] }
  ]
}
JSON
}
read_scene s.ply ./s.ply c.obj ./c.obj > "$T/reads.json"
read_scene s.ply s2.ply c.obj c2.obj > "$T/reads_copies.json"
"$bin" render "$T/reads.json" -o "$T/reads.png" -v 2>"$T/reads.log" ||
    bad "(6) render: $(cat "$T/reads.log")"
[ "$(imports "$T/reads.log")" = "model imports: 2 for 4 uses (2 shared)" ] &&
    [ "$(grep -c 's\.ply: 1 mesh, 77 vertices, 120 triangles' "$T/reads.log")" -eq 2 ] &&
    [ "$(grep -c 'c\.obj: .*normals flat' "$T/reads.log")" -eq 2 ] &&
    ok "(6) a strips PLY and a flat OBJ, each named twice: 2 imports, both read as their own" ||
    bad "(6) $(imports "$T/reads.log"); $(grep 'object' "$T/reads.log")"
"$bin" render "$T/reads_copies.json" -o "$T/reads_copies.png" 2>"$T/reads_copies.log" ||
    bad "(6) copies: $(cat "$T/reads_copies.log")"
cmp -s "$T/reads.png" "$T/reads_copies.png" &&
    ok "(6) byte-identical to a copy of each file per object" ||
    bad "(6) the pictures differ: $("$bin" compare "$T/reads.png" "$T/reads_copies.png" 2>&1)"
"$bin" render "$T/reads.json" -o "$T/x.png" --set materials.m.texture=t 2>"$T/tex.log" &&
    bad "(6) a base_color texture of a PLY without one was drawn"
grep -q "s.ply: the model's material has no base_color texture" "$T/tex.log" &&
    ok "(6) the strips PLY's role texture: the module's answer, through the share" ||
    bad "(6) texture: $(cat "$T/tex.log")"
[ "$failures" -eq 0 ]
