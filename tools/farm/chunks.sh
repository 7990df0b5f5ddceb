#!/bin/sh
# chunks.sh -- split the frames FIRST..LAST into N chunks of consecutive
# frames, as near equal as whole frames allow, one "A:B" (scene render's
# --frames) per line; with INDEX, print only chunk INDEX (0-based), which is
# what one Slurm array task renders. Chunks never overlap and together hold
# every frame once; a chunk that would be empty (N above the frame count)
# is left out.
# Usage: tools/farm/chunks.sh FIRST:LAST N [INDEX]
set -eu
usage() {
    echo "usage: tools/farm/chunks.sh FIRST:LAST N [INDEX]" >&2
    exit 2
}
[ $# -eq 2 ] || [ $# -eq 3 ] || usage
range=$1 n=$2 only=${3:-}
first=${range%%:*} last=${range#*:}
for v in "$first" "$last" "$n" ${only:+"$only"}; do
    case $v in '' | *[!0-9]*) usage ;; esac
done
[ "$last" -ge "$first" ] && [ "$n" -ge 1 ] || usage
total=$((last - first + 1))
i=0
while [ "$i" -lt "$n" ]; do
    a=$((first + i * total / n))
    b=$((first + (i + 1) * total / n - 1))
    if [ -z "$only" ] || [ "$only" -eq "$i" ]; then
        [ "$b" -ge "$a" ] && echo "$a:$b"
    fi
    i=$((i + 1))
done
exit 0
