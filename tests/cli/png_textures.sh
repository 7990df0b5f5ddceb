#!/bin/sh
# png_textures.sh -- PNG textures through the core's libpng decoder
# (core/image/png_decode.c): a PNG-only scene renders with -v naming libpng for
# its texture and OpenImageIO never loaded; hostile PNGs made here are each
# refused in one line naming the file, exit 1, no output, no libpng text;
# bytes after IEND, a zTXt bomb and an IDAT holding 16 KiB of surplus data
# are read as the image they hold, while 256 KiB of surplus (256 MiB to
# inflate) is refused as a bomb; and a PNG claiming 16384x16384 in a few hundred bytes is
# refused by the memory budget, counted from its header, before any pixel
# is allocated. Needs python3 (the files are written byte by byte). Run
# from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
. "$(dirname "$0")/support/refusals.sh"
# The decoder itself is under test ("read by libpng"): with the run's
# texture cache a second use of good.png would be "read by texture cache".
export SCENE_TEXTURE_CACHE=off
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
if ! command -v python3 >/dev/null 2>&1; then
    echo "png_textures: skipped (no python3 to write the files)"
    exit 0
fi
mkdir -p "$tmp/img" "$tmp/out"
python3 - "$tmp/img" <<'EOF'
import struct, sys, zlib
out = sys.argv[1]
def chunk(kind, data):
    crc = zlib.crc32(kind + data) & 0xffffffff
    return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', crc)
def png(w, h, idat, extra=b'', depth=8):
    ihdr = struct.pack('>IIBBBBB', w, h, depth, 2, 0, 0, 0)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + extra + chunk(b'IDAT', idat)
            + chunk(b'IEND', b''))
w = h = 16
rows = b''.join(b'\x00' + bytes((x * 5 + y * 11) & 255 for x in range(w * 3)) for y in range(h))
good = png(w, h, zlib.compress(rows))
def put(name, data):
    open(out + '/' + name, 'wb').write(data)
