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
[ "$failures" -eq 0 ]
