/* commands.h -- the scene subcommands, and the option parsing they share. */
#ifndef SCN_COMMANDS_H
#define SCN_COMMANDS_H

#include <stdbool.h>

#include "libscene.h"

enum { SCN_EXIT_OK = 0, SCN_EXIT_FAILURE = 1, SCN_EXIT_USAGE = 2 };

int scn_cmd_render(int argc, char **argv);
int scn_cmd_view(int argc, char **argv);
int scn_cmd_check(int argc, char **argv);
int scn_cmd_effects(int argc, char **argv);
int scn_cmd_compare(int argc, char **argv);
int scn_cmd_bench(int argc, char **argv);
int scn_cmd_reference(int argc, char **argv);
int scn_cmd_quality(int argc, char **argv);
int scn_cmd_format(int argc, char **argv);

/* The options every scene-taking command understands. parse_common
 * consumes argv[*i] (and its value) when it is one of them: returns 1 when
 * consumed, 0 when not one of ours, -1 on a bad value (message printed). */
#define SCN_COMMON_OPTIONS_HELP                                                       \
    "  --set KEY=VALUE      override any scene value (e.g. camera.fov=45,\n"         \
    "                       quality.sphere_slices=128); repeatable\n"                \
    "  --quality PRESET     draft | default | high | reference\n"                    \
    "  --size WxH           image size (default: the scene's \"image\")\n"           \
    "  --time T             scene time in seconds (animates the water)\n"            \
    "  --backend NAME       osmesa (default) | egl\n"                                \
    "  --effects DIR        look for effects in DIR first\n"                         \
    "  --effects-from-scene also load effects from the scene file's folder (runs\n"  \
    "                       their code: only for scenes you trust)\n"                \
    "  --memory-limit SIZE  refuse a scene estimated to need more (512M, 8G;\n"       \
    "                       default: 3/4 of physical memory)\n"                       \
    "  -v, --verbose        list what was loaded and why\n"

int scn_parse_common(int argc, char **argv, int *i, struct scn_session_options *o,
                     const char *cmd);

/* Parse "WxH". */
int scn_parse_size(const char *text, int *w, int *h);

#endif /* SCN_COMMANDS_H */
