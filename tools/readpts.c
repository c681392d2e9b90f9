/* readpts.c — the number grammar of p2geom(1) and its readers (readpts.h). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli.h"
#include "cli_args.h"
#include "readpts.h"

#define SEPARATORS " \t,\r\n\v\f"

/* The field s[0..len), followed by a separator, '#' or the end of the
 * string (none of which strtod reads as part of a number): parsed where it
 * is, so that a field of any length is read. */
static int number_span(double *x, const char *s, size_t len)
{
    const char *p = s + (*s == '+' || *s == '-');
    /* strtod's nan and inf are refused here, not by the library: the same
     * answer on every subcommand; so is its leading white space */
    if (len == 0 || strchr(SEPARATORS, *s) || strncasecmp(p, "nan", 3) == 0 ||
        strncasecmp(p, "inf", 3) == 0)
        return -1;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end != s + len)
        return -1;
    /* ERANGE is an overflow (HUGE_VAL) or an underflow, whose rounded
     * result, subnormal or zero, is the double nearest the text */
    if (!isfinite(v))
        return -2;
    *x = v;
    return 0;
}

int cli_number(double *x, const char *s)
{
    return number_span(x, s, strlen(s));
}

int parse_number(double *x, const char *s)
{
    return cli_number(x, s);
}

/* What went wrong in a field, for the messages. */
struct field_error {
    char field[64]; /* its start, cut to fit */
    int why;        /* -1 not a number, -2 out of range, -3 too many fields */
};

/* Parse the fields of text (up to '#' when comments) into out[*k..max-1].
 * 0, or a negative why with err filled. */
static int parse_fields(double *out, size_t max, size_t *k, const char *text, int comments,
                        struct field_error *err)
{
    const char *p = text;
    for (;;) {
        p += strspn(p, SEPARATORS);
        if (*p == '\0' || (comments && *p == '#'))
            return 0;
        size_t len = strcspn(p, comments ? SEPARATORS "#" : SEPARATORS);
        int why = *k == max ? -3 : number_span(&out[*k], p, len);
        if (why != 0) {
            snprintf(err->field, sizeof err->field, "%.*s%s", len < 48 ? (int)len : 48, p,
                     len < 48 ? "" : "...");
            err->why = why;
            return why;
        }
        ++*k;
        p += len;
    }
}

/* 1 when no field of the line (up to '#') reads as a number */
static int is_header(const char *line)
{
    double x;
    for (const char *p = line;;) {
        p += strspn(p, SEPARATORS);
        if (*p == '\0' || *p == '#')
            return 1;
        size_t len = strcspn(p, SEPARATORS "#");
        if (number_span(&x, p, len) != -1)
            return 0;
        p += len;
    }
}

int cli_numbers(double *out, size_t max, size_t *n, const char *s)
{
    struct field_error err;
    *n = 0;
    return parse_fields(out, max, n, s, 0, &err);
}

static void report(const char *cmd, const char *name, size_t lineno, size_t cols,
                   const struct field_error *err)
{
    fprintf(stderr, "p2geom %s: %s:%zu: ", cmd, name, lineno);
    if (err->why == -3)
        fprintf(stderr, "more than %zu %s (at '%s')\n", cols, cli_noun(cols, "number", "numbers"),
                err->field);
    else
        fprintf(stderr, "'%s' is %s\n", err->field,
                err->why == -2 ? "out of the range of a double" : "not a finite number");
}

