/* cli.h — what the subcommands of p2geom(1) share. */
#ifndef P2_CLI_H
#define P2_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "p2geom.h"

#define P2_COMMAND(name, summary) int cmd_##name(int argc, char **argv);
#include "commands.def"
#undef P2_COMMAND

/* Exit statuses: 0 success, 1 the computation failed (a p2geom status) or
 * the output could not be written, 2 bad usage or input. */
enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2 };

/* Report a failed p2geom call as "p2geom WHAT: words" on stderr. */
int cli_fail(const char *what, int status);
/* The same for a failure of the library function FUNCTION: "p2geom WHAT:
 * FUNCTION: the rule" (p2_status_rule(3), its page's ERRORS entry), or the
 * code's words where the page has no rule for it. */
int cli_fail_in(const char *what, const char *function, int status);

/* JSON values on stdout (cli_out.c): a number (null when not finite), a
 * string with its escapes, n numbers as an array, a matrix as its rows. */
void cli_json_number(double x);
void cli_json_string(const char *s);
void cli_json_vec(const double *v, size_t n);
void cli_json_mat3(const p2_mat3 *m);

/* 1 while every write to stdout so far succeeded: a long loop of output
 * stops at the first failure. */
int cli_stdout_ok(void);

/* Close stdout, which flushes it; when that or any earlier write failed,
 * say so on stderr and turn a status of CLI_OK into CLI_FAIL. */
int cli_close_stdout(int status);

#endif
