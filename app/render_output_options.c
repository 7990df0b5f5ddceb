/* render_output_options.c -- parsing render's output-pipeline options
 * (render_output_options.h). */
#include "render_output_options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "frame_pipeline.h"

void render_output_options_default(struct render_output_options *o)
{
    memset(o, 0, sizeof *o);
    o->compression = RENDER_COMPRESSION_UNSET;
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    o->encoders = cpus < 1 ? 1 : cpus > FRAME_PIPELINE_MAX_WORKERS ? FRAME_PIPELINE_MAX_WORKERS
                                                                   : (int)cpus;
    snprintf(o->folder_ext, sizeof o->folder_ext, ".png");
}

static int parse_int(const char *option, const char *text, int lo, int hi, int *out)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end || v < lo || v > hi) {
        fprintf(stderr, "scene render: %s %s: expected a whole number in %d..%d\n", option,
                text, lo, hi);
        return -1;
    }
    *out = (int)v;
    return 0;
}

int render_parse_output_option(int argc, char **argv, int *i, struct render_output_options *o)
{
    const char *a = argv[*i];
    bool has_value = *i + 1 < argc;
    if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0) {
        o->quiet = true;
    } else if (strcmp(a, "--raw") == 0) {
        o->raw = true;
    } else if (strcmp(a, "--compression") == 0 && has_value) {
        if (parse_int(a, argv[++*i], 0, 9, &o->compression) < 0)
            return -1;
    } else if (strcmp(a, "--encoders") == 0 && has_value) {
        if (parse_int(a, argv[++*i], 1, FRAME_PIPELINE_MAX_WORKERS, &o->encoders) < 0)
            return -1;
    } else if (strcmp(a, "--format") == 0 && has_value) {
        const char *ext = argv[++*i];
        if (*ext == '.')
            ext++;
        if (!*ext || strchr(ext, '/') || strlen(ext) + 2 > sizeof o->folder_ext) {
            fprintf(stderr, "scene render: --format %s: expected an extension such as png\n",
                    argv[*i]);
            return -1;
        }
        snprintf(o->folder_ext, sizeof o->folder_ext, ".%s", ext);
    } else {
        return 0;
    }
    return 1;
}
