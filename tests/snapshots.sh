#!/bin/sh
# snapshots.sh -- render every scene headless with OSMesa and compare it
# with its committed golden (tests/goldens/) through `scene compare`, the
# snapshot policy of the README: identical passes; otherwise pass when no
# channel differs by more than 3/255 except at most 0.1% of pixels, none by
# more than 32/255. A failure leaves expected, actual, an amplified
# difference and a side-by-side sheet in BUILD/snapshots/ and prints their
# paths. Goldens change only through `make goldens` (tests/make-goldens.sh);
# a scene without a golden fails, naming the command that makes its own.
# Usage: tests/snapshots.sh BUILD_DIR
set -u
B=${1:-build}
bin="$B/bin/scene"
out="$B/snapshots"
mkdir -p "$out"
pass=0
fail=0
missing=0
golden_renderer=$(cat tests/goldens/RENDERER 2>/dev/null || echo unknown)
# Every scene, JSON or YAML (the globs that match nothing dropped).
scenes=""
for scene in scenes/*.json scenes/*.yaml scenes/*.yml tests/scenes/*.json tests/scenes/*.yaml tests/scenes/*.yml; do
    [ -f "$scene" ] && scenes="$scenes $scene"
done
# Every scene in one batch render (one process, one GL context): each
# writes $out/batch/<name without extension>.png; a failed scene is reported
# in batch.log and leaves no image.
rm -rf "$out/batch"
mkdir -p "$out/batch"
# shellcheck disable=SC2086 # the list is split on purpose (no spaces in names)
"$bin" render $scenes -q -o "$out/batch/" 2>"$out/batch.log"
# The last run's images, differences and sheets, removed in one process
# rather than two for each scene (a process start costs ~5 ms here).
rm -f "$out"/*.actual.png "$out"/*.diff.png "$out"/*.sheet.png
for scene in $scenes; do
    [ -f "$scene" ] || continue
    # Its name: the path with / as _ and without .json, .yaml or .yml; and
    # the batch's (the file name without its extension). In the shell, not
    # by sed and basename: three processes and two subshells a scene.
    base=${scene##*/}
    base=${base%.*}
    name="" rest=$scene
    while :; do
        case $rest in
        */*) name=$name${rest%%/*}_ rest=${rest#*/} ;;
        *) break ;;
        esac
    done
    name=$name$rest
    case $name in *.json) name=${name%.json} ;; *.yaml) name=${name%.yaml} ;; *.yml) name=${name%.yml} ;; esac
    golden="tests/goldens/$name.png"
    if [ ! -f "$golden" ]; then
        echo "snapshot $scene: FAIL: no golden $golden; make it with: make goldens SCENE=$scene" \
             "(then look at the image before committing it)"
        missing=$((missing + 1))
        continue
    fi
    actual="$out/$name.actual.png"
    if ! mv "$out/batch/$base.png" "$actual" 2>/dev/null; then
        echo "snapshot $scene: render failed: $(grep -F "$scene" "$out/batch.log")"
        fail=$((fail + 1))
        continue
    fi
    # The difference and the sheet are written only for a failure (a second
    # compare, with the same result): encoding the two PNGs took twice
    # the comparison's own time (0.13 of 0.2 s CPU a scene).
    if result=$("$bin" compare "$golden" "$actual"); then
        echo "snapshot $scene: $result"
        pass=$((pass + 1))
    else
        result=$("$bin" compare "$golden" "$actual" --diff "$out/$name.diff.png" \
                 --sheet "$out/$name.sheet.png")
        cp "$golden" "$out/$name.expected.png"
        echo "snapshot $scene: $result"
        echo "  expected:   $out/$name.expected.png"
        echo "  actual:     $actual"
        echo "  difference: $out/$name.diff.png (x8)"
        echo "  sheet:      $out/$name.sheet.png (expected | actual | difference)"
        fail=$((fail + 1))
    fi
done
renderer=$("$bin" render --print-renderer 2>/dev/null || echo unknown)
if [ "$renderer" != "$golden_renderer" ]; then
    echo "warning: goldens were made with '$golden_renderer', this run uses '$renderer'"
fi
echo "snapshots: $pass passed, $fail failed, $missing without golden"
[ "$fail" -eq 0 ] && [ "$missing" -eq 0 ]
