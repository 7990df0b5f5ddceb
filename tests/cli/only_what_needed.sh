#!/bin/sh
# only_what_needed.sh -- a scene loads only what it uses: the effects of
# the materials some object uses (and the background's), the textures and
# environments those name, one kind of an environment, and tangent frames
# only for objects whose effect asks for them. Read from `scene render -v`
# (core/plan.c's listing); an unused texture file that does not exist, an
# unused environment and an unused material naming a missing effect must
# not stop the render. Run from the repository root (tests/run-all.sh sets
# SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
unset SCENE_EFFECT_PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

# plan NAME SCENE [ARGS]: render small with -v; the listing into $tmp/NAME.log.
plan() {
    name=$1
    scene=$2
    shift 2
    if "$bin" render "$scene" -v --size 80x60 -o "$tmp/$name.png" "$@" >"$tmp/$name.log" 2>&1; then
        return 0
    fi
    bad "$scene: render failed: $(cat "$tmp/$name.log")"
    return 1
}
# has NAME LINE: the listing has exactly this line.
# Every line of the listing begins with the command's prefix.
has() { grep -qxF -- "scene render: $2" "$tmp/$1.log"; }
count() { grep -c -- "$2" "$tmp/$1.log"; }

# --- the earth: one effect, one texture, no tangents --------------------
if plan earth scenes/earth.json; then
    if has earth "effects loaded: 1" && [ "$(count earth '^scene render:   effect ')" -eq 1 ] &&
       grep -q "^scene render:   effect phong (" "$tmp/earth.log" &&
       has earth "textures loaded: 1 of 1 declared" &&
       has earth "environments loaded: 0 of 0 declared" &&
       has earth "objects with tangents: 0 of 1" &&
       has earth "  object 0 (sphere, material earth): position normal uv"; then
        ok "earth: exactly one effect (phong), one texture, no environment, no tangents"
    else
        bad "earth listing:"; cat "$tmp/earth.log"
    fi
    # No background declared: black, and no background effect loaded.
    grep -q "effect background" "$tmp/earth.log" && bad "earth loaded a background effect"
fi

# --- the pool: tangents on exactly the bump (pool material) objects -----
if [ -f scenes/pool.json ] && plan pool scenes/pool.json; then
    objects=$(count pool '^scene render:   object [0-9]* ([a-z]*, material ')
    pool_objects=$(count pool '^scene render:   object [0-9]* ([a-z]*, material pool): ')
    with_tangents=$(count pool ' tangent$')
    pool_with=$(grep '^scene render:   object [0-9]* ([a-z]*, material pool): ' "$tmp/pool.log" | grep -c ' tangent$')
    if grep -q "^scene render:   effect bump (" "$tmp/pool.log" && [ "$pool_objects" -gt 0 ] &&
       [ "$pool_with" -eq "$pool_objects" ] && [ "$with_tangents" -eq "$pool_objects" ] &&
       has pool "objects with tangents: $pool_objects of $objects"; then
        ok "pool: tangents on the $pool_objects bump-mapped pool objects only, of $objects"
    else
        bad "pool: $with_tangents objects with tangents, $pool_with of $pool_objects pool objects:"
        cat "$tmp/pool.log"
    fi
    # Each environment the pool uses is loaded as one kind only.
    if grep "^scene render:   environment " "$tmp/pool.log" | grep -v ": not used, not loaded$" |
       grep -Eq ": [a-z]+ [a-z]+"; then
        bad "pool: an environment loaded as more than one kind: $(grep '^scene render:   environment ' "$tmp/pool.log")"
    fi
fi

