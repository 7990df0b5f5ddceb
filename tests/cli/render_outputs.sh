#!/bin/sh
# render_outputs.sh -- `scene render -o` by extension: every image format
# the error message lists as supported is written and read back (lossless
# ones pass the snapshot policy against the PNG, lossy ones keep PSNR above
# 30 dB); -o - gives the same bytes as a file render (PNG) or the frames'
# raw RGB (--raw), frames one after another; a video goes through ffmpeg
# (frame count by ffprobe, nothing but the video left in its folder); with
# no ffmpeg on PATH, one clear message and no file. The formats are written
# through --format's list (one render each for the 8-bit and the float
# ones) and two through -o FILE; a list's PNG equals a single render's.
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "render_outputs: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/render_outputs.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
scene=scenes/pool.json
size=64x48
"$bin" render "$scene" --size $size -o "$T/ref.png" || { bad "reference render"; exit 1; }

# The unknown extension's message lists what is supported.
if "$bin" render "$scene" --size $size -o "$T/x.nosuchformat" 2>"$T/unknown.log"; then
    bad "an unknown extension was accepted"
fi
msg=$(cat "$T/unknown.log")
case $msg in
"scene render: -o $T/x.nosuchformat: no image format for the extension '.nosuchformat'; supported: images "*" .exr "*" .png "*"; videos through ffmpeg "*".mp4"*)
    ok "an unknown extension: one message listing the formats" ;;
*) bad "unknown extension message: $msg" ;;
esac
[ -e "$T/x.nosuchformat" ] && bad "an unknown extension left a file"
list=$(echo "$msg" | sed 's/.*supported: images \(.*\); videos.*/\1/')
# Every format written by two renders, one per kind of target (--format
# with a list writes each extension from one render: 8-bit formats from an
# 8-bit target, float ones from a float target, as a render to one file of
# that extension would), and two files written by -o FILE for the file form
# (an 8-bit and a float format). Each file is then read back by one
# `scene compare` per reference (several ACTUALs against one EXPECTED).
# Every process that writes or reads a non-PNG file loads OpenImageIO once:
# 4 renders and 2 comparisons instead of one render and one comparison per
# format. Float formats (EXR, HDR) render into a float target, and so does
# their reference: the PNG the float list's render also writes (a list
# with a float format renders into a float target, its PNG the same bytes
# as a render --float to one PNG file: one render fewer).
int_exts=
float_exts=
for ext in $list; do
    case $ext in
    .exr | .sxr | .mxr | .hdr | .rgbe) float_exts="$float_exts,${ext#.}" ;;
    *) int_exts="$int_exts,${ext#.}" ;;
    esac
done
mkdir "$T/int" "$T/float"
"$bin" render "$scene" --size $size -q --format "${int_exts#,}" -o "$T/int/" 2>"$T/fmt.log" ||
    bad "the 8-bit formats: render failed: $(cat "$T/fmt.log")"
"$bin" render "$scene" --size $size -q --format "${float_exts#,},png" -o "$T/float/" 2>"$T/fmt.log" ||
    bad "the float formats: render failed: $(cat "$T/fmt.log")"
"$bin" render "$scene" --size $size -o "$T/file.tif" 2>"$T/fmt.log" ||
    bad "-o file.tif: render failed: $(cat "$T/fmt.log")"
"$bin" render "$scene" --size $size -o "$T/file.hdr" 2>"$T/fmt.log" ||
    bad "-o file.hdr: render failed: $(cat "$T/fmt.log")"
