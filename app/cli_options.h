/* cli_options.h -- one table of options per command, from which both
 * getopt_long's arguments and the command's --help are made: the help lists
 * exactly what the parser accepts, by construction. */
#ifndef APP_CLI_OPTIONS_H
#define APP_CLI_OPTIONS_H

#include <stdio.h>

#include "libscene.h"

/* An option's id: a letter when it also has that short form (-o), else a
 * number at or above APP_OPT_LONG_ONLY. The scene options (cmd_common.c)
 * take 256..511; a command's own long-only options start at APP_OPT_OWN. */
enum {
    APP_OPT_ARGUMENT = 1, /* an operand (SCENE, FILE ...), in command-line order */
    APP_OPT_LONG_ONLY = 256,
    APP_OPT_HELP = 'h',
    APP_OPT_VERSION = APP_OPT_LONG_ONLY,
    APP_OPT_OWN = 512,
};

struct app_option {
    int id;
    const char *name;    /* the long name, without "--" */
    const char *metavar; /* its value's name in --help ("FILE"); NULL: takes none */
    const char *help;    /* what it does; '\n' starts a continuation line */
    unsigned common_bit; /* the scene options only: its SCN_COMMON_* bit */
};

/* The scene options a command takes (cmd_common.c has the table). */
enum {
    APP_COMMON_SET = 1u << 0,
    APP_COMMON_QUALITY = 1u << 1,
    APP_COMMON_SIZE = 1u << 2,
    APP_COMMON_TIME = 1u << 3,
    APP_COMMON_BACKEND = 1u << 4,
    APP_COMMON_EFFECTS = 1u << 5,
    APP_COMMON_EFFECTS_FROM_SCENE = 1u << 6,
    APP_COMMON_MEMORY_LIMIT = 1u << 7,
    APP_COMMON_VERBOSE = 1u << 8,
    APP_COMMON_ALL = (1u << 9) - 1,
};

struct app_command_spec {
    const char *name;        /* "render": the messages' prefix and --help's */
    const char *synopsis;    /* after "usage: scene render " */
    const char *description; /* the paragraphs between the usage line and the options */
    const struct app_option *options; /* the command's own; ends with an id of 0 */
    unsigned common;         /* which scene options it takes (SCN_COMMON_*) */
    const char *footer;      /* after the options, or NULL */
};

/* A command's handler of one option or operand: value is the option's
 * value (NULL when it takes none) or the operand. Returns 0, or -1 after
 * printing why the value is wrong (a usage error). */
typedef int (*app_option_handler)(void *ctx, int id, const char *value);

enum app_parse_result {
    APP_PARSE_GO_ON,   /* everything parsed: run the command */
    APP_PARSE_DONE,    /* --help or --version printed: exit 0 */
    APP_PARSE_USAGE,   /* a usage error, printed: exit 2 */
};

/* Parse argv[1..] (argv[0] is the command's name) with getopt_long:
 * --opt=value, --opt value, -o value, -ovalue, unambiguous abbreviations,
 * and "--" ending the options. The scene options go into *scene (may be
 * NULL when spec->common is 0), the rest to handler, in order. */
enum app_parse_result app_options_parse(const struct app_command_spec *spec, int argc,
                                        char **argv, struct scn_session_options *scene,
                                        app_option_handler handler, void *ctx);

/* The handler of a command that takes no operands and no options of its
 * own (quality, format): every operand is refused as a usage error. */
int app_refuse_operands(void *ctx, int id, const char *value);

/* The exit status of a parse that did not go on: 0 after --help or
 * --version, 2 after a usage error. */
int app_parse_exit_status(enum app_parse_result result);

/* The command's --help, from its table. */
void app_options_print_help(const struct app_command_spec *spec, FILE *out);

#endif /* APP_CLI_OPTIONS_H */
