#!/bin/sh
# batch_sharing.sh -- a batch's scenes share what they have in common: the
# image files (core/image/texshare.c), the effect libraries (core/plugin/plugin_share.c)
# and the linked programs (core/gl/program_share.c). -v says per scene how many
# of its files, programs and effects an earlier scene had; one file under
# two spellings is one; a program from other sources (another quality
# switch) is not shared; a reused program starts with its uniforms as after
# link (a uniform the first scene set does not leak into the second); and
# sharing changes no pixel: every scene of scenes/ and tests/scenes/
# rendered in one batch is byte-identical to its render alone, with sharing
# and with --no-share.
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "batch_sharing: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/batch_sharing.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
size=64x48

# The four cases below (a quality switch, a uniform's leak, a generated
# texture, one file under two spellings) are one batch of their scenes
# (one process instead of four; written first, rendered and checked after
# the last): each check reads the -v lines of its own scenes (vsection),
# and each pair of scenes follows the pair before it, so what the second of
# a pair shares with the first is what is checked.
# vsection LOG N: the -v lines of a batch's Nth scene (each begins with its
# "quality:" line).
vsection() { awk -v n="$2" '/^scene render: quality: / { k++ } k == n' "$1"; }

# Another quality switch compiles other sources (per-vertex lighting is a
# #define): the phong library is shared, its program is not.
mkdir "$T/q"
printf '{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},\n "image": {"width": 16, "height": 16},\n "quality": {"lighting": "%s"},\n "lights": [{"position": [2, 2, 2]}],\n "materials": {"m": {"effect": "phong"}},\n "objects": [{"type": "sphere", "material": "m", "center": [0, 0, 0], "radius": 1}]}\n' \
    per_pixel >"$T/q/pixel.json"
sed 's|"per_pixel"|"per_vertex"|' "$T/q/pixel.json" >"$T/q/vertex.json"

# A uniform one scene sets must not leak into the next through the shared
# program: the test effect's bind sets tint_color (red) only where tint_once is
# 1; elsewhere tint_color keeps its GLSL initializer (blue). The second scene,
# drawn with the first one's program, must equal its render alone; as the
# control, the first scene's image differs from it (the uniform shows).
mkdir -p "$T/fx/tintonce" "$T/leak"
cat >"$T/fx/tintonce/tintonce.c" <<'EOF'
#include <stdlib.h>
#include "effect.h"
typedef int (*location_fn)(unsigned int program, const char *name);
typedef void (*uniform3f_fn)(int location, float x, float y, float z);
struct tint {
    int location;
    uniform3f_fn uniform3f;
};
static void *tint_create(const struct fx_host *host, unsigned int program, char *err,
                         size_t err_size)
{
    (void)err, (void)err_size;
    struct tint *t = calloc(1, sizeof *t);
    location_fn location = (location_fn)host->gl_proc("glGetUniformLocation");
    t->uniform3f = (uniform3f_fn)host->gl_proc("glUniform3f");
    t->location = location(program, "tint_color");
    return t;
}
static void tint_bind(void *state, const struct fx_host *host, const struct fx_draw *draw)
{
    (void)host;
    const struct tint *t = state;
    if (draw->values[0].v[0] > 0.5f)
        t->uniform3f(t->location, 1, 0, 0);
}
static void tint_destroy(void *state, const struct fx_host *host)
{
    (void)host;
    free(state);
}
static const struct fx_param params[] = {
    {.name = "tint_once", .type = FX_PARAM_FLOAT, .def = {0}, .min = 0, .max = 1,
     .doc = "1: bind sets tint_color to red; 0: leaves it alone"}};
static const struct fx_effect effect = FX_EFFECT_DESCRIPTOR(
    .name = "tintonce", .summary = "tint_color, set by bind only when asked",
    .kind = FX_KIND_SURFACE, .params = params, .param_count = 1,
    .vertex_shader = "tintonce.vert", .fragment_shader = "tintonce.frag",
    .create = tint_create, .bind = tint_bind, .destroy = tint_destroy);
FX_EXPORT const struct fx_effect *fx_effect_v1(void) { return &effect; }
EOF
printf '%s\n' 'layout(location = 0) in vec3 a_position;' 'uniform mat4 u_model_view;' \
    'uniform mat4 u_projection;' \
    'void main() { gl_Position = u_projection * (u_model_view * vec4(a_position, 1.0)); }' \
    >"$T/fx/tintonce/tintonce.vert"
printf '%s\n' 'uniform vec3 tint_color = vec3(0.0, 0.0, 1.0);' 'out vec4 colour;' \
    'void main() { colour = vec4(tint_color, 1.0); }' >"$T/fx/tintonce/tintonce.frag"
