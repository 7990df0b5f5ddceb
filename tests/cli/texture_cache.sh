#!/bin/sh
# texture_cache.sh -- the decoded-texture cache (core/image/texcache.h) from the
# command line: a first render fills a cache folder of its own, a second
# takes every image file from it without loading OpenImageIO, and both give
# the image the cache-off render gives (and the golden-equivalent pixels,
# which the snapshot suite checks, with the run's own cache). A damaged entry is
# ignored and rewritten; SCENE_TEXTURE_CACHE=off writes nothing. Generated
# textures and the generated sky (baked for the camera, and its cube faces)
# are kept too: stored on first use, hit on the second, identical to the
# cache-off render; another camera misses the baked map; a damaged entry,
# or one whose stored build-id is not this build's, is made again.
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The image files' cache is the default folder under XDG_CACHE_HOME, for
# the renders that run with SCENE_TEXTURE_CACHE unset (in_cache): their
# -v lines name the folder, so they check the default too.
cache="$tmp/xdg/scene/textures"
in_cache() { env -u SCENE_TEXTURE_CACHE XDG_CACHE_HOME="$tmp/xdg" "$bin" "$@"; }
identical() { case "$("$bin" compare "$1" "$2" 2>&1)" in identical*) return 0 ;; esac; return 1; }
# The scenes in $tmp/scenes: the generated ones (below) at a fraction of
# their default sizes, written into copies of the scenes (the planet
# 256x128, the sky 64 texels a side, and the water's again with the
# camera moved): what is under test -- the key, the store, the hit, the
# checks -- is the same at any size, and at the defaults these renders
# spent most of this test's time generating (about 1 s a process). Written
# in rather than --set so that the renders of different sizes go into one
# batch (an image of a batch is byte for byte the scene's render alone:
# tests/cli/render_batch.sh); every render of a generated scene below uses
# these same copies, so that its cache entries are the ones checked.
mkdir "$tmp/scenes"
planet=$tmp/scenes/earth_generated.json water=$tmp/scenes/fresnel_water.json
moved=$tmp/scenes/moved.json
sed 's|"generate": "planet"|"generate": "planet", "width": 256, "height": 128|' \
    tests/scenes/earth_generated.json >"$planet"
sed '1s|^{|{ "quality": { "environment_size": 64 },|' tests/scenes/fresnel_water.json >"$water"
# Another camera: its own baked sphere map.
sed 's|"position": \[0, 1.6, 7\]|"position": [1.5, 2.5, 6]|' "$water" >"$moved"
if ! grep -q '"width": 256, "height": 128' "$planet" || ! grep -q '"environment_size": 64' "$water" ||
   ! grep -q '"position": \[1.5, 2.5, 6\]' "$moved"; then
    bad "could not write the copies of the scenes"
fi
# vsection LOG N: the -v lines of a batch's Nth scene (each begins with its
# "quality:" line).
vsection() { awk -v n="$2" '/^scene render: quality: / { k++ } k == n' "$1"; }
# Every cache-off image by one batch (one process instead of six). It is
# also the check of off (below): run with HOME and XDG_CACHE_HOME pointing
# nowhere, it must write nothing anywhere and say so.
mkdir "$tmp/off"
HOME="$tmp/home" XDG_CACHE_HOME= SCENE_TEXTURE_CACHE=off "$bin" render -v -q scenes/earth.json \
    scenes/pool.json "$planet" "$water" "$moved" -o "$tmp/off/" 2>"$tmp/off.log" ||
    bad "the renders with the cache off failed: $(tail -3 "$tmp/off.log")"
for n in earth pool earth_generated fresnel_water moved; do
    mv "$tmp/off/$n.png" "$tmp/$n-off.png" || bad "$n: no render with the cache off"
