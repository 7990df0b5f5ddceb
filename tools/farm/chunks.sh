#!/bin/sh
# chunks.sh -- split the frames FIRST..LAST into N chunks of consecutive
# frames, as near equal as whole frames allow, one "A:B" (scene render's
# --frames) per line; with INDEX, print only chunk INDEX (0-based), which is
# what one Slurm array task renders. Chunks never overlap and together hold
# every frame once; a chunk that would be empty (N above the frame count)
# is left out.
# Usage: tools/farm/chunks.sh FIRST:LAST N [INDEX]
#
# Numbers are decimal: a leading zero does not make octal (the shell's
# $((08)) would), so 08 is frame 8, as `scene render --frames` reads it.
# The range must be one `scene render --frames` accepts (frames within
# 0..2147483647, at most 1000000 of them: app/cmd_render.c's
# MAX_FRAME_SPAN), so every line printed is a range the binary renders,
# and no arithmetic here can overflow the shell's integers.
set -eu
usage() {
    echo "usage: tools/farm/chunks.sh FIRST:LAST N [INDEX]" >&2
    exit 2
}
refuse() {
    echo "chunks.sh: $*" >&2
    exit 2
}
max_frame=2147483647
max_span=1000000
# The most chunks: one per frame of the longest range is already more
# than useful; the bound keeps INDEX * TOTAL within 10^12.
max_chunks=1000000
[ $# -eq 2 ] || [ $# -eq 3 ] || usage
range=$1 n=$2 only=${3-}
case $range in *:*) ;; *) usage ;; esac
first=${range%%:*} last=${range#*:}
# decimal NAME VALUE MAX: VALUE without its leading zeros, checked to be
# digits only and at most 10 of them before the shell does any arithmetic
# with it (11 digits could not be a frame, and 20 would overflow).
decimal() {
    case $2 in '' | *[!0-9]*) refuse "$1 '$2' is not a whole decimal number" ;; esac
    v=$2
    while :; do
        case $v in 0?*) v=${v#0} ;; *) break ;; esac
    done
    [ ${#v} -le 10 ] || refuse "$1 $2 is too large (at most $3)"
    echo "$v"
}
first=$(decimal "the first frame" "$first" $max_frame)
last=$(decimal "the last frame" "$last" $max_frame)
n=$(decimal "the chunk count" "$n" $max_chunks)
[ -z "$only" ] || only=$(decimal "the chunk index" "$only" $((max_chunks - 1)))
[ "$first" -le "$max_frame" ] && [ "$last" -le "$max_frame" ] ||
    refuse "$range: frames go up to $max_frame (scene render --frames)"
[ "$last" -ge "$first" ] || refuse "$range: the last frame is before the first"
total=$((last - first + 1))
[ "$total" -le "$max_span" ] ||
    refuse "$range: $total frames, scene render --frames takes at most $max_span"
[ "$n" -ge 1 ] && [ "$n" -le "$max_chunks" ] || refuse "$2 chunks: expected 1 to $max_chunks"
[ -z "$only" ] || [ "$only" -lt "$n" ] || refuse "chunk $only of $n: chunks are 0 to $((n - 1))"
# chunk I: frames FIRST + I*TOTAL/N .. FIRST + (I+1)*TOTAL/N - 1 (empty
# when N > TOTAL leaves it no frame).
chunk() {
    a=$((first + $1 * total / n))
    b=$((first + ($1 + 1) * total / n - 1))
    if [ "$b" -ge "$a" ]; then echo "$a:$b"; fi
}
if [ -n "$only" ]; then
    chunk "$only"
    exit 0
fi
i=0
while [ "$i" -lt "$n" ]; do
    chunk "$i"
    i=$((i + 1))
done
exit 0
