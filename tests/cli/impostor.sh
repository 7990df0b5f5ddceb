#!/bin/sh
# impostor.sh -- quality.sphere_impostor: spheres ray-cast in the fragment
# shader (their bounding cube drawn, the exact sphere intersected, its depth
# written) must look like a very finely tessellated mesh (1024 x 512, and
# 2048 x 1024 where two meshes intersect) of the same sphere: on the earth, where a sphere cuts a plane and another
# sphere (the curve where they meet is drawn by the depth test, so it is
# where gl_FragDepth puts it), facing the texture seam, with the near plane
# cutting a sphere open, with the camera inside a sphere, for radii 1e-4
# and 1e6, and beside a mesh sphere of an effect without the capability.
# Each comparison is shown to be able to fail: a coarse mesh, and copies of
# phong with the depth or the seam handling broken, are caught by it. Also:
# -v says which spheres are impostors and why not; a plugin built against
# effect ABI 1.0 (no `flags` in its descriptor) keeps drawing meshes; every
# pixel stays finite; the CPU reference agrees; with Xvfb, hot reload
# rebuilds the impostor program too. Run from the repository root
# (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
CC=${CC:-cc}
unset SCENE_EFFECT_PATH
[ -x "$bin" ] || { echo "impostor: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/impostor.XXXXXX") || exit 1
# The window tests' helpers (start_xvfb, start_view, shot; pid, xpid, tmp),
# for the hot-reload check; its exit trap is replaced by one that also
# removes this test's folder.
. "$(dirname "$0")/support/window.sh"
trap 'kill $pid $xpid 2>/dev/null; rm -rf "$T" "$tmp"' EXIT INT TERM

IMP="--set quality.sphere_impostor=true"
# The mesh the impostor must look like (the knobs of the batch's copies of
# the scenes, below): fine, 1024 x 512, whose chords lie within
# 0.003 px of the sphere at these image sizes (a sphere 300 px across:
# 150 * (1 - cos(pi / 1024))), so the mesh's own error is far below one
# 8-bit level; measured against 2048 x 1024, every PSNR below moved by
# 0.6 dB or less. finest, 2048 x 1024, where the depth test between two
# meshes decides pixels under the snapshot policy: in the depth scene, at
# 1024 x 512 one pixel on the sphere/sphere curve flips (150/255). 1024 x 512 is 4 times cheaper to
# build and draw (the bump sphere's tangents dominate: 2 s a render at
# 2048 x 1024).
fine="sphere_slices=1024 sphere_stacks=512"
finest="sphere_slices=2048 sphere_stacks=1024"

# PSNR in dB from `scene compare`'s report line ("inf" when identical).
psnr_of() {
    if grep -q '^identical' "$1"; then echo inf; return; fi
    sed -n 's/.*PSNR \([0-9.]*\) dB.*/\1/p' "$1"
}
# line_of REPORT ACTUAL: ACTUAL's line of a `scene compare` of several
# ACTUALs, without its "ACTUAL: " prefix (as a compare of that one prints).
line_of() {
    grep -F "$2: " "$1" | sed "s|^$2: ||"
}
# at_least A B: A >= B (A may be "inf")
at_least() { [ "$1" = inf ] || awk -v a="$1" -v b="$2" 'BEGIN { exit !(a >= b) }'; }

# render NAME SCENE OPTIONS...: render into $T/NAME.png, quietly (any
# message is a failure: the extremes test holds the same line).
render() {
    name=$1 scene=$2
    shift 2
    # shellcheck disable=SC2068 # options are split on purpose
    if ! "$bin" render "$scene" -o "$T/$name.png" $@ 2>"$T/$name.log" || [ -s "$T/$name.log" ]; then
        bad "render $name ($scene $*): $(cat "$T/$name.log")"
        return 1
    fi
}

