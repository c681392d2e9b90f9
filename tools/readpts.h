/* readpts.h — the one number grammar of p2geom(1), and the readers of
 * numbers from arguments, lines and files that every subcommand shares.
 *
 * A number is what strtod reads, whole, from a field: decimal or
 * hexadecimal floating point.  NaN and the infinities are refused, and so
 * is a value too large for a double; one too small rounds as strtod rounds
 * it (1e-310 is the subnormal it names, not an error).  Fields are
 * separated by white space or commas, on the command line as in files; a
 * field may be of any length. */
#ifndef P2_READPTS_H
#define P2_READPTS_H

#include <stddef.h>
#include <stdio.h>

/* Parse a whole field as a finite double: 0 on success, -1 when it is not
 * a number (or is nan/inf), -2 when it is out of the range of a double.
 * *x is written on success only. */
int cli_number(double *x, const char *s);

/* The same; kept under its first name. */
int parse_number(double *x, const char *s);

/*
 * Read rows of exactly `cols` numbers from f: one row a line, '#' starts a
 * comment, blank lines are skipped, and so are header lines (lines before
 * the first row of which no field is a number, such as "x y x' y'"),
 * reported once on stderr; a line with a number and a bad field is an
 * error, never a header.  On success *rows holds *n rows (malloc'd, row-major; free it)
 * and CLI_OK is returned.  On a bad line (a field that is not a number, a
 * wrong count, a NUL byte) a message naming `name`, the line and the field
 * goes to stderr and CLI_USAGE is returned; CLI_FAIL when out of memory.
 */
int read_rows(double **rows, size_t *n, FILE *f, size_t cols, const char *cmd,
              const char *name);

/* The same from the file path, or from stdin when path is NULL or "-"; the
 * name the messages give it ("<stdin>" or path) in *name unless name is
 * NULL.  CLI_USAGE after a message when the file cannot be opened. */
int read_rows_file(double **rows, size_t *n, const char *path, size_t cols, const char *cmd,
                   const char **name);

/* Up to max numbers from s, separated by white space or commas, into out;
 * *n of them.  0; -1 a field is not a finite number, -2 one is out of the
 * range of a double, -3 there are more than max. */
int cli_numbers(double *out, size_t max, size_t *n, const char *s);

/* Exactly `count` numbers from the operands argv[0..argc-1] (each may hold
 * several, separated by commas or white space) or, when argc is 0, from the
 * whole of stdin.  CLI_OK, or CLI_USAGE after a message naming the bad
 * field or the count found. */
int cli_read_numbers(double *out, size_t count, int argc, char **argv, const char *cmd);

#endif
