/* ffp_oracle.c -- the independent oracle of tests/oracle/README.md: reads a
 * scene file (a documented subset) and draws it with OpenGL's own
 * fixed-function pipeline, knowing nothing of the renderer's code.
 * Usage: ffp_oracle SCENE -o OUT.png [SCENE -o OUT.png]...
 * Several pairs (the k-th SCENE with the k-th -o) are drawn one after
 * another in one process, each as if alone: read, drawn in a context of its
 * own (orc_draw creates and destroys it) and written, or refused with its
 * own message while the others are still drawn. This spares
 * tests/cli/oracle.sh a process start per scene, which for a program
 * linked with OSMesa costs about 0.15 s of CPU.
 * Exit status: 0 when every scene was written, 1 when one was not, 2 for
 * usage. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "oracle_draw.h"
#include "oracle_png.h"
#include "oracle_scene.h"

static int usage(void)
{
    fprintf(stderr, "usage: ffp_oracle SCENE -o OUT.png [SCENE -o OUT.png]...\n");
    return 2;
}

/* One scene into one PNG: 0, or 1 after its message. */
static int draw_one(const char *scene_path, const char *out_path)
{
    struct orc_scene scene;
    if (orc_scene_load(scene_path, &scene) != 0)
        return 1;
    struct orc_image img;
    int rc = orc_draw(&scene, &img);
    orc_scene_free(&scene);
    if (rc != 0)
        return 1;
    rc = orc_png_write(out_path, &img);
    orc_image_free(&img);
    return rc != 0;
}

int main(int argc, char **argv)
{
    /* At most argc of each: the arguments split into scenes and outputs. */
    const char **scenes = malloc(sizeof *scenes * (size_t)argc);
    const char **outs = malloc(sizeof *outs * (size_t)argc);
    if (!scenes || !outs) {
        fprintf(stderr, "ffp_oracle: out of memory\n");
        return 1;
    }
    int n_scenes = 0, n_outs = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            outs[n_outs++] = argv[++i];
        else if (argv[i][0] != '-')
            scenes[n_scenes++] = argv[i];
        else
            return usage();
    }
    if (n_scenes == 0 || n_scenes != n_outs)
        return usage();
    int failed = 0;
    for (int k = 0; k < n_scenes; k++)
        failed |= draw_one(scenes[k], outs[k]);
    free(scenes);
    free(outs);
    return failed;
}
