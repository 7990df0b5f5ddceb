#!/bin/sh
# render_sequence.sh -- a sequence's frames are encoded and written on worker
# threads: every frame lands byte-identical to a one-frame render of it
# (whatever order they complete in), --compression changes the bytes but not
# the pixels, progress is one line per frame on a non-terminal stderr and
# nothing with --quiet, a frame that cannot be written stops the run with
# exit 1 and one message naming it, later frames are not written and no
# temporary or half-written file is left, and an interrupt leaves no
# temporary file either.
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "render_sequence: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/render_sequence.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
scene=scenes/pool.json
size=96x72

mkdir "$T/seq" "$T/one"
if "$bin" render "$scene" --size $size --frames 0:7 --encoders 3 -o "$T/seq/f_%02d.png" 2>"$T/progress.log"; then
    same=0
    for f in 0 3 7; do
        # Frame f alone (a chunk of one frame) at the same compression.
        "$bin" render "$scene" --size $size --frames $f:$f -q -o "$T/one/f_%02d.png"
        name=$(printf 'f_%02d.png' $f)
        cmp -s "$T/seq/$name" "$T/one/$name" && same=$((same + 1)) || bad "frame $f differs from its own render"
    done
    [ "$same" -eq 3 ] && ok "frames 0, 3, 7 of a threaded sequence equal one-frame renders, byte for byte"
    [ "$(ls "$T/seq" | wc -l)" -eq 8 ] && ok "8 frames, no other file" || bad "files: $(ls -A "$T/seq")"
else
    bad "sequence failed: $(cat "$T/progress.log")"
fi

# Progress on a non-terminal: one line per frame, each frame once.
lines=$(grep -c "^scene render: frame [0-7] ([1-8]/8) [0-9.]* ms, [0-9.]* frames/s, ETA [0-9]*:[0-9][0-9], wrote $T/seq/f_0[0-7].png\$" "$T/progress.log")
frames=$(sed -n 's/^scene render: frame \([0-7]\) .*/\1/p' "$T/progress.log" | sort -u | wc -l)
last=$(grep -c "(8/8)" "$T/progress.log")
[ "$lines" -eq 8 ] && [ "$frames" -eq 8 ] && [ "$last" -eq 1 ] &&
    [ "$(wc -l <"$T/progress.log")" -eq 8 ] && ok "non-terminal progress: 8 lines, each frame once, the count reaching 8/8" ||
    bad "progress lines: $(cat "$T/progress.log")"
"$bin" render "$scene" --size $size --frames 0:2 --quiet -o "$T/seq/q_%d.png" 2>"$T/quiet.log"
[ ! -s "$T/quiet.log" ] && [ -f "$T/seq/q_2.png" ] && ok "--quiet: no progress, frames written" ||
    bad "--quiet printed: $(cat "$T/quiet.log")"

# On a terminal (script(1) gives one): a bar redrawn in place, reaching 4/4.
if command -v script >/dev/null 2>&1; then
    script -qc "'$bin' render '$scene' --size $size --frames 0:3 -o '$T/seq/tty_%d.png'" /dev/null >"$T/tty.log" 2>&1
    if grep -q "] 4/4 [0-9.]* frames/s ETA 0:00" "$T/tty.log" && [ "$(tr -cd '\r' <"$T/tty.log" | wc -c)" -ge 4 ] &&
        grep -q "scene render: \[" "$T/tty.log" && ! grep -q "frame [0-9]* (" "$T/tty.log"; then
        ok "terminal progress: a bar redrawn with \\r, rate and ETA, reaching 4/4"
    else
        bad "terminal progress: $(od -c "$T/tty.log" | head -5)"
    fi
else
    echo "skip: no script(1) to give the render a terminal"
fi

# Compression: other bytes, the same pixels.
"$bin" render "$scene" --size $size --compression 9 -o "$T/c9.png"
"$bin" render "$scene" --size $size --compression 0 -o "$T/c0.png"
s0=$(wc -c <"$T/c0.png"); s9=$(wc -c <"$T/c9.png")
if [ "$s9" -lt "$s0" ] && "$bin" compare "$T/c0.png" "$T/c9.png" | grep -q "^identical"; then
    ok "--compression 0 ($s0 bytes) and 9 ($s9 bytes): identical pixels"
else
    bad "compression 0/9: $s0 / $s9 bytes"
fi
"$bin" render "$scene" --size $size --compression 0 -o "$T/c0.exr"
"$bin" render "$scene" --size $size --compression 4 -o "$T/c4.exr"
[ "$(wc -c <"$T/c4.exr")" -lt "$(wc -c <"$T/c0.exr")" ] &&
    "$bin" compare "$T/c0.exr" "$T/c4.exr" | grep -q "^identical" &&
    ok "EXR --compression 0 (none) and 4 (ZIP): identical pixels, ZIP smaller" || bad "EXR compression"
if "$bin" render "$scene" --compression 10 -o "$T/x.png" 2>"$T/c.log"; then bad "--compression 10 accepted"; else
    grep -q "^scene render: --compression 10: expected a whole number in 0..9$" "$T/c.log" &&
        ok "--compression 10 refused" || bad "--compression 10: $(cat "$T/c.log")"
fi

# A frame that cannot be written (its name is a folder) stops the run.
mkdir "$T/fail" "$T/fail/f_03.png"
if "$bin" render "$scene" --size $size --frames 0:39 -q -o "$T/fail/f_%02d.png" 2>"$T/fail.log"; then
    bad "a frame that cannot be written: exit 0"
else
    status=$?
    msg=$(cat "$T/fail.log")
    [ "$status" -eq 1 ] && [ "$msg" = "scene render: $T/fail/f_03.png: is a folder" ] &&
        ok "an unwritable frame: exit 1, one message naming it" || bad "unwritable frame: $status $msg"
    [ ! -e "$T/fail/f_39.png" ] && ok "the frames after the failure were not written" ||
        bad "the run went on to frame 39"
    tmp=$(ls -A "$T/fail" | grep -v '^f_[0-9][0-9]\.png$')
    [ -z "$tmp" ] && ok "no temporary file left" || bad "left: $tmp"
    for f in "$T"/fail/f_*.png; do
        [ -d "$f" ] && continue
        "$bin" compare "$f" "$f" >/dev/null 2>&1 || bad "$f is not a whole image"
    done
fi

# An interrupt mid-sequence: the files being written are removed.
mkdir "$T/int"
"$bin" render "$scene" --frames 0:400 -q -o "$T/int/f_%03d.png" 2>/dev/null &
pid=$!
i=0
while [ ! -e "$T/int/f_002.png" ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
kill -INT $pid
wait $pid
status=$?
tmp=$(ls -A "$T/int" | grep -v '^f_[0-9][0-9][0-9]\.png$')
[ "$status" -ne 0 ] && [ -z "$tmp" ] && ok "interrupted (status $status): no temporary file left" ||
    bad "after SIGINT: status $status, left: $tmp"

[ "$failures" -eq 0 ] || { echo "render_sequence: $failures check(s) failed"; exit 1; }
echo "render_sequence: all checks passed"
