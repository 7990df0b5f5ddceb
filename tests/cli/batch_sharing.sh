#!/bin/sh
# batch_sharing.sh -- a batch's scenes share the image files they have in
# common (core/texshare.c): -v says how many of each scene's files an
# earlier scene had decoded, one file under two spellings is one, and sharing changes no pixel: every scene of scenes/ and
# tests/scenes/ rendered in one batch is byte-identical to its render alone,
# with sharing and with --no-share.
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "batch_sharing: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/batch_sharing.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
size=64x48

# pool, pool_sky and pool_cubemap name the same tiles and swirl.
mkdir "$T/v"
"$bin" render scenes/pool.json scenes/pool_sky.json scenes/pool_cubemap.json --size $size -q -v \
    -o "$T/v/" 2>"$T/v.log"
grep "textures: " "$T/v.log" >"$T/shared"
first=$(sed -n 1p "$T/shared") second=$(sed -n 2p "$T/shared")
[ "$(wc -l <"$T/shared")" -eq 3 ] &&
    [ "$first" = "scene render: textures: 0 of 4 image files and 0 of 0 generated shared with earlier scenes" ] &&
    [ "$second" = "scene render: textures: 4 of 4 image files and 0 of 0 generated shared with earlier scenes" ] &&
    ok "-v: the first scene shares none, the second all 4 of its files" ||
    bad "sharing lines: $(cat "$T/shared")"
"$bin" render scenes/pool.json scenes/pool_sky.json --size $size -q -v --no-share -o "$T/v/" \
    2>"$T/none.log"
! grep -q "textures: " "$T/none.log" && ok "--no-share: nothing shared, nothing said" ||
    bad "--no-share: $(grep "textures: " "$T/none.log")"

# Generated textures by generator and size: the two bump planes make the
# same bumps.
mkdir "$T/g"
"$bin" render tests/scenes/bump_plane_bumps.json tests/scenes/bump_plane_mirrored.json --size $size \
    -q -v -o "$T/g/" 2>"$T/g.log"
[ "$(grep "textures: " "$T/g.log" | sed -n 2p)" = "scene render: textures: 0 of 0 image files and 1 of 1 generated shared with earlier scenes" ] &&
    ok "a generated texture: made once, shared with the next scene" || bad "generated: $(grep "textures: " "$T/g.log")"

# Two scenes naming one file (by different spellings of its folder): the
# second is handed the first's pixels. (A file rewritten between two scenes
# is read anew: tests/unit/test_texshare.c, which can rewrite it in between.)
mkdir -p "$T/w/sub"
"$bin" render scenes/uvgrid.json --size 16x16 -o "$T/w/tex.png"
printf '{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},\n "image": {"width": 32, "height": 32},\n "lights": [{"position": [2, 2, 2]}],\n "textures": {"t": "%s"},\n "materials": {"m": {"effect": "phong", "texture": "t"}},\n "objects": [{"type": "sphere", "material": "m", "center": [0, 0, 0], "radius": 1}]}\n' \
    tex.png >"$T/w/a.json"
sed 's|"tex.png"|"../tex.png"|' "$T/w/a.json" >"$T/w/sub/b.json"
mkdir "$T/w/out"
"$bin" render "$T/w/a.json" "$T/w/sub/b.json" -q -v -o "$T/w/out/" 2>"$T/w.log" &&
    grep -q "textures: 1 of 1 image files and 0 of 0 generated shared" "$T/w.log" &&
    ok "one file under two spellings: the second scene shares it" || bad "one file: $(cat "$T/w.log")"

# Every scene: batch (shared) == batch (--no-share) == alone, byte for byte.
scenes=""
for s in scenes/*.json scenes/*.yaml tests/scenes/*.json; do
    [ -f "$s" ] && scenes="$scenes $s"
done
mkdir "$T/shared_out" "$T/plain_out" "$T/alone"
# shellcheck disable=SC2086 # the list is split on purpose (no spaces in names)
"$bin" render $scenes --size $size -q -o "$T/shared_out/" 2>"$T/b1.log" || bad "batch: $(cat "$T/b1.log")"
# shellcheck disable=SC2086
"$bin" render $scenes --size $size -q --no-share -o "$T/plain_out/" 2>"$T/b2.log" ||
    bad "batch --no-share: $(cat "$T/b2.log")"
same=0 total=0
for s in $scenes; do
    n=$(basename "$s" | sed 's|\.[^.]*$||')
    total=$((total + 1))
    "$bin" render "$s" --size $size -o "$T/alone/$n.png" 2>>"$T/alone.log"
    if cmp -s "$T/shared_out/$n.png" "$T/alone/$n.png" && cmp -s "$T/plain_out/$n.png" "$T/alone/$n.png"; then
        same=$((same + 1))
    else
        bad "$s: the batch's image differs from its render alone"
    fi
done
[ "$same" -eq "$total" ] && [ "$total" -gt 30 ] &&
    ok "all $total scenes: shared batch, unshared batch and renders alone byte-identical"

[ "$failures" -eq 0 ] && echo "batch_sharing: all checks passed" ||
    { echo "batch_sharing: $failures check(s) failed"; exit 1; }
