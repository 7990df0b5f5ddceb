#!/bin/sh
# make-goldens.sh -- `make goldens`: re-render every scene's golden PNG with
# OSMesa and record the renderer string beside them. The only way goldens
# change; review the images before committing them.
# Usage: tests/make-goldens.sh BUILD_DIR
set -eu
B=${1:-build}
bin="$B/bin/scene"
mkdir -p tests/goldens
for scene in scenes/*.json scenes/*.yaml scenes/*.yml tests/scenes/*.json tests/scenes/*.yaml tests/scenes/*.yml; do
    [ -f "$scene" ] || continue
    name=$(echo "$scene" | sed 's|/|_|g; s|\.json$||; s|\.ya*ml$||')
    "$bin" render "$scene" -o "tests/goldens/$name.png"
    echo "golden tests/goldens/$name.png"
done
"$bin" render --print-renderer > tests/goldens/RENDERER
echo "renderer: $(cat tests/goldens/RENDERER)"
