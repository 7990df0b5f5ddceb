#!/bin/sh
# phong_convention.sh -- the phong effect's two colour conventions against
# the CPU reference (`scene reference`, which implements them separately in
# double precision, bench/reference_shade.c), on the earth (scene 0) at
# 400x300:
#   (1) the default, GL_SINGLE_COLOR: min(ambient + diffuse + specular, 1)
#       times the texture; and separate_specular (GL_SEPARATE_SPECULAR_COLOR):
#       the specular added after the texture. Each GL render matches the
#       reference of its own convention (>= 45 dB; measured on llvmpipe:
#       48.0 and 48.1 dB) and not the other's (< 30 dB; measured 27.5), so a
#       convention swapped in either renderer fails;
#   (2) the default really multiplies the highlight by the texture: on the
#       dark ocean the separate-specular render is far brighter (the two GL
#       renders differ by more than 150/255 somewhere).
# Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "phong_convention: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/phong_convention.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
psnr_of() {
    if grep -q '^identical' "$1"; then echo 999; return; fi
    sed -n 's/.*PSNR \([0-9.]*\) dB.*/\1/p' "$1"
}
at_least() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a >= b) }'; }

# The earth with its material's effect named, so its parameter can be set;
# the texture path made absolute to the repository's generated texture.
sed -e "s|\"textures/planet.png\"|\"$root/scenes/textures/planet.png\"|" \
    -e 's|"shininess": 18, "texture": "earth" }|"shininess": 18, "texture": "earth", "effect": { "name": "phong" } }|' \
    scenes/earth.json >"$T/earth.json"
grep -q '"name": "phong"' "$T/earth.json" || { bad "could not name the effect in the earth"; exit 1; }

FINE="--size 400x300 --set quality.sphere_slices=512 --set quality.sphere_stacks=256 --set quality.msaa=8"
for sep in false true; do
    set_sep="--set materials.earth.effect.separate_specular=$sep"
    # shellcheck disable=SC2086
    "$bin" render "$T/earth.json" -o "$T/gl_$sep.png" $FINE $set_sep || bad "render $sep"
    # shellcheck disable=SC2086
    "$bin" reference "$T/earth.json" -o "$T/ref_$sep.png" --size 400x300 --samples 4 $set_sep ||
        bad "reference $sep"
done

for pair in "false false match" "true true match" "false true differ" "true false differ"; do
    # shellcheck disable=SC2086
    set -- $pair
    "$bin" compare "$T/ref_$2.png" "$T/gl_$1.png" >"$T/cmp" 2>&1
    p=$(psnr_of "$T/cmp")
    what="GL separate_specular=$1 against the reference with separate_specular=$2"
    if [ -z "$p" ]; then
        bad "$what: no PSNR: $(cat "$T/cmp")"
    elif [ "$3" = match ] && at_least "$p" 45; then
        ok "$what: $p dB >= 45 dB"
    elif [ "$3" = differ ] && ! at_least "$p" 30; then
        ok "$what: $p dB < 30 dB"
    else
        bad "$what: $p dB ($3 expected)"
    fi
done

"$bin" compare "$T/gl_false.png" "$T/gl_true.png" --fail 150/255 >"$T/cmp" 2>&1
if [ $? -eq 1 ]; then
    ok "the highlight is textured by default, white with separate_specular ($(sed 's/^FAIL: //' "$T/cmp" | head -c 40))"
else
    bad "the two conventions do not differ by 150/255: $(cat "$T/cmp")"
fi

if [ "$failures" -ne 0 ]; then
    echo "phong_convention: $failures failure(s)"
    exit 1
fi
echo "phong_convention: all passed"