done
# Cold, then warm: earth and pool by one batch each (the warm one a second
# process, as a later render is), each scene's -v lines its own.
for run in cold warm; do
    mkdir "$tmp/$run"
    in_cache render -v -q scenes/earth.json scenes/pool.json \
        -o "$tmp/$run/" 2>"$tmp/$run.log" || bad "$run render failed: $(tail -3 "$tmp/$run.log")"
    vsection "$tmp/$run.log" 1 >"$tmp/earth-$run.log"
    vsection "$tmp/$run.log" 2 >"$tmp/pool-$run.log"
    for s in earth pool; do mv "$tmp/$run/$s.png" "$tmp/$s-$run.png" || bad "$s: no $run render"; done
    # Unset, the cache is the default folder.
    if [ "$run" = warm ]; then
        :
    elif [ -n "$(ls "$tmp/xdg/scene/textures/" 2>/dev/null)" ]; then
        ok "unset: the cache is \$XDG_CACHE_HOME/scene/textures"
    else
        bad "no entry under \$XDG_CACHE_HOME"
    fi
done
for s in earth pool; do
    if grep -q "^scene render: texture cache: 0 of [1-9][0-9]* image files from $cache$" "$tmp/$s-cold.log" &&
       grep -q "^scene render: texture cache: \([1-9][0-9]*\) of \1 image files from $cache$" "$tmp/$s-warm.log" &&
       grep -q "^scene render: assets: .* (image module not loaded[,)]" "$tmp/$s-warm.log"; then
        ok "$s: the second render takes every image file from the cache, OpenImageIO unloaded"
    else
        bad "$s: cache lines: $(grep 'texture cache\|assets' "$tmp/$s-cold.log" "$tmp/$s-warm.log")"
    fi
    if identical "$tmp/$s-off.png" "$tmp/$s-cold.png" && identical "$tmp/$s-off.png" "$tmp/$s-warm.png"; then
        ok "$s: cold and warm renders identical to the cache-off render"
    else
        bad "$s: the cache changes the image"
    fi
