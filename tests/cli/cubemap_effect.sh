#!/bin/sh
# cubemap_effect.sh -- the cubemap effect from the command line: listed with
# its parameters; its test scenes render with every pixel finite and without
# the "glEnable not found" warning (its create callback found the entry
# point that turns seamless cube filtering on); the analytic sky can replace
# the cube map by the quality knob alone (a different picture, still
# finite); and r0_override reaches the shader (a mirror, R0 = 1, against
# R0 = 0: a different picture; tests/unit/test_fresnel_mirror.c checks the
# values). Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
unset SCENE_EFFECT_PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

"$bin" effects >"$tmp/effects.txt" 2>&1
if grep -q "^cubemap — " "$tmp/effects.txt" &&
   grep -Eq "^  environment +environment default \(required\), kinds: cubemap analytic" "$tmp/effects.txt" &&
   grep -Eq "^  exact +bool +default false" "$tmp/effects.txt" &&
   grep -Eq "^  r0_override +float +default -1, range \[-1, 1\]" "$tmp/effects.txt"; then
    ok "scene effects lists cubemap with environment (cube map, analytic), exact and r0_override"
else
    bad "scene effects output:"; cat "$tmp/effects.txt"
fi

for s in tests/scenes/cubemap_*.json; do
    if "$bin" render "$s" --check-finite -o "$tmp/finite.png" >"$tmp/finite.log" 2>&1 &&
       ! grep -q "glEnable not found" "$tmp/finite.log"; then
        ok "$s: renders, every pixel finite, seamless filtering enabled"
    else
        bad "$s: $(cat "$tmp/finite.log")"
    fi
done

# The analytic sky in place of the cube map: quality knob only.
s=tests/scenes/cubemap_spheres.json
"$bin" render "$s" -o "$tmp/cube.png" >/dev/null 2>&1
if "$bin" render "$s" --check-finite -o "$tmp/analytic.png" --set quality.environment=analytic \
        >"$tmp/an.log" 2>&1 &&
   ! "$bin" compare "$tmp/cube.png" "$tmp/analytic.png" --warn 0 --fail 0 --fraction 0 >/dev/null 2>&1; then
    ok "quality.environment=analytic: the cube map replaced by the shader's sky, finite"
else
    bad "analytic: $(cat "$tmp/an.log")"
fi

# A mirror against R0 = 0 (then R = (1 - cos)^5: only the rim reflects).
cat > "$tmp/r0.json" <<EOF
{
  "camera": { "position": [0, 0.5, 5], "look_at": [0, 0, 0] },
  "image": { "width": 96, "height": 72 },
  "environments": { "sky": { "generate": "sky", "size": 64 } },
  "materials": { "m": { "diffuse": [0, 0, 0],
                        "effect": { "name": "cubemap", "environment": "sky", "r0_override": 1 } } },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1.5, "material": "m" } ]
}
EOF
"$bin" render "$tmp/r0.json" -o "$tmp/mirror.png" >/dev/null 2>&1
"$bin" render "$tmp/r0.json" -o "$tmp/r0.png" --set materials.m.effect.r0_override=0 >/dev/null 2>&1
"$bin" compare "$tmp/mirror.png" "$tmp/r0.png" --diff "$tmp/diff.png" >"$tmp/r0.log" 2>&1
if grep -q "^FAIL" "$tmp/r0.log"; then
    ok "r0_override 0 darkens the mirror ($(sed 's/^FAIL: //' "$tmp/r0.log"))"
else
    bad "r0_override 0 vs 1: $(cat "$tmp/r0.log")"
fi

if [ $failures -ne 0 ]; then
    echo "cubemap_effect: $failures check(s) failed"
    exit 1
fi
echo "cubemap_effect: all checks passed"
