/* readpts.c — reading tables of numbers for p2geom(1). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "readpts.h"

int parse_number(double *x, const char *s)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(v))
        return -1;
    *x = v;
    return 0;
}

/* Split one line into at most cols numbers; returns the count found, or
 * -1 when a field is not a number or there are too many. */
static long parse_line(double *out, char *line, size_t cols)
{
    char *hash = strchr(line, '#');
    if (hash)
        *hash = '\0';
    size_t k = 0;
    char *p = line;
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == ',' || *p == '\r' || *p == '\n')
            p++;
        if (*p == '\0')
            break;
        char *end;
        errno = 0;
        double v = strtod(p, &end);
        if (end == p || errno == ERANGE || !isfinite(v) || k == cols)
            return -1;
        if (*end != '\0' && strchr(" \t,\r\n", *end) == NULL)
            return -1;
        out[k++] = v;
        p = end;
    }
    return (long)k;
}

int read_rows(double **rows, size_t *n, FILE *f, size_t cols, const char *cmd,
              const char *name)
{
    size_t cap = 64, count = 0, lineno = 0, len = 0;
    double *buf = malloc(cap * cols * sizeof *buf);
    char *line = NULL;
    if (!buf)
        return CLI_FAIL;
    while (getline(&line, &len, f) != -1) {
        lineno++;
        double vals[8];
        long k = parse_line(vals, line, cols);
        if (k == 0)
            continue;
        if (k != (long)cols) {
            fprintf(stderr, "p2geom %s: %s:%zu: expected %zu numbers\n", cmd, name, lineno,
                    cols);
            free(line);
            free(buf);
            return CLI_USAGE;
        }
        if (count == cap) {
            double *bigger = realloc(buf, 2 * cap * cols * sizeof *buf);
            if (!bigger) {
                free(line);
                free(buf);
                return CLI_FAIL;
            }
            buf = bigger;
            cap *= 2;
        }
        memcpy(buf + count * cols, vals, cols * sizeof *vals);
        count++;
    }
    free(line);
    if (ferror(f)) {
        fprintf(stderr, "p2geom %s: %s: read error\n", cmd, name);
        free(buf);
        return CLI_USAGE;
    }
    *rows = buf;
    *n = count;
    return CLI_OK;
}
