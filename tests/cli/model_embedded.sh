#!/bin/sh
# model_embedded.sh -- textures a model file embeds (issue 24 item 2): a
# .glb's bufferView images and a .gltf's data: URIs (glTF 2.0 §3.9.2: an
# image is a uri, or a bufferView with a mimeType; §2.8: a uri may be a
# data: URI), named by role, decoded in memory by the project's own PNG
# path (image.c's checks, png_decode.c), with the texture cache and the
# memory budget of files. Models written by tools/modelgen.c (textured-gltf
# and textured-glb: one quad placed by nodes "left", "middle", "right", its
# base colour an 8x8 four-quadrant PNG with a diagonal, its normal map a
# tilted normal).
#
# The identity held to is glTF's own: an image is the same image whether it
# is a file, a bufferView or a data: URI, so the scene drawn from each must
# be byte-identical to the one drawn from .gltf + PNG files:
# (1) .glb, images in its BIN chunk      == .gltf + files
# (2) .gltf, images as data: URIs         == .gltf + files
# (3) .glb naming the same PNG files      == .gltf + files
# (4) with the texture cache on: the embedded image's entry is the file's
#     (keyed by the bytes): a render of the .glb after one of the .gltf
#     takes its textures from the cache.
# (5) hostile embedded images, one line each, exit 1: a PNG cut in its
#     IDAT, a KTX2 image (refused by name), a PNG whose header claims
#     1000000x1000000 (over the memory budget before anything is decoded;
#     with the budget lifted, over the side limit).
# Measured: (1)-(3) byte-identical. Broken on purpose (the module giving
# the next embedded image for "*N", so the base colour role gets the
# normal map): (1) and (2) fail at 24.2 dB, (3) passes (files), and (4)-(5)
# fail too.
. "$(dirname "$0")/prelude.sh"
gen=$build/bin/modelgen
[ -x "$gen" ] || { echo "model_embedded: no $gen (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/model_embedded.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
{ "$gen" textured-gltf "$T/files.gltf" files && "$gen" textured-gltf "$T/data.gltf" data &&
  "$gen" textured-glb "$T/embedded.glb" embedded && "$gen" textured-glb "$T/glbfiles.glb" files &&
  "$gen" textured-glb "$T/truncated.glb" truncated && "$gen" textured-glb "$T/ktx2.glb" ktx2 &&
  "$gen" textured-glb "$T/bomb.glb" bomb; } || { echo "model_embedded: modelgen failed"; exit 1; }
cp "$T/files-base.png" "$T/glbfiles-base.png" && cp "$T/files-normal.png" "$T/glbfiles-normal.png"

scene() { # MODEL > json
    cat <<JSON
{
  "camera": { "position": [0, 0, 9], "look_at": [0, 0, 0] },
  "image": { "width": 96, "height": 48 },
  "lights": [ { "position": [0, 0, 5] } ],
  "textures": {
    "base": { "model": "$1", "role": "base_color", "filter": "nearest" },
    "bump": { "model": "$1", "node": "right", "role": "normal" }
  },
  "materials": {
    "a": { "diffuse": [1, 1, 1], "texture": "base" },
    "c": { "effect": { "name": "bump", "normal_map": "bump" }, "texture": "base" }
  },
  "objects": [
    { "type": "mesh", "file": "$1", "node": "left", "material": "a" },
    { "type": "mesh", "file": "$1", "node": "right", "material": "c" }
  ]
}
JSON
}
for m in files.gltf data.gltf embedded.glb glbfiles.glb truncated.glb ktx2.glb bomb.glb; do
    scene "$m" > "$T/${m%.*}.json"
done
render() { # NAME [options]: NAME.json to NAME.png, cache off
    n=$1
    shift
    SCENE_TEXTURE_CACHE=off "$bin" render "$T/$n.json" -o "$T/$n.png" "$@" 2>"$T/$n.log"
}
render files || bad "files: $(cat "$T/files.log")"
for n in embedded data glbfiles; do
    if ! render "$n"; then
        bad "$n: $(cat "$T/$n.log")"
    elif cmp -s "$T/files.png" "$T/$n.png"; then
        ok "$n: byte-identical to the .gltf with PNG files"
    else
        bad "$n: differs from the .gltf with PNG files: $("$bin" compare "$T/files.png" "$T/$n.png" 2>&1)"
    fi
done

cache=$T/cache
SCENE_TEXTURE_CACHE=$cache "$bin" render "$T/files.json" -o "$T/c1.png" -v 2>"$T/c1.log" &&
    SCENE_TEXTURE_CACHE=$cache "$bin" render "$T/embedded.json" -o "$T/c2.png" -v 2>"$T/c2.log" ||
    bad "cache renders: $(cat "$T/c1.log" "$T/c2.log")"
grep -q "texture cache: 2 of 2 image files from" "$T/c2.log" && cmp -s "$T/c2.png" "$T/files.png" &&
    ok "(4) the embedded images are the files' cache entries" ||
    bad "(4) $(grep 'texture cache' "$T/c2.log")"

refused() { # NAME EXPECTED-TAIL [options]
    n=$1 want=$2
    shift 2
    render "$n" "$@"
    rc=$?
    lines=$(wc -l <"$T/$n.log")
    if [ "$rc" -eq 1 ] && [ "$lines" -eq 1 ] && grep -qF -- "$want" "$T/$n.log"; then
        ok "(5) $n: refused in one line"
    else
        bad "(5) $n: exit $rc, $lines lines: $(cat "$T/$n.log")"
    fi
}
refused truncated "textures.base: $T/truncated.glb: embedded image *0: truncated PNG (the file ends inside chunk IDAT)"
refused ktx2 "textures.base: $T/ktx2.glb: embedded image *0: a KTX2 image (KHR_texture_basisu), which is not supported: only PNG and JPEG"
refused bomb "TiB of memory (meshes"
refused bomb "textures.base: $T/bomb.glb: embedded image *0: 1000000x1000000 exceeds the 16384 limit" --memory-limit 100000G

# (6) An embedded JPEG (glTF 2.0 §3.9.2's other image type), decoded in
# memory by the image module (OpenImageIO's in-memory reader): a JPEG our
# own writer makes, as a data: URI, against the same JPEG as a file of its
# own: byte-identical, -v naming the decoder; cut short, one line naming
# the embedded image (and never the made-up name the reader is given).
cat > "$T/jpeg_source.json" <<JSON
{ "camera": { "position": [0, 0, 3], "look_at": [0, 0, 0] }, "image": { "width": 16, "height": 16 },
  "ambient": [1, 1, 1], "textures": { "t": { "generate": "uvgrid", "width": 64, "height": 64 } },
  "materials": { "m": { "ambient": [1, 1, 1], "diffuse": [0, 0, 0], "texture": "t" } },
  "objects": [ { "type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0],
                 "material": "m" } ] }
JSON
SCENE_TEXTURE_CACHE=off "$bin" render "$T/jpeg_source.json" -o "$T/base.jpg" 2>"$T/jpeg.log" ||
    bad "(6) writing the JPEG: $(cat "$T/jpeg.log")"
head -c 400 "$T/base.jpg" > "$T/cut.jpg"
sed 's/"uri":"files-base.png"/"uri":"base.jpg"/' "$T/files.gltf" > "$T/jpegfile.gltf"
for j in base cut; do
    b64=$(base64 -w0 "$T/$j.jpg")
    # The first image (the base colour) as a JPEG data: URI; base64 has no '|'.
    sed "0,/data:image\/png;base64,[^\"]*/s||data:image/jpeg;base64,$b64|" "$T/data.gltf" \
        > "$T/jpeg$j.gltf"
done
grep -q "image/jpeg" "$T/jpegbase.gltf" && grep -q '"uri":"base.jpg"' "$T/jpegfile.gltf" ||
    bad "(6) the JPEG was not put into the glTF files"
for m in jpegfile.gltf jpegbase.gltf jpegcut.gltf; do scene "$m" > "$T/${m%.*}.json"; done
render jpegfile || bad "(6) jpegfile: $(cat "$T/jpegfile.log")"
if ! render jpegbase -v; then
    bad "(6) jpegbase: $(cat "$T/jpegbase.log")"
elif ! cmp -s "$T/jpegfile.png" "$T/jpegbase.png"; then
    bad "(6) the embedded JPEG differs from the file: $("$bin" compare "$T/jpegfile.png" "$T/jpegbase.png" 2>&1)"
elif ! grep -q "jpegbase.gltf: embedded image \*0: read by OpenImageIO" "$T/jpegbase.log"; then
    bad "(6) -v does not name OpenImageIO for the embedded JPEG: $(grep 'read by' "$T/jpegbase.log")"
else
    ok "(6) an embedded JPEG (data: URI) is byte-identical to the same JPEG as a file, read by OpenImageIO"
fi
refused jpegcut "textures.base: $T/jpegcut.gltf: embedded image *0: cannot open: JPEG error: Premature end of JPEG file"
grep -q "embedded\.jpg" "$T/jpegcut.log" && bad "(6) the reader's made-up file name leaked: $(cat "$T/jpegcut.log")"
[ "$failures" -eq 0 ]
