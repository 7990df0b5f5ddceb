#!/bin/sh
# out_of_tree.sh -- an effect written and built outside the source tree,
# against core/effect.h alone, with the one cc line of effects/README.md,
# then found by `--effects DIR`, SCENE_EFFECT_PATH and (opted in with
# --effects-from-scene only) the scene's folder,
# listed by `scene effects`, and shown to compute what it says: Phong times
# a `tint` colour. Run from the repository root (tests/run-all.sh sets
# SCENE_BIN); exits 0 when every check passes.
. "$(dirname "$0")/prelude.sh"
CC=${CC:-cc}
unset SCENE_EFFECT_PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

# --- the effect: only effect.h is copied, nothing else of the core -------
mkdir -p "$tmp/include" "$tmp/fx/tinted" "$tmp/out"
cp core/effect.h "$tmp/include/"
cat > "$tmp/fx/tinted/tinted.c" <<'EOF'
/* tinted.c -- Phong times a colour (a test effect built out of tree). */
#include "effect.h"

static const struct fx_param params[] = {
    {.name = "tint", .type = FX_PARAM_COLOR, .def = {1, 1, 1}, .min = 0, .max = 1,
     .doc = "multiplies the lit colour"},
};

static const struct fx_effect effect = FX_EFFECT_DESCRIPTOR(
    .name = "tinted", .summary = "Phong times a colour",
    .kind = FX_KIND_SURFACE, .attributes = FX_ATTR_NORMAL | FX_ATTR_UV,
    .params = params, .param_count = 1,
    .vertex_shader = "tinted.vert", .fragment_shader = "tinted.frag");

FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }
EOF
cat > "$tmp/fx/tinted/tinted.vert" <<'EOF'
// tinted.vert -- positions and normals to eye space.
layout(location = 0) in vec3 a_position;   // object space
layout(location = 1) in vec3 a_normal;     // object space
layout(location = 2) in vec2 a_uv;
uniform mat4 u_model_view;                 // object -> eye
uniform mat4 u_projection;                 // eye -> clip
uniform mat3 u_normal_matrix;              // object -> eye, for normals
out vec3 v_position_eye;
out vec3 v_normal_eye;
out vec2 v_uv;
void main()
{
    vec4 p = u_model_view * vec4(a_position, 1.0);
    v_position_eye = p.xyz;
    v_normal_eye = u_normal_matrix * a_normal;
    v_uv = a_uv;
    gl_Position = u_projection * p;
}
EOF
# The same sums in the same order as effects/phong/phong.frag, so that a
# white tint reproduces phong to the bit and a tint equals pre-tinted
# material colours (multiplying by 1 or 0 is exact in float).
cat > "$tmp/fx/tinted/tinted.frag" <<'EOF'
// tinted.frag -- Phong from the first light, times `tint`.
#include "common.glsl"
#include "phong.glsl"
in vec3 v_position_eye;
in vec3 v_normal_eye;
in vec2 v_uv;
uniform vec3 u_light_position;             // eye space
uniform vec3 u_light_color;
uniform vec3 u_ambient;
uniform vec3 u_material_ambient, u_material_diffuse, u_material_specular;
uniform float u_material_shininess;
uniform sampler2D u_texture;
uniform vec3 tint;
layout(location = 0) out vec4 frag_color;
void main()
{
    vec3 N = scn_safe_normalize(v_normal_eye, vec3(0.0, 0.0, 1.0));
    vec3 L = scn_safe_normalize(u_light_position - v_position_eye, N);
    vec3 V = scn_safe_normalize(-v_position_eye, N);
    vec2 t = scn_phong_terms(N, L, V, u_material_shininess,
                             scn_light_gate(u_light_position, v_position_eye));
    vec3 b = texture(u_texture, v_uv).rgb;
    vec3 ambient = u_ambient * u_material_ambient;
    vec3 diffuse = u_light_color * u_material_diffuse * t.x;
    vec3 specular = u_light_color * u_material_specular * t.y;
    // GL_SINGLE_COLOR: the lit colour clamped, then times the texture.
    vec3 c = min(min(ambient + diffuse + specular, 1.0) * b + vec3(0.0), 1.0);
    frag_color = vec4(c * tint, 1.0);
}
EOF

