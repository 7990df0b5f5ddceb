#!/bin/sh
# fresnel_effect.sh -- the fresnel effect from the command line: it is
# listed with its parameters; its test scenes (and the reflection-pole
# extreme, where a reflection points at the sphere map's singular
# direction) render with every pixel finite; bad parameters are refused
# with one positioned message and no output; quality.fresnel=exact and the `exact` parameter give the
# same picture, different from Schlick's; and the pool's water switches
# between the fresnel and cubemap effects by one word. Run from the
# repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
unset SCENE_EFFECT_PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

# Listed, with the parameters the scenes use.
"$bin" effects >"$tmp/effects.txt" 2>&1
if grep -q "^fresnel — " "$tmp/effects.txt" &&
   grep -Eq "^  environment +environment default \(required\), kinds: spheremap analytic" "$tmp/effects.txt" &&
   grep -Eq "^  exact +bool +default false" "$tmp/effects.txt" &&
   grep -Eq "^  r0_override +float +default -1, range \[-1, 1\]" "$tmp/effects.txt"; then
    ok "scene effects lists fresnel with environment, exact and r0_override"
else
    bad "scene effects output:"; cat "$tmp/effects.txt"
fi

# Every pixel finite (float target), the singular direction included. All
# the scenes in one batch first (`scene render a.json b.json ... -o DIR/`:
# one process, each scene drawn as a render of its own would be; a scene
# with a non-finite pixel fails the batch); only when it fails is each
# scene rendered alone, to name the one.
finite_scenes="tests/scenes/fresnel_*.json tests/scenes/extreme_reflection_pole.json"
mkdir "$tmp/finite"
# shellcheck disable=SC2086 # the globs expand on purpose
if "$bin" render $finite_scenes --check-finite -q -o "$tmp/finite/" >"$tmp/finite.log" 2>&1; then
    # shellcheck disable=SC2086 # the globs expand on purpose
    for s in $finite_scenes; do
        if [ -s "$tmp/finite/$(basename "$s" .json).png" ]; then
            ok "$s: renders, every pixel finite"
        else
            bad "$s: no picture from the batch: $(cat "$tmp/finite.log")"
        fi
    done
else
    # shellcheck disable=SC2086 # the globs expand on purpose
    for s in $finite_scenes; do
        if "$bin" render "$s" --check-finite -o "$tmp/finite.png" >"$tmp/finite.log" 2>&1; then
            ok "$s: renders, every pixel finite"
        else
            bad "$s: $(cat "$tmp/finite.log")"
        fi
    done
fi

# expect_refusal NAME MATERIAL_JSON ENVIRONMENTS_JSON MESSAGE
expect_refusal() {
    cat > "$tmp/$1.json" <<EOF
{
  "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
  "image": { "width": 64, "height": 48 },
  "environments": $3,
  "materials": { "m": $2 },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m" } ]
}
EOF
    out=$tmp/$1.png
    "$bin" render "$tmp/$1.json" -o "$out" >"$tmp/$1.log" 2>&1
    rc=$?
    if [ $rc -eq 1 ] && grep -qF -- "$4" "$tmp/$1.log" && grep -q "$1.json:[0-9]*:[0-9]*: " "$tmp/$1.log" &&
       [ ! -e "$out" ]; then
        ok "$1: exit 1, no output, \"$4\" at the scene's file:line:col"
    else
        bad "$1: exit $rc, output $([ -e "$out" ] && echo written || echo absent): $(cat "$tmp/$1.log") (expected \"$4\")"
    fi
}
sky='{ "sky": { "generate": "sky", "size": 64 } }'
expect_refusal r0_too_big '{ "effect": { "name": "fresnel", "environment": "sky", "r0_override": 1.5 } }' \
    "$sky" "1.5 is outside [-1, 1]"
expect_refusal exact_not_bool '{ "effect": { "name": "fresnel", "environment": "sky", "exact": 1 } }' \
    "$sky" "expected true or false"
expect_refusal no_environment '{ "effect": { "name": "fresnel" } }' \
    "$sky" "missing required parameter 'environment'"
expect_refusal unknown_environment '{ "effect": { "name": "fresnel", "environment": "nope" } }' \
    "$sky" "no environment named 'nope'"
