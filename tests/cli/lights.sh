#!/bin/sh
# lights.sh -- every light of a scene (issue 25 item 2; core/glsl/lights.glsl):
# point, directional and spot lights, each with colour, intensity and GL's
# falloff, summed by phong and bump (per pixel and per vertex) and by their
# CPU twins. Held to identities that follow from the formulas, not to our
# own pictures:
# (1) linearity: two coincident point lights of colour c draw exactly one
#     light of colour 2c; intensity 2 draws exactly colour 2c; GL's falloff
#     with kc = 4 draws exactly colour c/4 (powers of two: exact in float);
# (2) a directional light is the limit of a point light far along the way
#     toward it: against one 1e5 away, >= 50 dB;
# (3) a spot's cone: with every point inside its inner angle it draws
#     exactly the point light at its place; pointed away (every point
#     outside the outer angle) exactly no light;
# (4) the CPU reference (`scene reference`, sharing no shading code with the
#     GL path) against GL for three lights of the three types, on phong and
#     on bump: >= 45 dB and 40 dB (below, with how they were measured; a
#     light left out of either side drops far below: the controls drop the
#     GL side's third light);
# (5) per-vertex lighting (quality.lighting per_vertex) sums the lights as
#     well: two coincident lights exactly one of double colour.
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lights.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
die() { echo "lights: $*"; exit 1; }
mkdir -p "$tmp/out" || die "cannot make $tmp/out"
compare() { "$bin" compare "$tmp/out/$1.png" "$tmp/out/$2.png" 2>&1; }
psnr_of() { echo "$1" | sed -n 's/.*PSNR \([^ ]*\) .*/\1/p'; }
at_least() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a == "inf" || a + 0 >= b + 0) }'; }
same() { # A B WHAT
    c=$(compare "$1" "$2")
    case $c in identical*) ok "$3 (byte-identical)" ;; *) bad "$3: $c" ;; esac
}

