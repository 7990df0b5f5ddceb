#!/bin/sh
# light_gate.sh -- no specular (and no diffuse) where N.L <= 0, robustly, in
# every built-in effect that lights (phong, bump; thinfilm has no specular
# term, fresnel/cubemap/background ignore lights): a light EXACTLY in the
# surface's plane gives the ambient term only, whatever the float rounding
# of N.L (core/glsl/phong.glsl, "the gate"). Asserted by rendering each
# scene twice, with its light and with no light at all (the ambient term
# alone, the same arithmetic): the two must agree to 1/255 on every pixel.
#   (1) a horizontal plane, the light in it far behind (the mirror direction
#       R = -L then points at the camera: an open gate draws a lobe) and
#       close by in the view, per pixel and per vertex;
#   (2) a tilted plane (normal (0, 1, 1)/sqrt 2), the light in it;
#   (3) a sphere lit from behind, its terminator on the rim the camera sees,
#       as a mesh and as an impostor: ambient only; and seen from the lit
#       side, the highlight is still there (at least 150/255 above ambient);
#   (4) bump (strength 0: the flat normal) with the light in the plane: ambient only
#       with the default self-shadow ramp.
# It can fail: with the margin set to 0 in phong.glsl (the bare N.L > 0
# gate) the plane with the light far behind differed by up to 166/255 on
# 5.5% of its pixels, the light on the plane by 91/255, the tilted plane by
# 13-16/255 (llvmpipe).
# Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "light_gate: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/light_gate.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM

# scene FILE CAMERA_POS LOOK_AT LIGHTS OBJECTS [EXTRA]: a 320x240 scene,
# scene ambient 0.2, a white untextured phong material "m" and a bump
# material "b" (strength 0: exactly the flat normal (0, 0, 1) whatever the
# map) -- LIGHTS is the JSON list.
scene() {
    cat > "$1" <<EOF
{
  "camera": { "position": $2, "look_at": $3, "up": [0, 1, 0], "fov": 60,
              "near": 0.1, "far": 1000 },
  "image": { "width": 320, "height": 240 },
  "ambient": [0.2, 0.2, 0.2],
  "lights": $4,
  "textures": { "bumps": { "generate": "bumps_normal" } },
  "materials": {
    "m": { "ambient": [1, 1, 1], "diffuse": [1, 1, 1], "specular": [1, 1, 1],
           "shininess": 10 },
    "b": { "ambient": [1, 1, 1], "diffuse": [1, 1, 1], "specular": [1, 1, 1],
           "shininess": 10, "effect": { "name": "bump", "normal_map": "bumps", "strength": 0 } }
  },
  "objects": $5
}
EOF
}

# render_dark SCENE [render options]: SCENE (the unlit one) into
# $T/dark.png. Several checks share one unlit picture (the three lights of
# each plane below, with the same camera and options), so each distinct
# scene and option list is rendered once and copied after: a render is
# deterministic (the snapshot goldens rest on it), so the copy is the
# picture a second render would give, and every check still compares its
# own lit render against it.
render_dark() {
    dark_scene=$1
    shift
    key=$({ cat "$dark_scene"; echo "$*"; } | cksum | cut -d' ' -f1)
    if [ ! -f "$T/dark.$key.png" ]; then
        "$bin" render "$dark_scene" -o "$T/dark.$key.tmp.png" "$@" &&
            mv "$T/dark.$key.tmp.png" "$T/dark.$key.png" || return 1
    fi
    cp "$T/dark.$key.png" "$T/dark.png"
}

# ambient_only WHAT SCENE_WITH_LIGHT SCENE_WITHOUT [render options]
ambient_only() {
    what=$1 lit=$2 dark=$3
    shift 3
    # shellcheck disable=SC2068 # options are split on purpose
    if ! "$bin" render "$lit" -o "$T/lit.png" $@ 2>"$T/log" ||
        ! render_dark "$dark" $@ 2>>"$T/log"; then
        bad "$what: render failed: $(cat "$T/log")"
        return
    fi
    if "$bin" compare "$T/dark.png" "$T/lit.png" --warn 1/255 --fraction 0 --fail 1/255 \
        >"$T/cmp" 2>&1; then
        ok "$what: ambient only ($(head -c 120 "$T/cmp"))"
    else
        bad "$what: lit where N.L <= 0: $(cat "$T/cmp")"
    fi
}

PLANE='[ { "type": "quad", "corner": [-10, 0, -10], "edge_u": [20, 0, 0],
           "edge_v": [0, 0, 20], "normal": [0, 1, 0], "material": "MAT" } ]'