done
# Every entry damaged in its last byte: each fails its check and is rewritten.
for e in "$cache"/*.tex; do
    printf 'X' | dd of="$e" bs=1 seek=$(($(wc -c <"$e") - 1)) conv=notrunc 2>/dev/null
done
in_cache render -v scenes/earth.json -o "$tmp/earth-damaged.png" \
    2>"$tmp/damaged.log" || bad "render over a damaged cache failed"
if grep -q "^scene render: texture cache: 0 of 1 image files" "$tmp/damaged.log" &&
   identical "$tmp/earth-off.png" "$tmp/earth-damaged.png"; then
    ok "a damaged entry is not trusted: decoded again, same image"
else
    bad "damaged entry: $(grep 'texture cache' "$tmp/damaged.log")"
fi
in_cache render -v scenes/earth.json -o "$tmp/earth-again.png" \
    2>"$tmp/again.log"
grep -q "^scene render: texture cache: 1 of 1 image files" "$tmp/again.log" &&
    ok "the damaged entry was rewritten" || bad "not rewritten: $(grep 'texture cache' "$tmp/again.log")"
# Generated images: the planet texture, and the sky baked as the water's
# sphere map for the camera plus its six cube faces (the copies above).
gen="$tmp/gen"
for run in cold warm; do
    mkdir "$tmp/gen-$run"
    SCENE_TEXTURE_CACHE=$gen "$bin" render -v -q "$planet" "$water" -o "$tmp/gen-$run/" \
        2>"$tmp/gen-$run.log" || bad "generated: $run render failed: $(tail -3 "$tmp/gen-$run.log")"
    vsection "$tmp/gen-$run.log" 1 >"$tmp/earth_generated-$run.log"
    vsection "$tmp/gen-$run.log" 2 >"$tmp/fresnel_water-$run.log"
    for n in earth_generated fresnel_water; do
        mv "$tmp/gen-$run/$n.png" "$tmp/$n-$run.png" || bad "$n: no $run render"
    done
done
for n in earth_generated fresnel_water; do
    if grep -q "^scene render: texture cache: 0 of [1-9][0-9]* generated images from $gen$" "$tmp/$n-cold.log" &&
       grep -q "^scene render: texture cache: \([1-9][0-9]*\) of \1 generated images from $gen$" "$tmp/$n-warm.log"; then
        ok "$n: generated images stored on first use, all taken from the cache on the second"
    else
        bad "$n: generated cache lines: $(grep 'texture cache' "$tmp/$n-cold.log" "$tmp/$n-warm.log")"
    fi
    if identical "$tmp/$n-off.png" "$tmp/$n-cold.png" && identical "$tmp/$n-off.png" "$tmp/$n-warm.png"; then
        ok "$n: cold and warm renders identical to the cache-off render"
    else
        bad "$n: the cache changes the generated images"
    fi
done
# fresnel_water: one baked sphere map and six cube faces.
grep -q "^scene render: texture cache: 7 of 7 generated images" "$tmp/fresnel_water-warm.log" ||
    bad "fresnel_water: not the 7 generated images expected: $(grep 'texture cache' "$tmp/fresnel_water-warm.log")"
# Another camera, another frame: the baked sphere map misses, the cube faces
# (in the world's frame) hit.
SCENE_TEXTURE_CACHE=$gen "$bin" render -v "$moved" -o "$tmp/moved.png" 2>"$tmp/moved.log" ||
    bad "moved camera: render failed"
if grep -q "^scene render: texture cache: 6 of 7 generated images from $gen$" "$tmp/moved.log" &&
   identical "$tmp/moved-off.png" "$tmp/moved.png" && ! identical "$tmp/moved.png" "$tmp/fresnel_water-warm.png"; then
    ok "another camera: its own sphere map baked (6 of 7 from the cache), as without the cache"
else
    bad "moved camera: $(grep 'texture cache' "$tmp/moved.log")"
fi
# A damaged generated entry (its last byte) is made again and rewritten.
for e in "$gen"/*planet.gen; do
    printf 'X' | dd of="$e" bs=1 seek=$(($(wc -c <"$e") - 1)) conv=notrunc 2>/dev/null
done
for run in damaged again; do
    SCENE_TEXTURE_CACHE=$gen "$bin" render -v "$planet" -o "$tmp/gen-$run.png" \
        2>"$tmp/gen-$run.log" || bad "generated, $run: render failed"
done
if grep -q "^scene render: texture cache: 0 of 1 generated images" "$tmp/gen-damaged.log" &&
   grep -q "^scene render: texture cache: 1 of 1 generated images" "$tmp/gen-again.log" &&
   identical "$tmp/earth_generated-off.png" "$tmp/gen-damaged.png"; then
    ok "a damaged generated entry is made again, same image, and rewritten"
else
    bad "damaged generated entry: $(grep 'texture cache' "$tmp/gen-damaged.log" "$tmp/gen-again.log")"
fi
# An entry whose stored build-id is another build's: the key follows the
# 64-byte header (its size the int32 at byte 44) and ends with the build-id;
# its last byte changed, the entry is another build's and is not used.
for e in "$gen"/*planet.gen; do
    key_size=$(od -An -t d4 -j 44 -N 4 "$e" | tr -d ' ')
    printf 'Y' | dd of="$e" bs=1 seek=$((64 + key_size - 1)) conv=notrunc 2>/dev/null
done
SCENE_TEXTURE_CACHE=$gen "$bin" render -v "$planet" -o "$tmp/gen-other-build.png" \
    2>"$tmp/gen-other-build.log" || bad "other build-id: render failed"
if grep -q "^scene render: texture cache: 0 of 1 generated images" "$tmp/gen-other-build.log" &&
   identical "$tmp/earth_generated-off.png" "$tmp/gen-other-build.png"; then
    ok "an entry with another build's id is not used: the texture is made again"
else
    bad "other build-id: $(grep 'texture cache' "$tmp/gen-other-build.log")"
fi
# Off (the cache-off batch above): nothing written anywhere, a line says
# so, for every scene.
if [ ! -e "$tmp/home" ] && [ "$(grep -c "^scene render: texture cache: off" "$tmp/off.log")" -eq 5 ]; then
    ok "SCENE_TEXTURE_CACHE=off writes no cache"
else
    bad "off: $(grep 'texture cache' "$tmp/off.log"); $(ls -R "$tmp/home" 2>&1 | head -3)"
fi
[ "$failures" -eq 0 ] && echo "texture_cache: all passed"
exit "$failures"
