#!/bin/sh
# preset_accuracy.sh -- presets never lose accuracy on the backend that runs
# them: `high` and `reference` score at least as well as `default` against
# the CPU reference (`scene reference`, supersampled, double precision) on
#   - the earth (scene 0, at 400x300);
#   - a normal map drawn as plain colour, magnified and head-on (texels
#     larger than pixels: where llvmpipe's anisotropic filter misreads
#     high-contrast texels, up to 8/255 on 0.6% of the pixels here);
#   - tests/scenes/bump_plane_bumps.json (bump glints);
# and impostor spheres with an anisotropic filter asked for by name score
# within 1 dB of impostors with trilinear filtering (on llvmpipe they had
# arcs of dots along the seam: 35.3 dB against 45.2 dB on the earth at
# 400x300; 37.6 against 49.8 at 800x600).
# It can fail: with the presets' anisotropic filter kept on llvmpipe, the
# magnified normal map scored 57.1 dB for `high` against 63.1 dB for
# `default` (docs/tradeoffs.md, "Anisotropic filtering on llvmpipe").
# Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "preset_accuracy: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/preset_accuracy.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
psnr_of() {
    if grep -q '^identical' "$1"; then echo 999; return; fi
    sed -n 's/.*PSNR \([0-9.]*\) dB.*/\1/p' "$1"
}
# at_least A B: A >= B
at_least() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a >= b) }'; }

cat > "$T/normal_map.json" <<'EOF'
{
  "camera": { "position": [0, 0.8, 0.0001], "look_at": [0, 0, 0], "up": [0, 0, -1],
              "fov": 50 },
  "image": { "width": 400, "height": 300 },
  "ambient": [1, 1, 1],
  "textures": { "nm": { "generate": "bricks_normal" } },
  "materials": { "m": { "ambient": [1, 1, 1], "diffuse": [0, 0, 0], "specular": [0, 0, 0],
                        "texture": "nm" } },
  "objects": [ { "type": "quad", "corner": [-2, 0, 2], "edge_u": [4, 0, 0],
                 "edge_v": [0, 0, -4], "material": "m" } ]
}
EOF

# score NAME SCENE OPTIONS...: PSNR of a render against $T/ref.png
score() {
    name=$1 scene=$2
    shift 2
    # shellcheck disable=SC2068 # options are split on purpose
    if ! "$bin" render "$scene" -o "$T/$name.png" --size "$size" $@ 2>"$T/log"; then
        bad "render $name: $(cat "$T/log")"
        echo 0
        return
    fi
    "$bin" compare "$T/ref.png" "$T/$name.png" >"$T/cmp" 2>&1
    psnr_of "$T/cmp"
}

for case in "earth scenes/earth.json 400x300" "normal_map $T/normal_map.json 400x300" \
            "bumps tests/scenes/bump_plane_bumps.json 256x256"; do
    # shellcheck disable=SC2086
    set -- $case
    what=$1 scene=$2 size=$3
    if ! "$bin" reference "$scene" -o "$T/ref.png" --size "$size" --samples 4 2>"$T/log"; then
        bad "$what: reference: $(cat "$T/log")"
        continue
    fi
    # Kept for the impostor check below, which scores against the same
    # reference (same scene, size and samples; the CPU reference is
    # deterministic), so it is ray cast once.
    cp "$T/ref.png" "$T/ref_$what.png"
    d=$(score default "$scene")
    for preset in high reference; do
        p=$(score "$preset" "$scene" --quality "$preset")
        if at_least "$p" "$d"; then
            ok "$what: $preset $p dB >= default $d dB"
        else
            bad "$what: $preset $p dB < default $d dB"
        fi
    done
done

size=400x300
cp "$T/ref_earth.png" "$T/ref.png" || bad "no earth reference from the first check"
tri=$(score impostor_trilinear scenes/earth.json --set quality.sphere_impostor=true)
aniso=$(score impostor_anisotropic scenes/earth.json --set quality.sphere_impostor=true \
        --set quality.filter=anisotropic --set quality.anisotropy=16)
if at_least "$aniso" "$(awk -v t="$tri" 'BEGIN { print t - 1 }')"; then
    ok "earth impostor: anisotropic 16 $aniso dB, trilinear $tri dB (no dots)"
else
    bad "earth impostor: anisotropic 16 $aniso dB, more than 1 dB below trilinear $tri dB"
fi

if [ "$failures" -ne 0 ]; then
    echo "preset_accuracy: $failures failure(s)"
    exit 1
fi
echo "preset_accuracy: all passed"
