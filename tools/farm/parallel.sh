#!/bin/sh
# parallel.sh -- render a sequence in chunks with GNU parallel: on this
# machine (-j JOBS at a time) or on several (-S, parallel's --sshlogin).
# Every frame depends only on its scene time (frame / fps), so a chunk
# renders exactly the frames one process would (tests/cli/farm_parallel.sh
# checks it byte for byte).
#
# Usage: tools/farm/parallel.sh [-j JOBS] [-n CHUNKS] [-S LOGINS] [-b SCENE]
#            SCENE FIRST:LAST OUTPUT [scene render options...]
#   -j JOBS    chunks rendered at a time on each machine (default: its cores)
#   -n CHUNKS  how many chunks (default: 4 per job slot)
#   -S LOGINS  parallel's --sshlogin list, e.g. '8/render1,8/render2,:'
#              (':' is this machine). Each machine runs the same command
#              in the same folder, so the scene, the scene binary and the
#              output folder must be at the same paths there (a shared
#              file system); parallel's --workdir . keeps the folder.
#   -b SCENE   the scene binary (default: scene on the PATH)
#   OUTPUT     a pattern with %d, %04d...: out/pool_%04d.png
# Anything after OUTPUT goes to every `scene render` (--fps, --size, --set).
# Chunks are logged to stderr by parallel only when a chunk fails; the run
# stops at the first failure (--halt now,fail=1) and exits non-zero.
# --quote passes every argument as one word (paths with spaces).
set -eu
usage() {
    echo "usage: tools/farm/parallel.sh [-j JOBS] [-n CHUNKS] [-S LOGINS] [-b SCENE] SCENE FIRST:LAST OUTPUT [render options...]" >&2
    exit 2
}
here=$(dirname "$0")
jobs="" chunks="" logins="" scene_bin=scene
while getopts j:n:S:b: opt; do
    case $opt in
    j) jobs=$OPTARG ;;
    n) chunks=$OPTARG ;;
    S) logins=$OPTARG ;;
    b) scene_bin=$OPTARG ;;
    *) usage ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 3 ] || usage
scene=$1 range=$2 output=$3
shift 3
command -v parallel >/dev/null 2>&1 || {
    echo "parallel.sh: GNU parallel is not installed (apt-get install parallel)" >&2
    exit 1
}
[ -n "$jobs" ] || jobs=$(nproc 2>/dev/null || echo 2)
[ -n "$chunks" ] || chunks=$((4 * jobs))
list=$("$here/chunks.sh" "$range" "$chunks") || exit 2
# shellcheck disable=SC2086
set -- parallel --will-cite --quote --halt now,fail=1 -j "$jobs" \
    ${logins:+--sshlogin "$logins" --workdir .} \
    "$scene_bin" render "$scene" --frames '{}' -o "$output" "$@" ::: $list
exec "$@"
