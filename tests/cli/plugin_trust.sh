#!/bin/sh
# plugin_trust.sh -- effects run only from places the user trusts, and a
# plugin's strings are read within bounds.
#  - A phong/phong.so beside a scene (its constructor leaves a marker file
#    when it is loaded) is not loaded by `check`, by `render` of a scene
#    that names no effect, or by `scene effects SCENE`; it is with
#    --effects-from-scene.
#  - SCENE_EFFECT_PATH of 40 entries still reaches the built-in effects.
#  - --effects naming no folder is refused in one line.
#  - A create() that fills its error buffer with no terminator, and
#    descriptors whose summary is unterminated, spans two lines or whose
#    parameter doc is not UTF-8, are refused in one line (under
#    AddressSanitizer, with no report: the stderr line count says so).
# Each refusal: its exit status, exactly one stderr line, no output file.
# Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
CC=${CC:-cc}
unset SCENE_EFFECT_PATH
tmp=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$tmp"' EXIT INT TERM

mkdir -p "$tmp/include" "$tmp/scene/phong" "$tmp/fx" "$tmp/out"
cp core/effect.h "$tmp/include/"
marker=$tmp/phong_ran

# --- a phong that says when its code runs --------------------------------
cp effects/phong/phong.vert effects/phong/phong.frag "$tmp/scene/phong/"
cat > "$tmp/scene/phong/phong.c" <<EOF
#include <stdio.h>
#include "effect.h"
__attribute__((constructor)) static void ran(void)
{
    FILE *f = fopen("$marker", "w");
    if (f)
        fclose(f);
}
static const struct fx_effect effect = {
    .size = sizeof(struct fx_effect), .abi_minor = FX_ABI_MINOR,
    .name = "phong", .summary = "a phong from beside the scene",
    .kind = FX_KIND_SURFACE, .attributes = FX_ATTR_NORMAL | FX_ATTR_UV,
    .vertex_shader = "phong.vert", .fragment_shader = "phong.frag",
};
FX_EXPORT const struct fx_effect *fx_effect_v1(void);
FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }
EOF
build() { # folder name
    if ! (cd "$1" && $CC -std=c11 -fPIC -shared -fvisibility=hidden -I"$tmp/include" \
            -o "$2.so" "$2.c" -Wl,-z,defs) 2>"$tmp/cc.log"; then
        echo "plugin_trust: cannot build $1/$2.so: $(cat "$tmp/cc.log")"
        exit 1
    fi
}
build "$tmp/scene/phong" phong
cp tests/bad_input/base.json "$tmp/scene/scene.json"

# run EXPECTED_STATUS NAME ARGS...: stderr in $tmp/err, its status checked.
run() {
    want=$1 name=$2
    shift 2
    "$@" >"$tmp/stdout" 2>"$tmp/err"
    got=$?
    if [ "$got" -ne "$want" ]; then
        bad "$name: exit $got, expected $want: $(head -c 600 "$tmp/err")"
        return 1
    fi
    return 0
}
one_line() { # name: exactly one stderr line
    n=$(wc -l < "$tmp/err")
    if [ "$n" -ne 1 ]; then
        bad "$1: $n stderr lines, expected one: $(head -c 600 "$tmp/err")"
        return 1
    fi
    return 0
}
not_ran() { # name
    if [ -e "$marker" ]; then
        bad "$1: the phong beside the scene was loaded (its constructor ran)"
        rm -f "$marker"
        return 1
    fi
    return 0
}

run 0 "check" "$bin" check "$tmp/scene/scene.json" && not_ran "check" &&
    ok "check: the phong beside the scene is not loaded (exit 0)"
run 0 "render" "$bin" render "$tmp/scene/scene.json" -o "$tmp/out/a.png" -v && not_ran "render" &&
    grep -q "effect phong (.*) from .*\[built-in\]" "$tmp/err" && [ -s "$tmp/out/a.png" ] &&
    ok "render of a scene naming no effect uses the built-in phong, not the one beside it"
