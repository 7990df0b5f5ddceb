#!/bin/sh
# effect_docs.sh -- each effect README's parameter table is the one its
# descriptor gives: tools/effect-docs.sh regenerates every
# effects/*/README.md in a temporary copy from `scene effects --markdown
# NAME`, and a copy that differs from the committed README fails, named,
# with the diff (as quality_doc.sh does for docs/quality.md). A README with
# one default changed by hand must be caught (the negative control), and
# the table's cells are checked against a test effect written here, one
# parameter of every type, so the generator itself is pinned down too.
# Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
tool="$root/tools/effect-docs.sh"

# stale README: 0 when README's table is its descriptor's, else 1 with the
# diff (committed -> regenerated) in $tmp/diff and the tool's errors in
# $tmp/err. The copy keeps the folder's name, which the marker must match.
stale() {
    name=$(basename "$(dirname "$1")")
    rm -rf "$tmp/copy"
    : >"$tmp/diff"
    mkdir -p "$tmp/copy/$name"
    cp "$1" "$tmp/copy/$name/README.md"
    SCENE_BIN="$bin" "$tool" "$tmp/copy/$name/README.md" 2>"$tmp/err" >/dev/null || return 1
    diff -u "$1" "$tmp/copy/$name/README.md" >"$tmp/diff" || return 1
    return 0
}

found=0 current=0
for dir in effects/*/; do
    name=$(basename "$dir")
    [ -f "$dir$name.c" ] || continue
    found=$((found + 1))
    readme="$dir"README.md
    if [ ! -f "$readme" ]; then
        bad "$readme: missing (every effect has one, with its generated parameter table)"
    elif stale "$readme"; then
        current=$((current + 1))
    else
        bad "$readme: its parameter table is not its descriptor's (regenerate: make effect-docs):"
        cat "$tmp/err" "$tmp/diff"
    fi
done
# Six built-in effects today: fewer found means the glob, not the tables, broke.
[ "$found" -ge 6 ] || bad "only $found effects found under effects/"
[ "$current" -eq "$found" ] && ok "the parameter tables of all $found effect READMEs are their descriptors'"

# Each table lists exactly the parameters `scene effects` lists, in order.
env -u SCENE_EFFECT_PATH "$bin" effects >"$tmp/list.txt" 2>"$tmp/err" || bad "scene effects failed: $(cat "$tmp/err")"
for readme in effects/*/README.md; do
    name=$(basename "$(dirname "$readme")")
    # The listing: a header line "NAME — ...", then two-space lines, a
    # parameter's name first; kind:, from: and its docs (deeper) are not.
    listed=$(awk -v n="$name" 'index($0, n " — ") == 1 {on = 1; next}
        on && /^$/ {exit}
        on && /^  [a-z0-9_]+ / && $1 != "kind:" && $1 != "from:" {printf "%s ", $1}' "$tmp/list.txt")
    tabled=$(awk '/^<!-- parameters: generated/ {on = 1; next} /^<!-- end of parameters -->/ {on = 0}
        on && /^\| `/ {split($0, f, "`"); printf "%s ", f[2]}' "$readme")
    if [ -n "$listed" ] && [ "$listed" = "$tabled" ]; then
        ok "$readme lists $name's parameters: $tabled"
    else
        bad "$readme lists '$tabled', scene effects lists '$listed'"
    fi
done

# The negative control: phong's README with the default of attenuation
# changed from 1 to 0.5, as a hand edit would, must be caught.
mkdir -p "$tmp/edited/phong"
sed 's/^\(| `attenuation` | float | \)`1`/\1`0.5`/' effects/phong/README.md >"$tmp/edited/phong/README.md"
if cmp -s effects/phong/README.md "$tmp/edited/phong/README.md"; then
    bad "the negative control could not change phong's attenuation default (the table's form changed?)"
elif stale "$tmp/edited/phong/README.md"; then
    bad "a README with attenuation's default changed to 0.5 passed as current"
elif grep -q '^-| `attenuation` | float | `0.5`' "$tmp/diff" && grep -q '^+| `attenuation` | float | `1`' "$tmp/diff"; then
    xfail "a README with one default changed (phong's attenuation 1 -> 0.5) is caught: $(grep '^[-+]|' "$tmp/diff" | tr '\n' ' ')"
else
    bad "the changed default was caught, but the diff does not show it:"; cat "$tmp/diff"
fi

# A README without its markers is refused, named, not passed unchecked.
mkdir -p "$tmp/bare/phong"
grep -v '^<!-- ' effects/phong/README.md >"$tmp/bare/phong/README.md"
if stale "$tmp/bare/phong/README.md"; then
    bad "a README without the parameter markers passed"
elif grep -q "README.md: needs exactly one generated parameter block" "$tmp/err"; then
    xfail "a README without markers is refused: $(cat "$tmp/err")"
else
    bad "a README without markers: $(cat "$tmp/err")"
fi

# The generator's cells, for a test effect with a parameter of every type
# (a float without a range, a '|' in a doc, a colour, an optional texture,
# an environment of two kinds), and one with no parameters.
fx="$tmp/fx"
mkdir -p "$fx/everytype" "$fx/bare"
cat >"$fx/everytype/everytype.c" <<'C'
#include "effect.h"
static const struct fx_param params[] = {
    {.name = "gain", .type = FX_PARAM_FLOAT, .def = {0.25f}, .min = -2, .max = 1e6f,
     .doc = "a float |x| with a range"},
    {.name = "free", .type = FX_PARAM_FLOAT, .def = {3}, .min = 1, .max = 0, .doc = "no range"},
    {.name = "count", .type = FX_PARAM_INT, .def = {4}, .min = 1, .max = 8, .doc = "an int"},
    {.name = "flag", .type = FX_PARAM_BOOL, .def = {1}, .min = 0, .max = 1, .doc = "a bool"},
    {.name = "offset", .type = FX_PARAM_VEC3, .def = {1, -0.5f, 2}, .min = -10, .max = 10,
     .doc = "a vec3"},
    {.name = "tint", .type = FX_PARAM_COLOR, .def = {1, 0.5f, 0}, .min = 0, .max = 1,
     .doc = "a colour"},
    {.name = "tex", .type = FX_PARAM_TEXTURE2D, .doc = "an optional texture"},
    {.name = "env", .type = FX_PARAM_ENVIRONMENT, .required = 1,
     .env_kinds = FX_ENV_ACCEPTS_CUBEMAP | FX_ENV_ACCEPTS_SPHEREMAP, .doc = "an environment"},
};
static const struct fx_effect effect = FX_EFFECT_DESCRIPTOR(
    .name = "everytype", .summary = "one parameter of every type", .kind = FX_KIND_SURFACE,
    .attributes = FX_ATTR_NORMAL | FX_ATTR_UV, .params = params,
    .param_count = sizeof params / sizeof params[0],
    .vertex_shader = "everytype.vert", .fragment_shader = "everytype.frag");
FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }
C
cat >"$fx/bare/bare.c" <<'C'
#include "effect.h"
static const struct fx_effect effect = FX_EFFECT_DESCRIPTOR(
    .name = "bare", .summary = "no parameters", .kind = FX_KIND_SURFACE,
    .vertex_shader = "bare.vert", .fragment_shader = "bare.frag");
FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }
C
# Loading reads the descriptor and checks the shader files exist; nothing
# here compiles them.
for e in everytype bare; do
    : >"$fx/$e/$e.vert"
    : >"$fx/$e/$e.frag"
    fx_compile "$fx" "$e"
