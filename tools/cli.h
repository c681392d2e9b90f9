/* cli.h — what the subcommands of p2geom(1) share. */
#ifndef P2_CLI_H
#define P2_CLI_H

#include <stdio.h>

#include "p2geom.h"

#define P2_COMMAND(name, summary) int cmd_##name(int argc, char **argv);
#include "commands.def"
#undef P2_COMMAND

/* Exit statuses: 0 success, 1 the computation failed (a p2geom status),
 * 2 bad usage or input. */
enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2 };

/* Report a failed p2geom call as "p2geom WHAT: words" on stderr. */
int cli_fail(const char *what, int status);

#endif