# batch OPTIONS NAME=SCENE...: the scenes rendered with OPTIONS by one
# process (a batch, whose images are byte for byte those of renders alone:
# tests/cli/render_batch.sh), each image then moved to $T/NAME.png; quietly,
# as render(): any message is a failure (a scene's names its file).
batch_n=0
batch() {
    opts=$1
    shift
    batch_n=$((batch_n + 1))
    dir=$T/batch$batch_n
    mkdir "$dir"
    scenes=
    for pair in "$@"; do scenes="$scenes ${pair#*=}"; done
    # shellcheck disable=SC2086 # word lists on purpose
    "$bin" render $scenes -q -o "$dir/" $opts 2>"$dir.log"
    [ -s "$dir.log" ] && bad "render of$scenes ($opts): $(cat "$dir.log")"
    for pair in "$@"; do
        name=${pair%%=*} scene=${pair#*=}
        file=$dir/$(basename "$scene" .json).png
        if [ -f "$file" ]; then mv "$file" "$T/$name.png"; else bad "render $name ($scene $opts): no image"; fi
    done
    return 0
}

# same WHAT EXPECTED ACTUAL [compare options]: pass the snapshot policy (or
# the stated tolerance), print the numbers.
same() {
    what=$1 a=$2 b=$3
    shift 3
    # shellcheck disable=SC2068
    if "$bin" compare "$T/$a.png" "$T/$b.png" $@ >"$T/cmp.txt" 2>&1; then
        ok "$what: $(cat "$T/cmp.txt")"
    else
        bad "$what: $(cat "$T/cmp.txt")"
        "$bin" compare "$T/$a.png" "$T/$b.png" --sheet "${SCENE_BUILD:-build}/impostor_$b.sheet.png" \
            >/dev/null 2>&1
        echo "  sheet (mesh | impostor | difference): ${SCENE_BUILD:-build}/impostor_$b.sheet.png"
    fi
}
# differ WHAT EXPECTED ACTUAL [compare options]: must FAIL the same policy
# (proves the comparison can see the fault).
differ() {
    what=$1 a=$2 b=$3
    shift 3
    # shellcheck disable=SC2068
    if "$bin" compare "$T/$a.png" "$T/$b.png" $@ >"$T/cmp.txt" 2>&1; then
        bad "$what was not caught: $(cat "$T/cmp.txt")"
    else
        xfail "$what is caught: $(cat "$T/cmp.txt")"
    fi
}

# --- -v: which spheres are impostors, and why not ------------------------
# The two -v renders (default options) as one batch, one process instead
# of two: its log says scene by scene (vsection) which spheres are
# impostors and why not; the earth comes second, after a scene with the
# knob on.
# vsection LOG N: the -v lines of a batch's Nth scene (each begins with its
# "quality:" line).
vsection() {
    awk -v n="$2" '/^scene render: quality: / { k++ } k == n' "$1"
}
mkdir "$T/v"
"$bin" render tests/scenes/impostor_mixed.json scenes/earth.json -q -v -o "$T/v/" >"$T/vv.log" 2>&1
vsection "$T/vv.log" 1 >"$T/v.log"
vsection "$T/vv.log" 2 >"$T/v2.log"
if grep -qF "sphere impostors (quality.sphere_impostor): 1 of 2 spheres" "$T/v.log" &&
   grep -qF "object 0: ray-cast impostor (bounding cube, position only)" "$T/v.log" &&
   grep -qF "object 1: drawn as a mesh: effect bump does not declare FX_FLAG_SPHERE_IMPOSTOR" "$T/v.log"; then
    ok "-v: the phong sphere is an impostor, the bump sphere a mesh, and why"
else
    bad "-v output: $(grep -i 'impostor\|mesh' "$T/v.log")"
fi
if [ ! -s "$T/v2.log" ]; then
    bad "-v said nothing of the earth: $(cat "$T/vv.log")"
elif grep -q "sphere impostors\|ray-cast" "$T/v2.log"; then
    bad "-v mentions impostors with quality.sphere_impostor off: $(grep 'impostors\|ray-cast' "$T/v2.log")"
else
    ok "-v says nothing of impostors when the knob is off"
fi

# --- the renders, one batch ----------------------------------------------
# Each render's knobs written into a copy of its scene (variant) rather
# than given by --set, so that all twenty go into one batch: one process
# instead of eight (--set quality.K=V and the scene's "quality": {"K": V}
# are one setting: the ABI checks below compare --set renders with two of
# these copies, identical). The copies live in $T, the earth's texture by
# its absolute path.
# variant NAME SCENE K=V...: $T/sc/NAME.json, SCENE with its quality knobs
# K set to V (the impostor scenes' own sphere_impostor kept unless K names
# it), added to the batch's list (pairs).
mkdir "$T/sc"
pairs=
variant() {
    name=$1 src=$2
    shift 2
    q='' own='"sphere_impostor": true'
    for kv in "$@"; do
        q="$q${q:+, }\"${kv%%=*}\": ${kv#*=}"
        case $kv in sphere_impostor=*) own='' ;; esac
    done
    out=$T/sc/$name.json
    if grep -q '"quality": { "sphere_impostor": true }' "$src"; then
        [ -n "$own" ] && q="$own${q:+, }$q"
        sed "s|\"quality\": { \"sphere_impostor\": true }|\"quality\": { $q }|" "$src" >"$out"
    elif [ -n "$q" ]; then
        sed "1s|^{|{ \"quality\": { $q },|" "$src" >"$out"
    else
        cp "$src" "$out"
    fi
    sed -i "s|\"textures/planet.png\"|\"$root/scenes/textures/planet.png\"|" "$out"
    for kv in "$@"; do
        grep -qF "\"${kv%%=*}\": ${kv#*=}" "$out" || bad "variant $name: no ${kv%%=*} in the copy"
    done
    pairs="$pairs $name=$out"
}
earth=scenes/earth.json
mixed=tests/scenes/impostor_mixed.json depth=tests/scenes/impostor_depth.json
seam=tests/scenes/impostor_seam.json near=tests/scenes/impostor_near_clip.json
# shellcheck disable=SC2086 # the knob lists are split on purpose
{
    variant earth_fine $earth $fine
    variant mixed_imp $mixed $fine
    for s in inside_sphere tiny_sphere huge_sphere; do
        variant extreme_${s}_fine tests/scenes/extreme_$s.json $fine
        variant extreme_${s}_imp tests/scenes/extreme_$s.json sphere_impostor=true
    done
    variant earth_imp $earth sphere_impostor=true
    variant depth_imp $depth
    variant seam_imp $seam
    variant near_imp $near
    variant earth_mesh $earth
    variant depth_fine $depth sphere_impostor=false $finest
    variant seam_fine $seam sphere_impostor=false $fine
    variant near_fine $near sphere_impostor=false $fine
    variant mixed_fine $mixed sphere_impostor=false $fine
    variant earth_16 $earth sphere_slices=16 sphere_stacks=8
    variant depth_msaa_fine $depth sphere_impostor=false $fine msaa=4
    variant depth_msaa_imp $depth msaa=4
}
# shellcheck disable=SC2086 # NAME=FILE words (no blank in $T)
batch "" $pairs
batch "--float --check-finite $IMP" \
    extreme_inside_sphere.float=tests/scenes/extreme_inside_sphere.json \
    extreme_tiny_sphere.float=tests/scenes/extreme_tiny_sphere.json \
    extreme_huge_sphere.float=tests/scenes/extreme_huge_sphere.json \
    impostor_near_clip.float=tests/scenes/impostor_near_clip.json