fx_compile "$T/fx" tintonce
# tint_scene FILE EXTRA: the sphere of effect tintonce, EXTRA its parameters.
tint_scene() {
    printf '{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},\n "image": {"width": 16, "height": 16},\n "materials": {"m": {"effect": {"name": "tintonce"%s}}},\n "objects": [{"type": "sphere", "material": "m", "center": [0, 0, 0], "radius": 1}]}\n' \
        "$2" >"$1"
}
tint_scene "$T/leak/set.json" ', "tint_once": 1'
tint_scene "$T/leak/unset.json" ''

# Generated textures by generator and size: the two bump planes make the
# same bumps.
# (tests/scenes/bump_plane_bumps.json, bump_plane_mirrored.json)

# Two scenes naming one file (by different spellings of its folder): the
# second is handed the first's pixels. (A file rewritten between two scenes
# is read anew: tests/unit/test_texshare.c, which can rewrite it in between.)
mkdir -p "$T/w/sub"
# Any image file will do: a copy of one the build generated (rather than a
# render made for it, one process less).
cp scenes/textures/checker.png "$T/w/tex.png" || bad "no scenes/textures/checker.png (run make)"
printf '{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},\n "image": {"width": 32, "height": 32},\n "lights": [{"position": [2, 2, 2]}],\n "textures": {"t": "%s"},\n "materials": {"m": {"effect": "phong", "texture": "t"}},\n "objects": [{"type": "sphere", "material": "m", "center": [0, 0, 0], "radius": 1}]}\n' \
    tex.png >"$T/w/a.json"
sed 's|"tex.png"|"../tex.png"|' "$T/w/a.json" >"$T/w/sub/b.json"

# The batch of the four cases, at 16x16 (what the leak's scenes and the
# quality switch's are; -v's lines do not depend on size, and the bump
# planes' generated texture has its own size whatever the picture's), with
# the test effect's folder for the leak's scenes.
mkdir "$T/four"
"$bin" render "$T/q/pixel.json" "$T/q/vertex.json" "$T/leak/set.json" "$T/leak/unset.json" \
    tests/scenes/bump_plane_bumps.json tests/scenes/bump_plane_mirrored.json \
    "$T/w/a.json" "$T/w/sub/b.json" --effects "$T/fx" --size 16x16 -q -v -o "$T/four/" 2>"$T/four.log" ||
    bad "the batch of the four cases: $(tail -3 "$T/four.log")"
i=0
for c in pixel vertex set unset bumps mirrored a b; do
    i=$((i + 1))
    vsection "$T/four.log" $i >"$T/$c.log"
done
# The quality switch: the second scene (per-vertex) after the first.
[ "$(grep "programs: " "$T/vertex.log")" = "scene render: programs: 0 of 1 shared with earlier scenes; effects: 1 of 1" ] &&
    ok "another quality switch: the effect shared, its program not" ||
    bad "quality switch: $(grep -h "programs: " "$T/pixel.log" "$T/vertex.log")"
# The leak: the second tint scene against its render alone.
"$bin" render "$T/leak/unset.json" --effects "$T/fx" --size 16x16 -o "$T/leak/alone.png" 2>"$T/leak.log" ||
    bad "the tint scene alone: $(cat "$T/leak.log")"
[ "$(grep "programs: " "$T/unset.log")" = "scene render: programs: 1 of 1 shared with earlier scenes; effects: 1 of 1" ] &&
    cmp -s "$T/four/unset.png" "$T/leak/alone.png" &&
    ok "a reused program: the uniform the first scene set is back at its default" ||
    bad "uniform leak: $(grep "programs: " "$T/unset.log"); $(cmp "$T/four/unset.png" "$T/leak/alone.png" 2>&1)"
if cmp -s "$T/four/set.png" "$T/leak/alone.png"; then
    bad "control: the scene that sets tint_color looks like the one that does not (the check sees nothing)"
else
    xfail "control: the scene that sets tint_color differs from the one that does not"
fi
# The generated texture: the mirrored plane shares the bumps.
[ "$(grep "textures: " "$T/mirrored.log")" = "scene render: textures: 0 of 0 image files and 1 of 1 generated shared with earlier scenes" ] &&
    ok "a generated texture: made once, shared with the next scene" ||
    bad "generated: $(grep -h "textures: " "$T/bumps.log" "$T/mirrored.log")"
# One file: b.json's spelling of a.json's file.
grep -q "textures: 1 of 1 image files and 0 of 0 generated shared" "$T/b.log" &&
    ok "one file under two spellings: the second scene shares it" || bad "one file: $(cat "$T/a.log" "$T/b.log")"

