#!/bin/sh
# texture_cache_bound.sh -- the texture cache's size bound
# (core/image/texcache_evict.h) from the command line: two loops of `scene render`
# sharing one cache folder with a tiny SCENE_TEXTURE_CACHE_MAX, each
# storing, hitting and evicting while the other does, give the very images
# the cache-off renders give and leave the folder within its bound; an
# image over a quarter of the bound is not kept (one -v line says so); an
# old entry nobody uses is evicted by the next write; a limit that cannot
# be read leaves the cache unused, with a note.
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
identical() { case "$("$bin" compare "$1" "$2" 2>&1)" in identical*) return 0 ;; esac; return 1; }
# The planet generated at sizes whose entries (124 bytes of header and key,
# the pixels, the levels where the sides halve evenly) are 0.4 to 1.9 KB:
# ten of them, 10.9 KB in all, against a bound of 8 KB (a quarter: 2 KB).
sizes="12x6 14x7 16x8 18x9 20x10 22x11 24x12 26x13 28x14 30x15"
render_size() { # SIZE OUT [ENV...]: the generated planet at SIZE, 64x48 pixels
    size=$1 out=$2
    shift 2
    env "$@" "$bin" render tests/scenes/earth_generated.json --size 64x48 \
        --set "textures.earth.width=${size%x*}" --set "textures.earth.height=${size#*x}" -o "$out"
}
# A sphere with one image file, the build's 512x512 checker (an entry of
# 1.4 MB with its levels), for the cases of one image file below: what they
# check (an entry over a quarter of the bound; a bound that cannot be read)
# does not depend on the image's size, and the earth's 2048x1024 planet
# (an 11 MB entry, 16M as the bound) cost some 0.1 s of CPU a render more.
[ -f "$root/scenes/textures/checker.png" ] || bad "no scenes/textures/checker.png (run make)"
printf '{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},\n "lights": [{"position": [2, 2, 2]}],\n "textures": {"t": "%s"},\n "materials": {"m": {"effect": "phong", "texture": "t"}},\n "objects": [{"type": "sphere", "material": "m", "center": [0, 0, 0], "radius": 1}]}\n' \
    "$root/scenes/textures/checker.png" >"$tmp/checker.json"
# The cache-off images, and the checker's, by one batch: one process
# instead of eleven, each size a copy of the scene with the planet's size
# written in (what the --set of render_size says); an image of the batch
# is byte for byte the scene's render alone (tests/cli/render_batch.sh),
# and the generated planets, each of its own size, share nothing.
mkdir "$tmp/off"
off_scenes=
for s in $sizes; do
    sed "s|\"generate\": \"planet\"|\"generate\": \"planet\", \"width\": ${s%x*}, \"height\": ${s#*x}|" \
        tests/scenes/earth_generated.json >"$tmp/off/off-$s.json"
    off_scenes="$off_scenes $tmp/off/off-$s.json"
done
grep -q '"width": 12, "height": 6' "$tmp/off/off-12x6.json" || bad "could not write the planet's size in"
# shellcheck disable=SC2086 # the list is split on purpose (no blank in $tmp)
SCENE_TEXTURE_CACHE=off "$bin" render $off_scenes "$tmp/checker.json" --size 64x48 -q -o "$tmp/off/" ||
    bad "the renders with the cache off failed"
for s in $sizes; do
    mv "$tmp/off/off-$s.png" "$tmp/off-$s.png" || bad "$s: no render with the cache off"
done
mv "$tmp/off/checker.png" "$tmp/checker-off.png" || bad "checker: no render with the cache off"
cache="$tmp/shared"
bound=8K
# LOOP ORDER: renders every size in that order, each compared with its
# cache-off render; prints one line per wrong or failed render.
loop() {
    for s in $2; do
        render_size "$s" "$tmp/$1-$s.png" SCENE_TEXTURE_CACHE="$cache" SCENE_TEXTURE_CACHE_MAX=$bound \
            2>>"$tmp/$1.log" || { echo "$1 $s: render failed"; continue; }
        identical "$tmp/off-$s.png" "$tmp/$1-$s.png" || echo "$1 $s: not the cache-off image"
    done >"$tmp/$1.out"
}
reversed=$(for s in $sizes; do echo "$s"; done | sort -t x -k1,1nr | tr '\n' ' ')
# In opposite orders: past the middle each loop meets what the other
# stored (a hit) or evicted (a miss).
loop a "$sizes" &
pid_a=$!
loop b "$reversed" &
pid_b=$!
wait "$pid_a"
wait "$pid_b"
if [ ! -s "$tmp/a.out" ] && [ ! -s "$tmp/b.out" ]; then
    ok "two render loops sharing a cache of $bound: all 20 renders are the cache-off images"
