/* p2geom — the command-line face of libp2geom: one subcommand per job. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

struct command {
    const char *name;
    const char *summary;
    int (*run)(int argc, char **argv);
};

static const struct command commands[] = {
#define P2_COMMAND(name, summary) {#name, summary, cmd_##name},
#include "commands.def"
#undef P2_COMMAND
};

#define N_COMMANDS (sizeof commands / sizeof commands[0])

int cli_fail(const char *what, int status)
{
    fprintf(stderr, "p2geom %s: %s\n", what, p2_strerror(status));
    return CLI_FAIL;
}

int cli_fail_in(const char *what, const char *function, int status)
{
    const char *rule = p2_status_rule(function, status);
    fprintf(stderr, "p2geom %s: %s: %s (%s)\n", what, function,
            rule ? rule : p2_strerror(status), p2_strerror(status));
    return CLI_FAIL;
}

static void usage(FILE *f)
{
    fprintf(f, "usage: p2geom COMMAND [ARGS]\n\ncommands:\n");
    for (size_t i = 0; i < N_COMMANDS; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
    fprintf(f, "\nEvery command takes --help and --json; p2geom --version prints the version.\n"
               "See p2geom(1).  HZ, the book cited, is R. Hartley and A. Zisserman, Multiple\n"
               "View Geometry in Computer Vision, 2nd ed., Cambridge University Press, 2004.\n");
}

static int run(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return CLI_USAGE;
    }
    if (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0 ||
        strcmp(argv[1], "help") == 0) {
        usage(stdout);
        return CLI_OK;
    }
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "-V") == 0) {
        printf("p2geom %s\n", p2_version());
        return CLI_OK;
    }
    for (size_t i = 0; i < N_COMMANDS; i++)
        if (strcmp(argv[1], commands[i].name) == 0)
            return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "p2geom: unknown %s '%s'\n", argv[1][0] == '-' ? "option" : "command",
            argv[1]);
    usage(stderr);
    return CLI_USAGE;
}

int main(int argc, char **argv)
{
    return cli_close_stdout(run(argc, argv));
}