# Every scene: batch (shared) == batch (--no-share) == alone, byte for byte.
# Small, since what is compared does not depend on size: --size, and the
# generated environments baked at 32 texels a side (at their own size the
# analytic sky's bake was most of the check's cost, about 0.7 s a process):
# the same bake, sampling and sharing code runs on fewer texels, in all
# three renders alike.
# pool, pool_sky and pool_cubemap come first: they name the same tiles and
# swirl, and the two batches' -v lines for them are the sharing checks
# below (once a batch of their own and one of two with --no-share: two
# processes fewer; -v's lines do not depend on the picture's or the
# environments' size, and a batch's order changes no scene's pixels, each
# being rendered as if alone, which is what the renders alone check).
scenes="scenes/pool.json scenes/pool_sky.json scenes/pool_cubemap.json"
for s in scenes/*.json scenes/*.yaml tests/scenes/*.json; do
    case $s in scenes/pool.json | scenes/pool_sky.json | scenes/pool_cubemap.json) continue ;; esac
    [ -f "$s" ] && scenes="$scenes $s"
done
small_env="--set quality.environment_size=32"
mkdir "$T/shared_out" "$T/plain_out" "$T/alone"
# shellcheck disable=SC2086 # the list is split on purpose (no spaces in names)
"$bin" render $scenes --size $size $small_env -q -v -o "$T/shared_out/" 2>"$T/b1.log" ||
    bad "batch: $(tail -5 "$T/b1.log")"
# shellcheck disable=SC2086
"$bin" render $scenes --size $size $small_env -q -v --no-share -o "$T/plain_out/" 2>"$T/b2.log" ||
    bad "batch --no-share: $(tail -5 "$T/b2.log")"

# The pools' -v lines (the batch's first three scenes).
vsection "$T/b1.log" 1 >"$T/v.log" && vsection "$T/b1.log" 2 >>"$T/v.log" &&
    vsection "$T/b1.log" 3 >>"$T/v.log"
grep "textures: " "$T/v.log" >"$T/shared"
first=$(sed -n 1p "$T/shared") second=$(sed -n 2p "$T/shared")
[ "$(wc -l <"$T/shared")" -eq 3 ] &&
    [ "$first" = "scene render: textures: 0 of 4 image files and 0 of 0 generated shared with earlier scenes" ] &&
    [ "$second" = "scene render: textures: 4 of 4 image files and 0 of 0 generated shared with earlier scenes" ] &&
    ok "-v: the first scene shares none, the second all 4 of its files" ||
    bad "sharing lines: $(cat "$T/shared")"
# Their programs and effects: pool's bump, phong and fresnel programs are
# pool_sky's too (the same sources), its background is new.
grep "programs: " "$T/v.log" >"$T/programs"
[ "$(wc -l <"$T/programs")" -eq 3 ] &&
    [ "$(sed -n 1p "$T/programs")" = "scene render: programs: 0 of 3 shared with earlier scenes; effects: 0 of 3" ] &&
    [ "$(sed -n 2p "$T/programs")" = "scene render: programs: 3 of 4 shared with earlier scenes; effects: 3 of 4" ] &&
    ok "-v: the second scene reuses 3 of its 4 programs and 3 of its 4 effects" ||
    bad "program sharing lines: $(cat "$T/programs")"
# --no-share: no scene of the whole batch says it shared anything.
! grep -q -e "textures: " -e "programs: " "$T/b2.log" && ok "--no-share: nothing shared, nothing said" ||
    bad "--no-share: $(grep -e "textures: " -e "programs: " "$T/b2.log")"

for s in $scenes; do
    # The file name without folder and extension, as the batch names it.
    n=${s##*/}
    n=${n%.*}
    # shellcheck disable=SC2086
    "$bin" render "$s" --size $size $small_env -o "$T/alone/$n.png" 2>>"$T/alone.log"
done
# Each scene's three images byte for byte, by two diffs of the folders
# instead of two cmp a scene (some 80 processes fewer): a file that differs
# ("Files A/N.png and B/N.png differ") or that one folder lacks ("Only in
# DIR: N.png") is named in their output; one missing from every folder is
# caught by the test for the render alone's file.
differ=$(diff -rq "$T/shared_out" "$T/alone" 2>&1; diff -rq "$T/plain_out" "$T/alone" 2>&1)
differ="$differ
"
same=0 total=0
for s in $scenes; do
    n=${s##*/}
    n=${n%.*}
    total=$((total + 1))
    case $differ in
    *"/$n.png and "* | *": $n.png
"*) bad "$s: the batch's image differs from its render alone" ;;
    *) if [ -f "$T/alone/$n.png" ]; then same=$((same + 1)); else
           bad "$s: the batch's image differs from its render alone"; fi ;;
    esac
done
[ "$same" -eq "$total" ] && [ "$total" -gt 30 ] &&
    ok "all $total scenes: shared batch, unshared batch and renders alone byte-identical"

[ "$failures" -eq 0 ] && echo "batch_sharing: all checks passed" ||
    { echo "batch_sharing: $failures check(s) failed"; exit 1; }
