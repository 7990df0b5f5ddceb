#!/bin/sh
# glsl_error.sh -- a GLSL compile error in an effect is reported as
# file:line:col of the file that has it: the effect's own fragment or
# vertex shader (with the line counted in that file, past an #include that
# pasted other lines in), or a snippet it includes; a missing or malformed
# #include, and a link error, are named too. Each: exit status 1, no output
# file. Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
CC=${CC:-cc}
unset SCENE_EFFECT_PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
mkdir -p "$tmp/include" "$tmp/fx"
cp core/effect.h "$tmp/include/"

GOOD_VERT='// a correct vertex shader
layout(location = 0) in vec3 a_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
out vec3 v_position_eye;
void main()
{
    vec4 p = u_model_view * vec4(a_position, 1.0);
    v_position_eye = p.xyz;
    gl_Position = u_projection * p;
}'
GOOD_FRAG='// a correct fragment shader
#include "common.glsl"
in vec3 v_position_eye;
layout(location = 0) out vec4 frag_color;
void main()
{
    vec3 c = scn_safe_normalize(v_position_eye, vec3(1.0));
    frag_color = vec4(abs(c), 1.0);
}'

# make_effect NAME VERT FRAG: effect NAME with these shader sources.
make_effect() {
    d=$tmp/fx/$1
    mkdir -p "$d"
    cat > "$d/$1.c" <<EOF
#include "effect.h"
static const struct fx_effect effect = {
    .size = sizeof(struct fx_effect), .abi_minor = FX_ABI_MINOR,
    .name = "$1", .summary = "a GLSL test effect",
    .kind = FX_KIND_SURFACE, .attributes = FX_ATTR_NORMAL,
    .vertex_shader = "$1.vert", .fragment_shader = "$1.frag",
};
FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }
EOF
    printf '%s\n' "$2" > "$d/$1.vert"
    printf '%s\n' "$3" > "$d/$1.frag"
    (cd "$tmp/fx" && $CC -shared -fPIC -fvisibility=hidden -I../include -o "$1/$1.so" \
        "$1/$1.c" -Wl,-z,defs) || bad "building $1"
}

# expect NAME PATTERN WHAT: rendering a sphere with effect NAME fails with
# exit 1, a message matching the extended regex PATTERN and no output file.
expect() {
    cat > "$tmp/$1.json" <<EOF
{
  "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
  "image": { "width": 64, "height": 48 },
  "materials": { "m": { "effect": "$1" } },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m" } ]
}
EOF
    out=$tmp/$1.png
    "$bin" render "$tmp/$1.json" --effects "$tmp/fx" -o "$out" >"$tmp/$1.log" 2>&1
    rc=$?
    msg=$(cat "$tmp/$1.log")
    if [ $rc -eq 1 ] && echo "$msg" | grep -Eq -- "$2" && [ ! -e "$out" ]; then
        ok "$3: exit 1, no output: $msg"
    else
        bad "$3: exit $rc, output $([ -e "$out" ] && echo written || echo absent), message: $msg (expected /$2/)"
    fi
}

fx=$tmp/fx
# The control: the correct pair compiles and renders.
make_effect fine "$GOOD_VERT" "$GOOD_FRAG"
cat > "$tmp/fine.json" <<EOF
{ "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] }, "image": { "width": 64, "height": 48 },
  "materials": { "m": { "effect": "fine" } },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m" } ] }
EOF
if "$bin" render "$tmp/fine.json" --effects "$fx" -o "$tmp/fine.png" >"$tmp/fine.log" 2>&1 &&
   [ -s "$tmp/fine.png" ]; then
    ok "control: the correct shaders compile and render"
else
    bad "control: $(cat "$tmp/fine.log")"
fi

# A syntax error on line 8 of the fragment shader, which includes
# common.glsl on line 2: the line is the file's own, not the pasted source's.
make_effect fragerr "$GOOD_VERT" '// line 1
#include "common.glsl"
in vec3 v_position_eye;
layout(location = 0) out vec4 frag_color;
void main()
{
    vec3 c = scn_safe_normalize(v_position_eye, vec3(1.0));
    frag_color = vec4(c, 1.0) +;
}'
expect fragerr "^scene render: effect 'fragerr': $fx/fragerr/fragerr\.frag:8:[0-9]+: error: " \
    "fragment shader error on line 8 (after an #include)"

# An undeclared name on line 9 of the vertex shader.
make_effect verterr '// line 1
layout(location = 0) in vec3 a_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
out vec3 v_position_eye;
void main()
{
    vec4 p = u_model_view * vec4(a_position, 1.0);
    v_position_eye = p.xyz * no_such_variable;
    gl_Position = u_projection * p;
}' "$GOOD_FRAG"
expect verterr "^scene render: effect 'verterr': $fx/verterr/verterr\.vert:9:[0-9]+: error: .*no_such_variable" \
    "vertex shader error on line 9"

# The error is in a snippet the fragment shader includes (from the
# effect's own folder): the message names the snippet and its line 4.
make_effect snipperr "$GOOD_VERT" '// line 1
#include "common.glsl"
#include "helpers.glsl"
in vec3 v_position_eye;
layout(location = 0) out vec4 frag_color;
void main()
{
    frag_color = vec4(helper(v_position_eye), 1.0);
}'
printf '%s\n' '// helpers.glsl -- line 1
vec3 helper(vec3 v)
{
    return v * 2.0 +* v;
}' > "$fx/snipperr/helpers.glsl"
expect snipperr "^scene render: effect 'snipperr': $fx/snipperr/helpers\.glsl:4:[0-9]+: error: " \
    "error in an included snippet, line 4 of the snippet"

# An #include that names no file anywhere on the include path.
make_effect noinc "$GOOD_VERT" '// line 1
#include "common.glsl"
#include "no_such_snippet.glsl"
layout(location = 0) out vec4 frag_color;
void main() { frag_color = vec4(1.0); }'
expect noinc "^scene render: effect 'noinc': $fx/noinc/noinc\.frag:3:1: error: #include \"no_such_snippet\.glsl\": not found in $fx/noinc or .*/glsl" \
    "a missing #include file"

# Includes are plain file names: no paths out of the effect's folder.
make_effect pathinc "$GOOD_VERT" '// line 1
#include "../fine/fine.frag"
layout(location = 0) out vec4 frag_color;
void main() { frag_color = vec4(1.0); }'
expect pathinc "^scene render: effect 'pathinc': $fx/pathinc/pathinc\.frag:2:1: error: malformed #include" \
    "an #include with a path in it"

# Both stages compile, the link fails: the fragment shader takes the
# vertex shader's vec3 output as a vec4.
make_effect linkerr "$GOOD_VERT" '// line 1
in vec4 v_position_eye;
layout(location = 0) out vec4 frag_color;
void main() { frag_color = v_position_eye; }'
expect linkerr "^scene render: effect 'linkerr': $fx/linkerr/linkerr\.vert \+ linkerr\.frag: link error: " \
    "a link error names both files"

if [ $failures -ne 0 ]; then
    echo "glsl_error: $failures check(s) failed"
    exit 1
fi
echo "glsl_error: all checks passed"
