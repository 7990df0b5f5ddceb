/* cmd_quality.c -- `scene quality`: the quality knobs as a Markdown table,
 * from the table the parser, the presets and the sweep read (quality.h);
 * docs/quality.md is its output (tests/cli/quality_doc.sh keeps it so). */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "libscene.h"

static const struct app_command_spec quality_spec = {
    "quality", "",
    "Print every quality knob (the keys under \"quality\", and `--set\n"
    "quality.KEY=VALUE`) as a Markdown table: its type, its values, its\n"
    "default, the draft, high and reference presets' values (empty: the\n"
    "preset keeps the scene's), and what it does.\n",
    NULL, 0, NULL,
};

int app_cmd_quality(int argc, char **argv)
{
    enum app_parse_result parsed = app_options_parse(&quality_spec, argc, argv, NULL,
                                                     app_refuse_operands, NULL);
    if (parsed != APP_PARSE_GO_ON)
        return app_parse_exit_status(parsed);
    scn_quality_write_doc(stdout);
    /* A table cut short (a full disk, a closed pipe) is a failure. */
    if (fflush(stdout) != 0 || ferror(stdout)) {
        app_message("cannot write the table");
        return SCN_EXIT_FAILURE;
    }
    return SCN_EXIT_OK;
}