else
    bad "two render loops: $(cat "$tmp/a.out" "$tmp/b.out" | head -5) $(tail -3 "$tmp/a.log" "$tmp/b.log")"
fi
# What is left: within the bound, and no write left half-done.
total=0 count=0
for e in "$cache"/*.gen; do
    [ -f "$e" ] || continue
    total=$((total + $(wc -c <"$e"))) count=$((count + 1))
done
temps=$(find "$cache" -name '.*.tmp-*' | wc -l)
if [ "$total" -le 8192 ] && [ "$count" -ge 1 ] && [ "$count" -lt 10 ] && [ "$temps" -eq 0 ]; then
    ok "afterwards the cache holds $count of the 10 images, $total bytes of 8192, no temporaries"
else
    bad "after the two loops: $count entries, $total bytes (bound 8192), $temps temporaries"
fi
# An image over a quarter of the bound: rendered, not kept, said under -v.
big="$tmp/big"
SCENE_TEXTURE_CACHE=$big SCENE_TEXTURE_CACHE_MAX=4M "$bin" render -v "$tmp/checker.json" --size 64x48 \
    -o "$tmp/checker-big.png" 2>"$tmp/big.log" || bad "checker with a 4M bound: render failed"
if grep -q "^scene render: texture cache: 1 images not kept: larger than 1.00 MiB, a quarter of SCENE_TEXTURE_CACHE_MAX$" "$tmp/big.log" &&
   [ -z "$(ls "$big" 2>/dev/null)" ] && identical "$tmp/checker-off.png" "$tmp/checker-big.png"; then
    ok "a 1.4 MB entry is not kept under a 4M bound (1 MiB an entry), the render unchanged"
else
    bad "too large: $(grep 'texture cache' "$tmp/big.log"); $(ls "$big" 2>&1)"
fi
# An entry left by an older build (what filled 3.1 GB before the bound),
# unused for a day: the next write takes the folder back within the bound.
old="$tmp/old"
mkdir -m 700 "$old"
head -c 3000000 /dev/zero >"$old/0000000000000000-3000000.tex"
touch -d '1 day ago' "$old/0000000000000000-3000000.tex"
render_size 16x8 "$tmp/after-old.png" SCENE_TEXTURE_CACHE="$old" SCENE_TEXTURE_CACHE_MAX=2M ||
    bad "render over an old entry failed"
if [ ! -e "$old/0000000000000000-3000000.tex" ] && [ -n "$(ls "$old"/*.gen 2>/dev/null)" ]; then
    ok "an old unused entry over the bound is evicted by the next write"
else
    bad "old entry: $(ls -l "$old")"
fi
# A bound that cannot be read: the cache is not used, with one line.
SCENE_TEXTURE_CACHE="$tmp/unread" SCENE_TEXTURE_CACHE_MAX=lots "$bin" render -v "$tmp/checker.json" --size 64x48 \
    -o "$tmp/checker-lots.png" 2>"$tmp/lots.log" || bad "render with a bad bound failed"
if grep -q "^scene render: texture cache: not used: SCENE_TEXTURE_CACHE_MAX=lots: expected a size such as 512M or 2G$" "$tmp/lots.log" &&
   [ ! -e "$tmp/unread" ] && identical "$tmp/checker-off.png" "$tmp/checker-lots.png"; then
    ok "SCENE_TEXTURE_CACHE_MAX=lots: the cache not used, one note"
else
    bad "bad bound: $(grep 'texture cache' "$tmp/lots.log")"
fi
[ "$failures" -eq 0 ] && echo "texture_cache_bound: all passed"
exit "$failures"
