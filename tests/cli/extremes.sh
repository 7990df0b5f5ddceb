#!/bin/sh
# extremes.sh -- every tests/scenes/extreme_*.json (camera inside a sphere,
# grazing angles, lights behind and on surfaces, the sphere map's
# singularity, 1x1 and odd-sized textures, near/far 1e6, radii 1e-4 and 1e6,
# 3 and 4096 slices, flat and 1e6-frequency water, ...) renders into a float
# target with zero NaN or Inf pixels (`scene render --check-finite`), once as
# written and once with every non-default quality path switched on. And the
# check itself can fail: a test effect that writes sqrt(-1) or 1/0 must be
# reported, with exit 1 and no image written.
# Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "extremes: no $bin (run make)"; exit 1; }
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0}"
T=$(mktemp -d "${TMPDIR:-/tmp}/extremes.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM

# Every non-default path at once: Gouraud lighting, ray-cast sphere
# impostors, finite-difference water normals, exact Fresnel, per-face
# tangents, the analytic environment, 4x MSAA.
variant="--set quality.lighting=per_vertex --set quality.sphere_impostor=true
         --set quality.water_normals=finite_difference --set quality.fresnel=exact
         --set quality.tangents=per_face --set quality.environment=analytic
         --set quality.msaa=4"

pass=0
fail=0
skip=0
# Each mode first renders every scene in one batch (`scene render a.json
# b.json ... -o DIR/`: one process and GL context, each scene drawn as a
# render of its own would be; 0.6 s of CPU against 7 s for 19 processes).
# A batch that passes, silent and with every picture written, passes each
# of its scenes: --check-finite fails the batch on any scene's non-finite
# pixel, and a scene whose effect is not built fails it too. Only when a
# batch fails are its scenes rendered one by one, to name the culprit (and
# to skip, by name, a scene for an effect not built yet).
mkdir "$T/plain" "$T/variant" || exit 1
batch_ok=0
for mode in plain variant; do
    opts=""
    [ "$mode" = variant ] && opts=$variant
    # shellcheck disable=SC2086 # the options are split on purpose
    if "$bin" render tests/scenes/extreme_*.json -q -o "$T/$mode/" --check-finite $opts \
        2>"$T/log" && [ ! -s "$T/log" ]; then
        batch_ok=$((batch_ok + 1))
    else
        echo "the $mode batch failed, rendering its scenes one by one: $(head -c 300 "$T/log")"
    fi
done
for scene in tests/scenes/extreme_*.json; do
    [ -f "$scene" ] || continue
    name=$(basename "$scene" .json)
    if [ "$batch_ok" -eq 2 ]; then
        for mode in plain variant; do
            if [ -s "$T/$mode/$name.png" ]; then
                echo "ok   $name ($mode): every pixel finite"
                pass=$((pass + 1))
            else
                echo "FAIL $name ($mode): no image from the batch"
                fail=$((fail + 1))
            fi
        done
        continue
    fi
    # A scene for an effect that is not built yet (another engineer's work
    # in progress) is skipped, by name, never silently.
    if ! "$bin" check "$scene" >/dev/null 2>"$T/check.log"; then
        if grep -q "no effect named" "$T/check.log"; then
            echo "SKIP $name: $(cat "$T/check.log")"
            skip=$((skip + 1))
            continue
        fi
    fi
    for mode in plain variant; do
        opts=""
        [ "$mode" = variant ] && opts=$variant
        out="$T/$name.$mode.png"
        # shellcheck disable=SC2086 # the options are split on purpose
        if "$bin" render "$scene" -o "$out" --check-finite $opts 2>"$T/log"; then
            if [ -s "$T/log" ] || [ ! -s "$out" ]; then
                echo "FAIL $name ($mode): no image or a message: $(cat "$T/log")"
                fail=$((fail + 1))
            else
                echo "ok   $name ($mode): every pixel finite"
                pass=$((pass + 1))
            fi
        else
            echo "FAIL $name ($mode): $(cat "$T/log")"
            fail=$((fail + 1))
        fi
    done
done

# --- the check can fail: effects that write NaN and Inf into a float target
for kind in nan inf; do
    fx="$T/effects/bad$kind"
    mkdir -p "$fx"
    cat > "$fx/bad$kind.c" <<EOF
/* bad$kind.c -- test effect: every pixel it covers is non-finite. */
#include "effect.h"
static const struct fx_param params[] = {
    {.name = "zero", .type = FX_PARAM_FLOAT, .def = {0}, .min = 0, .max = 0,
     .doc = "always 0, a uniform so the compiler cannot fold the result"},
};
static const struct fx_effect effect = {
    .size = sizeof(struct fx_effect), .abi_minor = FX_ABI_MINOR, .name = "bad$kind",
    .summary = "writes non-finite colours", .params = params, .param_count = 1,
    .vertex_shader = "bad$kind.vert", .fragment_shader = "bad$kind.frag",
};
FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }
EOF
    cat > "$fx/bad$kind.vert" <<'EOF'
