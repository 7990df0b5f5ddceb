#!/bin/sh
# render_batch.sh -- `scene render A.json B.json ... -o DIR/`: each scene
# writes DIR/<its file name without extension>.png (--format picks another
# extension), byte-identical to rendering it alone; two scenes that would
# write one file are refused before anything renders; a bad scene is
# reported with its file:line:col and skipped, the others still written,
# and the run exits 1 with no file for the bad one; no scene's output may
# be any scene's input, and a folder that cannot be written into stops the
# batch before it starts, each in one line.
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "render_batch: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/render_batch.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
size=80x60

mkdir "$T/out" "$T/alone"
if "$bin" render scenes/pool.json scenes/earth.json tests/scenes/fresnel_spheres.json --size $size -q \
    -o "$T/out/" 2>"$T/batch.log"; then
    same=0
    for s in scenes/pool.json scenes/earth.json tests/scenes/fresnel_spheres.json; do
        n=$(basename "$s" .json)
        "$bin" render "$s" --size $size -o "$T/alone/$n.png"
        cmp -s "$T/out/$n.png" "$T/alone/$n.png" && same=$((same + 1)) || bad "$n differs from its own render"
    done
    [ "$same" -eq 3 ] && ok "a batch of 3 scenes: DIR/<name>.png, each byte-identical to a render alone"
else
    bad "batch failed: $(cat "$T/batch.log")"
fi

# --format
mkdir "$T/exr"
"$bin" render scenes/pool.json --size $size --format exr -o "$T/exr/" &&
    [ -f "$T/exr/pool.exr" ] && ok "--format exr: DIR/pool.exr" || bad "--format exr"

# Two scenes, one name.
mkdir "$T/dup" "$T/dupout"
cp scenes/pool.json "$T/dup/pool.json"
if "$bin" render scenes/pool.json "$T/dup/pool.json" -o "$T/dupout/" 2>"$T/dup.log"; then
    bad "two scenes writing one file were accepted"
else
    status=$?
    [ "$status" -eq 2 ] && [ "$(cat "$T/dup.log")" = "scene render: scenes/pool.json and $T/dup/pool.json would both write $T/dupout/pool.png (rename one, or render them in two calls)" ] &&
        [ -z "$(ls -A "$T/dupout")" ] && ok "two scenes, one output name: refused (exit 2), nothing written" ||
        bad "duplicate names: status $status, $(cat "$T/dup.log")"
fi

# A bad scene in the middle: reported, skipped, exit 1.
printf '{\n  "camera": { "fov": "wide" }\n}\n' >"$T/broken.json"
mkdir "$T/mixed"
if "$bin" render scenes/pool.json "$T/broken.json" tests/scenes/fresnel_spheres.json --size $size -q \
    -o "$T/mixed/" 2>"$T/mixed.log"; then
    bad "a batch with a bad scene exited 0"
else
    status=$?
    grep -q "^scene render: $T/broken.json:2:[0-9]*: " "$T/mixed.log" && ok "the bad scene reported with file:line:col" ||
        bad "bad scene message: $(cat "$T/mixed.log")"
    grep -q "^scene render: 1 of 3 scenes failed$" "$T/mixed.log" && [ "$status" -eq 1 ] &&
        ok "the batch exits 1 and counts the failure" || bad "status $status: $(cat "$T/mixed.log")"
    [ -f "$T/mixed/pool.png" ] && [ -f "$T/mixed/fresnel_spheres.png" ] && [ ! -e "$T/mixed/broken.png" ] &&
        [ "$(ls -A "$T/mixed" | wc -l)" -eq 2 ] && ok "the scenes before and after it written, no file for it" ||
        bad "files: $(ls -A "$T/mixed")"
fi

# One scene's output is another's input: a.json's texture is out/b.png,
# which b.json writes. Refused before anything renders, whichever comes
# first (in either order the user's file would be replaced): one line,
# exit 1, the file as it was, nothing else written.
mkdir -p "$T/cross/out"
cat >"$T/cross/b.json" <<'JSON'
{ "camera": { "position": [0, 0, 10], "look_at": [0, 0, 0] },
  "materials": { "m": { "diffuse": [0.8, 0.2, 0.2] } },
  "objects": [ { "type": "sphere", "radius": 3, "material": "m" } ] }
JSON
sed 's#"materials": { "m": { "diffuse": \[0.8, 0.2, 0.2\] } }#"textures": { "t": "out/b.png" },\n  "materials": { "m": { "diffuse": [1, 1, 1], "texture": "t" } }#' \
    "$T/cross/b.json" >"$T/cross/a.json"
grep -q '"texture": "t"' "$T/cross/a.json" || bad "a.json was not made"
# The user's own image (another size than the batch's, so a render over it
# would show).
"$bin" render "$T/cross/b.json" --size 16x12 -o "$T/cross/out/b.png" || bad "the user's b.png"
cp "$T/cross/out/b.png" "$T/cross/b.before"
for order in "a.json b.json" "b.json a.json"; do
    # shellcheck disable=SC2086 # two scene names
    (cd "$T/cross" && "$bin" render $order --size $size -q -o out/ 2>../cross.log)
    status=$?
    want="scene render: out/b.png: would overwrite texture 't' of a.json (./out/b.png), an input; choose another output"
    if [ "$status" -eq 1 ] && [ "$(cat "$T/cross.log")" = "$want" ] &&
        cmp -s "$T/cross/out/b.png" "$T/cross/b.before" && [ "$(ls -A "$T/cross/out")" = b.png ]; then
        ok "render $order -o out/, a.json reading out/b.png: refused (exit 1, one line), the input untouched, nothing written"
    else
        bad "render $order -o out/ with a.json reading out/b.png: status $status, $(cat "$T/cross.log"), files: $(ls -A "$T/cross/out")"
    fi
done

# A folder that is a file: the batch stops before it starts, in one line.
: >"$T/afile"
"$bin" render scenes/pool.json scenes/earth.json --size $size -q -o "$T/afile/" 2>"$T/afile.log"
status=$?
[ "$status" -eq 1 ] && [ "$(cat "$T/afile.log")" = "scene render: $T/afile/pool.png: $T/afile is not a folder" ] &&
    ok "-o FILE/: exit 1, one line" || bad "-o FILE/: status $status, $(cat "$T/afile.log")"

# Several scenes need a folder.
if "$bin" render scenes/pool.json scenes/earth.json -o "$T/one.png" 2>"$T/nf.log"; then
    bad "two scenes into one file accepted"
else
    grep -q "^scene render: 2 scenes need a folder to write into (-o DIR/)$" "$T/nf.log" &&
        ok "two scenes into one file: refused" || bad "$(cat "$T/nf.log")"
fi

[ "$failures" -eq 0 ] || { echo "render_batch: $failures check(s) failed"; exit 1; }
echo "render_batch: all checks passed"
