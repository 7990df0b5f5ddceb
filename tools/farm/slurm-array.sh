#!/bin/sh
# slurm-array.sh -- a Slurm job-array script: each array task renders one
# chunk of a sequence. The chunks are the array's tasks in order (task
# SLURM_ARRAY_TASK_ID of the array MIN..MAX renders chunk ID - MIN of
# MAX - MIN + 1, tools/farm/chunks.sh), so the array's size is the number
# of chunks and no task knows of the others. Frames depend only on their
# scene time, so the chunks write exactly the files one process would.
#
# Submit from the folder the scene's paths are relative to (sbatch starts
# the tasks there):
#   sbatch --array=0-3 tools/farm/slurm-array.sh SCENE FIRST:LAST OUTPUT [render options...]
# e.g. sbatch --array=0-3 --output='logs/pool_%a.log' tools/farm/slurm-array.sh \
#          scenes/pool.json 0:59 'out/pool_%04d.png' --fps 30
# SCENE_BIN (environment, default: scene on the PATH) names the binary;
# sbatch passes the environment on (--export=ALL, its default). The
# output folder must exist and be reachable from every node.
#SBATCH --job-name=scene-render
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -eu
[ $# -ge 3 ] || {
    echo "usage: sbatch --array=0-N tools/farm/slurm-array.sh SCENE FIRST:LAST OUTPUT [render options...]" >&2
    exit 2
}
scene=$1 range=$2 output=$3
shift 3
: "${SLURM_ARRAY_TASK_ID:?not a job-array task (submit with sbatch --array=...)}"
min=${SLURM_ARRAY_TASK_MIN:-0}
max=${SLURM_ARRAY_TASK_MAX:-$SLURM_ARRAY_TASK_ID}
# sbatch runs a copy of this script from its spool folder: find chunks.sh
# beside the original, whose path Slurm keeps in the job's command.
farm=${SCENE_FARM_DIR:-$(dirname "$0")}
[ -x "$farm/chunks.sh" ] || farm=$(pwd)/tools/farm
frames=$("$farm/chunks.sh" "$range" $((max - min + 1)) $((SLURM_ARRAY_TASK_ID - min)))
if [ -z "$frames" ]; then
    echo "task $SLURM_ARRAY_TASK_ID: no frames (more tasks than frames)"
    exit 0
fi
echo "task $SLURM_ARRAY_TASK_ID on $(hostname): frames $frames"
exec "${SCENE_BIN:-scene}" render "$scene" --frames "$frames" -o "$output" "$@"