# The documented line, run from the folder that holds the effects.
if (cd "$tmp/fx" && $CC -shared -fPIC -fvisibility=hidden -I../include \
        -o tinted/tinted.so tinted/tinted.c -Wl,-z,defs) 2>"$tmp/cc.log"; then
    ok "built tinted.so with the one cc line against effect.h alone"
else
    bad "the documented cc line failed: $(cat "$tmp/cc.log")"
    exit 1
fi
if command -v nm >/dev/null 2>&1; then
    syms=$(nm -D --defined-only "$tmp/fx/tinted/tinted.so" | awk '$2 == "T" { print $3 }')
    if [ "$syms" = "fx_effect_v1" ]; then
        ok "tinted.so exports exactly one function, fx_effect_v1"
    else
        bad "tinted.so exports: $syms (expected fx_effect_v1 only)"
    fi
fi

# --- scenes: a textured sphere, tinted or plain Phong -------------------
# $1 file, $2 the material's colour, $3 the effect object
write_scene() {
    cat > "$1" <<EOF
{
  "camera": { "position": [0, 0, 8], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 45 },
  "image": { "width": 160, "height": 120 },
  "ambient": [0.2, 0.2, 0.2],
  "lights": [ { "position": [10, 10, 20], "color": [1, 1, 1] } ],
  "textures": { "checker": { "generate": "checker" } },
  "materials": {
    "m": { "ambient": $2, "diffuse": $2, "specular": $2, "shininess": 20,
           "texture": "checker", "effect": $3 }
  },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 2.5, "material": "m" } ]
}
EOF
}
write_scene "$tmp/red_tint.json" "[1, 1, 1]" '{ "name": "tinted", "tint": [1, 0, 0] }'
write_scene "$tmp/white_tint.json" "[1, 1, 1]" '{ "name": "tinted" }'
write_scene "$tmp/red_phong.json" "[1, 0, 0]" '"phong"'
write_scene "$tmp/white_phong.json" "[1, 1, 1]" '"phong"'
write_scene "$tmp/bad_tint.json" "[1, 1, 1]" '{ "name": "tinted", "tint": [2, 0, 0] }'

# --- scene effects lists it, from the --effects folder ------------------
if "$bin" effects --effects "$tmp/fx" >"$tmp/effects.txt" 2>&1; then
    if grep -q "^tinted — Phong times a colour" "$tmp/effects.txt" &&
       grep -q "from: $tmp/fx/tinted (--effects)" "$tmp/effects.txt" &&
       grep -Eq "^  tint +color +default \[1, 1, 1\], range \[0, 1\]" "$tmp/effects.txt" &&
       grep -q "multiplies the lit colour" "$tmp/effects.txt" &&
       grep -q "^phong — " "$tmp/effects.txt"; then
        ok "scene effects --effects DIR lists tinted (its folder, its tint parameter) and the built-ins"
    else
        bad "scene effects output lacks tinted's entry:"; cat "$tmp/effects.txt"
    fi
else
    bad "scene effects --effects DIR failed"; cat "$tmp/effects.txt"
fi

# --- not on the path: a clear refusal, no output ------------------------
"$bin" render "$tmp/red_tint.json" -o "$tmp/out/none.png" >"$tmp/none.log" 2>&1
rc=$?
if [ $rc -eq 1 ] && grep -q "no effect named 'tinted'" "$tmp/none.log" && [ ! -e "$tmp/out/none.png" ]; then
    ok "without --effects: exit 1, \"no effect named 'tinted'\", no output file"
else
    bad "without --effects: exit $rc, $(cat "$tmp/none.log")"
fi

# --- renders through each way of finding it -----------------------------
render() { # $1 name, then render arguments
    name=$1
    shift
    if "$bin" render "$@" -o "$tmp/out/$name.png" >"$tmp/$name.log" 2>&1 && [ -s "$tmp/out/$name.png" ]; then
        return 0
    fi
    bad "render $name failed: $(cat "$tmp/$name.log")"
    return 1
}
if render red_tint "$tmp/red_tint.json" --effects "$tmp/fx" -v; then
    if grep -q "effect tinted (.*) from $tmp/fx/tinted/tinted.so \[--effects\]" "$tmp/red_tint.log"; then
        ok "render --effects DIR loads $tmp/fx/tinted/tinted.so [--effects]"
    else
        bad "render -v does not say tinted came from --effects: $(cat "$tmp/red_tint.log")"
    fi
