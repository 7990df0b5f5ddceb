/* cmd_format.c -- `scene format`: the scene format's reference (every
 * section and key, its type, default, range and meaning) as Markdown, from
 * the tables the parser reads (scene_schema.h); docs/scene-format.md is its
 * output (tests/cli/format_doc.sh keeps it so). */
#include <stdio.h>

#include "commands.h"
#include "libscene.h"

static const struct app_command_spec format_spec = {
    "format", "",
    "Print the scene file format as Markdown: every section and key, its type,\n"
    "its default, its range or allowed names, and what it means, from the\n"
    "tables the parser checks scenes with (docs/scene-format.md is this).\n",
    NULL, 0, NULL,
};

int app_cmd_format(int argc, char **argv)
{
    enum app_parse_result parsed = app_options_parse(&format_spec, argc, argv, NULL,
                                                     app_refuse_operands, NULL);
    if (parsed != APP_PARSE_GO_ON)
        return app_parse_exit_status(parsed);
    scn_schema_write_doc(stdout);
    /* A reference cut short (a full disk, a closed pipe) is a failure. */
    if (fflush(stdout) != 0 || ferror(stdout)) {
        app_message("cannot write the reference");
        return SCN_EXIT_FAILURE;
    }
    return SCN_EXIT_OK;
}
