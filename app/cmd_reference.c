/* cmd_reference.c -- `scene reference`: render a scene with the CPU
 * reference renderer (bench/reference.h), no GL context. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "libscene.h"
#include "reference.h"

/* What the command line asked for, beyond the scene options. */
struct reference_args {
    struct scn_session_options o;
    const char *output;
    int samples;
};

enum { OPT_SAMPLES = APP_OPT_OWN };

static const struct app_option reference_options[] = {
    {'o', "output", "FILE", "the image (written atomically)", 0},
    {OPT_SAMPLES, "samples", "N", "N x N samples per pixel, 1..64 (default 4: 16 per pixel)", 0},
    {0, NULL, NULL, NULL, 0},
};

/* No --backend: nothing here uses GL. */
static const struct app_command_spec reference_spec = {
    "reference", "SCENE -o FILE [options]",
    "Render SCENE on the CPU in double precision -- exact spheres and triangles,\n"
    "per-sample shading, the analytic sky for generated environments, the same\n"
    "texture pixels as the GL path, N x N stratified samples per pixel -- into\n"
    "FILE: .png (8-bit) or .exr (float). This is the picture the GL path\n"
    "converges to, the one `scene bench --sweep` scores against. Each effect\n"
    "shades with its own CPU twin; water, and effects without a twin, are\n"
    "skipped with a warning that names them. Needs no GL.\n",
    reference_options, APP_COMMON_ALL & ~APP_COMMON_BACKEND, NULL,
};

static int reference_option(void *ctx, int id, const char *value)
{
    struct reference_args *r = ctx;
    switch (id) {
    case 'o': r->output = value; return 0;
    case OPT_SAMPLES: {
        char *end;
        long n = strtol(value, &end, 10);
        if (end == value || *end || n < 1 || n > BENCH_REFERENCE_MAX_SAMPLES) {
            app_message("--samples %s: expected an integer in 1..%d (samples per axis)", value,
                            BENCH_REFERENCE_MAX_SAMPLES);
            return -1;
        }
        r->samples = (int)n;
        return 0;
    }
    }
    return app_scene_operand(&r->o, id, value);
}

int app_cmd_reference(int argc, char **argv)
{
    struct reference_args args = {.samples = 4};
    app_session_options_init(&args.o);
    enum app_parse_result parsed =
        app_options_parse(&reference_spec, argc, argv, &args.o, reference_option, &args);
    if (parsed != APP_PARSE_GO_ON)
        return app_parse_exit_status(parsed);
    struct scn_session_options o = args.o;
    const char *output = args.output;
    int samples = args.samples;
    if (!o.scene_path || !output) {
        app_message("needs SCENE and -o FILE (see scene reference --help)");
        return SCN_EXIT_USAGE;
    }
    const char *ext = strrchr(output, '.');
    if (!ext || (strcmp(ext, ".png") != 0 && strcmp(ext, ".exr") != 0)) {
        app_message("%s: the output must end in .png or .exr", output);
        return SCN_EXIT_USAGE;
    }
    /* A PNG's pixels are what an 8-bit framebuffer resolves: each sample
     * clamped, then averaged (bench/reference.h). */
    bool eight_bit = strcmp(ext, ".png") == 0;

    struct scn_session s;
    struct scn_error err;
    o.cpu_reference = true;
    /* The output may not replace an input: the scene file is checked before
     * it is read, the files it names before any of them is. */
    if (scn_output_not(output, o.scene_path, "the scene file", &err) < 0) {
        app_error(&err);
        return SCN_EXIT_FAILURE;
    }
    if (scn_session_prepare(&s, &o, &err) < 0) {
        app_error(&err);
        return SCN_EXIT_FAILURE;
    }
    int rc = scn_output_not_scene_input(output, s.scene, &err);
    if (rc == 0)
        rc = scn_assets_load(s.scene, &s.plan, &s.assets, &err);
    struct scn_image img;
    struct bench_reference_info info;
    if (rc == 0)
        rc = bench_reference_render_as(s.scene, &s.plan, &s.assets, s.width, s.height, samples,
                                       eight_bit, &img, &info, &err);
    if (rc == 0) {
        if (info.unsupported_objects)
            app_message("warning: %s: skipped %d object%s the reference "
                    "cannot render: %s", s.scene->path, info.unsupported_objects,
                    info.unsupported_objects == 1 ? "" : "s", info.unsupported);
        if (o.verbose)
            app_message("reference: %dx%d, %d samples per pixel, %.3f s", s.width,
                    s.height, samples * samples, info.seconds);
        rc = scn_image_write(output, &img, &err);
        scn_image_free(&img);
        if (rc == 0 && o.verbose)
            app_message("wrote %s", output);
    }
    if (rc < 0)
        app_error(&err);
    scn_session_close(&s);
    return rc < 0 ? SCN_EXIT_FAILURE : SCN_EXIT_OK;
}
