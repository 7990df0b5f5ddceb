#!/bin/sh
# thinfilm.sh -- the thin-film effect against the limits its README derives
# from Airy's formula, measured through the fresnel effect (docs/spec.md §7's
# c = c_e R + c_d (1 - R) with the exact Fresnel equations): a film that is
# not there optically -- thickness 0, or the film's index equal to the
# outside medium's or to the substrate's -- must render as exact Fresnel,
# whatever its thickness; a real film (oil, 1.5, on water) must not. The
# spectral sum is converged at the default 16 wavelengths (64 agrees), and
# no pixel is NaN or infinite at grazing angles. Run from the repository
# root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
unset SCENE_EFFECT_PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

# make NAME EFFECT: a sphere on rippled water, both of a water material
# (diffuse (0, 0.2, 0.3), ior 1.33) under EFFECT, the sky generated; render.
make() {
    cat > "$tmp/$1.json" <<EOF
{
  "camera": { "position": [0, 3, -6], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 50 },
  "image": { "width": 200, "height": 150 },
  "environments": { "sky": { "generate": "sky", "size": 256 } },
  "materials": { "w": { "diffuse": [0.0, 0.2, 0.3], "ior": 1.33, "effect": $2 } },
  "objects": [
    { "type": "sphere", "center": [0, 0.5, 0], "radius": 1.5, "material": "w" },
    { "type": "water", "position": [0, 0, 0], "scale": [4, 0.2, 4], "resolution": [100, 100],
      "waves": [ { "origin": [0.3, 0.2], "falloff": 2, "amplitude": 0.3,
                   "time_rate": -6, "frequency": 30 } ], "material": "w" }
  ],
  "quality": { "fresnel": "exact" }
}
EOF
    "$bin" render "$tmp/$1.json" -o "$tmp/$1.png" >"$tmp/$1.log" 2>&1 && return 0
    bad "render $1: $(cat "$tmp/$1.log")"
    return 1
}
# same A B WHAT / differs A B WHAT: scene compare's snapshot policy.
same() {
    if r=$("$bin" compare "$tmp/$1.png" "$tmp/$2.png" 2>&1); then
        ok "$3: $r"
    else
        bad "$3: $r"
    fi
}
differs() {
    if r=$("$bin" compare "$tmp/$1.png" "$tmp/$2.png" 2>&1); then
        bad "$3: $r"
    else
        xfail "$3: $r"
    fi
}

make fresnel '{ "name": "fresnel", "environment": "sky" }' || exit 1
make none '{ "name": "thinfilm", "environment": "sky", "film_ior": 1.5, "thickness": 0, "variation": 0 }' &&
    same fresnel none "thickness 0: the film vanishes, exact Fresnel air -> water"
make air '{ "name": "thinfilm", "environment": "sky", "film_ior": 1.0, "thickness": 700, "variation": 300 }' &&
    same fresnel air "film index = outside index (1.0), 700 nm: exact Fresnel"
make water '{ "name": "thinfilm", "environment": "sky", "film_ior": 1.33, "thickness": 700, "variation": 300 }' &&
    same fresnel water "film index = substrate index (1.33), 700 nm: exact Fresnel"
make oil '{ "name": "thinfilm", "environment": "sky", "film_ior": 1.5 }' &&
    differs fresnel oil "control: a real film (1.5 on water, 380 +- 150 nm) shows interference colours"
make oil64 '{ "name": "thinfilm", "environment": "sky", "film_ior": 1.5, "wavelengths": 64 }' &&
    same oil oil64 "16 wavelengths agree with 64 (the spectral sum is converged)"
make thick '{ "name": "thinfilm", "environment": "sky", "film_ior": 1.5, "thickness": 2000 }' &&
    differs oil thick "control: the thickness matters (2000 nm against 380 nm)"

# Grazing views and a bubble (substrate 1.0, past no critical angle) and a
# film denser than both sides: finite everywhere, in a float target.
cat > "$tmp/grazing.json" <<'EOF'
{
  "camera": { "position": [0, 0.05, -9], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 60 },
  "image": { "width": 160, "height": 120 },
  "background": { "effect": "background", "environment": "sky" },
  "environments": { "sky": { "generate": "sky", "size": 256 } },
  "materials": {
    "bubble": { "ior": 1.0, "effect": { "name": "thinfilm", "environment": "sky", "transmit": true } },
    "dense": { "ior": 1.2, "effect": { "name": "thinfilm", "environment": "sky", "film_ior": 3,
                                       "thickness": 5000, "variation": 5000, "swirl": 100, "lit": true } }
  },
  "lights": [ { "position": [0, 10, -10], "color": [1, 1, 1] } ],
  "objects": [
    { "type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "bubble" },
    { "type": "quad", "corner": [-50, 0, -50], "edge_u": [100, 0, 0], "edge_v": [0, 0, 100],
      "normal": [0, 1, 0], "material": "dense" }
  ]
}
EOF
if "$bin" render "$tmp/grazing.json" --float --check-finite -o "$tmp/grazing.exr" >"$tmp/grazing.log" 2>&1; then
    ok "grazing film, bubble, 5000 nm film of index 3: every pixel finite"
else
    bad "grazing: $(cat "$tmp/grazing.log")"
fi

if [ $failures -ne 0 ]; then
    echo "thinfilm: $failures check(s) failed"
    exit 1
fi
echo "thinfilm: all checks passed"
