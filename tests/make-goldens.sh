#!/bin/sh
# make-goldens.sh -- `make goldens`: re-render every scene's golden PNG with
# OSMesa and record the renderer string beside them. The only way goldens
# change; review the images before committing them.
# `make goldens SCENE=NAME` re-renders only the scenes NAME names: a scene's
# path (tests/scenes/extreme_grazing.json) or its file name without the
# extension (earth), either as a glob; a NAME that names no scene is an
# error, so a typo never looks like a refreshed golden.
# Usage: tests/make-goldens.sh BUILD_DIR [NAME...]
set -eu
B=${1:-build}
[ $# -gt 0 ] && shift
bin="$B/bin/scene"
mkdir -p tests/goldens
# wanted SCENE: SCENE is one the arguments name (all, without arguments).
wanted() {
    [ $# -eq 1 ] && [ -z "$names" ] && return 0
    base=$(basename "$1")
    base=${base%.*}
    for n in $names; do
        # shellcheck disable=SC2254 # the name is a glob on purpose
        case $1 in $n) return 0 ;; esac
        # shellcheck disable=SC2254 # the same glob, on the file name
        case $base in $n) return 0 ;; esac
    done
    return 1
}
names="$*"
made=0
for scene in scenes/*.json scenes/*.yaml scenes/*.yml tests/scenes/*.json tests/scenes/*.yaml tests/scenes/*.yml; do
    [ -f "$scene" ] || continue
    wanted "$scene" || continue
    name=$(echo "$scene" | sed 's|/|_|g; s|\.json$||; s|\.ya*ml$||')
    "$bin" render "$scene" -o "tests/goldens/$name.png"
    echo "golden tests/goldens/$name.png"
    made=$((made + 1))
done
if [ "$made" -eq 0 ]; then
    echo "make-goldens.sh: no scene matches '$names' (scenes/ and tests/scenes/, *.json, *.yaml, *.yml)" >&2
    exit 2
fi
"$bin" render --print-renderer > tests/goldens/RENDERER
echo "renderer: $(cat tests/goldens/RENDERER)"
