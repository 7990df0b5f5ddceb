/* commands.h -- the scene subcommands, and what they share: exit codes, the
 * scene options' table and handler, --version. */
#ifndef SCN_COMMANDS_H
#define SCN_COMMANDS_H

#include <stdbool.h>
#include <stdio.h>

#include "app_messages.h"
#include "cli_options.h"
#include "libscene.h"

/* Every command: 0 success, 1 failure, 2 a usage error (compare keeps
 * diff(1)'s meaning: 1 the images differ, 2 trouble). */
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

/* The options every scene-taking command understands (--set ... -v), each
 * with its SCN_COMMON_* bit; a command picks them with its spec's mask. */
enum {
    SCN_OPT_SET = SCN_OPT_LONG_ONLY + 1,
    SCN_OPT_QUALITY,
    SCN_OPT_SIZE,
    SCN_OPT_TIME,
    SCN_OPT_BACKEND,
    SCN_OPT_EFFECTS,
    SCN_OPT_EFFECTS_FROM_SCENE,
    SCN_OPT_MEMORY_LIMIT,
    SCN_OPT_VERBOSE = 'v',
};
extern const struct scn_option scn_common_options[];

/* Store one scene option's value in *o; -1 after printing why it is wrong. */
int scn_common_option(struct scn_session_options *o, int id, const char *value);

/* The session options every scene-taking command starts from. */
void scn_session_options_init(struct scn_session_options *o);

/* The handler of a command whose only operand is SCENE: ctx is its
 * struct scn_session_options. */
int scn_scene_operand(void *ctx, int id, const char *value);

/* Parse "WxH". */
int scn_parse_size(const char *text, int *w, int *h);

/* Print the library's error, with the command's prefix. */
void scn_app_error(const struct scn_error *err);

/* `--version`: the version and the ABI numbers. */
void scn_print_version(FILE *out);

#endif /* SCN_COMMANDS_H */
