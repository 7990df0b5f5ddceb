#!/bin/sh
# gpu-knobs.sh -- where the GPU's frame time goes in the pool: `scene bench`
# of tests/scenes/pool_generated.json through EGL at 1920x1080 with one
# thing changed at a time: the first session's defaults, the draft preset,
# per-vertex water normals, no Newton step, bilinear filtering, sphere
# impostors, the objects reordered so the water and spheres are drawn
# before the bricks they hide, the pool cut down to its quads, its water,
# its spheres or all but its water, a 16x16 image, and animated
# (docs/tradeoffs.md's second GPU table). Run where tools/gpu-bench.sh runs
# (see there: an installed tree in PREFIX, libglvnd's EGL in .gl/), after
# it: this script expects those packages already unpacked.
# Usage: tools/gpu-knobs.sh PREFIX OUTDIR [FRAMES]
set -eu
prefix=$1
out=$2
frames=${3:-2000}
bin="$prefix/bin/scene"
scene=tests/scenes/pool_generated.json
mkdir -p "$out"

# Variants of the scene, written with python3 where there is one. The
# effects are drawn in the order their objects first appear, so
# "reordered" (water and spheres first) lets the pool floor and the walls
# under the water fail the depth test instead of being shaded and painted
# over; the others keep only some of the objects.
variants=""
if command -v python3 >/dev/null 2>&1; then
    python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
objects = s["objects"]
def write(name, chosen):
    v = dict(s)
    v["objects"] = chosen
    json.dump(v, open("%s/pool_%s.json" % (sys.argv[2], name), "w"), indent=1)
first = [o for o in objects if o["type"] in ("water", "sphere")]
write("reordered", first + [o for o in objects if o not in first])
write("quads_only", [o for o in objects if o["type"] == "quad"])
write("water_only", [o for o in objects if o["type"] == "water"])
write("spheres_only", [o for o in objects if o["type"] == "sphere"])
write("no_water", [o for o in objects if o["type"] != "water"])
' "$scene" "$out"
    variants="reordered quads_only water_only spheres_only no_water"
else
    echo "== scene variants: skipped (no python3 to write them)"
fi

old="--set quality.water_resolution=240 --set quality.water_normals=analytic"
old="$old --set quality.sphere_slices=64 --set quality.sphere_stacks=32"
row() {
    name=$1
    shift
    echo "== $name"
    "$bin" bench "$@" --backend egl --frames "$frames" --warmup 300 2>&1 |
        grep -E "renderer|timer|wall clock|back to back|read-back"
}
row default "$scene" --size 1920x1080
row session1-defaults "$scene" --size 1920x1080 $old
row draft "$scene" --size 1920x1080 --quality draft
row per-vertex-water "$scene" --size 1920x1080 --set quality.water_normals=analytic
row no-newton-step "$scene" --size 1920x1080 --set quality.water_refine=0
row bilinear "$scene" --size 1920x1080 --set quality.filter=bilinear
row impostor "$scene" --size 1920x1080 --set quality.sphere_impostor=true
for v in $variants; do
    row "$v" "$out/pool_$v.json" --size 1920x1080
done
row image-16x16 "$scene" --size 16x16
row animated "$scene" --size 1920x1080 --animate
