/* render_output_options.h -- the options of `scene render` about its
 * output pipeline (compression, encoder threads, progress, raw stream,
 * batch format), parsed apart from the rest so they move as one block. */
#ifndef SCN_RENDER_OUTPUT_OPTIONS_H
#define SCN_RENDER_OUTPUT_OPTIONS_H

#include <stdbool.h>

/* --compression not given: -1 (the format's default) for one image,
 * SEQUENCE_COMPRESSION for sequences. */
#define RENDER_COMPRESSION_UNSET (-2)
/* The fast default of sequences, from the measurement in docs/tradeoffs.md. */
#define SEQUENCE_COMPRESSION 1

struct render_output_options {
    int compression;        /* -1..9, or RENDER_COMPRESSION_UNSET */
    int encoders;           /* worker threads encoding and writing files */
    bool quiet;             /* no progress */
    bool raw;               /* -o -: raw RGB instead of PNG */
    char folder_ext[32];    /* a batch's image extension, ".png" */
};

#define SCN_RENDER_OUTPUT_OPTIONS_HELP                                                   \
    "  --compression N      0 (fastest) .. 9 (smallest): PNG's zlib level; EXR 0 none,\n" \
    "                       1 RLE, 2-9 ZIP; TIFF 0 none else ZIP; JPEG/WebP quality\n"  \
    "                       100-5N (default: the format's own for one image, 1 for\n"   \
    "                       --frames)\n"                                      \
    "  --encoders N         threads encoding and writing frames (default: the CPUs)\n"   \
    "  -q, --quiet          no progress (on a terminal a bar; elsewhere one line per\n"  \
    "                       frame: frame, its time, rate, ETA, file written)\n"          \
    "  --raw                with -o -: raw 8-bit RGB frames, one after another (for\n"   \
    "                       ffmpeg -f rawvideo -pix_fmt rgb24 -video_size WxH)\n"        \
    "  --format EXT         with -o DIR/: the images' extension (default png); each\n"   \
    "                       scene writes DIR/<scene file name without extension>.EXT\n"

void render_output_options_default(struct render_output_options *o);
/* Like scn_parse_common: 1 consumed argv[*i] (and its value), 0 not ours,
 * -1 a bad value (message printed). */
int render_parse_output_option(int argc, char **argv, int *i, struct render_output_options *o);

#endif /* SCN_RENDER_OUTPUT_OPTIONS_H */