int read_rows(double **rows, size_t *n, FILE *f, size_t cols, const char *cmd,
              const char *name)
{
    size_t cap = 64, count = 0, lineno = 0, len = 0, headers = 0;
    double *buf = malloc(cap * cols * sizeof *buf);
    char *line = NULL;
    ssize_t got;
    int status = CLI_OK;
    if (!buf)
        return CLI_FAIL;
    while ((got = getline(&line, &len, f)) != -1) {
        lineno++;
        if (strlen(line) != (size_t)got) {
            fprintf(stderr, "p2geom %s: %s:%zu: a NUL byte inside the line\n", cmd, name,
                    lineno);
            status = CLI_USAGE;
            break;
        }
        if (count == cap) {
            double *bigger = realloc(buf, 2 * cap * cols * sizeof *buf);
            if (!bigger) {
                status = CLI_FAIL;
                break;
            }
            buf = bigger;
            cap *= 2;
        }
        size_t k = 0;
        struct field_error err;
        if (parse_fields(buf + count * cols, cols, &k, line, 1, &err) != 0) {
            /* a header: before the first row, a line of which no field is
             * a number ("x y x' y'"); a row with one bad field is an error */
            if (count == 0 && is_header(line)) {
                if (headers++ == 0)
                    fprintf(stderr, "p2geom %s: %s:%zu: skipping a header line\n", cmd, name,
                            lineno);
                continue;
            }
            report(cmd, name, lineno, cols, &err);
            status = CLI_USAGE;
            break;
        }
        if (k == 0)
            continue;
        if (k != cols) {
            fprintf(stderr, "p2geom %s: %s:%zu: expected %zu %s, got %zu\n", cmd, name,
                    lineno, cols, cli_noun(cols, "number", "numbers"), k);
            status = CLI_USAGE;
            break;
        }
        count++;
    }
    if (status == CLI_OK && ferror(f)) {
        fprintf(stderr, "p2geom %s: %s: read error: %s\n", cmd, name, strerror(errno));
        status = CLI_USAGE;
    }
    free(line);
    if (status != CLI_OK) {
        free(buf);
        return status;
    }
    *rows = buf;
    *n = count;
    return CLI_OK;
}

int read_rows_file(double **rows, size_t *n, const char *path, size_t cols, const char *cmd,
                   const char **name)
{
    FILE *f = stdin;
    const char *fname = "<stdin>";
    if (path && strcmp(path, "-") != 0) {
        if (!(f = fopen(path, "r"))) {
            fprintf(stderr, "p2geom %s: cannot open %s: %s\n", cmd, path, strerror(errno));
            return CLI_USAGE;
        }
        fname = path;
    }
    if (name)
        *name = fname;
    int status = read_rows(rows, n, f, cols, cmd, fname);
    if (f != stdin)
        fclose(f);
    return status;
}

int cli_read_numbers(double *out, size_t count, int argc, char **argv, const char *cmd)
{
    double v[64];
    size_t k = 0;
    struct field_error err;
    if (count > sizeof v / sizeof v[0])
        return CLI_FAIL;
    if (argc > 0) {
        for (int i = 0; i < argc; i++)
            if (parse_fields(v, count, &k, argv[i], 0, &err) != 0) {
                if (err.why == -3)
                    fprintf(stderr, "p2geom %s: expected %zu %s, got more (at '%s')\n",
                            cmd, count, cli_noun(count, "number", "numbers"), err.field);
                else
                    fprintf(stderr, "p2geom %s: argument '%s' is %s\n", cmd, err.field,
                            err.why == -2 ? "out of the range of a double"
                                          : "not a finite number");
                return CLI_USAGE;
            }
    } else {
        char *line = NULL;
        size_t len = 0, lineno = 0;
        ssize_t got;
        int status = CLI_OK;
        while (status == CLI_OK && (got = getline(&line, &len, stdin)) != -1) {
            lineno++;
            if (strlen(line) != (size_t)got) {
                fprintf(stderr, "p2geom %s: <stdin>:%zu: a NUL byte inside the line\n", cmd,
                        lineno);
                status = CLI_USAGE;
            } else if (parse_fields(v, count, &k, line, 1, &err) != 0) {
                report(cmd, "<stdin>", lineno, count, &err);
                status = CLI_USAGE;
            }
        }
        free(line);
        if (status != CLI_OK)
            return status;
    }
    if (k != count) {
        fprintf(stderr, "p2geom %s: expected %zu %s, got %zu\n", cmd, count,
                cli_noun(count, "number", "numbers"), k);
        return CLI_USAGE;
    }
    memcpy(out, v, count * sizeof *v);
    return CLI_OK;
}