# Exact Fresnel: the parameter and the quality knob (the core's
# SCN_FRESNEL_EXACT define) give the same picture, and it is not Schlick's.
# Schlick's and the parameter's pictures as one batch (each scene drawn as
# if alone; the parameter written into a copy of the scene, where --set
# would put it), the knob's with its --set alone.
w=tests/scenes/fresnel_water.json
mkdir "$tmp/w" "$tmp/wout" || exit 1
sed 's|"effect": { "name": "fresnel", "environment": "sky" }|"effect": { "name": "fresnel", "environment": "sky", "exact": true }|' \
    "$w" >"$tmp/w/exact_p.json"
grep -q '"exact": true' "$tmp/w/exact_p.json" || bad "the exact parameter was not written into the copy"
"$bin" render "$w" "$tmp/w/exact_p.json" -o "$tmp/wout/" >/dev/null 2>&1
mv "$tmp/wout/fresnel_water.png" "$tmp/schlick.png"
mv "$tmp/wout/exact_p.png" "$tmp/exact_p.png"
"$bin" render "$w" -o "$tmp/exact_q.png" --set quality.fresnel=exact >/dev/null 2>&1
if "$bin" compare "$tmp/exact_q.png" "$tmp/exact_p.png" --warn 0 --fail 0 --fraction 0 >"$tmp/c1.log" 2>&1; then
    ok "quality.fresnel=exact and \"exact\": true render the same"
else
    bad "exact by quality vs by parameter: $(cat "$tmp/c1.log")"
fi
if ! "$bin" compare "$tmp/schlick.png" "$tmp/exact_q.png" --warn 2/255 --fraction 0.001 >"$tmp/c2.log" 2>&1; then
    ok "exact Fresnel differs from Schlick's on the water ($(sed 's/^FAIL: //' "$tmp/c2.log"))"
else
    bad "exact and Schlick render alike: $(cat "$tmp/c2.log")"
fi

# The pool: the water's effect is one word, the rest of the two files is
# the same, and the word can be switched from the command line too.
if [ -f scenes/pool.json ] && [ -f scenes/pool_cubemap.json ]; then
    if sed 's/"name": "fresnel", "environment": "sky"/"name": "cubemap", "environment": "sky"/' scenes/pool.json |
       cmp -s - scenes/pool_cubemap.json; then
        ok "scenes/pool_cubemap.json is scenes/pool.json with fresnel -> cubemap"
    else
        bad "scenes/pool_cubemap.json differs from pool.json by more than the effect's name"
    fi
    "$bin" render scenes/pool.json -o "$tmp/pool_set.png" --size 200x150 \
        --set materials.water.effect.name=cubemap >"$tmp/p1.log" 2>&1
    # The two files as they are, in one batch (each scene drawn as if alone).
    mkdir "$tmp/pools" || exit 1
    "$bin" render scenes/pool_cubemap.json scenes/pool.json -o "$tmp/pools/" --size 200x150 >"$tmp/p2.log" 2>&1
    cp "$tmp/p2.log" "$tmp/p3.log"
    mv "$tmp/pools/pool_cubemap.png" "$tmp/pool_cube.png"
    mv "$tmp/pools/pool.png" "$tmp/pool_fresnel.png"
    if "$bin" compare "$tmp/pool_cube.png" "$tmp/pool_set.png" --warn 0 --fail 0 --fraction 0 >"$tmp/c3.log" 2>&1; then
        ok "--set materials.water.effect.name=cubemap renders pool_cubemap.json"
    else
        bad "pool with --set vs pool_cubemap.json: $(cat "$tmp/c3.log" "$tmp/p1.log" "$tmp/p2.log")"
    fi
    # Sphere map against cube map of the same sky: close (both sample one
    # environment) but not the same picture.
    if "$bin" compare "$tmp/pool_fresnel.png" "$tmp/pool_cube.png" --warn 16/255 --fail 64/255 --fraction 0.01 >"$tmp/c4.log" 2>&1 &&
       ! "$bin" compare "$tmp/pool_fresnel.png" "$tmp/pool_cube.png" --warn 0 --fail 0 --fraction 0 >/dev/null 2>&1; then
        ok "the pool's water by sphere map and by cube map: close, not identical ($(cat "$tmp/c4.log"))"
    else
        bad "pool fresnel vs cubemap: $(cat "$tmp/c4.log" "$tmp/p3.log")"
    fi
else
    bad "scenes/pool.json or scenes/pool_cubemap.json is missing"
fi

if [ $failures -ne 0 ]; then
    echo "fresnel_effect: $failures check(s) failed"
    exit 1
fi
echo "fresnel_effect: all checks passed"
