/* cmd_format.c -- `scene format`: the scene format's reference (every
 * section and key, its type, default, range and meaning) as Markdown, from
 * the tables the parser reads (scene_schema.h); docs/scene-format.md is its
 * output (tests/cli/format_doc.sh keeps it so). */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "libscene.h"

static const char format_help[] =
    "usage: scene format\n"
    "\n"
    "Print the scene file format as Markdown: every section and key, its type,\n"
    "its default, its range or allowed names, and what it means, from the\n"
    "tables the parser checks scenes with (docs/scene-format.md is this).\n";

int scn_cmd_format(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(format_help, stdout);
            return SCN_EXIT_OK;
        }
        fprintf(stderr, "scene format: unexpected argument '%s'\n", argv[i]);
        return SCN_EXIT_USAGE;
    }
    scn_schema_write_doc(stdout);
    /* A reference cut short (a full disk, a closed pipe) is a failure. */
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "scene format: cannot write the reference\n");
        return SCN_EXIT_FAILURE;
    }
    return SCN_EXIT_OK;
}
