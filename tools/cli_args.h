/* cli_args.h — the options of a p2geom(1) subcommand, declared once as a
 * table: parsing, the errors that name the bad option or value, and the
 * subcommand's --help, all come from it.
 *
 *     static int json = 0, model = 0;
 *     static const char *const models[] = {"homography", "affine", NULL};
 *     static const struct cli_option opts[] = {
 *         CLI_CHOICE("--model", &model, models, "the group to fit"),
 *         CLI_JSON(&json),
 *     };
 *     static const struct cli_spec spec = CLI_SPEC("estimate", "[FILE]",
 *         "Estimate a transformation from correspondences.", opts, 0, 1);
 *     char **pos; int npos;
 *     int rc = cli_parse(&spec, argc, argv, &pos, &npos);
 *     if (rc != CLI_CONTINUE) return rc;
 *
 * Every subcommand also takes -h/--help (its help on stdout, exit 0) and
 * --version.  "--opt value" and "--opt=value" are the same; "--" ends the
 * options; an argument that starts with '-' and then a digit or '.' is a
 * number (a positional argument), not an option. */
#ifndef P2_CLI_ARGS_H
#define P2_CLI_ARGS_H

#include <stddef.h>

enum cli_kind {
    CLI_KIND_FLAG,   /* int *: set to 1 */
    CLI_KIND_NUMBER, /* double *: one number of the grammar of cli_number() */
    CLI_KIND_CHOICE, /* int *: the index of the value in choices (NULL-ended) */
    CLI_KIND_STRING  /* const char **: the value itself */
};

struct cli_option {
    const char *name; /* "--model" */
    enum cli_kind kind;
    void *target;
    const char *const *choices; /* CLI_KIND_CHOICE only */
    const char *metavar;        /* the value's name in the help, e.g. "T" */
    const char *help;
};

#define CLI_FLAG(name, target, help) {name, CLI_KIND_FLAG, target, NULL, NULL, help}
#define CLI_NUMBER(name, target, metavar, help) \
    {name, CLI_KIND_NUMBER, target, NULL, metavar, help}
#define CLI_CHOICE(name, target, choices, help) \
    {name, CLI_KIND_CHOICE, target, choices, NULL, help}
#define CLI_STRING(name, target, metavar, help) \
    {name, CLI_KIND_STRING, target, NULL, metavar, help}
#define CLI_JSON(target) CLI_FLAG("--json", target, "print the result as one JSON object")

struct cli_spec {
    const char *command;  /* "estimate" */
    const char *operands; /* the positional part of the synopsis, "[FILE]" */
    const char *summary;  /* what the subcommand does, for --help */
    const struct cli_option *options;
    size_t n_options;
    int min_operands, max_operands; /* max < 0: any number */
};

#define CLI_SPEC(command, operands, summary, options, min, max) \
    {command, operands, summary, options, sizeof options / sizeof options[0], min, max}

/* cli_parse's answer when the subcommand should go on */
#define CLI_CONTINUE (-1)

/* Parse argv[1..argc-1] (argv[0] is the subcommand's name) against spec:
 * the options' targets are set, *operands points into argv at the *n
 * operands left in order.  Returns CLI_CONTINUE, or the exit status to
 * return at once: CLI_OK after --help or --version, CLI_USAGE after a
 * message on stderr that names the bad option or value. */
int cli_parse(const struct cli_spec *spec, int argc, char **argv, char ***operands, int *n);

/* A counted noun: one for n == 1, else many ("1 correspondence",
 * "2 correspondences", "0 iterations"). */
const char *cli_noun(unsigned long long n, const char *one, const char *many);

/* An unsigned 64-bit integer, decimal or 0x hexadecimal, the whole of s:
 * no sign, no white space (" -1" is not 2^64 - 1).  0 on success, -1 when
 * s is not one, -2 when it exceeds max. */
int cli_unsigned(unsigned long long *v, const char *s, unsigned long long max);

/* A failed p2geom call, in the words of what the command was given, then
 * the library's: "p2geom CMD: WHY (p2_strerror(status))" on stderr;
 * CLI_FAIL. */
int cli_explain(const char *command, const char *why, int status);

/* "p2geom CMD: " and the formatted message on stderr; returns CLI_USAGE. */
int cli_usage_error(const char *command, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