put('good.png', good)
broken = bytearray(zlib.compress(rows))
broken[2:10] = b'\xff' * 8
put('badzlib.png', png(w, h, bytes(broken)))
put('shortidat.png', png(w, h, zlib.compress(rows[:len(rows) // 2])))
put('truncated.png', good[:len(good) // 2])
crc = bytearray(good)
crc[60] ^= 0x40
put('badcrc.png', bytes(crc))
put('zerowidth.png', png(0, h, zlib.compress(rows)))
put('depth3.png', png(w, h, zlib.compress(rows), depth=3))
put('wrongsig.png', b'\x89PNH' + good[4:])
put('trailing.png', good + b'garbage' * 1000)
# N zero bytes as a zlib stream, without compressing N bytes (256 MiB at
# level 9 took most of this script's 2 s of CPU): a MiB of zeros compressed
# and ended by a full flush, which leaves the next block byte-aligned and
# free of references to anything before it, so the block that a second MiB
# gives is the same for every later MiB and is repeated; then an empty
# final block (fixed codes) and the Adler-32 of N zeros (a = 1, b = N mod
# 65521). About as long as zlib.compress(bytes(N), 9) (within 2 %), and
# inflating to the same N zeros: checked here on 2 MiB, which exercises
# each piece (first, repeated, end).
def zeros_z(n, unit=1 << 20):
    c = zlib.compressobj(9)
    z = bytes(unit)
    first = c.compress(z) + c.flush(zlib.Z_FULL_FLUSH)
    again = c.compress(z) + c.flush(zlib.Z_FULL_FLUSH)
    assert n % unit == 0 and n >= 2 * unit
    return (first + again * (n // unit - 1)
            + b'\x03\x00' + ((n % 65521) << 16 | 1).to_bytes(4, 'big'))
assert zlib.decompress(zeros_z(2 << 20)) == bytes(2 << 20)
put('ztxtbomb.png', png(w, h, zlib.compress(rows),
                        extra=chunk(b'zTXt', b'bomb\x00\x00' + zeros_z(64 << 20))))
put('idatbomb.png', png(1, 1, zeros_z(16 << 20)))
put('idatbomb_big.png', png(1, 1, zeros_z(256 << 20)))
put('big.png', png(16384, 16384, zlib.compress(rows)))
EOF
[ -s "$tmp/img/big.png" ] || { echo "png_textures: python3 wrote nothing"; exit 1; }

scene_with() { # image -> a scene whose sphere is textured with it
    sed "s|\"diffuse\": \[1, 0, 0\]|\"diffuse\": [1, 0, 0], \"texture\": \"t\"|;
         s|\"materials\"|\"textures\": { \"t\": \"img/$1\" },\n  \"materials\"|" \
        tests/bad_input/base.json > "$tmp/scene_$1.json"
}
lines() { wc -l < "$tmp/err" | tr -d ' '; }

# The readable ones in one batch (`scene render a.json b.json ... -o DIR/`:
# each scene read and drawn as a render of its own would be, its -v lines
# a block of their own that starts with its "quality:" line): a picture
# for each, its own block naming libpng for its file and the image module
# not loaded, and no libpng text or warning anywhere.
goods="good.png trailing.png ztxtbomb.png idatbomb.png"
mkdir "$tmp/good" || exit 1
scenes=""
for good in $goods; do
    scene_with "$good"
    scenes="$scenes $tmp/scene_$good.json"
done
# shellcheck disable=SC2086 # one word a scene (mktemp's folder has no blanks)
"$bin" render -v $scenes -o "$tmp/good/" >/dev/null 2>"$tmp/batch.err"
rc=$?
# Each scene's block into $tmp/err.N, in the shell.
n=0
while IFS= read -r line; do
    case $line in "scene render: quality: "*) n=$((n + 1)); : >"$tmp/err.$n" ;; esac
    [ "$n" -gt 0 ] && printf '%s\n' "$line" >>"$tmp/err.$n"
done <"$tmp/batch.err"
n=0
for good in $goods; do
    n=$((n + 1))
    # -v writes its lines to stderr: none of them may be libpng's.
    if [ "$rc" -eq 0 ] && [ -s "$tmp/good/scene_$good.png" ] && [ -f "$tmp/err.$n" ] &&
       ! grep -qi "^libpng\|warning" "$tmp/batch.err" &&
       grep -q "image file .*img/$good: read by libpng" "$tmp/err.$n" &&
       grep -q "image module not loaded" "$tmp/err.$n"; then
        ok "$good is a texture, read by libpng, OpenImageIO not loaded"
    else
        bad "$good (batch exit $rc): $(cat "$tmp/err.$n" 2>/dev/null || cat "$tmp/batch.err")"
    fi
done

# The damaged ones in one batch too: each scene's message is its own line
# naming its file (a batch reports a bad scene and goes on), then the
# batch's count. Each must have exactly one line, naming the image, no
# libpng text, and no picture. When the batch does not add up (its exit,
# its count, its number of lines), each is rendered alone, for its own
# exit and lines.
damaged_all="badzlib.png shortidat.png truncated.png badcrc.png zerowidth.png depth3.png
             wrongsig.png idatbomb_big.png"
for damaged in $damaged_all; do scene_with "$damaged"; done
# shellcheck disable=SC2086 # the names, split on purpose
refusals_render "the damaged PNGs" $damaged_all
for damaged in $damaged_all; do
    refusal_of "$damaged"
    if [ $rc -eq 1 ] && [ "$(lines)" -eq 1 ] && [ ! -e "$out" ] &&
       grep -q "img/$damaged: " "$tmp/err" && ! grep -qi "libpng" "$tmp/err"; then
        ok "$damaged: exit 1, one line: $(sed 's|.*textures.t: ||' "$tmp/err")"
    else
        bad "$damaged: exit $rc, $(lines) line(s), output $( [ -e "$out" ] && echo written || echo none): $(cat "$tmp/err")"
    fi
done
if [ "$refusals_alone" -eq 0 ] && grep -qi "libpng" "$tmp/batch.err"; then
    bad "libpng text in the damaged PNGs' batch: $(cat "$tmp/batch.err")"
fi
[ -z "$(ls "$tmp/out")" ] || bad "files written for damaged PNGs: $(ls "$tmp/out")"

# 16384 x 16384 RGBA: 1 GiB decoded, 2.67 GiB as budget.c counts a texture
# file (the image, its CPU levels, the GL copy with its chain), from the
# IHDR alone; under 1G it is refused before the decode starts. Under
# `ulimit -v` of 2 GiB an allocation of the image would fail instead, with
# another message. AddressSanitizer (make test SANITIZE=1) reserves
# terabytes of address space for its shadow memory and cannot start under
# any `ulimit -v`, so there the budget check runs without the safety net.
scene_with big.png
if ldd "$bin" 2>/dev/null | grep -q 'libasan'; then
    vlimit=unlimited
else
    vlimit=2097152
fi
(ulimit -v "$vlimit" 2>/dev/null
 "$bin" render "$tmp/scene_big.png.json" --memory-limit 1G -o "$tmp/out/big.png") >/dev/null 2>"$tmp/err"
rc=$?
if [ $rc -ne 0 ] && [ "$(lines)" -eq 1 ] && grep -q "textures 2.67 GiB" "$tmp/err" &&
   grep -q "over the budget of 1.00 GiB" "$tmp/err" && [ ! -e "$tmp/out/big.png" ]; then
    ok "16384x16384 PNG refused by the budget from its header: $(cut -c 1-150 "$tmp/err")"
else
    bad "16384x16384 PNG under --memory-limit 1G: exit $rc: $(cat "$tmp/err")"
fi

if [ "$failures" -ne 0 ]; then
    echo "png_textures: $failures check(s) failed"
    exit 1
fi
echo "png_textures: all checks passed"
