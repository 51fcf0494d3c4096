/* tow_cli.c - see tow_cli.h. */
#include "tow_cli.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>

#include "tow_table.h"

void tow_cli_version(const char *prog)
{
    printf("%s (towadvisor %s) wire table crc32 %08x\n", prog, TOW_VERSION, (unsigned)tow_table_crc32());
}

static void simple_usage(FILE *f, const char *about)
{
    fprintf(f, "%s  -h, --help     this text\n  -V, --version  the version and the wire table's CRC\n", about);
}

void tow_cli_bit_failed(const char *prog)
{
    fprintf(stderr, "%s: built-in test failed: the wire table's CRC-32 is %08x, towgen recorded %08x\n", prog,
            (unsigned)tow_table_crc32(), (unsigned)tow_wire_tbl_crc32);
}

int tow_cli_simple(int argc, char **argv, const char *prog, const char *about)
{
    static const struct option opts[] = {{"help", no_argument, 0, 'h'}, {"version", no_argument, 0, 'V'}, {0, 0, 0, 0}};
    int c, rc = -1;
    opterr = 0;
    while (rc < 0 && (c = getopt_long(argc, argv, "hV", opts, NULL)) != -1) {
        if (c == 'h') {
            simple_usage(stdout, about);
            rc = TOW_EXIT_OK;
        } else if (c == 'V') {
            tow_cli_version(prog);
            rc = TOW_EXIT_OK;
        } else {
            fprintf(stderr, "%s: unknown option '%s'\n", prog, argv[optind - 1]);
            simple_usage(stderr, about);
            rc = TOW_EXIT_USAGE;
        }
    }
    if (rc < 0 && optind < argc) {
        fprintf(stderr, "%s: unexpected argument '%s'\n", prog, argv[optind]);
        simple_usage(stderr, about);
        rc = TOW_EXIT_USAGE;
    }
    return rc;
}

bool tow_cli_number(const char *prog, const char *opt, const char *s, double lo, double hi, double *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(v) || v < lo || v > hi) {
        fprintf(stderr, "%s: %s: '%s' is not a number in [%g, %g]\n", prog, opt, s, lo, hi);
        return false;
    }
    *out = v;
    return true;
}
