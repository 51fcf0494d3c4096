/* test_fly.c - the flights' turbulence (tow_fly.h) against MIL-HDBK-1797's
 * Dryden forms: the scale lengths and intensities by height, and the
 * generator's variances and correlation functions, which the handbook
 * gives in closed form (MIL-F-8785C):
 *     R_u(x) = sigma_u^2 exp(-x / L_u),
 *     R_w(x) = sigma_w^2 (1 - x / (2 L_w)) exp(-x / L_w),   x = V tau;
 * and the lateral system the flights fly across the plane, and the
 * scale of the side gust that drives it. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "example_config.h"
#include "tow_fly.h"
#include "tow_modes.h"
#include "tow_rng.h"

static double normal(void *rng) { return tow_rng_normal(rng); }

static void test_dryden_parameters(void **st)
{
    (void)st;
    tow_dryden_t d;
    /* 300 m = 984.25 ft, W20 30 kt: L_w = h, L_u = h / (0.177 + 0.000823 h)^1.2, sigma_w = 0.1 W20 */
    assert_int_equal(tow_dryden_at(300.0, 30 * TOW_FLY_KT_MPS, &d), 0);
    assert_float_equal(d.l_w_m, 300.0, 1e-9);
    assert_float_equal(d.l_u_m, 304.7333, 1e-3);    /* 984.252 ft / 0.987039^1.2 = 999.78 ft */
    assert_float_equal(d.sigma_w_mps, 1.543332, 1e-5);
    assert_float_equal(d.sigma_u_mps, 1.551407, 1e-5); /* sigma_w / 0.987039^0.4 = 1.543332 / 0.994795 */
    /* from 2000 ft: 1750 ft both; between, linear in h from 1000 ft */
    assert_int_equal(tow_dryden_at(700.0, 30 * TOW_FLY_KT_MPS, &d), 0);
    assert_float_equal(d.l_u_m, 533.4, 1e-9);
    assert_float_equal(d.l_w_m, 533.4, 1e-9);
    assert_int_equal(tow_dryden_at(450.0, 30 * TOW_FLY_KT_MPS, &d), 0);
    assert_float_equal(d.l_w_m, (1000.0 + 750.0 * (450.0 / 0.3048 - 1000.0) / 1000.0) * 0.3048, 1e-9);
    /* bad arguments */
    assert_int_equal(tow_dryden_at(1.0, 15.0, &d), -1);
    assert_int_equal(tow_dryden_at(300.0, -1.0, &d), -1);
    assert_int_equal(tow_dryden_at(NAN, 15.0, &d), -1);
}

/* the sample autocovariance of x at lag k, over n */
static double acov(const double *x, size_t n, size_t k)
{
    double s = 0;
    for (size_t i = 0; i + k < n; ++i) s += x[i] * x[i + k];
    return s / (double)(n - k);
}

/* 10^7 samples at 0.01 s (28 hours; about 16,000 correlation times of u):
 * the variances within 5 % (4 standard errors), the correlations at one and
 * two scale lengths within 0.03 of the closed forms */
static void test_dryden_series(void **st)
{
    (void)st;
    const size_t n = 10000000;
    const double V = 50.0, h = 0.01;
    tow_dryden_t d;
    assert_int_equal(tow_dryden_at(300.0, 30 * TOW_FLY_KT_MPS, &d), 0);
    double *u = malloc(n * sizeof *u), *w = malloc(n * sizeof *w);
    assert_non_null(u);
    assert_non_null(w);
    tow_rng_t r;
    tow_rng_seed(&r, 12345);
    assert_int_equal(tow_dryden_series(&d, V, h, n, normal, &r, u, w), 0);
    const double vu = acov(u, n, 0), vw = acov(w, n, 0);
    assert_true(fabs(vu / (d.sigma_u_mps * d.sigma_u_mps) - 1) < 0.05);
    assert_true(fabs(vw / (d.sigma_w_mps * d.sigma_w_mps) - 1) < 0.05);
    for (int m = 1; m <= 2; ++m) {
        const size_t ku = (size_t)llround(m * d.l_u_m / V / h), kw = (size_t)llround(m * d.l_w_m / V / h);
        const double xu = (double)ku * h * V / d.l_u_m, xw = (double)kw * h * V / d.l_w_m;
        assert_true(fabs(acov(u, n, ku) / vu - exp(-xu)) < 0.03);
        assert_true(fabs(acov(w, n, kw) / vw - (1 - xw / 2) * exp(-xw)) < 0.03);
    }
    assert_int_equal(tow_dryden_series(&d, 0.0, h, 1, normal, &r, u, w), -1);
    free(u), free(w);
}

/* the lateral system the flights fly across the plane (tow_md_lateral):
 * its units against the paper's (35) written the other way, l^2 =
 * (m / (rho V)) sqrt(R / m), and its two modes against the quartic (61)'s
 * coefficients (Vieta: the product of the four roots and the sum of their
 * real parts); names by the nearer undamped frequency */
