/* render_output_options.h -- the values of `scene render`'s output-pipeline
 * options (compression, encoder threads, progress, raw stream, batch
 * format) and their checks; the options themselves are rows of render's
 * table in cmd_render.c, so --help lists them with the rest. */
#ifndef APP_RENDER_OUTPUT_OPTIONS_H
#define APP_RENDER_OUTPUT_OPTIONS_H

#include <stdbool.h>

/* --compression not given: -1 (the format's default) for one image,
 * SEQUENCE_COMPRESSION for sequences. */
#define RENDER_COMPRESSION_UNSET (-2)
/* The fast default of sequences, from the measurement in docs/tradeoffs.md. */
#define SEQUENCE_COMPRESSION 1
/* The most extensions one --format may list (every image format the image
 * module writes fits), and the room for one with its dot. */
#define RENDER_MAX_FORMATS 64
#define RENDER_EXT_SIZE 32

struct render_output_options {
    int compression;        /* -1..9, or RENDER_COMPRESSION_UNSET */
    int encoders;           /* worker threads encoding and writing files */
    bool quiet;             /* no progress */
    bool raw;               /* -o -: raw RGB instead of PNG */
    /* A batch's image extensions (".png" unless --format names others):
     * each scene writes one file of each, from one render. */
    char folder_ext[RENDER_MAX_FORMATS][RENDER_EXT_SIZE];
    int folder_ext_count;   /* 1..RENDER_MAX_FORMATS */
    const char *format;     /* --format as given, NULL when not: it applies to -o DIR/ only */
};

void render_output_options_default(struct render_output_options *o);

/* The values of --compression, --encoders and --format (EXT or a comma
 * list EXT,EXT...): 0, or -1 after printing why the value is wrong (a
 * usage error). */
int render_parse_compression(const char *text, struct render_output_options *o);
int render_parse_encoders(const char *text, struct render_output_options *o);
int render_parse_format(const char *text, struct render_output_options *o);

#endif /* APP_RENDER_OUTPUT_OPTIONS_H */