// object -> clip: the surface covers some pixels, nothing else matters.
layout(location = 0) in vec3 a_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
void main() { gl_Position = u_projection * u_model_view * vec4(a_position, 1.0); }
EOF
    if [ "$kind" = nan ]; then
        expr="vec4(sqrt(zero - 1.0))"      # sqrt of a negative number: NaN
    else
        expr="vec4(1.0 / zero)"            # division by zero: +Inf
    fi
    printf '// every pixel %s\nuniform float zero;\nlayout(location = 0) out vec4 frag_color;\nvoid main() { frag_color = %s; }\n' \
        "$kind" "$expr" > "$fx/bad$kind.frag"
    if ! ${CC:-cc} -std=c11 -fPIC -shared -fvisibility=hidden -Icore -o "$fx/bad$kind.so" \
         "$fx/bad$kind.c" -Wl,-z,defs; then
        echo "FAIL bad$kind: cannot build the test effect"
        fail=$((fail + 1))
        continue
    fi
    cat > "$T/bad$kind.json" <<EOF
{
  "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
  "image": { "width": 64, "height": 48 },
  "materials": { "ok": { "diffuse": [1, 1, 1] }, "bad": { "effect": "bad$kind" } },
  "objects": [ { "type": "sphere", "center": [-1.5, 0, 0], "radius": 1, "material": "ok" },
               { "type": "sphere", "center": [1.5, 0, 0], "radius": 1, "material": "bad" } ]
}
EOF
    out="$T/bad$kind.png"
    "$bin" render "$T/bad$kind.json" -o "$out" --check-finite --effects "$T/effects" \
        2>"$T/log"
    rc=$?
    msg=$(cat "$T/log")
    lines=$(wc -l < "$T/log")
    # The right sphere covers roughly pi*r^2 of a 64x48 image at this
    # distance: some hundreds of pixels, never all 3072, never none.
    count=$(printf '%s\n' "$msg" | sed -n 's/.*: \([0-9][0-9]*\) non-finite (NaN or Inf) pixels at time 0; no image written$/\1/p')
    if [ "$rc" -eq 1 ] && [ "$lines" -eq 1 ] && [ -n "$count" ] && [ "$count" -gt 50 ] &&
       [ "$count" -lt 3072 ] && [ ! -e "$out" ]; then
        echo "ok   bad$kind: --check-finite reports $count non-finite pixels, exit 1, no image"
        pass=$((pass + 1))
    else
        echo "FAIL bad$kind: exit $rc, output $( [ -e "$out" ] && echo written || echo absent): $msg"
        fail=$((fail + 1))
    fi
    # Without the check the same scene renders (NaN clamps to 0 in a PNG):
    # the failure above comes from the check, not from the effect.
    if "$bin" render "$T/bad$kind.json" -o "$out" --effects "$T/effects" 2>"$T/log" &&
       [ -s "$out" ]; then
        echo "ok   bad$kind: renders without --check-finite"
        pass=$((pass + 1))
    else
        echo "FAIL bad$kind: does not render without --check-finite: $(cat "$T/log")"
        fail=$((fail + 1))
    fi
done

echo "extremes: $pass passed, $fail failed, $skip skipped"
[ "$fail" -eq 0 ]
