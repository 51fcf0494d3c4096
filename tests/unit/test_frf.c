/* test_frf.c - the forced-response identification (tow_frf.h) on linear
 * modal systems of known modes (frf_sys.h): the period found, the
 * frequency response and the modes against the system's own in closed
 * form, and modes narrower than its lines never reported as a confident
 * wrong number. Its accuracy over 100 records a case:
 * tests/host/frf_accuracy.c. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "tow_frf.h"

#include "frf_sys.h"

static void test_period(void **st)
{
    (void)st;
    enum { N = MAX_N };
    static double u[N], y[N * CH];
    simulate(&frf_heavy, 1, N, u, y);
    const double T = tow_frf_period(u, N, DT_S, 10.0, 150.0);
    assert_true(fabs(T - TOW_FLY_MS_PERIOD_S) < 0.5 * DT_S);
    /* white noise has none; nor a record shorter than two periods */
    tow_rng_t r;
    tow_rng_seed(&r, 7);
    for (int k = 0; k < N; ++k) u[k] = tow_rng_normal(&r);
    assert_true(tow_frf_period(u, N, DT_S, 10.0, 150.0) == 0.0);
    simulate(&frf_heavy, 1, 4000, u, y);
    assert_true(tow_frf_period(u, 4000, DT_S, 10.0, 150.0) == 0.0);
}

/* without the forcing and the noise the estimate is the system's response */
static void test_response(void **st)
{
    (void)st;
    enum { N = MAX_N };
    static double u[N], y[N * CH];
    sys_t s = frf_heavy;
    s.ambient = 0, s.noise[0] = s.noise[1] = s.noise[2] = 0;
    simulate(&s, 1, N, u, y);
    tow_frf_t F;
    char why[128];
    assert_int_equal(tow_frf_estimate(u, y, N, CH, DT_S, TOW_FLY_MS_PERIOD_S, 2.0, &F, why, sizeof why), 0);
    assert_int_equal(F.periods, 5);
    assert_int_equal(F.n_lines, TOW_FLY_MS_LINE_HI - TOW_FLY_MS_LINE_LO + 1);
    for (int l = 0; l < F.n_lines; ++l) {
        assert_true(fabs(F.f_hz[l] - (TOW_FLY_MS_LINE_LO + l) / TOW_FLY_MS_PERIOD_S) < 1e-12);
        for (int c = 0; c < CH; ++c) {
            double re, im;
            response(&s, c, F.f_hz[l], &re, &im);
            /* the transient of the first period is gone from the rest to e^-(zeta w 50 s) */
            assert_true(hypot(F.h_re[c][l] - re, F.h_im[c][l] - im) < 1e-3 * hypot(re, im));
        }
    }
    tow_frf_fit_t fit;
    assert_int_equal(tow_frf_fit(&F, &fit, why, sizeof why), 0);
    assert_int_equal(fit.n_modes, 2);
    for (int j = 0; j < 2; ++j) {
        assert_true(fabs(fit.mode[j].f_hz / s.f_hz[j] - 1) < 1e-3);
        assert_true(fabs(fit.mode[j].zeta / s.zeta[j] - 1) < 1e-3);
    }
}

/* bad input: a specific reason, no response */
static void test_bad_input(void **st)
{
    (void)st;
    enum { N = MAX_N };
    static double u[N], y[N * CH];
    tow_frf_t F;
    char why[128];
    simulate(&frf_heavy, 1, N, u, y);
    y[7000 * CH + 1] = NAN;
    assert_int_equal(tow_frf_estimate(u, y, N, CH, DT_S, TOW_FLY_MS_PERIOD_S, 2.0, &F, why, sizeof why), -1);
    assert_string_equal(why, "a non-finite sample");
    y[7000 * CH + 1] = 0;
    assert_int_equal(tow_frf_estimate(u, y, 12000, CH, DT_S, TOW_FLY_MS_PERIOD_S, 2.0, &F, why, sizeof why), -1);
    assert_string_equal(why, "fewer whole periods of the excitation than 4 after the first");
    assert_int_equal(tow_frf_estimate(u, y, N, 0, DT_S, TOW_FLY_MS_PERIOD_S, 2.0, &F, why, sizeof why), -1);
    assert_string_equal(why, "bad arguments");
    memset(u, 0, sizeof u);
    assert_int_equal(tow_frf_estimate(u, y, N, CH, DT_S, TOW_FLY_MS_PERIOD_S, 2.0, &F, why, sizeof why), -1);
    assert_string_equal(why, "fewer than 3 excited harmonics");
}

/* modes narrower than the lines' spacing (the quasi-static wire's,
 * 2 zeta f 0.006-0.011 Hz, lines 0.02 Hz apart) are not the forced
 * response's to report (towid leaves them to SSI-cov): none, or one whose
 * interval holds the truth, never a confident wrong number */
static void test_narrow(void **st)
{
    (void)st;
    enum { N = MAX_N };
    static double u[N], y[N * CH];
    int reported = 0;
    for (int r = 0; r < 20; ++r) {
        simulate(&frf_light, 2000 + (uint64_t)r, N, u, y);
        tow_frf_t F;
        tow_frf_fit_t fit;
        char why[128];
        assert_int_equal(tow_frf_estimate(u, y, N, CH, DT_S, TOW_FLY_MS_PERIOD_S, 2.0, &F, why, sizeof why), 0);
        if (tow_frf_fit(&F, &fit, why, sizeof why) != 0) continue;
        for (int k = 0; k < fit.n_modes; ++k) {
            const tow_ssi_mode_t *m = &fit.mode[k];
            int held = 0;
            for (int j = 0; j < 2; ++j) held |= m->zeta_lo <= frf_light.zeta[j] && frf_light.zeta[j] <= m->zeta_hi;
            assert_true(held || m->status != TOW_SSI_OK);
            ++reported;
        }
    }
    printf("frf narrow modes: %d reported in 20 records\n", reported);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_period), cmocka_unit_test(test_response), cmocka_unit_test(test_narrow),
                                       cmocka_unit_test(test_bad_input)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
