/* cli_options.c -- getopt_long and --help from a command's option table
 * (cli_options.h). */
#include <getopt.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "app_messages.h"
#include "cli_options.h"
#include "commands.h"

/* Room for the largest table: a command's own options, the scene options,
 * --help and --version. */
#define MAX_OPTIONS 64

static const struct app_option builtin_options[] = {
    {APP_OPT_HELP, "help", NULL, "print this help and exit", 0},
    {APP_OPT_VERSION, "version", NULL, "print the version and the ABI numbers, and exit", 0},
    {0, NULL, NULL, NULL, 0},
};

static bool clashes(const struct app_option *const *all, int n, const struct app_option *o)
{
    for (int i = 0; i < n; i++)
        if (all[i]->id == o->id || strcmp(all[i]->name, o->name) == 0)
            return true;
    return false;
}

/* Every option the command takes, in --help's order: its own, the scene
 * options it takes, then --help and --version. -1 when they do not fit or
 * two share an id or a name (a table to fix: every run refuses it, so the
 * first test of the command shows it). */
static int collect(const struct app_command_spec *spec, const struct app_option **all)
{
    int n = 0;
    const struct app_option *groups[] = {spec->options, app_common_options, builtin_options};
    for (size_t g = 0; g < sizeof groups / sizeof groups[0]; g++) {
        for (const struct app_option *o = groups[g]; o && o->id; o++) {
            if (groups[g] == app_common_options && !(spec->common & o->common_bit))
                continue;
            if (n == MAX_OPTIONS || clashes(all, n, o))
                return -1;
            all[n++] = o;
        }
    }
    return n;
}

static bool has_short(const struct app_option *o)
{
    return o->id < APP_OPT_LONG_ONLY && o->id != APP_OPT_ARGUMENT;
}

void app_options_print_help(const struct app_command_spec *spec, FILE *out)
{
    const struct app_option *all[MAX_OPTIONS];
    int n = collect(spec, all);
    fprintf(out, "usage: scene %s%s%s\n\n%s\n", spec->name, spec->synopsis[0] ? " " : "",
            spec->synopsis, spec->description);
    for (int i = 0; i < n; i++) {
        const struct app_option *o = all[i];
        char left[128];
        int used = has_short(o) ? snprintf(left, sizeof left, "-%c, ", o->id) : 0;
        snprintf(left + used, sizeof left - (size_t)used, "--%s%s%s", o->name,
                 o->metavar ? " " : "", o->metavar ? o->metavar : "");
        fprintf(out, "  %-20s ", left);
        for (const char *p = o->help; *p; p++) {
            fputc(*p, out);
            if (*p == '\n')
                fprintf(out, "%23s", "");
        }
        fputc('\n', out);
    }
    if (spec->footer)
        fprintf(out, "\n%s", spec->footer);
}

static const struct app_option *find_id(const struct app_option *const *all, int n, int id)
{
    for (int i = 0; i < n; i++)
        if (all[i]->id == id)
            return all[i];
    return NULL;
}

/* The option as the user typed it, for a message: "--name" (without any
 * "=value") or "-c". */
static void typed_name(const char *element, int letter, char *out, size_t size)
{
    if (element && strncmp(element, "--", 2) == 0)
        snprintf(out, size, "%.*s", (int)strcspn(element, "="), element);
    else
        snprintf(out, size, "-%c", letter);
}

/* How many long names begin with `typed` (after its "--"): more than one
 * makes an abbreviation ambiguous rather than unknown. */
static int prefix_matches(const struct app_option *const *all, int n, const char *typed)
{
    size_t len = strlen(typed + 2);
    int matches = 0;
    for (int i = 0; i < n; i++)
        matches += strncmp(all[i]->name, typed + 2, len) == 0;
    return matches;
}

/* Why getopt_long stopped at argv[optind - 1] ('?' or ':'), printed. */
static void print_refusal(const struct app_command_spec *spec, const struct app_option *const *all,
                          int n, int c, char **argv)
{
    const char *element = argv[optind - 1];
    char typed[128];
    const struct app_option *known = optopt ? find_id(all, n, optopt) : NULL;
    if (c == ':') {
        typed_name(element, optopt, typed, sizeof typed);
        app_message("option '%s' needs a value (%s)", typed,
                        known && known->metavar ? known->metavar : "see --help");
    } else if (known) {
        /* A known id with '?': a long option given "=value" it does not take. */
        app_message("option '--%s' takes no value", known->name);
    } else if (optopt) {
        app_message("unknown option '-%c' (see scene %s --help)", optopt, spec->name);
    } else {
        typed_name(element, 0, typed, sizeof typed);
        if (prefix_matches(all, n, typed) > 1)
            app_message("option '%s' is ambiguous (see scene %s --help)", typed, spec->name);
        else
            app_message("unknown option '%s' (see scene %s --help)", typed, spec->name);
    }
}

enum app_parse_result app_options_parse(const struct app_command_spec *spec, int argc,
                                        char **argv, struct scn_session_options *scene,
                                        app_option_handler handler, void *ctx)
{
    const struct app_option *all[MAX_OPTIONS];
    int n = collect(spec, all);
    if (n < 0) {
        app_message("the option table of '%s' is broken: more than %d options, or two "
                        "with one id or name", spec->name, MAX_OPTIONS);
        return APP_PARSE_USAGE;
    }
    struct option longs[MAX_OPTIONS + 1];
    /* '-': operands come back in order as APP_OPT_ARGUMENT, whatever
     * POSIXLY_CORRECT says, so SCENE may come before or after the options;
     * ':': a missing value is told apart from an unknown option. */
    char shorts[2 + 2 * MAX_OPTIONS + 1] = "-:";
    size_t k = 2;
    for (int i = 0; i < n; i++) {
        longs[i] = (struct option){all[i]->name, all[i]->metavar ? required_argument : no_argument,
                                   NULL, all[i]->id};
        if (has_short(all[i])) {
            shorts[k++] = (char)all[i]->id;
            if (all[i]->metavar)
                shorts[k++] = ':';
        }
    }
    shorts[k] = '\0';
    longs[n] = (struct option){NULL, 0, NULL, 0};
    opterr = 0; /* our messages, with the prefix */
    optind = 0; /* 0, not 1: glibc starts afresh (a second parse in one process) */
    int c;
    while ((c = getopt_long(argc, argv, shorts, longs, NULL)) != -1) {
        if (c == '?' || c == ':') {
            print_refusal(spec, all, n, c, argv);
            return APP_PARSE_USAGE;
        }
        if (c == APP_OPT_HELP) {
            app_options_print_help(spec, stdout);
            return APP_PARSE_DONE;
        }
        if (c == APP_OPT_VERSION) {
            app_print_version(stdout);
            return APP_PARSE_DONE;
        }
        const struct app_option *o = find_id(all, n, c);
        int rc = o && o->common_bit ? app_common_option(scene, c, optarg)
                                    : handler(ctx, c, optarg);
        if (rc < 0)
            return APP_PARSE_USAGE;
    }
    /* After "--": every element left is an operand. */
    for (int i = optind; i < argc; i++)
        if (handler(ctx, APP_OPT_ARGUMENT, argv[i]) < 0)
            return APP_PARSE_USAGE;
    return APP_PARSE_GO_ON;
}

int app_parse_exit_status(enum app_parse_result result)
{
    return result == APP_PARSE_DONE ? SCN_EXIT_OK : SCN_EXIT_USAGE;
}

int app_refuse_operands(void *ctx, int id, const char *value)
{
    (void)ctx;
    (void)id;
    app_message("unexpected argument '%s'", value);
    return -1;
}