finite_log=$T/batch$batch_n.log

# --- the earth: impostor against a 1024 x 512 mesh ------------------------
same "earth: impostor against the 1024x512 mesh (snapshot policy)" earth_fine earth_imp
differ "earth: a 16x8 mesh against the 1024x512 one" earth_fine earth_16

# --- the CPU reference, where `scene reference` exists --------------------
if "$bin" reference --help >/dev/null 2>&1; then
    "$bin" reference scenes/earth.json -o "$T/earth_ref.png" --samples 4 2>"$T/ref.log"
    # Both against the reference by one `scene compare` (the reference read
    # once), its line for each picture split off.
    "$bin" compare "$T/earth_ref.png" "$T/earth_imp.png" "$T/earth_fine.png" --warn 0.5 --fail 1 \
        --fraction 1 >"$T/r.txt" 2>&1
    line_of "$T/r.txt" "$T/earth_imp.png" >"$T/ri.txt"
    line_of "$T/r.txt" "$T/earth_fine.png" >"$T/rf.txt"
    pi=$(psnr_of "$T/ri.txt") pf=$(psnr_of "$T/rf.txt")
    # The floor of reference_vs_gl.sh (45 dB), and no worse than the fine
    # mesh by more than 1 dB (measured with llvmpipe: 49.8 dB each).
    if [ -n "$pi" ] && [ -n "$pf" ] && at_least "$pi" 45 &&
       at_least "$pi" "$(awk -v f="$pf" 'BEGIN { print f - 1 }')"; then
        ok "earth against the CPU reference (16 samples/pixel): impostor $pi dB, 1024x512 mesh $pf dB"
    else
        bad "earth against the CPU reference: impostor '$pi' dB, mesh '$pf' dB: $(cat "$T/ri.txt")"
    fi
else
    echo "SKIP: no 'scene reference' in this build"
