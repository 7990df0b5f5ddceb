#!/bin/sh
# decoder_errors.sh -- damaged images, made here, refused in one line by a
# texture (render, exit 1) and by `scene compare` (exit 2, "unreadable"),
# with nothing written: a PNG whose CRCs are right over broken zlib data,
# a PNG whose IDAT holds half the image, an uncompressed TIFF cut inside
# its strip, and JPEG, OpenEXR and Radiance HDR files cut at two thirds.
# The undamaged originals are read (the checks are not refusing all).
# Needs python3 (the PNG and TIFF are written byte by byte). Run from the
# repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
. "$(dirname "$0")/support/refusals.sh"
# The decoders are under test, originals included: every read decodes, none
# is taken from the run's texture cache.
export SCENE_TEXTURE_CACHE=off
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
if ! command -v python3 >/dev/null 2>&1; then
    echo "decoder_errors: skipped (no python3 to write the damaged files)"
    exit 0
fi
mkdir -p "$tmp/img" "$tmp/out"

python3 - "$tmp/img" <<'EOF'
import struct, sys, zlib
out = sys.argv[1]
def chunk(kind, data):
    crc = zlib.crc32(kind + data) & 0xffffffff
    return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', crc)
def png(w, h, idat):
    ihdr = struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + chunk(b'IDAT', idat)
            + chunk(b'IEND', b''))
w = h = 16
rows = b''.join(b'\x00' + bytes((x * 5 + y * 11) & 255 for x in range(w * 3)) for y in range(h))
good = zlib.compress(rows)
broken = bytearray(good)
broken[2:10] = b'\xff' * 8          # the deflate block header and its data
open(out + '/good.png', 'wb').write(png(w, h, good))
open(out + '/badzlib.png', 'wb').write(png(w, h, bytes(broken)))
open(out + '/shortidat.png', 'wb').write(png(w, h, zlib.compress(rows[:len(rows) // 2])))
# A baseline TIFF: 8-bit RGB, no compression, one strip right after the IFD.
pixels = bytes((i * 7) & 255 for i in range(w * h * 3))
tags = [(256, 3, w), (257, 3, h), (258, 3, 8), (259, 3, 1), (262, 3, 2), (273, 4, None),
        (277, 3, 3), (278, 3, h), (279, 4, len(pixels))]
strip = 8 + 2 + 12 * len(tags) + 4
ifd = struct.pack('<H', len(tags))
for tag, kind, value in tags:
    value = strip if value is None else value
    packed = struct.pack('<HH', value, 0) if kind == 3 else struct.pack('<I', value)
    ifd += struct.pack('<HHI', tag, kind, 1) + packed
tiff = b'II*\x00' + struct.pack('<I', 8) + ifd + struct.pack('<I', 0) + pixels
open(out + '/good.tif', 'wb').write(tiff)
open(out + '/truncated.tif', 'wb').write(tiff[:strip + len(pixels) // 3])
EOF
[ -s "$tmp/img/truncated.tif" ] || { echo "decoder_errors: python3 wrote nothing"; exit 1; }

# JPEG, OpenEXR, HDR: a small render written in each format by one render
# (`--format jpg,exr,hdr` writes every format from the one picture: a
# process that loads OpenImageIO costs about 0.4 s of CPU), then cut.
mkdir "$tmp/src" || exit 1
"$bin" render tests/bad_input/base.json --size 64x48 --format jpg,exr,hdr -o "$tmp/src/" \
    2>"$tmp/err" || { echo "decoder_errors: cannot render the source images: $(cat "$tmp/err")"; exit 1; }
for ext in jpg exr hdr; do
    mv "$tmp/src/base.$ext" "$tmp/img/good.$ext" ||
        { echo "decoder_errors: no .$ext written: $(cat "$tmp/err")"; exit 1; }
    size=$(wc -c < "$tmp/img/good.$ext")
    head -c $((size * 2 / 3)) "$tmp/img/good.$ext" > "$tmp/img/truncated.$ext"
done

scene_with() { # image -> a scene whose sphere is textured with it
    sed "s|\"diffuse\": \[1, 0, 0\]|\"diffuse\": [1, 0, 0], \"texture\": \"t\"|;
         s|\"materials\"|\"textures\": { \"t\": \"img/$1\" },\n  \"materials\"|" \
        tests/bad_input/base.json > "$tmp/scene_$1.json"
}
lines() { wc -l < "$tmp/err" | tr -d ' '; }

# The undamaged ones in one batch (`scene render a.json b.json ... -o
# DIR/`: one process loads the image module once, and each scene is read
# and drawn as a render of its own would be); silent, a picture for each.
mkdir "$tmp/good" || exit 1
goods=""
for good in good.png good.tif good.jpg good.exr good.hdr; do
    scene_with "$good"
    goods="$goods $tmp/scene_$good.json"
done
# shellcheck disable=SC2086 # one word a scene (mktemp's folder has no blanks)
"$bin" render $goods -q -o "$tmp/good/" 2>"$tmp/err"
rc=$?
for good in good.png good.tif good.jpg good.exr good.hdr; do
    if [ "$rc" -eq 0 ] && [ -s "$tmp/good/scene_$good.png" ] && [ "$(lines)" -eq 0 ]; then
        ok "the undamaged $good is a texture"
    else
        bad "the undamaged $good is refused (exit $rc): $(cat "$tmp/err")"
    fi
done

# The damaged ones as textures in one batch too: each scene's message is its
# own line naming its file (a batch reports a bad scene and goes on), then
# the batch's count. Each must have exactly one line, naming the image, no
# libpng text, and no picture. When the batch does not add up (its exit,
# its count, its number of lines), each is rendered alone, for its own exit
# and lines.
damaged_all="badzlib.png shortidat.png truncated.tif truncated.jpg truncated.exr truncated.hdr"
for damaged in $damaged_all; do scene_with "$damaged"; done
# shellcheck disable=SC2086 # the names, split on purpose
refusals_render "the damaged textures" $damaged_all
for damaged in $damaged_all; do
    refusal_of "$damaged"
    if [ $rc -eq 1 ] && [ "$(lines)" -eq 1 ] && [ ! -e "$out" ] &&
       grep -q "img/$damaged: " "$tmp/err" && ! grep -q "^libpng" "$tmp/err"; then
        ok "texture $damaged: exit 1, one line, no output: $(cut -c 1-160 "$tmp/err")"
    else
        bad "texture $damaged: exit $rc, $(lines) line(s), output $( [ -e "$out" ] && echo written || echo none): $(cat "$tmp/err")"
    fi
done
for damaged in $damaged_all; do
    good=good.${damaged##*.}
    "$bin" compare "$tmp/img/$good" "$tmp/img/$damaged" >"$tmp/stdout" 2>"$tmp/err"
    rc=$?
    if [ $rc -eq 2 ] && [ "$(lines)" -eq 1 ] && [ ! -s "$tmp/stdout" ] &&
       grep -q "$damaged: " "$tmp/err"; then
        ok "compare $good $damaged: exit 2 (unreadable), one line"
    else
        bad "compare $good $damaged: exit $rc, $(lines) line(s): $(cat "$tmp/err") $(cat "$tmp/stdout")"
    fi
done
if [ -n "$(ls "$tmp/out" | grep -v '^good')" ]; then
    bad "files written for damaged inputs: $(ls "$tmp/out")"
fi

if [ "$failures" -ne 0 ]; then
    echo "decoder_errors: $failures check(s) failed"
    exit 1
fi
echo "decoder_errors: all checks passed"