TILTED='[ { "type": "quad", "corner": [-10, -10, 10], "edge_u": [20, 0, 0],
            "edge_v": [0, 20, -20], "material": "MAT" } ]'
SPHERE='[ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "MAT" } ]'
objects() { echo "$1" | sed "s/MAT/$2/"; }

# (1) the light in a horizontal plane: far behind it, and on it in view.
for light in '[0, 0, -30]' '[3, 0, -1]' '[-40, 0, 25]'; do
    scene "$T/lit.json" '[0, 3, 8]' '[0, 0, 0]' "[ { \"position\": $light } ]" \
        "$(objects "$PLANE" m)"
    scene "$T/dark.json" '[0, 3, 8]' '[0, 0, 0]' '[]' "$(objects "$PLANE" m)"
    ambient_only "plane, light at $light, per pixel" "$T/lit.json" "$T/dark.json"
    ambient_only "plane, light at $light, per vertex" "$T/lit.json" "$T/dark.json" \
        --set quality.lighting=per_vertex
done

# (2) a tilted plane through the origin, normal (0, 1, 1)/sqrt 2; the
# lights satisfy y + z = 0.
for light in '[0, 20, -20]' '[7, -3, 3]'; do
    scene "$T/lit.json" '[0, 4, 8]' '[0, 0, 0]' "[ { \"position\": $light } ]" \
        "$(objects "$TILTED" m)"
    scene "$T/dark.json" '[0, 4, 8]' '[0, 0, 0]' '[]' "$(objects "$TILTED" m)"
    ambient_only "tilted plane, light at $light, per pixel" "$T/lit.json" "$T/dark.json"
    ambient_only "tilted plane, light at $light, per vertex" "$T/lit.json" "$T/dark.json" \
        --set quality.lighting=per_vertex
done

# (3) the sphere's terminator: the light far along +x, the camera on -x.
# Every visible point has N.L < -0.09 (the camera at distance 10 sees
# n_x < -0.1; the light at distance 100 lights n_x > 0.01), and at the rim
# R = -L points at the camera: an open gate would draw a bright ring.
scene "$T/lit.json" '[-10, 0, 0]' '[0, 0, 0]' '[ { "position": [100, 0, 0] } ]' \
    "$(objects "$SPHERE" m)"
scene "$T/dark.json" '[-10, 0, 0]' '[0, 0, 0]' '[]' "$(objects "$SPHERE" m)"
ambient_only "sphere lit from behind, mesh" "$T/lit.json" "$T/dark.json"
ambient_only "sphere lit from behind, impostor" "$T/lit.json" "$T/dark.json" \
    --set quality.sphere_impostor=true
ambient_only "sphere lit from behind, per vertex" "$T/lit.json" "$T/dark.json" \
    --set quality.lighting=per_vertex
# The same light seen from the front-right: the lit side keeps its
# highlight (white, shininess 10: close to 255/255 where it peaks).
for mode in "" "--set quality.sphere_impostor=true" "--set quality.lighting=per_vertex"; do
    scene "$T/lit.json" '[0, 0, 10]' '[0, 0, 0]' '[ { "position": [100, 0, 0] } ]' \
        "$(objects "$SPHERE" m)"
    scene "$T/dark.json" '[0, 0, 10]' '[0, 0, 0]' '[]' "$(objects "$SPHERE" m)"
    # shellcheck disable=SC2086
    "$bin" render "$T/lit.json" -o "$T/lit.png" $mode 2>"$T/log" &&
        "$bin" render "$T/dark.json" -o "$T/dark.png" $mode 2>>"$T/log"
    "$bin" compare "$T/dark.png" "$T/lit.png" --fail 150/255 >"$T/cmp" 2>&1
    rc=$?
    if [ "$rc" -eq 1 ]; then
        ok "sphere lit from the side ${mode:-(mesh)}: the highlight is there ($(sed 's/^FAIL: //' "$T/cmp" | head -c 60))"
    else
        bad "sphere lit from the side ${mode:-(mesh)}: no highlight of 150/255: $(cat "$T/cmp" "$T/log")"
    fi
done

# (4) bump, a flat normal map, the light in the plane.
for light in '[0, 0, -30]' '[3, 0, -1]'; do
    scene "$T/lit.json" '[0, 3, 8]' '[0, 0, 0]' "[ { \"position\": $light } ]" \
        "$(objects "$PLANE" b)"
    scene "$T/dark.json" '[0, 3, 8]' '[0, 0, 0]' '[]' "$(objects "$PLANE" b)"
    ambient_only "bump plane, light at $light" "$T/lit.json" "$T/dark.json"
done

if [ "$failures" -ne 0 ]; then
    echo "light_gate: $failures failure(s)"
    exit 1
fi
echo "light_gate: all passed"