done
cat >"$tmp/everytype.md" <<'MD'
| name | type | default | range | meaning |
|------|------|---------|-------|---------|
| `gain` | float | `0.25` | [-2, 1e+06] | a float \|x\| with a range |
| `free` | float | `3` |  | no range |
| `count` | int | `4` | [1, 8] | an int |
| `flag` | bool | `true` |  | a bool |
| `offset` | vec3 | `[1, -0.5, 2]` | [-10, 10] | a vec3 |
| `tint` | color | `[1, 0.5, 0]` | [0, 1] | a colour |
| `tex` | texture2d | (none) |  | an optional texture |
| `env` | environment (spheremap, cubemap) | (required) |  | an environment |
MD
if "$bin" effects --effects "$fx" --markdown everytype >"$tmp/got.md" 2>"$tmp/err" &&
        cmp -s "$tmp/everytype.md" "$tmp/got.md"; then
    ok "--markdown writes every type's cells (ranges, kinds, '|' escaped)"
else
    bad "--markdown everytype: $(cat "$tmp/err")"; diff "$tmp/everytype.md" "$tmp/got.md"
fi
got=$("$bin" effects --effects "$fx" --markdown bare 2>&1)
[ "$got" = "This effect has no parameters." ] && ok "--markdown of an effect without parameters: '$got'" ||
    bad "--markdown bare: '$got'"

# An effect that is not found: exit 1, one line, nothing on stdout.
"$bin" effects --markdown nosuch >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 1 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
        grep -q "^scene effects: no effect named 'nosuch'" "$tmp/err"; then
    ok "--markdown nosuch: exit 1, '$(cat "$tmp/err")'"
else
    bad "--markdown nosuch: exit $rc, '$(cat "$tmp/err")'"
fi

[ "$failures" -eq 0 ] && echo "effect_docs: all passed"
[ "$failures" -eq 0 ]