# A sphere and a floor quad, phong; LIGHTS is the "lights" array's body,
# EXTRA more top-level members.
scene() { # NAME LIGHTS [EXTRA]
    cat > "$tmp/$1.json" <<JSON
{ "camera": { "position": [0, 2, 6], "look_at": [0, 0, 0], "fov": 45 },
  "image": { "width": 80, "height": 60 }, "ambient": [0.1, 0.1, 0.1] ${3:-},
  "lights": [ $2 ],
  "materials": { "m": { "ambient": [0.6, 0.5, 0.4], "diffuse": [0.6, 0.5, 0.4],
                        "specular": [0.5, 0.5, 0.5], "shininess": 24 } },
  "objects": [
    { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m" },
    { "type": "quad", "corner": [-3, -1, 3], "edge_u": [6, 0, 0], "edge_v": [0, 0, -6],
      "normal": [0, 1, 0], "material": "m" } ] }
JSON
}
P='"position": [2, 3, 2]'
scene one "{ $P, \"color\": [0.8, 0.6, 0.4] }"
scene two "{ $P, \"color\": [0.4, 0.3, 0.2] }, { $P, \"color\": [0.4, 0.3, 0.2] }"
scene intensity "{ $P, \"color\": [0.4, 0.3, 0.2], \"intensity\": 2 }"
scene quarter "{ $P, \"color\": [0.2, 0.15, 0.1] }"
scene falloff "{ $P, \"color\": [0.8, 0.6, 0.4], \"attenuation\": [4, 0, 0] }"
# The direction toward the light (2, 3, 2), unit, and a point light 1e5
# along it.
scene directional '{ "type": "directional", "direction": [-2, -3, -2], "color": [0.8, 0.6, 0.4] }'
scene far '{ "position": [48507.125007, 72760.687511, 48507.125007], "color": [0.8, 0.6, 0.4] }'
# A spot at the light's place pointed at the sphere, its inner cone (80
# degrees) holding everything in view; the same pointed away.
scene spot_in "{ \"type\": \"spot\", $P, \"direction\": [-2, -3, -2], \"inner_angle\": 80, \"outer_angle\": 89, \"color\": [0.8, 0.6, 0.4] }"
scene spot_away "{ \"type\": \"spot\", $P, \"direction\": [2, 3, 2], \"inner_angle\": 10, \"outer_angle\": 20, \"color\": [0.8, 0.6, 0.4] }"
scene dark "{ $P, \"color\": [0, 0, 0] }"
vertex='"quality": { "lighting": "per_vertex", "sphere_slices": 24, "sphere_stacks": 12 },'
scene v_one "{ $P, \"color\": [0.8, 0.6, 0.4] }" ", $vertex \"time\": 0"
scene v_two "{ $P, \"color\": [0.4, 0.3, 0.2] }, { $P, \"color\": [0.4, 0.3, 0.2] }" ", $vertex \"time\": 0"
# (4) three lights, one of each type, and the same with the third left out.
three='{ "position": [2, 3, 2], "color": [0.5, 0.4, 0.3] },
  { "type": "directional", "direction": [1, -1, -0.5], "color": [0.2, 0.3, 0.4], "intensity": 1.5 },
  { "type": "spot", "position": [-2, 3, 1], "direction": [1, -1.5, -0.5], "inner_angle": 15,
    "outer_angle": 35, "color": [0.6, 0.6, 0.2], "attenuation": [1, 0.05, 0.01] }'
two_of_three='{ "position": [2, 3, 2], "color": [0.5, 0.4, 0.3] },
  { "type": "directional", "direction": [1, -1, -0.5], "color": [0.2, 0.3, 0.4], "intensity": 1.5 }'
hq='"quality": { "sphere_slices": 512, "sphere_stacks": 256, "msaa": 8 },'
scene three "$three" ", $hq \"time\": 0"
scene three_minus "$two_of_three" ", $hq \"time\": 0"
# Bump: the same three lights on a bumped quad (a generated normal map).
cat > "$tmp/bump3.json" <<JSON
{ "camera": { "position": [0, 2.5, 4], "look_at": [0, 0, 0], "fov": 45 },
  "image": { "width": 80, "height": 60 }, "ambient": [0.1, 0.1, 0.1],
  "quality": { "msaa": 8, "filter": "trilinear" },
  "lights": [ $three ],
  "textures": { "n": { "generate": "bumps_normal", "width": 32, "height": 32 } },
  "materials": { "b": { "ambient": [0.6, 0.5, 0.4], "diffuse": [0.6, 0.5, 0.4],
                        "specular": [0.4, 0.4, 0.4], "shininess": 16,
                        "effect": { "name": "bump", "normal_map": "n", "self_shadow": 0 } } },
  "objects": [ { "type": "quad", "corner": [-2, 0, 2], "edge_u": [4, 0, 0], "edge_v": [0, 0, -4],
                 "normal": [0, 1, 0], "material": "b" } ] }
JSON

# The bump scene with the third light left out, for its control.
cat > "$tmp/bump3_minus.json" <<JSON
$(sed -n '1,3p' "$tmp/bump3.json")
  "lights": [ $two_of_three ],
$(sed -n '/"textures"/,$p' "$tmp/bump3.json")
JSON

set -- one two intensity quarter falloff directional far spot_in spot_away dark v_one v_two \
    three three_minus bump3 bump3_minus
files=""
for n in "$@"; do files="$files $tmp/$n.json"; done
# shellcheck disable=SC2086 # the scene list, split on purpose
"$bin" render $files -o "$tmp/out/" 2>"$tmp/batch.log" ||
    die "the batch failed: $(cat "$tmp/batch.log")"
"$bin" reference "$tmp/three.json" -o "$tmp/out/three_ref.png" --samples 4 2>"$tmp/ref.log" &&
    "$bin" reference "$tmp/bump3.json" -o "$tmp/out/bump3_ref.png" --samples 4 2>>"$tmp/ref.log" ||
    die "the reference failed: $(cat "$tmp/ref.log")"

same two one "(1) two coincident lights of colour c == one of colour 2c"
same intensity one "(1) intensity 2 == colour doubled"
same falloff quarter "(1) GL falloff kc = 4 == colour / 4"
c=$(compare directional far)
p=$(psnr_of "$c")
if at_least "$p" 50; then
    ok "(2) a directional light == a point light 1e5 along it ($p dB)"
else
    bad "(2) directional against the far point light: $c"
fi
same spot_in one "(3) a spot with everything inside its inner cone == the point light"
same spot_away dark "(3) a spot pointed away == no light"
same v_two v_one "(5) per vertex: two coincident lights == one of double colour"
# Floors: phong 45 dB (reference_vs_gl.sh's; measured 46.5); bump 40 dB:
# its normal map is filtered differently on the two sides (GL's trilinear
# mip chain, the reference's bilinear texel), an error each light adds to
# (measured 48.1 dB with the point light alone, 48.3 the directional alone,
# 51.6 the spot alone, 42.7 all three); a light left out: 26.6 and below.
for pair in "three three_ref 45" "bump3 bump3_ref 40"; do
    set -- $pair
    c=$(compare "$1" "$2")
    p=$(psnr_of "$c")
    if at_least "$p" "$3"; then
        ok "(4) $1: the CPU reference against GL, three lights of three types ($p dB, floor $3)"
    else
        bad "(4) $1: the CPU reference against GL (floor $3 dB): $c"
    fi
done
for pair in "three_minus three_ref 45" "bump3_minus bump3_ref 40"; do
    set -- $pair
    c=$(compare "$1" "$2")
    if at_least "$(psnr_of "$c")" "$3"; then
        bad "(4) control: $1 (GL without its spot) passed against the reference"
    else
        xfail "(4) control: $1, GL without its third light, is far from the reference ($(psnr_of "$c") dB)"
    fi
done

[ "$failures" -eq 0 ] || { echo "lights: $failures failed"; exit 1; }
echo "lights: all checks passed"