static void test_lateral(void **st)
{
    (void)st;
    tow_config_t cfg;
    example_config(&cfg);
    tow_lm_t m;
    const double V = 50.0, rho = 1.225;
    tow_lm_from_config(&cfg, V, rho, 20, TOW_LM_QUASI_STATIC, &m);
    tow_md_lateral_t L;
    assert_int_equal(tow_md_lateral(&m, 150.0, &L), 0);
    const double R = (double)cfg.wire_cd_normal * (double)cfg.wire_diameter_m * 0.5 * rho * V * V;
    assert_float_equal(L.tau0_s, sqrt((double)cfg.mass_kg / R), 1e-12);
    assert_float_equal(L.l_m * L.l_m, (double)cfg.mass_kg / (rho * V) * sqrt(R / (double)cfg.mass_kg), 1e-9);
    assert_float_equal(L.mu, V * L.tau0_s / L.l_m, 1e-12);
    tow_md_pred_t p[TOW_MD_MAX];
    int n = 0;
    assert_int_equal(tow_md_lateral_modes(&L, p, &n), 0);
    assert_int_equal(n, 2);
    double prod = 1, sum_re = 0;
    for (int k = 0; k < 2; ++k) {
        const double w = 2 * M_PI * p[k].f_hz * L.tau0_s; /* tau units */
        prod *= w * w, sum_re += 2 * p[k].zeta * w;
        assert_true(tow_md_is_lateral(p[k].name));
    }
    assert_float_equal(prod / (L.gamma * L.mu_mw), 1.0, 1e-9); /* c0 / c4 */
    assert_float_equal(sum_re / (L.z_w + L.m_q), 1.0, 1e-9);   /* -c3 / c4 */
    const int lat = p[0].name[0] == 'l' ? 0 : 1;
    assert_string_equal(p[lat].name, "lateral");
    assert_string_equal(p[1 - lat].name, "yawing");
    assert_true(p[lat].f_hz < p[1 - lat].f_hz); /* gamma is far below mu m_w here */
    assert_false(tow_md_is_lateral("pendulum"));
    assert_int_equal(tow_md_lateral(&m, -1.0, &L), -1);
}

/* a draw that is always the same: the generators then settle to a steady gust */
static double steady_draw(void *rng)
{
    (void)rng;
    return 0.01;
}

typedef struct {
    double h_s, psi_rad, ay_mps2, r_radps;
} yaw_t;

/* the yaw as the integral of the flight's yaw rate, and the last sideways acceleration */
static void yaw_sink(void *ctx, const tow_fly_sample_t *s)
{
    yaw_t *y = ctx;
    y->psi_rad += 0.5 * (y->r_radps + s->r_radps) * y->h_s; /* the trapezoid rule, from r = 0 at rest */
    y->r_radps = s->r_radps;
    y->ay_mps2 = s->ay_mps2;
}

/* The lateral gust's scale and sign in the flights' (61) against the
 * paper's (53)-(54): the body's velocity across its axis relative to the
 * air is b de/dt - V psi - v_g, so a steady side gust v_g (air moving to
 * starboard) leaves the body at rest yawed into the relative wind, psi =
 * -v_g / V (N_v's term zero), whatever the body. The gust: the flight's
 * lateral generator driven by a constant draw; its steady value is
 * tow_dryden_series's w for the same form (H_w at sigma_u and L_u) and
 * draws. 1500 s at 150 m: the lateral modes settled (the lateral mode's
 * time constant about 80 s: 0.058 Hz, zeta 0.034). */
static void test_lateral_gust(void **st)
{
    (void)st;
    tow_config_t cfg;
    example_config(&cfg);
    tow_lm_t m;
    const double V = 50.0, h = 0.01;
    /* the law holds whatever the wire's shape: its fewest segments, the flight's cost a fifth */
    tow_lm_from_config(&cfg, V, 1.225, 4, TOW_LM_QUASI_STATIC, &m);
    m.wire_mass_per_m_kg = 0.0, m.ea_over_t = 1e4; /* as towsim --fly flies quasi-static drag */
    tow_dryden_t d;
    assert_int_equal(tow_dryden_at(300.0, 30 * TOW_FLY_KT_MPS, &d), 0);
    const tow_dryden_t dv = {0.0, d.sigma_u_mps, d.l_u_m, d.l_u_m};
    const size_t n = 150000;
    double *u = malloc(n * sizeof *u), *w = malloc(n * sizeof *w);
    assert_non_null(u);
    assert_non_null(w);
    assert_int_equal(tow_dryden_series(&dv, V, h, n, steady_draw, NULL, u, w), 0);
    const double v_g = w[n - 1];
    assert_true(v_g > 0.1 && fabs(w[n - 2] / v_g - 1) < 1e-12); /* settled */
    const tow_fly_seg_t seg = {.cable_m = 150.0, .tas_mps = V, .duration_s = (double)n * h};
    int lat_stream = 0; /* the lateral draws' stream: steady_draw needs none, tow_fly_segment a pointer */
    yaw_t y = {h, 0.0, NAN, 0.0};
    static tow_fly_truth_t truth;
    assert_int_equal(tow_fly_segment(&m, &seg, h, &d, steady_draw, NULL, &lat_stream, yaw_sink, &y, &truth), 0);
    /* the yaw from r by steps over the fade-in, the gust held over each: an O(h^2) error, measured
     * 2.3e-4 at 0.01 s and 5.7e-5 at 0.005 s (the same beyond 1500 s: settled) */
    assert_float_equal(y.psi_rad / (-v_g / V), 1.0, 1e-3);
    assert_true(fabs(y.ay_mps2) < 1e-6);
    free(u), free(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_dryden_parameters), cmocka_unit_test(test_dryden_series),
                                       cmocka_unit_test(test_lateral), cmocka_unit_test(test_lateral_gust)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