fi
render white_tint "$tmp/white_tint.json" --effects "$tmp/fx"
render red_phong "$tmp/red_phong.json"
render white_phong "$tmp/white_phong.json"

# env(1), not a prefix assignment: whether one before a shell function
# outlives the call is up to the shell.
if env SCENE_EFFECT_PATH="/nonexistent:$tmp/fx" "$bin" render "$tmp/red_tint.json" -v \
       -o "$tmp/out/env_path.png" >"$tmp/env_path.log" 2>&1 &&
   grep -q "tinted.so \[SCENE_EFFECT_PATH\]" "$tmp/env_path.log"; then
    ok "SCENE_EFFECT_PATH (second entry) finds it"
else
    bad "SCENE_EFFECT_PATH did not find tinted: $(cat "$tmp/env_path.log")"
fi
cp "$tmp/red_tint.json" "$tmp/fx/beside.json"
if render beside "$tmp/fx/beside.json" --effects-from-scene -v &&
   grep -q "tinted.so \[the scene's folder (--effects-from-scene)\]" "$tmp/beside.log"; then
    ok "an effect folder beside the scene file is found with --effects-from-scene"
else
    bad "the scene's folder did not provide tinted: $(cat "$tmp/beside.log")"
fi
"$bin" render "$tmp/fx/beside.json" -o "$tmp/out/beside_untrusted.png" >"$tmp/untrusted.log" 2>&1
rc=$?
if [ $rc -eq 1 ] && grep -q "no effect named 'tinted'" "$tmp/untrusted.log" &&
   [ ! -e "$tmp/out/beside_untrusted.png" ]; then
    ok "without --effects-from-scene the effect beside the scene is not loaded (exit 1)"
else
    bad "an effect beside the scene loaded with no opt-in: exit $rc, $(cat "$tmp/untrusted.log")"
fi

# --- it computes Phong times the tint -----------------------------------
cmp() { "$bin" compare "$1" "$2" >"$tmp/cmp.txt" 2>&1; }
o=$tmp/out
if cmp "$o/white_phong.png" "$o/white_tint.png"; then
    ok "tint [1,1,1] reproduces phong: $(cat "$tmp/cmp.txt")"
else
    bad "tint [1,1,1] differs from phong: $(cat "$tmp/cmp.txt")"
fi
if cmp "$o/red_phong.png" "$o/red_tint.png"; then
    ok "tint [1,0,0] on white equals phong with red material colours: $(cat "$tmp/cmp.txt")"
else
    bad "tint [1,0,0] differs from red phong: $(cat "$tmp/cmp.txt")"
fi
if cmp "$o/white_phong.png" "$o/red_tint.png"; then
    bad "the red tint made no difference: $(cat "$tmp/cmp.txt")"
else
    ok "tint [1,0,0] differs from untinted phong: $(sed 's/^FAIL: //' "$tmp/cmp.txt")"
fi
for f in env_path beside; do
    if cmp "$o/red_tint.png" "$o/$f.png"; then
        ok "$f render equals the --effects render"
    else
        bad "$f render differs: $(cat "$tmp/cmp.txt")"
    fi
done

# --- its parameter table is enforced ------------------------------------
"$bin" render "$tmp/bad_tint.json" --effects "$tmp/fx" -o "$o/bad.png" >"$tmp/bad.log" 2>&1
rc=$?
if [ $rc -eq 1 ] && grep -q "bad_tint.json:[0-9]*:[0-9]*: materials.m.effect.tint: effect 'tinted': component 0: 2 is outside \[0, 1\]" "$tmp/bad.log" &&
   [ ! -e "$o/bad.png" ]; then
    ok "tint [2,0,0] refused with file:line:col and the range, exit 1, no output"
else
    bad "out-of-range tint: exit $rc, $(cat "$tmp/bad.log")"
fi

if [ $failures -ne 0 ]; then
    echo "out_of_tree: $failures check(s) failed"
    exit 1
fi
echo "out_of_tree: all checks passed"
