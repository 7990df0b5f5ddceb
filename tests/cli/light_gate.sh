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

PLANE='[ { "type": "quad", "corner": [-10, 0, -10], "edge_u": [20, 0, 0],
           "edge_v": [0, 0, 20], "normal": [0, 1, 0], "material": "MAT" } ]'
TILTED='[ { "type": "quad", "corner": [-10, -10, 10], "edge_u": [20, 0, 0],
            "edge_v": [0, 20, -20], "material": "MAT" } ]'
SPHERE='[ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "MAT" } ]'
objects() { echo "$1" | sed "s/MAT/$2/"; }

# Every scene is written first into $T/s/, then rendered in one batch per
# option list (per pixel, per vertex, impostor) into $T/<mode>/<name>.png:
# three processes instead of one per picture, the generated normal map made
# once a batch. A batch renders each scene as a render of its own would
# (tests/cli/render_batch.sh). The lights of one plane share one unlit
# picture (the same camera, objects and options), compared with each.
mkdir "$T/s" "$T/pixel" "$T/vertex" "$T/impostor"
# (1) the light in a horizontal plane: far behind it, and on it in view.
n=0
for light in '[0, 0, -30]' '[3, 0, -1]' '[-40, 0, 25]'; do
    n=$((n + 1))
    scene "$T/s/plane$n.json" '[0, 3, 8]' '[0, 0, 0]' "[ { \"position\": $light } ]" \
        "$(objects "$PLANE" m)"
done
scene "$T/s/plane_dark.json" '[0, 3, 8]' '[0, 0, 0]' '[]' "$(objects "$PLANE" m)"
# (2) a tilted plane through the origin, normal (0, 1, 1)/sqrt 2; the
# lights satisfy y + z = 0.
n=0
for light in '[0, 20, -20]' '[7, -3, 3]'; do
    n=$((n + 1))
    scene "$T/s/tilted$n.json" '[0, 4, 8]' '[0, 0, 0]' "[ { \"position\": $light } ]" \
        "$(objects "$TILTED" m)"
done
scene "$T/s/tilted_dark.json" '[0, 4, 8]' '[0, 0, 0]' '[]' "$(objects "$TILTED" m)"
# (3) the sphere's terminator: the light far along +x, the camera on -x.
# Every visible point has N.L < -0.09 (the camera at distance 10 sees
# n_x < -0.1; the light at distance 100 lights n_x > 0.01), and at the rim
# R = -L points at the camera: an open gate would draw a bright ring.
scene "$T/s/back.json" '[-10, 0, 0]' '[0, 0, 0]' '[ { "position": [100, 0, 0] } ]' \
    "$(objects "$SPHERE" m)"
scene "$T/s/back_dark.json" '[-10, 0, 0]' '[0, 0, 0]' '[]' "$(objects "$SPHERE" m)"
# The same light seen from the front-right: the lit side keeps its
# highlight (white, shininess 10: close to 255/255 where it peaks).
scene "$T/s/side.json" '[0, 0, 10]' '[0, 0, 0]' '[ { "position": [100, 0, 0] } ]' \
    "$(objects "$SPHERE" m)"
scene "$T/s/side_dark.json" '[0, 0, 10]' '[0, 0, 0]' '[]' "$(objects "$SPHERE" m)"
# (4) bump, a flat normal map, the light in the plane.
n=0
for light in '[0, 0, -30]' '[3, 0, -1]'; do
    n=$((n + 1))
    scene "$T/s/bump$n.json" '[0, 3, 8]' '[0, 0, 0]' "[ { \"position\": $light } ]" \
        "$(objects "$PLANE" b)"
done
scene "$T/s/bump_dark.json" '[0, 3, 8]' '[0, 0, 0]' '[]' "$(objects "$PLANE" b)"

# batch MODE NAME... [-- OPTIONS...]: $T/s/NAME.json for each NAME into $T/MODE/.
batch() {
    mode=$1
    shift
    list=
    while [ $# -gt 0 ] && [ "$1" != -- ]; do list="$list $T/s/$1.json"; shift; done
    [ $# -gt 0 ] && shift
    # shellcheck disable=SC2086 # the scene list is split on purpose
    "$bin" render $list -q -o "$T/$mode/" "$@" 2>"$T/$mode.log" ||
        bad "the $mode batch: $(cat "$T/$mode.log")"
}
batch pixel plane1 plane2 plane3 plane_dark tilted1 tilted2 tilted_dark back back_dark \
    side side_dark bump1 bump2 bump_dark
batch vertex plane1 plane2 plane3 plane_dark tilted1 tilted2 tilted_dark back back_dark \
    side side_dark -- --set quality.lighting=per_vertex
batch impostor back back_dark side side_dark -- --set quality.sphere_impostor=true

# ambient_only WHAT MODE LIT DARK: the two pictures agree to 1/255 on every pixel.
ambient_only() {
    what=$1 lit=$T/$2/$3.png dark=$T/$2/$4.png
    if [ ! -f "$lit" ] || [ ! -f "$dark" ]; then
        bad "$what: render failed: $(cat "$T/$2.log")"
        return
    fi
    if "$bin" compare "$dark" "$lit" --warn 1/255 --fraction 0 --fail 1/255 \
        >"$T/cmp" 2>&1; then
        ok "$what: ambient only ($(head -c 120 "$T/cmp"))"
    else
        bad "$what: lit where N.L <= 0: $(cat "$T/cmp")"
    fi
}

n=0
for light in '[0, 0, -30]' '[3, 0, -1]' '[-40, 0, 25]'; do
    n=$((n + 1))
    ambient_only "plane, light at $light, per pixel" pixel plane$n plane_dark
    ambient_only "plane, light at $light, per vertex" vertex plane$n plane_dark
done
n=0
for light in '[0, 20, -20]' '[7, -3, 3]'; do
    n=$((n + 1))
    ambient_only "tilted plane, light at $light, per pixel" pixel tilted$n tilted_dark
    ambient_only "tilted plane, light at $light, per vertex" vertex tilted$n tilted_dark
done
ambient_only "sphere lit from behind, mesh" pixel back back_dark
ambient_only "sphere lit from behind, impostor" impostor back back_dark
ambient_only "sphere lit from behind, per vertex" vertex back back_dark
for mode in pixel impostor vertex; do
    case $mode in
    pixel) label="(mesh)" ;;
    impostor) label="--set quality.sphere_impostor=true" ;;
    vertex) label="--set quality.lighting=per_vertex" ;;
    esac
    "$bin" compare "$T/$mode/side_dark.png" "$T/$mode/side.png" --fail 150/255 >"$T/cmp" 2>&1
    rc=$?
    if [ "$rc" -eq 1 ]; then
        ok "sphere lit from the side $label: the highlight is there ($(sed 's/^FAIL: //' "$T/cmp" | head -c 60))"
    else
        bad "sphere lit from the side $label: no highlight of 150/255: $(cat "$T/cmp" "$T/$mode.log")"
    fi
done
n=0
for light in '[0, 0, -30]' '[3, 0, -1]'; do
    n=$((n + 1))
    ambient_only "bump plane, light at $light" pixel bump$n bump_dark
done

if [ "$failures" -ne 0 ]; then
    echo "light_gate: $failures failure(s)"
    exit 1
fi
echo "light_gate: all passed"
