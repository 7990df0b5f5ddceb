#!/bin/sh
# quality_doc.sh -- the quality table's two texts: docs/quality.md holds
# exactly what `scene quality` prints (the table the parser reads), and
# -v's "quality:" line, given back as --set overrides, resolves to the same
# line (each knob printed as the parser reads it). Run from the repository
# root (tests/run-all.sh sets SCENE_BIN).
set -u
bin=${SCENE_BIN:-build/bin/scene}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
failures=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; failures=$((failures + 1)); }

if ! "$bin" quality >"$tmp/table.md"; then
    bad "scene quality failed"
elif [ "$(grep -c '^| `' "$tmp/table.md")" -lt 10 ]; then
    bad "scene quality printed too few knobs"; cat "$tmp/table.md"
elif grep '^|' docs/quality.md | cmp -s - "$tmp/table.md"; then
    ok "docs/quality.md is scene quality's table"
else
    bad "docs/quality.md is out of date (regenerate its table with scene quality):"
    grep '^|' docs/quality.md | diff - "$tmp/table.md"
fi

# quality_line LOG: the -v line of a render's log.
quality_line() { grep '^scene render: quality: ' "$1"; }
if ! "$bin" render scenes/pool.json -v --quality high --size 32x24 -o "$tmp/a.png" \
        >"$tmp/a.log" 2>&1; then
    bad "render -v failed"; cat "$tmp/a.log"
else
    line=$(quality_line "$tmp/a.log")
    case $line in
    *" water_refine=2 "*" msaa=4 "*) ok "-v prints the high preset's knobs: $line" ;;
    *) bad "-v's quality line: '$line'" ;;
    esac
    # The line as overrides, on the default preset: the same knobs.
    set --
    for kv in ${line#scene render: quality: }; do set -- "$@" --set "quality.$kv"; done
    if "$bin" render scenes/pool.json -v --size 32x24 -o "$tmp/b.png" "$@" \
            >"$tmp/b.log" 2>&1 && [ "$(quality_line "$tmp/b.log")" = "$line" ]; then
        ok "-v's line given back as --set resolves to the same knobs"
    else
        bad "-v's line as --set: '$(quality_line "$tmp/b.log")'"; cat "$tmp/b.log"
    fi
fi

[ "$failures" -eq 0 ] && echo "quality_doc: all passed"
[ "$failures" -eq 0 ]
