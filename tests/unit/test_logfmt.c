/* test_logfmt.c - the CSV writer's number formatting (tow_fmt_g7,
 * tow_fmt_f3) against printf, byte for byte: random float bit patterns
 * over every exponent, the values an advisory holds, decimal ties and
 * rounding carries, and the special values. */
#include "tcheck.h"

#include <stdlib.h>
#include <string.h>

#include "tow_advcsv.h"

static unsigned long long rng = 88172645463325252ULL;
static uint32_t xr(void)
{
    return tc_xorshift(&rng);
}

/* one value through a formatter and through printf's format */
static int check(int (*fmt)(char *, double), const char *pf, double v)
{
    char a[64], b[64];
    int n = fmt(a, v);
    a[n] = '\0';
    snprintf(b, sizeof b, pf, v);
    if (strcmp(a, b) != 0) {
        print_error("%s of %.17g: got '%s', printf '%s'\n", pf, v, a, b);
        return 1;
    }
    return 0;
}

static int check_g7(double v)
{
    return check(tow_fmt_g7, "%.7g", v);
}

static int check_f3(double v)
{
    return check(tow_fmt_f3, "%.3f", v);
}

/* a whole row: every cell as the printf formats would write it (command
 * and flags written without printf too) */
static void test_row(void **state)
{
    (void)state;
    const uint32_t flags[] = {0u, 1u, 0x2Au, 0xABCDEFu, 0x1000000u, 0xFFFFFFFFu};
    for (int c = 0; c < TOW_CMD_COUNT; ++c) {
        for (size_t i = 0; i < sizeof flags / sizeof flags[0]; ++i) {
            tow_advisory_t a;
            memset(&a, 0, sizeof a);
            a.command = (tow_cmd_t)c;
            a.flags = flags[i];
            a.cable_m = 123.5f;
            a.tas_mps = 41.25f;
            a.rho_kgm3 = 1.225f;
            a.phi_deg = 7.125f;
            a.c_m = 88.0f;
            a.sigma = 1.40625f;
            a.s_min_m = 69.7f;
            a.s_max_m = 400.0f;
            a.margin = 0.3125f;
            a.v_min_mps = 33.5f;
            a.p_b_s = 5.5f;
            a.p_a_s = 9.75f;
            a.exact_stable = (c % 2) != 0;
            a.s_min51_m = 69.7f;
            a.s_min_exact_m = 66.0f;
            a.s_min_lateral_m = NAN;
            a.s_max_lateral_m = NAN;
            a.cd_implied = 0.4125f;
            a.s_min_nominal_m = NAN;
            a.zeta_bowing = 0.0390625f;
            a.zeta_bowing_lo = NAN;
            a.f_bowing_hz = 0.15625f;
            char *buf = NULL, ref[640];
            size_t len = 0;
            FILE *m = open_memstream(&buf, &len);
            assert_non_null(m);
            tow_advcsv_write_row(m, 12.3456, &a);
            fclose(m);
            const float v[] = {a.cable_m, a.tas_mps, a.rho_kgm3, a.phi_deg, a.c_m, a.sigma, a.s_min_m,
                               a.s_max_m, a.margin};
            int n = snprintf(ref, sizeof ref, "%.3f", 12.3456);
            for (size_t k = 0; k < sizeof v / sizeof v[0]; ++k) n += snprintf(ref + n, sizeof ref - (size_t)n, ",%.7g", (double)v[k]);
            n += snprintf(ref + n, sizeof ref - (size_t)n, ",%s,0x%06x,%.7g,%.7g,%.7g,%d,%.7g,%.7g,,,%.7g,,%.7g,,%.7g\n",
                          tow_cmd_name(a.command), (unsigned)a.flags, (double)a.v_min_mps, (double)a.p_b_s,
                          (double)a.p_a_s, a.exact_stable ? 1 : 0, (double)a.s_min51_m, (double)a.s_min_exact_m,
                          (double)a.cd_implied, (double)a.zeta_bowing, (double)a.f_bowing_hz);
            if (strcmp(buf, ref) != 0) {
                print_error("row '%s'\nprintf '%s'\n", buf, ref);
                fail();
            }
            free(buf);
        }
    }
}

static void test_g7(void **state)
{
    (void)state;
    int bad = 0;
    long n = 0;
    /* random finite floats, every exponent */
    for (long i = 0; i < 3000000 && bad < 5; ++i, ++n) {
        uint32_t u = xr();
        float f;
        memcpy(&f, &u, sizeof f);
        if (!isfinite(f)) continue;
        bad += check_g7((double)f);
    }
    /* the advisory's own ranges: lengths, speeds, margins, periods */
    for (long i = 0; i < 2000000 && bad < 5; ++i, ++n) {
        float f = (float)((double)xr() / 4294967296.0 * pow(10.0, (double)(xr() % 9) - 3.0));
        bad += check_g7((double)f) + check_g7(-(double)f);
    }
    /* ties and carries in the 7th digit, integers, powers of ten */
    const double special[] = {0.0, -0.0, 1234567.5, 1234568.5, 9999999.5, 9999999.0, 99999995.0, 0.5, 1e-5,
                              1e-4, 9.9999995e-5, 1e6, 1e7, 1e15, 1e-15, 3.4028235e38, 1.4e-45, 1.1754944e-38,
                              NAN, INFINITY, -INFINITY, 100.0, 0.1, 0.2, 0.3, 69.7, 31.8};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; ++i, ++n) bad += check_g7(special[i]);
    for (int k = -45; k <= 38 && bad < 5; ++k)
        for (int m = 1; m < 100; ++m, ++n) bad += check_g7((double)(float)(m * pow(10.0, k)));
    printf("%%.7g: %ld values, %d differ from printf\n", n, bad);
    assert_int_equal(bad, 0);
}

static void test_f3(void **state)
{
    (void)state;
    int bad = 0;
    long n = 0;
    for (long ms = 0; ms < 3000000 && bad < 5; ms += 1 + (long)(xr() % 7), ++n) bad += check_f3(ms / 1000.0);
    for (long i = 0; i < 1000000 && bad < 5; ++i, ++n) bad += check_f3((double)xr() / 4294967296.0 * 2e6);
    const double special[] = {0.0, 0.0005, 0.0015, 0.0125, 1e6, 1e7, 1e12, 12345678.9, NAN, INFINITY, -0.5};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; ++i, ++n) bad += check_f3(special[i]);
    printf("%%.3f: %ld values, %d differ from printf\n", n, bad);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_g7), cmocka_unit_test(test_f3),
                                       cmocka_unit_test(test_row)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
