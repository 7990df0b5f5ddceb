#!/bin/sh
# failure_paths.sh -- what happens around a render when the system says no:
# a full disk (a 64 KiB tmpfs), a file-size limit (ulimit -f), a folder the
# user may not write, and SIGINT / SIGTERM in the middle of --frames.
#
# Each write failure must: exit 1, print exactly one line on stderr naming
# the file and the reason, leave no temporary file, and leave an older
# output byte for byte as it was. An interrupted --frames must exit 130 or
# 143 (the signal's own status), leave no temporary file, and keep the
# frames already written, each one a complete image, with no gap from the
# first (frames are encoded side by side but written in order).
#
# Cases needing root (mount) or another user are skipped, with a line that
# says so, where they cannot run. Run from the repository root
# (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "failure_paths: no $bin (run make)"; exit 1; }
case $bin in /*) ;; *) bin=$root/$bin ;; esac
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0}"
T=$(mktemp -d "${TMPDIR:-/tmp}/failure_paths.XXXXXX") || exit 1
full=$T/full
mounted=0
cleanup() {
    [ "$mounted" -eq 1 ] && umount "$full" 2>/dev/null
    rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail=0
bad() {
    echo "FAIL: $*"
    fail=$((fail + 1))
}

# A scene of its own, generated texture only (no file is read but it), so
# that another user can read everything the render needs. The planet at
# 512x256 rather than its default 2048x1024: every process here generates
# it, and at a sixteenth of the texels (0.2 s of CPU a render against 1.1 s)
# the 256x256 picture keeps its detail and its size (18 KiB as PNG, 60 KiB
# as EXR), which is all the write failures below depend on.
scene=$T/scene.json
cat > "$scene" <<'EOF'
{
  "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
  "image": { "width": 256, "height": 256 },
  "lights": [ { "position": [5, 5, 5] } ],
  "textures": { "t": { "generate": "planet", "width": 512, "height": 256 } },
  "materials": { "m": { "texture": "t" } },
  "objects": [ { "type": "sphere", "radius": 1.5, "material": "m" } ]
}
EOF
# What every failed write must keep: an older output, not an image at all,
# so that any rewrite of it shows.
old_bytes="an older output that must survive"

# expect_write_failure NAME DIR STATUS REASON: after a command run with
# $DIR/out.* holding $old_bytes, the status is STATUS, stderr is exactly one
# line naming the output and REASON, the old bytes are intact and no
# temporary file is left in DIR.
expect_write_failure() {
    name=$1 dir=$2 rc=$3 want_rc=$4 reason=$5 out=$6
    if [ "$rc" -ne "$want_rc" ]; then
        bad "$name: exit status $rc, expected $want_rc: $(head -c 300 "$T/err")"
        return
    fi
    lines=$(wc -l < "$T/err")
    if [ "$lines" -ne 1 ]; then
        bad "$name: $lines lines on stderr, expected one:"
        sed 's/^/    | /' "$T/err" | head -n 10
        return
    fi
    msg=$(cat "$T/err")
    case $msg in
    "scene "[a-z]*": $out: "*"$reason"*) ;; # "scene CMD: " first, as on every line
    *) bad "$name: the message does not name $out and '$reason': $msg"; return ;;
    esac
    if [ "$(cat "$out")" != "$old_bytes" ]; then
        bad "$name: the older $out changed"
        return
    fi
    if ls -A "$dir" | grep -q '\.tmp'; then
        bad "$name: a temporary file was left: $(ls -A "$dir" | grep '\.tmp')"
        return
    fi
    echo "ok   $name: $msg"
}

# --- a full disk -------------------------------------------------------------
if [ "$(id -u)" -eq 0 ] && mkdir "$full" && mount -t tmpfs -o size=64k tmpfs "$full" 2>/dev/null; then
    mounted=1
    # Leave about 8 KiB: room for the small old files, not for a 256x256
    # PNG (some 18 KiB) nor its EXR (60 KiB).
    dd if=/dev/zero of="$full/filler" bs=1024 count=52 2>/dev/null
    for ext in png exr; do
        printf '%s' "$old_bytes" > "$full/out.$ext"
        "$bin" render "$scene" -o "$full/out.$ext" 2>"$T/err" >/dev/null
        expect_write_failure "render .$ext on a full disk" "$full" $? 1 \
            "No space left on device" "$full/out.$ext"
    done
    printf '%s' "$old_bytes" > "$full/out.png"
    "$bin" reference "$scene" --samples 1 -o "$full/out.png" 2>"$T/err" >/dev/null
    expect_write_failure "reference on a full disk" "$full" $? 1 "No space left on device" \
        "$full/out.png"
    # compare's difference image: of two different images of one size, the
    # build's generated sky faces (256x256, as the scene's picture; their
    # difference is some 45 KiB as PNG, far over the room left), rather
    # than two renders of the scene made for it (two processes less).
    a=scenes/textures/sky_px.png b=scenes/textures/sky_nx.png
    [ -f "$a" ] && [ -f "$b" ] && ! cmp -s "$a" "$b" ||
        bad "no two different images to compare: $a, $b (run make)"
    printf '%s' "$old_bytes" > "$full/out.png"
    "$bin" compare "$a" "$b" --diff "$full/out.png" 2>"$T/err" >/dev/null
    expect_write_failure "compare --diff on a full disk" "$full" $? 2 \
        "No space left on device" "$full/out.png"
    # With room again, the same render succeeds: the failure was the disk.
    rm -f "$full/filler"
    "$bin" render "$scene" -o "$full/out.png" 2>"$T/err" ||
        bad "render after freeing the disk failed: $(cat "$T/err")"
    umount "$full" && mounted=0
else
    echo "skip the full-disk cases: needs root and a tmpfs mount (uid $(id -u))"
fi

# --- a file-size limit (ulimit -f): EFBIG, not death by SIGXFSZ -------------
mkdir "$T/limit"
printf '%s' "$old_bytes" > "$T/limit/out.png"
# 16 blocks (8 or 16 KiB, by the shell's unit): less than the PNG.
(ulimit -f 16 && exec "$bin" render "$scene" -o "$T/limit/out.png") 2>"$T/err" >/dev/null
rc=$?
if [ "$rc" -gt 128 ]; then
    bad "ulimit -f: killed by signal $((rc - 128)) instead of reporting EFBIG"
else
    expect_write_failure "render beyond ulimit -f" "$T/limit" "$rc" 1 "File too large" \
        "$T/limit/out.png"
fi

# --- a folder the user may not write ------------------------------------------
mkdir "$T/locked"
printf '%s' "$old_bytes" > "$T/locked/out.png"
as_user=""
if [ "$(id -u)" -ne 0 ]; then
    chmod 555 "$T/locked"
elif command -v setpriv >/dev/null 2>&1 && id nobody >/dev/null 2>&1; then
    chmod 755 "$T" "$T/locked"
    chmod 644 "$scene" "$T/locked/out.png"
    as_user="setpriv --reuid=nobody --regid=$(id -g nobody) --clear-groups"
    # The user must reach the program and its modules, or the case says
    # nothing about the folder.
    $as_user "$bin" check "$scene" >/dev/null 2>&1 || as_user=skip
fi
if [ "$as_user" = skip ]; then
    echo "skip the unwritable-folder case: user nobody cannot run $bin"
else
    # shellcheck disable=SC2086 # as_user is a command and its arguments
    $as_user "$bin" render "$scene" -o "$T/locked/out.png" 2>"$T/err" >/dev/null
    expect_write_failure "render into a folder the user may not write" "$T/locked" $? 1 \
        "Permission denied" "$T/locked/out.png"
fi
chmod 700 "$T/locked" 2>/dev/null

# --- SIGINT and SIGTERM during --frames -----------------------------------------
# A long sequence of small frames; the signal comes once a few are written.
interrupt() {
    sig=$1 want=$2
    dir=$T/frames_$sig
    mkdir "$dir"
    "$bin" render "$scene" --size 48x48 --frames 0:100000 -q -o "$dir/f_%06d.png" \
        2>"$T/err" >/dev/null &
    pid=$!
    # Frames are written in order, so the third is there once
    # f_000002.png is: a test of the shell's, not an ls and a grep a
    # poll, so the poll can be finer and the render (busy on every core
    # while it runs) is stopped sooner after its third frame. (Were a frame
    # written before an earlier one, the checks below would see the gap.)
    tries=0
    while [ ! -e "$dir/f_000002.png" ] && [ "$tries" -lt 3000 ] &&
        kill -0 "$pid" 2>/dev/null; do
        sleep 0.02
        tries=$((tries + 1))
    done
    kill -"$sig" "$pid" 2>/dev/null
    # (the shell's own "Terminated" notice is no part of the render's output)
    wait "$pid" 2>/dev/null
    rc=$?
    written=$(ls "$dir" | grep -c '^f_.*\.png$')
    if [ "$rc" -ne "$want" ]; then
        bad "SIG$sig during --frames: exit status $rc, expected $want: $(head -c 300 "$T/err")"
    elif [ -s "$T/err" ]; then
        bad "SIG$sig during --frames: printed $(head -c 300 "$T/err")"
    elif ls -A "$dir" | grep -q '\.tmp'; then
        bad "SIG$sig during --frames: a temporary file was left: $(ls -A "$dir" | grep '\.tmp')"
    elif [ "$written" -lt 3 ]; then
        bad "SIG$sig during --frames: only $written frames kept"
    else
        # The frames kept are 0..N-1 with none missing, the first and the
        # last decode, and the last is the frame a fresh render of its
        # number gives: nothing half-written was kept.
        ok=1
        last=$(printf 'f_%06d.png' $((written - 1)))
        if [ ! -f "$dir/f_000000.png" ] || [ ! -f "$dir/$last" ]; then
            bad "SIG$sig: the $written frames kept are not f_000000.png .. $last: $(ls "$dir" | head -n 5)"
            ok=0
        fi
        for f in "$dir/f_000000.png" "$dir/$last"; do
            [ "$ok" -eq 1 ] || break
            "$bin" compare "$f" "$f" >/dev/null 2>"$T/cmp" ||
                { bad "SIG$sig: kept frame $f does not decode: $(cat "$T/cmp")"; ok=0; }
        done
        if [ "$ok" -eq 1 ]; then
            n=$((written - 1))
            "$bin" render "$scene" --size 48x48 --frames "$n:$n" -o "$T/again_%06d.png" 2>"$T/cmp" &&
                cmp -s "$dir/$last" "$T/again_$(printf '%06d' "$n").png" ||
                { bad "SIG$sig: the last kept frame $last differs from a fresh render"; ok=0; }
        fi
        [ "$ok" -eq 1 ] && echo "ok   SIG$sig during --frames: exit $rc, $written whole frames kept, no temporary file"
    fi
}
interrupt INT 130
interrupt TERM 143

if [ "$fail" -ne 0 ]; then
    echo "failure paths: $fail failures"
    exit 1
fi
echo "failure paths: all passed"