run 2 "effects SCENE" "$bin" effects "$tmp/scene/scene.json" && one_line "effects SCENE" &&
    not_ran "effects SCENE" && grep -q "only with --effects-from-scene" "$tmp/err" &&
    ok "scene effects SCENE: refused without --effects-from-scene (exit 2, one line), nothing loaded"
run 0 "effects (no scene)" "$bin" effects && not_ran "effects (no scene)" &&
    ok "scene effects lists the trusted effects only"
run 0 "check --effects-from-scene" "$bin" check --effects-from-scene "$tmp/scene/scene.json" &&
    [ -e "$marker" ] &&
    ok "check --effects-from-scene loads the scene's phong (its code runs: the opt-in is real)"
rm -f "$marker"
run 0 "effects --effects-from-scene" "$bin" effects --effects-from-scene "$tmp/scene/scene.json" &&
    [ -e "$marker" ] && grep -q "a phong from beside the scene" "$tmp/stdout" &&
    ok "scene effects --effects-from-scene SCENE lists the scene's phong"
rm -f "$marker"

# --- the search path -----------------------------------------------------
long=""
i=0
while [ $i -lt 40 ]; do long="$long$tmp/nothing_$i:"; i=$((i + 1)); done
if env SCENE_EFFECT_PATH="$long" "$bin" render "$tmp/scene/scene.json" -o "$tmp/out/b.png" -v \
       >/dev/null 2>"$tmp/err" && grep -q "phong.*\[built-in\]" "$tmp/err" && [ -s "$tmp/out/b.png" ]; then
    ok "SCENE_EFFECT_PATH of 40 entries: the built-in effects are still found"
else
    bad "SCENE_EFFECT_PATH of 40 entries: $(head -c 600 "$tmp/err")"
fi
run 1 "--effects missing" "$bin" render "$tmp/scene/scene.json" --effects "$tmp/no_such" \
    -o "$tmp/out/c.png" && one_line "--effects missing" && [ ! -e "$tmp/out/c.png" ] &&
    grep -qx -- "scene render: --effects $tmp/no_such: no such folder" "$tmp/err" &&
    ok "render --effects naming no folder: exit 1, one line, no output"
run 2 "effects --effects missing" "$bin" effects --effects "$tmp/no_such" &&
    one_line "effects --effects missing" && grep -q "no such folder" "$tmp/err" &&
    ok "scene effects --effects naming no folder: exit 2, one line"
run 1 "check --effects file" "$bin" check "$tmp/scene/scene.json" --effects "$tmp/scene/scene.json" &&
    one_line "check --effects file" && grep -q "not a folder" "$tmp/err" &&
    ok "check --effects naming a file: exit 1, one line"

