#!/bin/sh
# bench-sequence.sh -- part of `make bench`: how fast `scene render --frames`
# writes a sequence of scenes/pool.json, against the rate `scene bench`
# reads the same animated frames back (--animate: the water rebuilt each
# frame, as in a sequence), all measured side by side in one run, rounds
# interleaved, medians.
#
# A sequence's cost per frame is (time of N frames - time of 1 frame) /
# (N - 1): the process's start-up (context, textures, programs) cancels.
# Rows: each output format and compression level, one encoder thread
# against the default (one per CPU), and llvmpipe's own threads
# (LP_NUM_THREADS) competing with the encoders.
# Usage: tools/bench-sequence.sh BUILD_DIR [OUT_DIR]; writes
# OUT_DIR/sequence.csv and prints a Markdown table.
# SEQ_FRAMES (default 30) and SEQ_ROUNDS (default 3) set the size.
set -eu
build=${1:-build}
out=${2:-docs}
frames=${SEQ_FRAMES:-30}
rounds=${SEQ_ROUNDS:-3}
bin="$build/bin/scene"
scene=scenes/pool.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
# Its own caches unless bench.sh (or the caller) gave some: not ~/.cache.
export SCENE_TEXTURE_CACHE="${SCENE_TEXTURE_CACHE:-$tmp/texture-cache}"
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$tmp/mesa-shaders}"

now() { date +%s.%N; }
median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# seconds to render frames 0..n-1 with the given options into pattern
render_time() { # n pattern env options...
    n=$1; pattern=$2; envs=$3; shift 3
    rm -f "$tmp"/f_*
    t0=$(now)
    env $envs "$bin" render "$scene" --frames "0:$((n - 1))" -o "$tmp/$pattern" -q "$@"
    t1=$(now)
    echo "$t0 $t1" | awk '{printf "%.6f\n", $2 - $1}'
}

# the rows: label | pattern | environment | options
rows="png, --compression 1 (sequence default)|f_%04d.png|LP_NUM_THREADS=2|
png, --compression 6 (adaptive filter, zlib search)|f_%04d.png|LP_NUM_THREADS=2|--compression 6
png, --compression 0|f_%04d.png|LP_NUM_THREADS=2|--compression 0
png, --compression 1, --encoders 1|f_%04d.png|LP_NUM_THREADS=2|--encoders 1
png, --compression 1, LP_NUM_THREADS=1|f_%04d.png|LP_NUM_THREADS=1|
exr, --compression 1 (RLE, sequence default)|f_%04d.exr|LP_NUM_THREADS=2|
exr, --compression 0 (none)|f_%04d.exr|LP_NUM_THREADS=2|--compression 0
exr, --compression 4 (ZIP)|f_%04d.exr|LP_NUM_THREADS=2|--compression 4
raw RGB to a pipe (-o - --raw)|-|LP_NUM_THREADS=2|--raw"

: >"$tmp/bench.txt"
i=0
echo "$rows" | while IFS='|' read -r label _ _ _; do : >"$tmp/row$i.txt"; i=$((i + 1)); done
r=0
while [ "$r" -lt "$rounds" ]; do
    "$bin" bench "$scene" --frames "$frames" --warmup 3 --animate --csv |
        awk -F'"' '{print $NF}' | awk -F, '{print $5}' >>"$tmp/bench.txt"
    i=0
    echo "$rows" | while IFS='|' read -r label pattern envs opts; do
        # shellcheck disable=SC2086
        if [ "$pattern" = "-" ]; then
            t0=$(now); env $envs "$bin" render "$scene" --frames "0:$((frames - 1))" -o - -q $opts >/dev/null; t1=$(now)
            tn=$(echo "$t0 $t1" | awk '{print $2 - $1}')
            t0=$(now); env $envs "$bin" render "$scene" --frames 0:0 -o - -q $opts >/dev/null; t1=$(now)
            t1f=$(echo "$t0 $t1" | awk '{print $2 - $1}')
        else
            tn=$(render_time "$frames" "$pattern" "$envs" $opts)
            t1f=$(render_time 1 "$pattern" "$envs" $opts)
        fi
        echo "$tn $t1f" | awk -v n="$frames" '{printf "%.3f\n", ($1 - $2) / (n - 1) * 1e3}' >>"$tmp/row$i.txt"
        i=$((i + 1))
    done
    r=$((r + 1))
done
bench_ms=$(median <"$tmp/bench.txt")
machine="$(nproc) cores, $("$bin" render --print-renderer)"
echo "sequence of $scene, $frames frames, median of $rounds interleaved rounds; $machine; $(date -u +%Y-%m-%d)"
echo
echo "| output | ms per frame | frames/s | x scene bench read-back |"
echo "|---|---|---|---|"
printf '| scene bench --animate, read-back (2 PBOs) | %.1f | %.1f | 1.00 |\n' "$bench_ms" \
    "$(echo "$bench_ms" | awk '{print 1e3 / $1}')"
echo "label,ms_per_frame,fps,ratio_to_readback" >"$out/sequence.csv"
echo "scene bench read-back,$bench_ms,$(echo "$bench_ms" | awk '{print 1e3 / $1}'),1" >>"$out/sequence.csv"
i=0
echo "$rows" | while IFS='|' read -r label _ _ _; do
    ms=$(median <"$tmp/row$i.txt")
    printf '| %s | %.1f | %.1f | %.2f |\n' "$label" "$ms" "$(echo "$ms" | awk '{print 1e3 / $1}')" \
        "$(echo "$ms $bench_ms" | awk '{print $2 / $1}')"
    echo "$label,$ms,$(echo "$ms" | awk '{print 1e3 / $1}'),$(echo "$ms $bench_ms" | awk '{print $2 / $1}')" >>"$out/sequence.csv"
    i=$((i + 1))
done
