/* readpts.h — the number-table reader shared by the subcommands. */
#ifndef P2_READPTS_H
#define P2_READPTS_H

#include <stddef.h>
#include <stdio.h>

/*
 * Read rows of exactly `cols` numbers from f: one row a line, numbers
 * separated by whitespace or commas, '#' starts a comment, blank lines are
 * skipped.  On success *rows holds *n rows (malloc'd, row-major; free it)
 * and 0 is returned.  On a bad line a message naming `name` and the line
 * number goes to stderr and 2 (CLI_USAGE) is returned; 1 when out of memory.
 */
int read_rows(double **rows, size_t *n, FILE *f, size_t cols, const char *cmd,
              const char *name);

/* Parse a whole argument as a finite double; 0 on success. */
int parse_number(double *x, const char *s);

#endif