# --- strings a plugin hands back -----------------------------------------
# make_effect NAME: a pure-data effect, its C body after the includes read
# from stdin; it must define `effect`.
make_effect() {
    d=$tmp/fx/$1
    mkdir -p "$d"
    printf '#version 330 core\nlayout(location = 0) in vec3 a_position;\nvoid main() { gl_Position = vec4(a_position, 1.0); }\n' > "$d/$1.vert"
    printf '#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n' > "$d/$1.frag"
    { echo '#include <string.h>'; echo '#include "effect.h"'; cat
      echo 'FX_EXPORT const struct fx_effect *fx_effect_v1(void);'
      echo 'FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }'
    } > "$d/$1.c"
    build "$d" "$1"
    sed "s/\"diffuse\": \[1, 0, 0\]/\"effect\": \"$1\"/" tests/bad_input/base.json > "$tmp/$1.json"
}
make_effect unterminated <<'EOF'
static void *create(const struct fx_host *host, unsigned int program, char *err, size_t size)
{
    (void)host; (void)program;
    memset(err, 'x', size); /* no terminator */
    return NULL;
}
static const struct fx_effect effect = {
    .size = sizeof(struct fx_effect), .abi_minor = FX_ABI_MINOR,
    .name = "unterminated", .summary = "create() fills its error buffer",
    .kind = FX_KIND_SURFACE, .vertex_shader = "unterminated.vert",
    .fragment_shader = "unterminated.frag", .create = create,
};
EOF
make_effect longsummary <<'EOF'
static const char summary[300] = {[0 ... 299] = 'a'}; /* no terminator */
static const struct fx_effect effect = {
    .size = sizeof(struct fx_effect), .abi_minor = FX_ABI_MINOR,
    .name = "longsummary", .summary = summary, .kind = FX_KIND_SURFACE,
    .vertex_shader = "longsummary.vert", .fragment_shader = "longsummary.frag",
};
EOF
make_effect twolines <<'EOF'
static const struct fx_effect effect = {
    .size = sizeof(struct fx_effect), .abi_minor = FX_ABI_MINOR,
    .name = "twolines", .summary = "one\ntwo", .kind = FX_KIND_SURFACE,
    .vertex_shader = "twolines.vert", .fragment_shader = "twolines.frag",
};
EOF
make_effect baddoc <<'EOF'
static const struct fx_param params[] = {
    {.name = "k", .type = FX_PARAM_FLOAT, .def = {0}, .min = 0, .max = 1, .doc = "\xff\xfe"},
};
static const struct fx_effect effect = {
    .size = sizeof(struct fx_effect), .abi_minor = FX_ABI_MINOR,
    .name = "baddoc", .summary = "a doc that is not UTF-8", .kind = FX_KIND_SURFACE,
    .params = params, .param_count = 1,
    .vertex_shader = "baddoc.vert", .fragment_shader = "baddoc.frag",
};
EOF
# A C1 control (U+009B, a terminal's CSI, as UTF-8 C2 9B) is a control
# character too, not text to echo.
make_effect c1summary <<'EOF'
static const struct fx_effect effect = {
    .size = sizeof(struct fx_effect), .abi_minor = FX_ABI_MINOR,
    .name = "c1summary", .summary = "a\xc2\x9b[2Jb", .kind = FX_KIND_SURFACE,
    .vertex_shader = "c1summary.vert", .fragment_shader = "c1summary.frag",
};
EOF
refused() { # name status expected-substring command...
    name=$1 want=$2 text=$3
    shift 3
    rm -f "$tmp/out/r.png"
    run "$want" "$name" "$@" && one_line "$name" && [ ! -e "$tmp/out/r.png" ] &&
        if grep -qF -- "$text" "$tmp/err"; then
            ok "$name: exit $want, one line, no output: $(cut -c 1-150 "$tmp/err")"
        else
            bad "$name: the message lacks '$text': $(head -c 600 "$tmp/err")"
        fi
}
refused "create() leaves its error buffer unterminated" 1 "create refused: xxxxxxxx" \
    "$bin" render "$tmp/unterminated.json" --effects "$tmp/fx" -o "$tmp/out/r.png"
refused "unterminated 300-byte summary" 1 "summary is too long or not terminated" \
    "$bin" render "$tmp/longsummary.json" --effects "$tmp/fx" -o "$tmp/out/r.png"
refused "summary of two lines (check)" 1 "summary is not one line of text (a control character)" \
    "$bin" check "$tmp/twolines.json" --effects "$tmp/fx"
refused "summary with a C1 control (check)" 1 "summary is not one line of text (a control character)" \
    "$bin" check "$tmp/c1summary.json" --effects "$tmp/fx"
refused "parameter doc not UTF-8" 1 "its doc is not UTF-8" \
    "$bin" render "$tmp/baddoc.json" --effects "$tmp/fx" -o "$tmp/out/r.png"
if "$bin" effects --effects "$tmp/fx" >"$tmp/stdout" 2>"$tmp/err" &&
   grep -q "^longsummary  (cannot load: .*summary is too long or not terminated" "$tmp/stdout" &&
   ! grep -qx "two" "$tmp/stdout"; then
    ok "scene effects lists the bad descriptors as 'cannot load', each on its own line"
else
    bad "scene effects with bad descriptors: $(head -c 800 "$tmp/stdout") $(head -c 300 "$tmp/err")"
fi

if [ "$failures" -ne 0 ]; then
    echo "plugin_trust: $failures check(s) failed"
    exit 1
fi
echo "plugin_trust: all checks passed"
