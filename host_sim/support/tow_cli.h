/* tow_cli.h - what every towadvisor program's command line shares: the
 * version string, the exit codes, and --help / --version for a program
 * with no other options. Options are parsed with getopt_long; each
 * program's usage() writes one line per option (what it does, its
 * default).
 */
#ifndef TOW_CLI_H
#define TOW_CLI_H

#include <stdbool.h>
#include <stdio.h>

/* One version for the project (every program prints it). */
#define TOW_VERSION "0.2.0"

/* Exit codes of every program (docs/programs.md). */
enum {
    TOW_EXIT_OK = 0,
    TOW_EXIT_RUNTIME = 1, /* I/O error, malformed input under --strict, ... */
    TOW_EXIT_USAGE = 2,   /* bad command line */
    TOW_EXIT_CONFIG = 3,  /* configuration file invalid */
    TOW_EXIT_BIT = 4      /* built-in test failed */
};

/* tow_cli_version: "PROG (towadvisor VERSION) wire table crc32 XXXXXXXX"
 * on stdout. */
void tow_cli_version(const char *prog);

/* tow_cli_bit_failed: "PROG: built-in test failed: the wire table's CRC-32
 * is X, towgen recorded Y" on stderr, for a program whose built-in test
 * failed (the caller decides that, and exits TOW_EXIT_BIT). */
void tow_cli_bit_failed(const char *prog);

/* tow_cli_simple: for a program whose only options are -h/--help and
 * -V/--version: TOW_EXIT_OK after printing either, TOW_EXIT_USAGE (usage
 * on stderr) for any other argument, -1 when there are no arguments (go
 * on). about: the usage line and what the program does, one line each;
 * the two options' lines are added. */
int tow_cli_simple(int argc, char **argv, const char *prog, const char *about);

/* tow_cli_number: the whole of s as a finite number within [lo, hi];
 * false (and "PROG: OPT: 'S' is not a number in [lo, hi]" on stderr)
 * otherwise. No silent atof: a typo is a usage error. */
bool tow_cli_number(const char *prog, const char *opt, const char *s, double lo, double hi, double *out);

#endif