fi

# --- depth: spheres cut by a tilted plane and by each other ---------------
same "depth: sphere/plane and sphere/sphere intersections against the mesh" depth_fine depth_imp

# --- the seam faces the camera --------------------------------------------
# Stated tolerance: anisotropic filtering of the grid's fine print differs a
# little between analytic and finite-difference texture gradients (measured:
# max 8/255, 0.32% of pixels over 3/255, 60 dB), so up to 1% may exceed
# 3/255; none may exceed 32/255 (a blurred seam line does) and PSNR >= 55 dB.
same "seam: impostor against the mesh (1% over 3/255 allowed)" seam_fine seam_imp --fraction 0.01
# The PSNR from that same comparison's report ($T/cmp.txt): it is computed
# over the two pictures whatever the thresholds, so a second compare of the
# pair without --fraction would print the same figure.
p=$(psnr_of "$T/cmp.txt")
if [ -n "$p" ] && at_least "$p" 55; then ok "seam: PSNR $p dB >= 55 dB"; else bad "seam: PSNR '$p' dB < 55 dB"; fi

# --- the near plane cuts a sphere open (the far root shows) --------------
same "near plane cutting the sphere: impostor against the mesh" near_fine near_imp

# --- an impostor beside a mesh sphere of another effect -------------------
# Both renders tessellate finely, so the bump sphere (always a mesh) is the
# same in both and only the phong sphere changes path.
same "impostor intersecting a mesh sphere of an effect without the flag" mixed_fine mixed_imp

# --- extremes: inside a sphere, radii 1e-4 and 1e6; every pixel finite ----
for s in extreme_inside_sphere extreme_tiny_sphere extreme_huge_sphere impostor_near_clip; do
    f=tests/scenes/$s.json
    # Rendered in the batch above: --check-finite names a scene whose
    # pixels are not all finite, and writes no image of it.
    if [ -f "$T/$s.float.png" ] && ! grep -qF "$f" "$finite_log"; then
        ok "$s: impostor, float target, every pixel finite"
    else
        bad "$s: --check-finite: $(cat "$finite_log")"
    fi
    case $s in extreme_*)
        same "$s: impostor against the mesh" "${s}_fine" "${s}_imp" ;;
    esac
done

# --- broken copies of phong are caught ------------------------------------
# The same GLSL with one fault each, found first through --effects.
built=$(dirname "$bin")/../lib/scene/effects/phong
mkdir -p "$T/fx_depth" "$T/fx_seam"
cp -rL "$built" "$T/fx_depth/phong"
cp -rL "$built" "$T/fx_seam/phong"
sed -i 's/gl_FragDepth = h\.depth;/gl_FragDepth = gl_FragCoord.z;/' "$T/fx_depth/phong/phong.frag"
sed -i 's/textureGrad(u_texture, uv, duv_dx, duv_dy)/texture(u_texture, uv)/' \
    "$T/fx_seam/phong/phong.frag"
if grep -q 'gl_FragDepth = gl_FragCoord.z' "$T/fx_depth/phong/phong.frag" &&
   grep -q 'texture(u_texture, uv)' "$T/fx_seam/phong/phong.frag"; then
    render depth_wrong tests/scenes/impostor_depth.json --effects "$T/fx_depth"
    differ "depth: gl_FragDepth = gl_FragCoord.z (the cube's depth)" depth_fine depth_wrong
    render seam_wrong tests/scenes/impostor_seam.json --effects "$T/fx_seam"
    differ "seam: implicit derivatives of u (a blurred line at u = 0/1)" seam_fine seam_wrong \
        --fraction 0.01
else
    bad "could not make the broken copies of phong.frag (did its text change?)"
fi

# --- MSAA: the outline is antialiased through alpha-to-coverage ----------
# Stated tolerance: the impostor resolves depth per pixel, not per sample,
# so where it cuts the plane the curve differs from a 4x mesh's (measured:
# 45.6 dB; one decision per pixel, as with the alpha forced to 1 below:
# 39 dB). Asserted: >= 44 dB, and >= 3 dB better than without coverage.
# The 4x mesh at 1024 x 512: this check bounds PSNR, not single pixels, and
# against 2048 x 1024 the PSNR moved by 0.03 dB (46.01 against 45.98;
# 3.97 s of CPU against 1.16 for the render).
# (depth_msaa_fine and depth_msaa_imp: rendered in the batch above)
mkdir -p "$T/fx_alpha"
cp -rL "$built" "$T/fx_alpha/phong"
sed -i 's/frag_color\.a \*= alpha;/frag_color.a = 1.0;/' "$T/fx_alpha/phong/phong.frag"
grep -q 'frag_color.a = 1.0;' "$T/fx_alpha/phong/phong.frag" ||
    bad "could not force the alpha to 1 in the copy of phong.frag"
