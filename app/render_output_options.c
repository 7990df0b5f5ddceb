/* render_output_options.c -- the values of render's output-pipeline
 * options (render_output_options.h). */
#include "render_output_options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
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
    snprintf(o->folder_ext[0], sizeof o->folder_ext[0], ".png");
    o->folder_ext_count = 1;
}

static int parse_int(const char *option, const char *text, int lo, int hi, int *out)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end || v < lo || v > hi) {
        app_message("%s %s: expected a whole number in %d..%d", option, text, lo, hi);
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
    char exts[RENDER_MAX_FORMATS][RENDER_EXT_SIZE];
    int count = 0;
    const char *p = text;
    for (;;) {
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (len > 0 && *p == '.') {
            p++;
            len--;
        }
        if (len == 0 || memchr(p, '/', len) || len + 2 > RENDER_EXT_SIZE) {
            app_message("--format %s: expected an extension such as png, or a comma "
                            "list such as png,exr", text);
            return -1;
        }
        if (count == RENDER_MAX_FORMATS) {
            app_message("--format %s: at most %d extensions", text, RENDER_MAX_FORMATS);
            return -1;
        }
        snprintf(exts[count], sizeof exts[count], ".%.*s", (int)len, p);
        /* Two equal extensions would write one file twice; png and PNG
         * name one format, and on a case-blind file system one file. */
        for (int k = 0; k < count; k++)
            if (strcasecmp(exts[k], exts[count]) == 0) {
                app_message("--format %s: %s is listed twice", text, exts[count]);
                return -1;
            }
        count++;
        if (!comma)
            break;
        p = comma + 1;
    }
    memcpy(o->folder_ext, exts, sizeof exts);
    o->folder_ext_count = count;
    o->format = text;
    return 0;
}
