#!/bin/sh
# capabilities.sh -- a core feature reaches an effect through the
# capability flag its descriptor declares (effects/README.md,
# "Capabilities"), shown on FX_CAP_WATER_PER_PIXEL with three builds of the
# fresnel effect, the same GLSL each, on the water close-up
# (tests/scenes/fresnel_water.json, per-pixel water normals):
#   - the built-in (declares it): the per-pixel water program, so
#     quality.water_refine changes the picture;
#   - the same without the flag (ABI 1.3): the plain program, so
#     water_refine changes nothing;
#   - the same built as an ABI 1.1 plugin (abi_minor 1, no capabilities
#     to declare): still the per-pixel program it always had, identical to
#     the built-in's picture.
# Run from the repository root (tests/run-all.sh sets SCENE_BIN).
set -u
bin=${SCENE_BIN:-build/bin/scene}
case $bin in /*) ;; *) bin=$(pwd)/$bin ;; esac
CC=${CC:-cc}
unset SCENE_EFFECT_PATH
[ -x "$bin" ] || { echo "capabilities: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/capabilities.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
failures=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; failures=$((failures + 1)); }

scene=tests/scenes/fresnel_water.json

# build NAME SED: fresnel.c edited by SED, built into $T/NAME/fresnel/
build() {
    dir="$T/$1/fresnel"
    mkdir -p "$dir"
    cp build/lib/scene/effects/fresnel/*.vert build/lib/scene/effects/fresnel/*.frag "$dir/"
    sed "$2" effects/fresnel/fresnel.c > "$dir/fresnel.c"
    if cmp -s effects/fresnel/fresnel.c "$dir/fresnel.c"; then
        bad "$1: the edit did not apply"
        return 1
    fi
    # -Ieffects/fresnel: the copy still includes fresnel_mix.h from beside the original.
    $CC -std=c11 -shared -fPIC -fvisibility=hidden -Icore -Ieffects/fresnel -o "$dir/fresnel.so" "$dir/fresnel.c" \
        -Wl,-z,defs 2>"$T/$1.cc.log" || { bad "$1: cc failed: $(cat "$T/$1.cc.log")"; return 1; }
}

# render NAME REFINE [options...]: the close-up into $T/NAME_REFINE.png
render() {
    name=$1
    refine=$2
    shift 2
    "$bin" render "$scene" -o "$T/${name}_$refine.png" --set quality.environment=analytic \
        --set quality.water_normals=per_pixel --set quality.water_resolution=30 \
        --set quality.water_refine="$refine" "$@" 2>"$T/$name.err" ||
        { bad "render $name: $(cat "$T/$name.err")"; return 1; }
}

same() { "$bin" compare "$T/$1.png" "$T/$2.png" 2>&1 | grep -q "max error 0.0/255"; }

no_flag='/\.flags = FX_CAP_WATER_PER_PIXEL/d'
build nocap "$no_flag" &&
build abi11 "$no_flag; s/FX_EFFECT_DESCRIPTOR(/{ .size = sizeof(struct fx_effect), .abi_minor = 1,/; s/\.reference = fresnel_mix_reference);/.reference = fresnel_mix_reference };/" &&
render builtin 0 && render builtin 4 &&
render nocap 0 --effects "$T/nocap" && render nocap 4 --effects "$T/nocap" &&
render abi11 4 --effects "$T/abi11" || { echo "capabilities: $failures check(s) failed"; exit 1; }

if same builtin_0 builtin_4; then
    bad "with FX_CAP_WATER_PER_PIXEL, water_refine 0 and 4 give the same picture"
else
    ok "with FX_CAP_WATER_PER_PIXEL the water is shaded per pixel (water_refine matters)"
fi
if same nocap_0 nocap_4; then
    ok "without the flag the per-pixel water is compiled out (water_refine changes nothing)"
else
    bad "without FX_CAP_WATER_PER_PIXEL, water_refine still changes the picture"
fi
if same builtin_4 nocap_4; then
    bad "the flag makes no difference to the picture"
else
    ok "the flag makes the difference between the two programs"
fi
if same builtin_4 abi11_4; then
    ok "an ABI 1.1 plugin keeps its per-pixel water program: identical to the built-in"
else
    bad "the ABI 1.1 plugin's picture changed: $("$bin" compare "$T/builtin_4.png" "$T/abi11_4.png" 2>&1)"
fi

if [ "$failures" -ne 0 ]; then
    echo "capabilities: $failures check(s) failed"
    exit 1
fi
echo "capabilities: all checks passed"
