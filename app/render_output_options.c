/* render_output_options.c -- the values of render's output-pipeline
 * options (render_output_options.h). */
#include "render_output_options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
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
        scn_app_message("%s %s: expected a whole number in %d..%d", option, text, lo, hi);
        return -1;
    }
    *out = (int)v;
    return 0;
}

int render_parse_compression(const char *text, struct render_output_options *o)
{
    return parse_int("--compression", text, 0, 9, &o->compression);
}

int render_parse_encoders(const char *text, struct render_output_options *o)
{
    return parse_int("--encoders", text, 1, FRAME_PIPELINE_MAX_WORKERS, &o->encoders);
}

int render_parse_format(const char *text, struct render_output_options *o)
{
    const char *ext = *text == '.' ? text + 1 : text;
    if (!*ext || strchr(ext, '/') || strlen(ext) + 2 > sizeof o->folder_ext) {
        scn_app_message("--format %s: expected an extension such as png", text);
        return -1;
    }
    snprintf(o->folder_ext, sizeof o->folder_ext, ".%s", ext);
    return 0;
}