# --- a scene of unused things -------------------------------------------
cat > "$tmp/unused.json" <<'EOF'
{
  "camera": { "position": [0, 0, 9], "look_at": [0, 0, 0] },
  "lights": [ { "position": [10, 10, 10], "color": [1, 1, 1] } ],
  "textures": {
    "bricks": { "generate": "bricks" },
    "bricks_n": { "generate": "bricks_normal" },
    "missing": "textures/this_file_does_not_exist.png"
  },
  "environments": { "unused_sky": { "spheremap": "textures/no_such_spheremap.png" } },
  "materials": {
    "bumpy": { "texture": "bricks", "effect": { "name": "bump", "normal_map": "bricks_n" } },
    "plain": { "diffuse": [0.8, 0.3, 0.2] },
    "never": { "texture": "missing",
               "effect": { "name": "no_such_effect", "anything": 1 } }
  },
  "objects": [
    { "type": "sphere", "center": [-2, 0, 0], "radius": 1.5, "material": "bumpy" },
    { "type": "sphere", "center": [2, 0, 0], "radius": 1.5, "material": "plain" }
  ]
}
EOF
if plan unused "$tmp/unused.json"; then
    ok "unused: renders although an unused texture file, environment file and effect do not exist"
    if has unused "effects loaded: 2" && grep -q "^scene render:   effect bump (" "$tmp/unused.log" &&
       grep -q "^scene render:   effect phong (" "$tmp/unused.log" && ! grep -q "no_such_effect" "$tmp/unused.log"; then
        ok "unused: only bump and phong loaded, not the unused material's effect"
    else
        bad "unused effects:"; cat "$tmp/unused.log"
    fi
    if has unused "textures loaded: 2 of 3 declared" &&
       grep -qx "scene render:   texture missing: .*this_file_does_not_exist.png (not used, not loaded)" "$tmp/unused.log" &&
       has unused "environments loaded: 0 of 1 declared" &&
       has unused "  environment unused_sky: not used, not loaded"; then
        ok "unused: the unused texture and environment are not loaded"
    else
        bad "unused resources:"; cat "$tmp/unused.log"
    fi
    if has unused "objects with tangents: 1 of 2" &&
       has unused "  object 0 (sphere, material bumpy): position normal uv tangent" &&
       has unused "  object 1 (sphere, material plain): position normal uv"; then
        ok "unused: tangents for the bump sphere only"
    else
        bad "unused tangents:"; cat "$tmp/unused.log"
    fi
    # Generated textures only and PNG output: OpenImageIO is needed for the
    # output alone, not for any input.
    if grep -q "^scene render: assets: .* (image module not loaded[,)]" "$tmp/unused.log"; then
        ok "unused: no image file read, so the image module was not loaded for assets"
    else
        bad "unused: $(grep '^scene render: assets' "$tmp/unused.log")"
    fi
fi

# --- one kind of an environment: the one the effects sample -------------
if [ -f scenes/thinfilm.json ]; then
    for kind in spheremap cubemap analytic; do
        if plan "env_$kind" scenes/thinfilm.json --set quality.environment=$kind; then
            if has "env_$kind" "environments loaded: 1 of 1 declared" &&
               has "env_$kind" "  environment sky: $kind"; then
                ok "thinfilm scene with quality.environment=$kind loads the sky as $kind only"
            else
                bad "environment kinds ($kind): $(grep 'environment' "$tmp/env_$kind.log")"
            fi
        fi
    done
fi

# --- and only the lookups of the kinds bound: SCN_ENV_KINDS ---------------
# A copy of the fresnel effect whose fragment shader refuses to compile
# when the analytic sky's branch is compiled in: the pool binds a sphere
# map to it, so it must render; with quality.environment=analytic it must
# fail with that message (the define follows the binding, not a constant).
mkdir -p "$tmp/fx/fresnel"
cp build/lib/scene/effects/fresnel/* "$tmp/fx/fresnel/"
{
    printf '#include "common.glsl"\n#if SCN_ENV_MAY_BE(3)\n'
    printf '#error the analytic sky compiled in\n#endif\n'
    cat build/lib/scene/effects/fresnel/fresnel.frag
} > "$tmp/fx/fresnel/fresnel.frag"
if "$bin" render scenes/pool.json --effects "$tmp/fx" --size 80x60 -o "$tmp/kinds.png" \
    >"$tmp/kinds.log" 2>&1; then
    ok "pool: the sphere-mapped water's program has no analytic-sky branch"
else
    bad "pool with the sky-refusing fresnel: $(cat "$tmp/kinds.log")"
fi
if "$bin" render scenes/pool.json --effects "$tmp/fx" --size 80x60 -o "$tmp/kinds_sky.png" \
    --set quality.environment=analytic >"$tmp/kinds_sky.log" 2>&1; then
    bad "quality.environment=analytic compiled the fresnel program without the sky"
elif grep -q "the analytic sky compiled in" "$tmp/kinds_sky.log" && [ ! -e "$tmp/kinds_sky.png" ]; then
    ok "pool with quality.environment=analytic: the sky's branch is compiled in"
else
    bad "analytic: unexpected failure: $(cat "$tmp/kinds_sky.log")"
fi

if [ $failures -ne 0 ]; then
    echo "only_what_needed: $failures check(s) failed"
    exit 1
fi
echo "only_what_needed: all checks passed"
