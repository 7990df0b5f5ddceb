#!/bin/sh
# gpu-bench.sh -- `scene bench` on a GPU machine through EGL (device
# platform), for docs/tradeoffs.md's GPU rows. Run from the repository root
# with an installed tree in PREFIX (tools/install.sh PREFIX build) and, in
# .gl/, the Debian packages of libglvnd's EGL, libfyaml and OpenEXRCore
# (libopenexr-3-1-30: the binary links libOpenEXRCore, core/image/exr_encode.c)
# (unpacked into / here: the GPU machine has the NVIDIA driver but not
# these). The scenes name
# generated textures, so OpenImageIO is never loaded there.
# Usage: tools/gpu-bench.sh PREFIX OUTDIR [FRAMES]
set -eu
prefix=$1
out=$2
frames=${3:-300}
for f in .gl/*.deb; do dpkg -x "$f" /; done
ldconfig
for vendor in /usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json \
              /usr/share/glvnd/egl_vendor.d/10_nvidia.json; do
    if [ -f "$vendor" ]; then export __EGL_VENDOR_LIBRARY_FILENAMES="$vendor"; break; fi
done
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader || true
bin="$prefix/bin/scene"
"$bin" render --print-renderer --backend egl
csv="$out/gpu-bench.csv"
echo "scene,size,machine,backend,renderer,animate,wall_ms,gl_ms,readback_ms,wall_p10_p90_ms,throughput_fps,readback_fps,peak_mib" > "$csv"
for scene in tests/scenes/pool_generated.json tests/scenes/earth_generated.json; do
    for size in 800x600 1920x1080; do
        for anim in "" --animate; do
            "$bin" bench "$scene" --backend egl --size "$size" --frames "$frames" --warmup 20 \
                $anim --csv >> "$csv"
        done
    done
done
"$bin" bench tests/scenes/pool_generated.json --backend egl --size 1920x1080 --frames "$frames"
cat "$csv"
