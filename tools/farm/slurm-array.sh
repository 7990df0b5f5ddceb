#!/bin/sh
# slurm-array.sh -- a Slurm job-array script: each array task renders one
# chunk of a sequence. The array's tasks are the chunks, in the order of
# their ids: with N ids, the task whose id is the k-th smallest renders
# chunk k of N (tools/farm/chunks.sh), whatever the ids are (0-3, 0-12:4,
# 1,3 ...), so every frame is rendered by exactly one task and no task
# knows of the others. Frames depend only on their scene time, so the
# chunks write exactly the files one process would.
#
#   sbatch --array=0-3 tools/farm/slurm-array.sh SCENE FIRST:LAST OUTPUT [render options...]
# e.g. sbatch --array=0-3 --output='logs/pool_%a.log' tools/farm/slurm-array.sh \
#          scenes/pool.json 0:59 'out/pool_%04d.png' --fps 30
# The scene and output paths are relative to the folder the tasks start in
# (where sbatch ran, or its --chdir); the output folder must exist and be
# reachable from every node. tools/farm/README.md says more.
#
# Which chunk: Slurm (22.05) gives each task SLURM_ARRAY_TASK_ID and the
# array's SLURM_ARRAY_TASK_COUNT, _MIN, _MAX and _STEP, but not the ids
# themselves; for a list it reports step 1 (1,3 is count 2, min 1, max 3,
# step 1). The rank of the id is known when the ids are MIN, MIN+STEP ...
# MAX (a range, a range with a step, a list Slurm sees as one) or when
# there are at most two of them (MIN and MAX); for other lists
# (1,2,7) SCENE_ARRAY_IDS, set at submit time to the same list as
# --array, gives them. Otherwise, or when the variables are missing, the
# task refuses (exit 2, one line): a guess would lose frames silently.
#
# Which code: Slurm runs a copy of this script from its spool folder, so
# $0 says nothing of the checkout. chunks.sh is taken from the folder of
# the script that was submitted: SCENE_FARM_DIR (an absolute path) if set,
# else the path sbatch was given, which Slurm keeps in the job's record
# (scontrol's Command=; a relative one is relative to the folder sbatch ran
# in, SLURM_SUBMIT_DIR). That script must be byte-identical to the copy
# running, or chunks.sh may not be the one it was submitted with. The
# binary is SCENE_BIN (an absolute path) if set, else that checkout's
# build/bin/scene, else scene on the PATH if that is an absolute path.
# Nothing is ever looked up in the folder the task runs in.
#SBATCH --job-name=scene-render
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -eu
refuse() {
    echo "slurm-array.sh: ${SLURM_ARRAY_TASK_ID:+task $SLURM_ARRAY_TASK_ID: }$*" >&2
    exit 2
}
[ $# -ge 3 ] || refuse "usage: sbatch --array=IDS tools/farm/slurm-array.sh SCENE FIRST:LAST OUTPUT [render options...]"
# The arguments as the job's record joins them (one space apart), to find
# the script's path before them there.
args=$*
scene=$1 range=$2 output=$3
shift 3

# is_id VALUE: a decimal array id (Slurm's are below 4000001, MaxArraySize's
# ceiling; 9 digits keep the arithmetic below exact).
is_id() {
    case $1 in '' | *[!0-9]* | 0?*) return 1 ;; esac
    [ ${#1} -le 9 ]
}
id=${SLURM_ARRAY_TASK_ID-}
is_id "$id" || refuse "not a job-array task (submit with sbatch --array=...)"
count=${SLURM_ARRAY_TASK_COUNT-} min=${SLURM_ARRAY_TASK_MIN-} max=${SLURM_ARRAY_TASK_MAX-}
step=${SLURM_ARRAY_TASK_STEP:-1}
is_id "$count" && is_id "$min" && is_id "$max" && is_id "$step" && [ "$step" -ge 1 ] &&
    [ "$count" -ge 1 ] && [ "$min" -le "$id" ] && [ "$id" -le "$max" ] ||
    refuse "Slurm gave no usable SLURM_ARRAY_TASK_COUNT, _MIN, _MAX (count '$count', min '$min', max '$max', step '$step'): the task cannot know its chunk"

# rank_in_list LIST: the rank of $id among the ids of an --array list
# (items N, A-B or A-B:S in increasing order, a %N throttle ignored), and
# the list must be the array's: as many ids, the same least and greatest.
rank_in_list() {
    given=$1 list=${1%\%*} rank="" total=0 prev=-1 low=""
    old_ifs=$IFS
    IFS=,
    # shellcheck disable=SC2086
    set -- $list
    IFS=$old_ifs
    [ $# -ge 1 ] || refuse "SCENE_ARRAY_IDS is empty"
    for item in "$@"; do
        case $item in
        *-*:*) a=${item%%-*} b=${item#*-} s=${b#*:} b=${b%%:*} ;;
        *-*) a=${item%%-*} b=${item#*-} s=1 ;;
        *) a=$item b=$item s=1 ;;
        esac
        is_id "$a" && is_id "$b" && is_id "$s" && [ "$s" -ge 1 ] && [ "$a" -le "$b" ] ||
            refuse "SCENE_ARRAY_IDS=$given: '$item' is not N, A-B or A-B:S"
        [ "$a" -gt "$prev" ] ||
            refuse "SCENE_ARRAY_IDS=$given: give the ids in increasing order, each once"
        b=$((a + (b - a) / s * s))
        if [ "$id" -ge "$a" ] && [ "$id" -le "$b" ] && [ $(((id - a) % s)) -eq 0 ]; then
            rank=$((total + (id - a) / s))
        fi
        total=$((total + (b - a) / s + 1))
        prev=$b
        [ -n "$low" ] || low=$a
    done
    [ "$total" -eq "$count" ] && [ "$low" -eq "$min" ] && [ "$prev" -eq "$max" ] ||
        refuse "SCENE_ARRAY_IDS=$given is $total ids from $low to $prev, the array $count from $min to $max: give the list given to --array"
    [ -n "$rank" ] || refuse "the id $id is not in SCENE_ARRAY_IDS=$given"
}
if [ -n "${SCENE_ARRAY_IDS-}" ]; then
    rank_in_list "$SCENE_ARRAY_IDS"
elif [ "$count" -eq 1 ] && [ "$id" -eq "$min" ] && [ "$id" -eq "$max" ]; then
    rank=0
elif [ "$count" -eq 2 ] && [ "$id" -eq "$min" ]; then
    rank=0
elif [ "$count" -eq 2 ] && [ "$id" -eq "$max" ]; then
    rank=1
elif [ $(((max - min) % step)) -eq 0 ] && [ $(((max - min) / step + 1)) -eq "$count" ] &&
         [ $(((id - min) % step)) -eq 0 ]; then
    # COUNT ids, each MIN + k*STEP within MIN..MAX, and just COUNT such
    # numbers: the ids are all of them.
    rank=$(((id - min) / step))
else
    refuse "the array's $count ids from $min to $max (step $step) are not evenly spaced, so this task cannot know its chunk: submit --array=A-B or A-B:S, or set SCENE_ARRAY_IDS to the --array list"
fi

# The submitted script's folder, and the check that it is that script.
if [ -n "${SCENE_FARM_DIR-}" ]; then
    case $SCENE_FARM_DIR in
    /*) farm=$SCENE_FARM_DIR script=$SCENE_FARM_DIR/slurm-array.sh ;;
    *) refuse "SCENE_FARM_DIR=$SCENE_FARM_DIR: give an absolute path (tasks do not run where it was set)" ;;
    esac
else
    : "${SLURM_JOB_ID:?}"
    command -v scontrol >/dev/null 2>&1 ||
        refuse "no scontrol to find the submitted script: set SCENE_FARM_DIR to the absolute path of tools/farm"
    record=$(scontrol -o show job "$SLURM_JOB_ID" 2>/dev/null) ||
        refuse "scontrol show job $SLURM_JOB_ID failed: set SCENE_FARM_DIR to the absolute path of tools/farm"
    # One line of Key=Value fields: " Command=" holds the script's path
    # and then its arguments, one space apart, up to " WorkDir=", the field
    # after it. Cutting our own arguments off its end leaves the path
    # exactly, spaces in it included.
    case $record in
    *" Command="*" $args WorkDir="*) script=${record#* Command=} script=${script%% "$args" WorkDir=*} ;;
    *) refuse "the job's record has no Command= with this task's arguments: set SCENE_FARM_DIR to the absolute path of tools/farm" ;;
    esac
    case $script in
    /*) ;;
    '' | '(null)') refuse "the job was submitted without a script file: set SCENE_FARM_DIR to the absolute path of tools/farm" ;;
    *)
        case ${SLURM_SUBMIT_DIR-} in
        /*) script=$SLURM_SUBMIT_DIR/$script ;;
        *) refuse "no SLURM_SUBMIT_DIR for the relative script path $script: set SCENE_FARM_DIR" ;;
        esac
        ;;
    esac
    farm=$(dirname -- "$script")
fi
cmp -s -- "$0" "$script" ||
    refuse "$script is not the script this task runs (changed since sbatch, or another one): resubmit, or set SCENE_FARM_DIR"
[ -f "$farm/chunks.sh" ] || refuse "no $farm/chunks.sh beside $script"

if [ -n "${SCENE_BIN-}" ]; then
    case $SCENE_BIN in
    /*) bin=$SCENE_BIN ;;
    *) refuse "SCENE_BIN=$SCENE_BIN: give an absolute path (tasks do not run where it was set)" ;;
    esac
else
    bin=$(dirname -- "$farm")
    bin=$(dirname -- "$bin")/build/bin/scene
    if [ ! -x "$bin" ]; then
        bin=$(command -v scene 2>/dev/null) || bin=""
        case $bin in
        /*) ;;
        *) refuse "no scene binary: neither $(dirname -- "$(dirname -- "$farm")")/build/bin/scene (run make) nor scene on the PATH; set SCENE_BIN to its absolute path" ;;
        esac
    fi
fi

frames=$(sh "$farm/chunks.sh" "$range" "$count" "$rank" 2>&1) || {
    case $frames in
    usage:*) refuse "$range: expected FIRST:LAST (frames)" ;;
    *) refuse "${frames#chunks.sh: }" ;;
    esac
}
if [ -z "$frames" ]; then
    echo "task $id on $(hostname): no frames (chunk $rank of $count: more tasks than frames)"
    exit 0
fi
echo "task $id on $(hostname): chunk $rank of $count, frames $frames"
exec "$bin" render --frames "$frames" -o "$output" "$@" -- "$scene"
