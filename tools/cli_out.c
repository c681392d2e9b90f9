/* cli_out.c — what p2geom(1) writes: JSON values, and stdout checked to
 * its final close, so that a full disk is an error and not lost output. */
#include <errno.h>
#include <math.h>
#include <string.h>

#include "cli.h"

void cli_json_number(double x)
{
    /* JSON has no NaN or infinity */
    if (isfinite(x))
        printf("%.17g", x + 0.0); /* + 0.0: no "-0" */
    else
        printf("null");
}

void cli_json_string(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20)
            printf("\\u%04x", c);
        else
            putchar(c);
    }
    putchar('"');
}

void cli_json_vec(const double *v, size_t n)
{
    putchar('[');
    for (size_t i = 0; i < n; i++) {
        if (i)
            printf(", ");
        cli_json_number(v[i]);
    }
    putchar(']');
}

void cli_json_mat3(const p2_mat3 *m)
{
    putchar('[');
    for (int i = 0; i < 3; i++) {
        if (i)
            printf(", ");
        cli_json_vec(m->m[i], 3);
    }
    putchar(']');
}

int cli_stdout_ok(void)
{
    return !ferror(stdout);
}

int cli_close_stdout(int status)
{
    /* the error flag of a stream is sticky: one test here sees a failure
     * of any write before, and fclose the one of the final flush */
    int failed = ferror(stdout);
    errno = 0;
    if (fclose(stdout) != 0 || failed) {
        fprintf(stderr, "p2geom: error writing the output: %s\n",
                errno ? strerror(errno) : "write failed");
        return status == CLI_OK ? CLI_FAIL : status;
    }
    return status;
}
