#!/bin/sh
# gpu-knobs.sh -- where the GPU's frame time goes in the pool: `scene bench`
# of tests/scenes/pool_generated.json through EGL at 1920x1080 with one
# setting changed at a time (the first session's defaults, the draft preset,
# sphere impostors, bilinear filtering, a 2-cell water, 3-slice spheres, a
# 16x16 image, the objects reordered so the water and spheres are drawn
# before the bricks they hide), then animated. Run where tools/gpu-bench.sh
# runs (see there: an installed tree in PREFIX, libglvnd's EGL in .gl/),
# after it: this script expects those packages already unpacked.
# Usage: tools/gpu-knobs.sh PREFIX OUTDIR [FRAMES]
set -eu
prefix=$1
out=$2
frames=${3:-2000}
bin="$prefix/bin/scene"
scene=tests/scenes/pool_generated.json
mkdir -p "$out"
# The same scene with the water and the spheres first: the effects are
# drawn in the order their objects first appear, so the pool floor and the
# walls under the water then fail the depth test instead of being shaded
# and painted over (overdraw).
reordered="$out/pool_reordered.json"
if command -v python3 >/dev/null 2>&1; then
    python3 - "$scene" "$reordered" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
first = [o for o in s["objects"] if o["type"] in ("water", "sphere")]
s["objects"] = first + [o for o in s["objects"] if o not in first]
json.dump(s, open(sys.argv[2], "w"), indent=1)
EOF
else
    reordered=""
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
row impostor "$scene" --size 1920x1080 --set quality.sphere_impostor=true
row bilinear "$scene" --size 1920x1080 --set quality.filter=bilinear
row water-2-cells "$scene" --size 1920x1080 --set quality.water_resolution=2
row spheres-3-slices "$scene" --size 1920x1080 --set quality.sphere_slices=3 \
    --set quality.sphere_stacks=2
row image-16x16 "$scene" --size 16x16
if [ -n "$reordered" ]; then
    row reordered "$reordered" --size 1920x1080
else
    echo "== reordered: skipped (no python3 to write the reordered scene)"
fi
row animated "$scene" --size 1920x1080 --animate
row session1-animated "$scene" --size 1920x1080 --animate $old