render depth_msaa_noaa tests/scenes/impostor_depth.json --set quality.msaa=4 --effects "$T/fx_alpha"
# One `scene compare` for both (the 4x mesh read once), split by picture.
"$bin" compare "$T/depth_msaa_fine.png" "$T/depth_msaa_imp.png" "$T/depth_msaa_noaa.png" \
    >"$T/c.txt" 2>&1
line_of "$T/c.txt" "$T/depth_msaa_imp.png" >"$T/c1.txt"
line_of "$T/c.txt" "$T/depth_msaa_noaa.png" >"$T/c2.txt"
p1=$(psnr_of "$T/c1.txt") p2=$(psnr_of "$T/c2.txt")
if [ -n "$p1" ] && [ -n "$p2" ] && at_least "$p1" 44 &&
   at_least "$p1" "$(awk -v p="$p2" 'BEGIN { print p + 3 }')"; then
    ok "4x MSAA, depth scene, against a 4x mesh: $p1 dB with coverage, $p2 dB without"
else
    bad "4x MSAA: '$p1' dB with coverage, '$p2' dB without: $(cat "$T/c1.txt")"
fi

# --- effect ABI 1.0: no flags, so meshes ----------------------------------
# A copy of phong whose descriptor ends before `flags` (as built against
# ABI 1.0) -- even with the bit set in the source, the host must not read
# it -- and the same built as 1.1, which is ray-cast.
mkdir -p "$T/include"
cp core/effect.h "$T/include/"
make_phong() { # NAME SIZE MINOR
    d=$T/fx_abi/$1
    mkdir -p "$d"
    cp "$built/phong.vert" "$d/$1.vert"
    cp "$built/phong.frag" "$d/$1.frag"
    cat >"$d/$1.c" <<EOF
#include <stddef.h>
#include "effect.h"
static const struct fx_param params[] = {
    {.name = "attenuation", .type = FX_PARAM_FLOAT, .def = {1}, .min = 0, .max = 1,
     .doc = "as phong's"},
};
static const struct fx_effect effect = {
    .size = $2, .abi_minor = $3,
    .name = "$1", .summary = "phong, rebuilt",
    .kind = FX_KIND_SURFACE, .attributes = FX_ATTR_NORMAL | FX_ATTR_UV,
    .params = params, .param_count = 1,
    .vertex_shader = "$1.vert", .fragment_shader = "$1.frag",
    .flags = FX_FLAG_SPHERE_IMPOSTOR,
};
FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }
EOF
    (cd "$T/fx_abi" && $CC -shared -fPIC -fvisibility=hidden -I../include -o "$1/$1.so" \
        "$1/$1.c" -Wl,-z,defs) 2>"$T/cc.log" || { bad "building $1: $(cat "$T/cc.log")"; return 1; }
}
make_phong old "offsetof(struct fx_effect, flags)" 0
make_phong new "sizeof(struct fx_effect)" FX_ABI_MINOR
# The earth scene with the material's effect named and the texture's path
# made absolute (the copy lives in $T).
for e in old new; do
    sed -e "s/\"earth\": { \"ambient\"/\"earth\": { \"effect\": \"$e\", \"ambient\"/" \
        -e "s|\"textures/planet.png\"|\"$(pwd)/scenes/textures/planet.png\"|" scenes/earth.json \
        >"$T/abi_$e.json"
    grep -q "\"effect\": \"$e\"" "$T/abi_$e.json" || bad "could not name effect $e in the scene"
done
# Both scenes in one batch (one process instead of two), its -v log split
# by scene (vsection); each scene names its own plugin.
mkdir "$T/abi"
"$bin" render "$T/abi_old.json" "$T/abi_new.json" -q -o "$T/abi/" --effects "$T/fx_abi" $IMP \
    -v >"$T/abi.log" 2>&1 || bad "render with the old and new plugins: $(tail -3 "$T/abi.log")"
