/* cli_args.c — options, errors and --help of the subcommands, from their
 * tables (cli_args.h). */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli.h"
#include "cli_args.h"
#include "readpts.h"

int cli_usage_error(const char *command, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "p2geom %s: ", command);
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n(see 'p2geom %s --help')\n", command);
    va_end(ap);
    return CLI_USAGE;
}

int cli_explain(const char *command, const char *why, int status)
{
    fprintf(stderr, "p2geom %s: %s (%s)\n", command, why, p2_strerror(status));
    return CLI_FAIL;
}

const char *cli_noun(unsigned long long n, const char *one, const char *many)
{
    return n == 1 ? one : many;
}

int cli_unsigned(unsigned long long *v, const char *s, unsigned long long max)
{
    /* strtoull would skip white space and accept a sign: "-1" and " -1"
     * would wrap to 2^64 - 1; only digits are let through */
    int hex = s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
    const char *digits = s + 2 * hex;
    if (*digits == '\0' || strspn(digits, hex ? "0123456789abcdefABCDEF" : "0123456789")
                               != strlen(digits))
        return -1;
    errno = 0;
    char *end;
    unsigned long long x = strtoull(s, &end, hex ? 16 : 10);
    if (errno == ERANGE || *end != '\0')
        return -2;
    if (x > max)
        return -2;
    *v = x;
    return 0;
}

/* the value part of an option in the help: "T", "a|b|c", or nothing */
static void print_value(FILE *f, const struct cli_option *o, int *width)
{
    if (o->kind == CLI_KIND_CHOICE) {
        for (int i = 0; o->choices[i]; i++)
            *width += fprintf(f, "%s%s", i ? "|" : " ", o->choices[i]);
    } else if (o->kind != CLI_KIND_FLAG) {
        *width += fprintf(f, " %s", o->metavar ? o->metavar : "VALUE");
    }
}

static void print_help(const struct cli_spec *s)
{
    printf("usage: p2geom %s%s%s%s\n\n%s\n\noptions:\n", s->command,
           s->n_options ? " [OPTIONS]" : "", *s->operands ? " " : "", s->operands, s->summary);
    for (size_t i = 0; i < s->n_options; i++) {
        const struct cli_option *o = &s->options[i];
        int width = printf("  %s", o->name);
        print_value(stdout, o, &width);
        if (width > 30)
            printf("\n%30s  %s\n", "", o->help);
        else
            printf("%*s  %s\n", 30 - width, "", o->help);
    }
    printf("  %-28s  %s\n  %-28s  %s\n", "-h, --help", "print this help and exit",
           "--version", "print the library's version and exit");
    printf("\nNumbers are decimal or hexadecimal floating point (strtod without nan and\n"
           "inf), separated by white space or commas, on the command line as in files.\n"
           "See p2geom(1).  HZ, the book cited, is R. Hartley and A. Zisserman, Multiple\n"
           "View Geometry in Computer Vision, 2nd ed., Cambridge University Press, 2004.\n");
}

static const struct cli_option *find(const struct cli_spec *s, const char *arg, size_t len)
{
    for (size_t i = 0; i < s->n_options; i++)
        if (strlen(s->options[i].name) == len && strncmp(s->options[i].name, arg, len) == 0)
            return &s->options[i];
    return NULL;
}

/* Store the value of option o; CLI_CONTINUE or CLI_USAGE. */
static int set_value(const struct cli_spec *s, const struct cli_option *o, const char *value)
{
    if (o->kind == CLI_KIND_NUMBER) {
        if (cli_number(o->target, value) != 0)
            return cli_usage_error(s->command, "%s needs a finite number, got '%s'", o->name,
                                   value);
    } else if (o->kind == CLI_KIND_CHOICE) {
        for (int i = 0; o->choices[i]; i++)
            if (strcmp(o->choices[i], value) == 0) {
                *(int *)o->target = i;
                return CLI_CONTINUE;
            }
        fprintf(stderr, "p2geom %s: unknown value '%s' for %s; one of:", s->command, value,
                o->name);
        for (int i = 0; o->choices[i]; i++)
            fprintf(stderr, " %s", o->choices[i]);
        fprintf(stderr, "\n");
        return CLI_USAGE;
    } else {
        *(const char **)o->target = value;
    }
    return CLI_CONTINUE;
}

/* "-2", "-.5", "-inf": a negative number (cli_number says whether it is
 * a valid one), not an option */
static int is_number_like(const char *a)
{
    return a[0] == '-' && ((a[1] >= '0' && a[1] <= '9') || a[1] == '.' ||
                           strncasecmp(a + 1, "inf", 3) == 0 || strncasecmp(a + 1, "nan", 3) == 0);
}

int cli_parse(const struct cli_spec *s, int argc, char **argv, char ***operands, int *n)
{
    int k = 0, options_done = 0;
    /* the operands are moved to the front of argv + 1, in order */
    char **out = argv + 1;
    for (int i = 1; i < argc; i++) {
        char *a = argv[i];
        if (options_done || a[0] != '-' || a[1] == '\0' || is_number_like(a)) {
            out[k++] = a;
            continue;
        }
        if (strcmp(a, "--") == 0) {
            options_done = 1;
        } else if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            print_help(s);
            return CLI_OK;
        } else if (strcmp(a, "--version") == 0) {
            printf("p2geom %s\n", p2_version());
            return CLI_OK;
        } else {
            const char *eq = strchr(a, '=');
            size_t len = eq ? (size_t)(eq - a) : strlen(a);
            const struct cli_option *o = find(s, a, len);
            if (!o)
                return cli_usage_error(s->command, "unknown option '%.*s'", (int)len, a);
            if (o->kind == CLI_KIND_FLAG) {
                if (eq)
                    return cli_usage_error(s->command, "%s takes no value", o->name);
                *(int *)o->target = 1;
                continue;
            }
            const char *value = eq ? eq + 1 : (i + 1 < argc ? argv[++i] : NULL);
            if (!value)
                return cli_usage_error(s->command, "%s needs a value", o->name);
            int rc = set_value(s, o, value);
            if (rc != CLI_CONTINUE)
                return rc;
        }
    }
    if (k < s->min_operands || (s->max_operands >= 0 && k > s->max_operands)) {
        if (k > s->max_operands && s->max_operands >= 0)
            return cli_usage_error(s->command, "unexpected argument '%s'",
                                   out[s->max_operands]);
        return cli_usage_error(s->command, "missing %s", s->operands);
    }
    *operands = out;
    *n = k;
    return CLI_CONTINUE;
}
