/* towgen - writes firmware/tow_wire_table.c from the closed forms of R&M 1312.
 *
 * Usage: towgen > firmware/tow_wire_table.c   (what `make tables` runs)
 *
 * The grid is the one in firmware/tow_table.h. Each entry (see tow_table.h
 * for the four quantities) is computed by the exact path (ref_exact.c: long double, series
 * for beta < 1 so Delta (21) has no cancellation), rounded once to the
 * nearest float and printed with 9 significant digits (round-trips exactly).
 * The output depends on nothing but the grid and libm, so it regenerates
 * byte for byte; tests/test_tables.sh checks that.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tow_table.h"
#include "ref_exact.h"
#include "tow_cli.h"

static const char *const qname[TOW_TBL_NQ] = {"ln a1", "ln b2", "ln P", "ln B", "p / (p + q)"};

/* quantity q of the table (see tow_table.h) */
static double qval(const ref_wire_t *w, int q)
{
    double v = 0.0;
    switch (q) {
    case TOW_Q_A1: v = w->a1; break;
    case TOW_Q_B2: v = w->b2; break;
    case TOW_Q_P: v = w->P; break;
    case TOW_Q_B: v = w->B; break;
    default: return w->p / (w->p + w->q); /* t: the same in both tables */
    }
    return log(v);
}

static const char about[] =
    "Usage: towgen > firmware/tow_wire_table.c   (make tables)\n"
    "Writes the firmware's wire-coefficient table (C source) from R&M 1312's closed forms.\n";

int main(int argc, char **argv)
{
    int rc = tow_cli_simple(argc, argv, "towgen", about);
    if (rc >= 0) return rc;
    printf("/* tow_wire_table.c - GENERATED, do not edit. Regenerate with `make tables`.\n"
           " *\n"
           " * command:   towgen > firmware/tow_wire_table.c (make tables; host_sim/programs/towgen.c)\n"
           " * source:    R&M 1312 eqs (5), (8), (21)-(23) via host_sim/ref/ref_exact.c\n"
           " * precision: long double (64-bit mantissa), series in beta below 1 for\n"
           " *            Delta and the small differences of (22); each entry rounded\n"
           " *            once to float, printed with %%.9g (exact round trip)\n"
           " * grid:      phi = 0 .. %g deg step %g deg (%d rows);\n"
           " *            ln(sigma) = ln(%g) + k ln(10)/%d, k = %d .. %d (envelope %g .. %g)\n"
           " * layout:    [phi row][quantity][sigma column]; quantities:",
           (TOW_TBL_NP - 1) * (double)TOW_TBL_PHI_STEP_DEG, (double)TOW_TBL_PHI_STEP_DEG,
           TOW_TBL_NP, (double)TOW_TBL_SIGMA_LO, TOW_TBL_PER_DECADE, -TOW_TBL_PAD_U,
           TOW_TBL_NU - 1 - TOW_TBL_PAD_U,
           (double)TOW_TBL_SIGMA_LO, (double)TOW_TBL_SIGMA_HI);
    for (int q = 0; q < TOW_TBL_NQ; ++q) printf("%s%s", q ? ", " : " ", qname[q]);
    printf("\n */\n#include \"tow_table.h\"\n\n");
    const double u0 = log((double)TOW_TBL_SIGMA_LO) - TOW_TBL_PAD_U * log(10.0) / TOW_TBL_PER_DECADE,
                 du = log(10.0) / TOW_TBL_PER_DECADE;
    {
        /* [phi][quantity][sigma]: the scans read four neighbouring columns of
         * one quantity as one contiguous run */
        static float tbl[TOW_TBL_NP][TOW_TBL_NQ][TOW_TBL_NU]; /* as printed: for the CRC */
        printf("const float tow_wire_tbl[TOW_TBL_NP][TOW_TBL_NQ][TOW_TBL_NU] = {\n");
        for (int i = 0; i < TOW_TBL_NP; ++i) {
            double phi = i * (double)TOW_TBL_PHI_STEP_DEG * M_PI / 180.0;
            ref_wire_t w[TOW_TBL_NU];
            for (int j = 0; j < TOW_TBL_NU; ++j) {
                if (ref_wire_from_sigma(phi, exp(u0 + j * du), &w[j]) != 0) {
                    fprintf(stderr, "towgen: no wire shape at row %d column %d\n", i, j);
                    return 1;
                }
            }
            printf("  /* phi %g deg */\n  {\n", i * (double)TOW_TBL_PHI_STEP_DEG);
            for (int q = 0; q < TOW_TBL_NQ; ++q) {
                printf("    /* %s, sigma %.6g .. %.6g */\n    {", qname[q], exp(u0), exp(u0 + (TOW_TBL_NU - 1) * du));
                for (int j = 0; j < TOW_TBL_NU; ++j) {
                    tbl[i][q][j] = (float)qval(&w[j], q);
                    printf("%s%.9gf", (j == 0) ? "" : (j % 6 == 0) ? ",\n     " : ", ", (double)tbl[i][q][j]);
                }
                printf("},\n");
            }
            printf("  },\n");
        }
        printf("};\n\n/* tow_crc32 of the table's bytes as generated (little-endian IEEE single, as\n"
               " * on the host and the target): the built-in test's reference (tow_bit.h) */\n"
               "const uint32_t tow_wire_tbl_crc32 = 0x%08xu;\n",
               (unsigned)tow_crc32(0u, tbl, sizeof tbl));
    }
    return 0;
}