# "EXT FILE" for each file to check.
{
    for ext in $list; do
        case $ext in
        .exr | .sxr | .mxr | .hdr | .rgbe) echo "$ext $T/float/pool$ext" ;;
        *) echo "$ext $T/int/pool$ext" ;;
        esac
    done
    echo ".tif $T/file.tif"
    echo ".hdr $T/file.hdr"
} >"$T/files"
# Float formats against the float reference, the rest against the PNG; a
# status of 2 (an unreadable file) shows as that file's missing line below.
# shellcheck disable=SC2046 # word lists on purpose (no blank in $T's names)
{
    "$bin" compare "$T/ref.png" $(awk '$2 !~ /\/float\/|\.hdr$/ { print $2 }' "$T/files")
    "$bin" compare "$T/float/pool.png" $(awk '$2 ~ /\/float\/|\.hdr$/ { print $2 }' "$T/files")
} >"$T/compare.log" 2>&1
count=0
# Each file's line of the comparisons, "EXT FILE RESULT" (its "FILE: "
# dropped; every line naming it, an error's too, in one awk for all files
# rather than a grep and a sed per file).
awk 'NR == FNR { log_[++n] = $0; next }
    {
        out = $2; r = ""
        for (i = 1; i <= n; i++)
            if (index(log_[i], out ": ")) {
                l = log_[i]
                if (index(l, out ": ") == 1) l = substr(l, length(out) + 3)
                r = r == "" ? l : r " " l
            }
        print $1, out, r
    }' "$T/compare.log" "$T/files" >"$T/results"
while read -r ext out result; do
    # Float files keep highlights above 1 that the PNG clamps: a closer
    # PSNR bound than the lossy formats', not the snapshot policy.
    floor=
    case $ext in
    .jpg | .jpeg | .jpe | .jfif | .jfi | .jif | .webp | .hdr | .rgbe) floor=30 ;;
    .exr | .sxr | .mxr) floor=45 ;;
    esac
    case $floor in
    ?*)
        # The figure after the last "PSNR " (inf, or digits with at most
        # one point), above the floor: by its whole part, or equal to it
        # with a fraction that is not all zeros.
        psnr=
        case $result in *"PSNR "*) psnr=${result##*PSNR }; psnr=${psnr%% *} ;; esac
        whole=${psnr%%.*} frac=
        case $psnr in *.*) frac=${psnr#*.} ;; esac
        above=0
        case $psnr in
        inf) above=1 ;;
        '' | .* | *. | *.*.* | *[!0-9.]*) ;;
        *) if [ "$whole" -gt "$floor" ]; then above=1
           elif [ "$whole" -eq "$floor" ]; then case $frac in *[1-9]*) above=1 ;; esac
           fi ;;
        esac
        if [ "$above" -eq 1 ]; then
            count=$((count + 1))
        else
            bad "$ext (lossy): ${result:-not read back: $(grep -F "$out" "$T/compare.log")}"
        fi ;;
    *)
        case $result in
        identical:* | pass:*) count=$((count + 1)) ;;
        *) bad "$ext: ${result:-not read back: $(grep -F "$out" "$T/compare.log")}" ;;
        esac ;;
    esac
done <"$T/results"
# The list's PNG is the one render's, byte for byte; a list that names an
# extension twice, or an empty one, is a usage error that writes nothing.
cmp -s "$T/ref.png" "$T/int/pool.png" && ok "--format LIST: its .png is a single render's, byte for byte" ||
    bad "--format LIST: its .png differs from a single render's"
mkdir "$T/twice"
"$bin" render "$scene" --size $size --format png,tif,png -o "$T/twice/" 2>"$T/twice.log"
rc=$?
[ "$rc" -eq 2 ] && [ "$(cat "$T/twice.log")" = "scene render: --format png,tif,png: .png is listed twice" ] &&
    [ -z "$(ls -A "$T/twice")" ] && ok "--format with an extension twice: one message, exit 2, no file" ||
    bad "--format png,tif,png (exit $rc): $(cat "$T/twice.log")"
if "$bin" render "$scene" --size $size --format png, -o "$T/twice/" 2>"$T/empty.log"; then
    bad "--format png, was accepted"
else
    grep -q "^scene render: --format png,: expected an extension such as png" "$T/empty.log" &&
        ok "--format with an empty extension: refused" || bad "--format png,: $(cat "$T/empty.log")"
fi
[ "$count" -gt 10 ] && ok "$count image files (every extension, and -o FILE twice) written and read back"

