#!/bin/sh
# parallel.sh -- render a sequence in chunks with GNU parallel: on this
# machine (-j JOBS at a time) or on several (-S, parallel's --sshlogin).
# Every frame depends only on its scene time (frame / fps), so a chunk
# renders exactly the frames one process would (tests/cli/farm_parallel.sh
# checks it byte for byte).
#
# Usage: tools/farm/parallel.sh [-j JOBS] [-n CHUNKS] [-S LOGINS] [-b SCENE]
#            [--] SCENE FIRST:LAST OUTPUT [scene render options...]
#   -j JOBS    chunks rendered at a time on each machine (default: its cores)
#   -n CHUNKS  how many chunks (default: 4 per job slot)
#   -S LOGINS  parallel's --sshlogin list, e.g. '8/render1,8/render2,:'
#              (':' is this machine). Each machine runs the same command
#              in the same folder, so the scene, the scene binary and the
#              output folder must be at the same paths there (a shared
#              file system); parallel's --workdir . keeps the folder.
#   -b SCENE   the scene binary (default: this checkout's build/bin/scene
#              after make, else scene on the PATH)
#   --         ends the options, for a SCENE whose name begins with '-'
#   OUTPUT     a pattern with %d, %04d...: out/pool_%04d.png
# Anything after OUTPUT goes to every `scene render` (--fps, --size, --set).
# Chunks are logged to stderr by parallel only when a chunk fails; the run
# stops at the first failure (--halt now,fail=1) and exits non-zero.
#
# Nothing the user typed is ever part of parallel's command template: the
# template is `{1} render --frames {2} -o {3} {4}... -- {N}`, and the
# binary, the chunks, the output, the options and the scene are parallel's
# input values (one input source each; the one-value sources make the
# cross product one job per chunk). Parallel substitutes {}, {#}, {= =}...
# only in the template, never in input values, and quotes every value as
# one word, so a path holding '{}' or a space reaches scene render as
# typed. --null reads the values whole (parallel splits them at newlines
# otherwise), and the separators are chosen to differ from every value (a
# value ':::' would otherwise start a new input source). The `--` before
# the scene stops scene render from reading a scene named '-x.json' as an
# option.
set -eu
# usage [REASON]: the usage line (after the reason, on the same line).
usage() {
    echo "${1:+parallel.sh: $1; }usage: tools/farm/parallel.sh [-j JOBS] [-n CHUNKS] [-S LOGINS] [-b SCENE] [--] SCENE FIRST:LAST OUTPUT [render options...]" >&2
    exit 2
}
refuse() {
    echo "parallel.sh: $*" >&2
    exit 2
}
# The folder of this script, absolute: the binary found here must be
# found at the same path by every machine and every job.
here=$(cd -- "$(dirname -- "$0")" && pwd)
jobs="" chunks="" logins="" scene_bin=""
# getopts quiet (the leading ':'): its own messages would be a second line.
while getopts :j:n:S:b: opt; do
    case $opt in
    j) jobs=$OPTARG ;;
    n) chunks=$OPTARG ;;
    S) logins=$OPTARG ;;
    b) scene_bin=$OPTARG ;;
    :) usage "-$OPTARG needs a value" ;;
    *) usage "-$OPTARG: no such option" ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 3 ] || usage "expected SCENE FIRST:LAST OUTPUT"
scene=$1 range=$2 output=$3
shift 3
[ -n "$scene" ] || refuse "the scene is an empty name"
[ -n "$output" ] || refuse "the output is an empty name"
# -j: decimal (a leading zero is not octal), 1 to 9999, so that 4 * JOBS
# below is plain arithmetic.
if [ -n "$jobs" ]; then
    case $jobs in '' | *[!0-9]*) refuse "-j $jobs: expected a number of jobs, 1 to 9999" ;; esac
    while :; do case $jobs in 0?*) jobs=${jobs#0} ;; *) break ;; esac; done
    [ ${#jobs} -le 4 ] && [ "$jobs" -ge 1 ] || refuse "-j $jobs: expected a number of jobs, 1 to 9999"
fi
if [ -z "$scene_bin" ]; then
    # This checkout's binary after make; else scene on the PATH.
    scene_bin=$(dirname -- "$here")
    scene_bin=$(dirname -- "$scene_bin")/build/bin/scene
    [ -x "$scene_bin" ] || scene_bin=scene
fi
command -v parallel >/dev/null 2>&1 || {
    echo "parallel.sh: GNU parallel is not installed (apt-get install parallel)" >&2
    exit 1
}
[ -n "$jobs" ] || jobs=$(nproc 2>/dev/null || echo 2)
[ -n "$chunks" ] || chunks=$((4 * jobs))
# chunks.sh checks the range and the count; its reason, under our name.
list=$("$here/chunks.sh" "$range" "$chunks" 2>&1) || {
    case $list in
    usage:*) refuse "$range: expected FIRST:LAST (frames)" ;;
    *) refuse "${list#chunks.sh: }" ;;
    esac
}

# Separators that no value equals (nor its linked form with '+').
sep=":::scene"
collides() {
    for v in "$scene_bin" "$output" "$scene" "$@"; do
        case $v in "$sep" | "$sep+" | ":$sep" | ":$sep+") return 0 ;; esac
    done
    return 1
}
while collides "$@"; do sep="${sep}_"; done

set -f # the chunks and the template are split at blanks, never globbed
# The template, {1} the binary, {2} the chunk, {3} the output, then one
# {k} per render option, the scene last.
template="{1} render --frames {2} -o {3}"
k=4
for _ in "$@"; do
    template="$template {$k}"
    k=$((k + 1))
done
template="$template -- {$k}"
# The input sources, in the same order, after the options; "$@" becomes
# parallel's whole command line.
n_opts=$#
for v in "$@"; do set -- "$@" "$sep" "$v"; done
shift "$n_opts"
# shellcheck disable=SC2086
set -- parallel --will-cite --null --quote --halt now,fail=1 -j "$jobs" \
    --arg-sep "$sep" --arg-file-sep ":$sep" \
    ${logins:+--sshlogin "$logins" --workdir .} \
    $template \
    "$sep" "$scene_bin" "$sep" $list "$sep" "$output" "$@" "$sep" "$scene"
exec "$@"