vsection "$T/abi.log" 1 >"$T/abi_old.log"
vsection "$T/abi.log" 2 >"$T/abi_new.log"
for e in old new; do mv "$T/abi/abi_$e.png" "$T/abi_$e.png" || bad "no image with the $e plugin"; done
if grep -qF "object 0: drawn as a mesh: effect old does not declare FX_FLAG_SPHERE_IMPOSTOR" "$T/abi_old.log" &&
   grep -qF "object 0: ray-cast impostor" "$T/abi_new.log"; then
    ok "ABI 1.0 plugin (flags beyond its size) draws a mesh; the same built as 1.1 ray-casts"
else
    bad "ABI: $(grep -h 'object 0:' "$T/abi_old.log" "$T/abi_new.log")"
fi
"$bin" compare "$T/earth_mesh.png" "$T/abi_old.png" >"$T/cmp.txt" 2>&1 &&
    grep -q '^identical' "$T/cmp.txt" &&
    ok "ABI 1.0 plugin: the picture is the mesh one, identical" ||
    bad "ABI 1.0 plugin against the mesh: $(cat "$T/cmp.txt")"
"$bin" compare "$T/earth_imp.png" "$T/abi_new.png" >"$T/cmp.txt" 2>&1 &&
    grep -q '^identical' "$T/cmp.txt" &&
    ok "ABI 1.1 plugin: the picture is the impostor one, identical" ||
    bad "ABI 1.1 plugin against the impostor: $(cat "$T/cmp.txt")"

# --- hot reload rebuilds both programs (needs Xvfb) ------------------------
if command -v Xvfb >/dev/null 2>&1; then
    mkdir -p "$T/fx_reload"
    cp -rL "$built" "$T/fx_reload/phong"
    # impostor.glsl found in the effect's folder first, so editing this copy
    # changes only the impostor program's files.
    cp -L "$(dirname "$bin")/../lib/scene/glsl/impostor.glsl" "$T/fx_reload/phong/"
    start_xvfb 141 190
    start_view scenes/earth.json $IMP --size 320x240 --effects "$T/fx_reload" \
        --screenshot "$T/shot.png"
    shot "$T/shot.png" || bad "hot reload: no first screenshot: $(cat "$tmp/view.log")"
    # A broken save of the impostor snippet alone: reported, old programs kept.
    printf 'this is not glsl;\n' >>"$T/fx_reload/phong/impostor.glsl"
    line=$(wc -l <"$T/fx_reload/phong/impostor.glsl")
    # Polled every 0.05 s (within the same 10 s): the window renders without
    # pause while the test waits, so each wait's slack costs its CPU.
    for _ in $(seq 1 200); do grep -qs "error" "$tmp/view.log" && break; sleep 0.05; done
    if grep -q "impostor.glsl:$line:" "$tmp/view.log"; then
        ok "hot reload: a broken impostor.glsl is reported as impostor.glsl:$line"
    else
        bad "hot reload: no impostor.glsl error: $(cat "$tmp/view.log")"
    fi
    # Then a good edit of the snippet alone: the sphere's radius halved,
    # saved in one step (save), and the screenshot asked for only after the
    # reload that follows it.
    reloads=$(grep -c "reloaded" "$tmp/view.log")
    sed 's/float disc = (radius - fl) \* (radius + fl);/radius *= 0.5;\n    float disc = (radius - fl) * (radius + fl);/' \
        "$(dirname "$bin")/../lib/scene/glsl/impostor.glsl" | save "$T/fx_reload/phong/impostor.glsl"
    grep -q "radius \*= 0.5;" "$T/fx_reload/phong/impostor.glsl" || bad "hot reload: the edit did not apply"
    for _ in $(seq 1 200); do
        [ "$(grep -c "reloaded" "$tmp/view.log")" -gt "$reloads" ] && break
        sleep 0.05
    done
    if grep -q "reloaded 2 programs" "$tmp/view.log" && shot "$T/shot-2.png" &&
       ! "$bin" compare "$T/shot.png" "$T/shot-2.png" >/dev/null 2>&1; then
        ok "hot reload: editing impostor.glsl rebuilt both programs and changed the picture"
    else
        bad "hot reload: $(cat "$tmp/view.log")"
    fi
    kill "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    kill "$xpid" 2>/dev/null
    pid="" xpid=""
else
    echo "SKIP: hot reload (no Xvfb)"
fi

if [ "$failures" -ne 0 ]; then
    echo "impostor: $failures check(s) failed"
    exit 1
fi
echo "impostor: all checks passed"