# Standard output: PNG byte for byte as the file; raw RGB as the frames.
if "$bin" render "$scene" --size $size -o - >"$T/stdout.png" && cmp -s "$T/ref.png" "$T/stdout.png"; then
    ok "-o - writes the PNG a file render writes, byte for byte"
else
    bad "-o - differs from the file render"
fi
"$bin" render "$scene" --size $size --frames 0:2 -q -o "$T/seq_%d.png"
if "$bin" render "$scene" --size $size --frames 0:2 -q -o - >"$T/seq.png" &&
    cat "$T/seq_0.png" "$T/seq_1.png" "$T/seq_2.png" | cmp -s - "$T/seq.png"; then
    ok "-o - with --frames: the frames' PNG files one after another, in order"
else
    bad "-o - with --frames differs from the files"
fi
"$bin" render "$scene" --size $size --frames 0:2 -q --raw -o - >"$T/seq.rgb"
bytes=$(wc -c <"$T/seq.rgb")
[ "$bytes" -eq $((64 * 48 * 3 * 3)) ] && ok "--raw: 3 frames of 64x48 RGB, $bytes bytes" ||
    bad "--raw: $bytes bytes"
if command -v ffmpeg >/dev/null 2>&1; then
    # The raw frames decoded by ffmpeg equal the PNG frames' RGB.
    ffmpeg -v error -f rawvideo -pix_fmt rgb24 -video_size $size -i "$T/seq.rgb" -f rawvideo "$T/back.rgb" &&
    ffmpeg -v error -i "$T/seq_%d.png" -pix_fmt rgb24 -f rawvideo "$T/png.rgb" &&
    cmp -s "$T/back.rgb" "$T/png.rgb" && cmp -s "$T/seq.rgb" "$T/png.rgb" &&
        ok "--raw bytes equal the PNG frames' RGB (decoded by ffmpeg)" ||
        bad "--raw bytes differ from the PNG frames"
fi
if "$bin" render "$scene" --size $size --raw -o "$T/r.png" 2>"$T/raw.log"; then
    bad "--raw with a file was accepted"
else
    grep -q "^scene render: --raw writes to standard output" "$T/raw.log" && ok "--raw needs -o -" ||
        bad "--raw message: $(cat "$T/raw.log")"
fi

# Videos through ffmpeg.
if command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1; then
    mkdir "$T/video"
    for ext in mp4 mkv webm gif; do
        if "$bin" render "$scene" --size 65x48 --frames 0:4 -q -o "$T/video/v.$ext" 2>"$T/v.log"; then
            n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries \
                stream=nb_read_frames -of csv=p=0 "$T/video/v.$ext")
            [ "$n" = 5 ] && ok "-o v.$ext: ffprobe counts 5 frames" || bad "v.$ext: $n frames"
        else
            bad "v.$ext: $(cat "$T/v.log")"
        fi
    done
    left=$(ls -A "$T/video" | grep -v '^v\.\(mp4\|mkv\|webm\|gif\)$')
    [ -z "$left" ] && ok "no temporary file left beside the videos" || bad "left: $left"
else
    echo "skip: ffmpeg/ffprobe not installed (tools/install-deps.sh installs them)"
fi
# No ffmpeg on PATH: one message, exit 1, no file.
mkdir "$T/nobin"
if PATH="$T/nobin" "$bin" render "$scene" --size $size -o "$T/nf.mp4" 2>"$T/nf.log"; then
    bad "a video without ffmpeg succeeded"
else
    [ "$(cat "$T/nf.log")" = "scene render: -o $T/nf.mp4: a video needs the ffmpeg program, which is not on PATH (install ffmpeg, or write frames with -o out_%04d.png)" ] &&
        [ ! -e "$T/nf.mp4" ] && ok "no ffmpeg on PATH: one clear message, no file" ||
        bad "no ffmpeg: $(cat "$T/nf.log")"
fi

[ "$failures" -eq 0 ] || { echo "render_outputs: $failures check(s) failed"; exit 1; }
echo "render_outputs: all checks passed"
