#!/bin/sh
# texture_cache.sh -- the decoded-texture cache (core/texcache.h) from the
# command line: a first render fills a cache folder of its own, a second
# takes every image file from it without loading OpenImageIO, and both give
# the image the cache-off render gives (and the golden-equivalent pixels,
# which the snapshot suite checks with the cache off). A damaged entry is
# ignored and rewritten; SCENE_TEXTURE_CACHE=off writes nothing.
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cache="$tmp/cache"
identical() { case "$("$bin" compare "$1" "$2" 2>&1)" in identical*) return 0 ;; esac; return 1; }
for s in earth pool; do
    SCENE_TEXTURE_CACHE=off "$bin" render scenes/$s.json -o "$tmp/$s-off.png" ||
        bad "$s: render with the cache off failed"
    SCENE_TEXTURE_CACHE=$cache "$bin" render -v scenes/$s.json -o "$tmp/$s-cold.png" \
        2>"$tmp/$s-cold.log" || bad "$s: cold render failed: $(tail -3 "$tmp/$s-cold.log")"
    SCENE_TEXTURE_CACHE=$cache "$bin" render -v scenes/$s.json -o "$tmp/$s-warm.png" \
        2>"$tmp/$s-warm.log" || bad "$s: warm render failed: $(tail -3 "$tmp/$s-warm.log")"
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
SCENE_TEXTURE_CACHE=$cache "$bin" render -v scenes/earth.json -o "$tmp/earth-damaged.png" \
    2>"$tmp/damaged.log" || bad "render over a damaged cache failed"
if grep -q "^scene render: texture cache: 0 of 1 image files" "$tmp/damaged.log" &&
   identical "$tmp/earth-off.png" "$tmp/earth-damaged.png"; then
    ok "a damaged entry is not trusted: decoded again, same image"
else
    bad "damaged entry: $(grep 'texture cache' "$tmp/damaged.log")"
fi
SCENE_TEXTURE_CACHE=$cache "$bin" render -v scenes/earth.json -o "$tmp/earth-again.png" \
    2>"$tmp/again.log"
grep -q "^scene render: texture cache: 1 of 1 image files" "$tmp/again.log" &&
    ok "the damaged entry was rewritten" || bad "not rewritten: $(grep 'texture cache' "$tmp/again.log")"
# Off: nothing written anywhere, a line says so.
HOME="$tmp/home" XDG_CACHE_HOME= SCENE_TEXTURE_CACHE=off "$bin" render -v scenes/earth.json \
    -o "$tmp/earth-off2.png" 2>"$tmp/off.log"
if [ ! -e "$tmp/home" ] && grep -q "^scene render: texture cache: off" "$tmp/off.log"; then
    ok "SCENE_TEXTURE_CACHE=off writes no cache"
else
    bad "off: $(grep 'texture cache' "$tmp/off.log"); $(ls -R "$tmp/home" 2>&1 | head -3)"
fi
# Unset: the default folder under XDG_CACHE_HOME.
mkdir "$tmp/xdg"
env -u SCENE_TEXTURE_CACHE XDG_CACHE_HOME="$tmp/xdg" "$bin" render scenes/earth.json \
    -o "$tmp/earth-xdg.png" && [ -n "$(ls "$tmp/xdg/scene/textures/" 2>/dev/null)" ] &&
    ok "unset: the cache is \$XDG_CACHE_HOME/scene/textures" || bad "no entry under \$XDG_CACHE_HOME"
[ "$failures" -eq 0 ] && echo "texture_cache: all passed"
exit "$failures"
