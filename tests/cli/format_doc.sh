#!/bin/sh
# format_doc.sh -- docs/scene-format.md is exactly what `scene format`
# prints (the reference written from the tables the parser reads), and the
# reference names every object type and key the parser takes. Run from the
# repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

if ! "$bin" format >"$tmp/format.md"; then
    bad "scene format failed"
elif cmp -s docs/scene-format.md "$tmp/format.md"; then
    ok "docs/scene-format.md is scene format's output"
else
    bad "docs/scene-format.md is out of date (regenerate it: build/bin/scene format > docs/scene-format.md):"
    diff docs/scene-format.md "$tmp/format.md"
fi

# The keys the issue asked about, each in its section's table.
for want in '## camera' '| `orientation` |' '## objects[i] (type quad)' '| `corner` |' \
            '| `edge_u` |' '| `edge_v` |' '| `uv_scale` |' '| `waves` |' \
            '## objects[i].waves[j]' '## textures.NAME' '| `generate` |' '## quality'; do
    if grep -qF -- "$want" "$tmp/format.md"; then
        ok "the reference has $want"
    else
        bad "the reference lacks $want"
    fi
done

# The parser's own list of a section's keys (its unknown-key message) is
# the reference's table for that section, key for key.
keys_of_section() { # HEADING: the keys of the table under it, comma-separated
    awk -v h="$1" '$0 == h {on = 1; next} on && /^## / {exit}
        on && /^\| `/ {split($0, f, "`"); printf "%s%s", n++ ? ", " : "", f[2]}' "$tmp/format.md"
}
check_keys() { # HEADING --set-KEY: the message must list the heading's keys
    "$bin" check scenes/pool.json --set "$2" >/dev/null 2>"$tmp/err"
    want=$(keys_of_section "$1")
    if grep -qF "expected one of: $want)" "$tmp/err"; then
        ok "$1: the parser's keys are the reference's ($want)"
    else
        bad "$1: the reference lists '$want', the parser says: $(cat "$tmp/err")"
    fi
}
check_keys '## camera' camera.zzz=1
check_keys '## top level' zzz=1
check_keys '## materials.NAME' materials.pool.zzz=1
check_keys '## lights[i]' lights.0.zzz=1
check_keys '## environments.NAME' environments.sky.zzz=1
# An object's keys: every object's, then its type's (the pool's first
# object is a quad).
"$bin" check scenes/pool.json --set objects.0.zzz=1 >/dev/null 2>"$tmp/err"
want="$(keys_of_section '## objects[i]'), $(keys_of_section '## objects[i] (type quad)')"
if grep -qF "expected one of: $want)" "$tmp/err"; then
    ok "a quad's keys are the reference's ($want)"
else
    bad "a quad: the reference lists '$want', the parser says: $(cat "$tmp/err")"
fi

# Usage: --help on stdout, an extra argument refused with exit status 2.
if "$bin" format --help | grep -q '^usage: scene format'; then
    ok "scene format --help"
else
    bad "scene format --help printed no usage"
fi
"$bin" format extra >/dev/null 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 2 ] && [ "$(cat "$tmp/err")" = "scene format: unexpected argument 'extra'" ]; then
    ok "scene format extra: exit 2, one line"
else
    bad "scene format extra: exit $rc, '$(cat "$tmp/err")'"
fi

[ "$failures" -eq 0 ] && echo "format_doc: all passed"
[ "$failures" -eq 0 ]
