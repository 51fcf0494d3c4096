/* test_ident.c - the identification's parts against references that do
 * not come from them: linear interpolation and least squares on lines,
 * the Butterworth magnitude |H|^2 = 1 / (1 + (f/fc)^8) after the forward
 * and backward passes, the stationary variance of a white-forced
 * oscillator 1 / (4 zeta w^3) (unit intensity), known modes identified
 * from a long record, Au's law's value, and every refusal. */
#include <stdlib.h>
#include <string.h>

#include "tcheck.h"
#include "tow_sig.h"
#include "tow_ssi.h"
#include "tow_synth.h"
#include "tow_verdict.h"

static void test_resample_line_and_gap(void **st)
{
    (void)st;
    const double t[6] = {0.0, 0.013, 0.02, 0.041, 0.06, 0.5}, v[6] = {1.0, 1.026, 1.04, 1.082, 1.12, 2.0};
    double out[8];
    /* v = 1 + 2 t on the first five: the grid 0.01 .. 0.05 exact; from 0.06 on
     * (a hair past the sample at 0.06 in binary) the 0.44 s gap */
    const size_t nan = tow_sig_resample(t, v, 6, 0.01, 0.01, 0.05, out, 8);
    for (int j = 0; j < 5; ++j) CHECK_NEAR(out[j], 1 + 2 * (0.01 + 0.01 * j), 1e-12, "grid point %d", j);
    for (int j = 5; j < 8; ++j) assert_true(isnan(out[j]));
    assert_int_equal(nan, 3);
    /* before the first sample: NaN */
    assert_int_equal(tow_sig_resample(t, v, 6, -0.01, 0.01, 0.05, out, 1), 1);
}

static void test_detrend_removes_a_line(void **st)
{
    (void)st;
    /* a line plus +-0.5 in the pattern + - - +, which is orthogonal to 1 and
     * to k over whole groups of four: the fit takes the line exactly */
    static const double pat[4] = {0.5, -0.5, -0.5, 0.5};
    double x[2 * 48];
    for (int k = 0; k < 48; ++k) x[2 * k] = 3.0 - 0.25 * k + pat[k % 4], x[2 * k + 1] = 7.0;
    tow_sig_detrend(x, 48, 2);
    for (int k = 0; k < 48; ++k) CHECK_NEAR(x[2 * k], pat[k % 4], 1e-12, "sample %d", k);
    assert_float_equal(x[1], 7.0, 0.0); /* the other channel untouched */
}

/* the zero-phase filter's gain at f/fc: 1 / (1 + (f/fc)^8), measured on a
 * long sinusoid's middle (the ends carry the start-up) */
static void test_lowpass_gain(void **st)
{
    (void)st;
    const double dt = 0.02, fc = 2.0, ratios[4] = {0.1, 0.5, 1.0, 2.0};
    enum { N = 20000 };
    double *x = malloc(N * sizeof(double));
    assert_non_null(x);
    for (int r = 0; r < 4; ++r) {
        const double f = ratios[r] * fc;
        for (int k = 0; k < N; ++k) x[k] = sin(2 * M_PI * f * k * dt);
        assert_int_equal(tow_sig_lowpass(x, N, 1, dt, fc), 0);
        double ss = 0;
        for (int k = N / 4; k < 3 * N / 4; ++k) ss += x[k] * x[k];
        const double gain = sqrt(ss / (N / 2) * 2), want = 1 / (1 + pow(ratios[r], 8));
        /* the bilinear transform warps frequency: tan(pi f dt) / tan(pi fc dt) is the true ratio */
        const double warped = tan(M_PI * f * dt) / tan(M_PI * fc * dt), want_w = 1 / (1 + pow(warped, 8));
        CHECK_NEAR(gain, want_w, 2e-3, "gain at %.1f fc (unwarped %.4f)", ratios[r], want);
    }
    assert_int_equal(tow_sig_lowpass(x, N, 1, dt, 25.0), -1); /* at Nyquist */
    free(x);
}

/* x'' + 2 zeta w x' + w^2 x = unit white noise: var x = 1 / (4 zeta w^3) */
static void test_synth_variance(void **st)
{
    (void)st;
    tow_synth_t s = {0};
    s.n_modes = 1, s.ch = 1, s.dt_s = 0.1, s.f_hz[0] = 0.2, s.zeta[0] = 0.1, s.shape[0][0] = 1, s.seed = 42;
    const size_t n = 400000; /* 8,000 cycles, 5,000 correlation times */
    double *y = malloc(n * sizeof(double));
    assert_non_null(y);
    assert_int_equal(tow_synth_make(&s, n, y, NULL), 0);
    double ss = 0;
    for (size_t k = 0; k < n; ++k) ss += y[k] * y[k];
    const double w = 2 * M_PI * 0.2;
    CHECK_REL(ss / (double)n, 1 / (4 * 0.1 * w * w * w), 0.05, "stationary variance");
    /* bad arguments refused */
    s.zeta[0] = 0;
    assert_int_equal(tow_synth_make(&s, n, y, NULL), -1);
    s.zeta[0] = 0.1, s.f_hz[0] = 3.0; /* above a quarter of 10 Hz */
    assert_int_equal(tow_synth_make(&s, n, y, NULL), -1);
    free(y);
}

/* two modes, two channels, 4,000 cycles of the slower: both found, close,
 * and their intervals cover the truth */
static void test_ssi_two_modes(void **st)
{
    (void)st;
    tow_synth_t s = {0};
    s.n_modes = 2, s.ch = 2, s.dt_s = 0.25, s.seed = 7, s.noise_frac = 0.1;
    s.f_hz[0] = 0.1, s.zeta[0] = 0.03, s.f_hz[1] = 0.3, s.zeta[1] = 0.08;
    s.shape[0][0] = 1, s.shape[0][1] = 0.6, s.shape[1][0] = 0.5, s.shape[1][1] = -1;
    const size_t n = 160000;
    double *y = malloc(n * 2 * sizeof(double));
    assert_non_null(y);
    assert_int_equal(tow_synth_make(&s, n, y, NULL), 0);
    tow_ssi_opt_t o;
    tow_ssi_defaults(&o, 0.02, 1.0, 20);
    o.order_max = 12;
    tow_ssi_result_t r;
    char why[128];
    assert_int_equal(tow_ssi_identify(y, n, 2, 0.25, &o, &r, why, sizeof why), 0);
    assert_int_equal(r.n_modes, 2);
    for (int m = 0; m < 2; ++m) {
        CHECK_REL(r.mode[m].f_hz, s.f_hz[m], 0.005, "mode %d frequency", m);
        CHECK_REL(r.mode[m].zeta, s.zeta[m], 0.10, "mode %d damping", m);
        /* one record: its interval need not cover (ident_accuracy counts how
         * often it does); it must be as wide as the record allows, at most 2.5
         * times the Au-law floor, and hold its own estimate */
        const double floor_ = tow_ssi_au_cov(s.zeta[m], n * 0.25 * s.f_hz[m]);
        printf("mode %d: f %.5f [%.5f, %.5f], zeta %.4f [%.4f, %.4f], c.o.v. %.3f, floor %.3f\n", m, r.mode[m].f_hz,
               r.mode[m].f_lo_hz, r.mode[m].f_hi_hz, r.mode[m].zeta, r.mode[m].zeta_lo, r.mode[m].zeta_hi,
               r.mode[m].zeta_cov, floor_);
        assert_true(r.mode[m].zeta_lo <= r.mode[m].zeta && r.mode[m].zeta <= r.mode[m].zeta_hi);
        assert_true(r.mode[m].zeta_cov >= 0.5 * floor_ && r.mode[m].zeta_cov <= 2.5 * floor_);
        assert_int_equal(r.mode[m].status == TOW_SSI_SHORT, 0);
        CHECK_REL(r.mode[m].cycles, n * 0.25 * r.mode[m].f_hz, 1e-12, "cycles");
    }
    assert_true(r.n_poles > 0 && r.n_orders == 6);
    tow_ssi_free(&r);
    free(y);
}

/* three free decays (a payout pulse each, different amplitude and phase),
 * two channels, noise of 3 % of the first peak, down to e^-span of the
 * slowest decay: ERA's damping within 10 % and frequency within 2 % for
 * zeta 0.05, 0.1 and 0.3, and for two modes; each with its interval from
 * the residual bootstrap, holding the estimate and the true damping */
static int decays(int n_modes, const double *P_s, const double *zeta, double dt, double noise, double span,
                  double *buf[3], size_t len[3], unsigned long long seed)
{
    unsigned long long rng = seed;
    double zmin = 1;
    for (int m = 0; m < n_modes; ++m) zmin = fmin(zmin, zeta[m] * 2 * M_PI / P_s[m]);
    const size_t n = (size_t)(span / zmin / dt);
    for (int d = 0; d < 3; ++d) {
        buf[d] = malloc(n * 2 * sizeof(double));
        if (!buf[d]) return -1;
        len[d] = n;
        for (size_t k = 0; k < n; ++k)
            for (int c = 0; c < 2; ++c) {
                double v = 0;
                for (int m = 0; m < n_modes; ++m) {
                    const double w = 2 * M_PI / P_s[m], wd = w * sqrt(1 - zeta[m] * zeta[m]), t = (double)k * dt;
                    const double amp = (1.0 + 0.4 * d) * (m ? 0.7 : 1.0) * (c ? (m ? -0.8 : 0.5) : 1.0);
                    v += amp * exp(-zeta[m] * w * t) * cos(wd * t + 0.7 * d + m);
                }
                /* uniform noise of the same RMS as a normal's of sd noise */
                const double u = (double)tc_xorshift(&rng) / 4294967296.0 - 0.5;
                buf[d][k * 2 + (size_t)c] = v + noise * u * sqrt(12.0);
            }
    }
    return 0;
}

static void test_era_decays(void **st)
{
    (void)st;
    static const double one_z[3] = {0.05, 0.1, 0.3};
    for (int cse = 0; cse < 4; ++cse) {
        const int nm = cse < 3 ? 1 : 2;
        const double P[2] = {5.0, 12.0}, z[2] = {cse < 3 ? one_z[cse] : 0.05, 0.1};
        double *buf[3];
        size_t len[3];
        assert_int_equal(decays(nm, P, z, 0.25, 0.03, 4.0, buf, len, 99u + (unsigned)cse), 0);
        tow_ssi_opt_t o;
        tow_ssi_defaults(&o, 0.03, 1.0, nm == 1 ? 12 : 26);
        o.order_max = 12;
        tow_ssi_result_t r;
        char why[128];
        const double *yy[3] = {buf[0], buf[1], buf[2]};
        assert_int_equal(tow_era_identify(yy, len, 3, 2, 0.25, &o, &r, why, sizeof why), 0);
        for (int m = 0; m < nm; ++m) {
            int best = -1;
            for (int k = 0; k < r.n_modes; ++k)
                if (best < 0 || fabs(r.mode[k].f_hz * P[m] - 1) < fabs(r.mode[best].f_hz * P[m] - 1)) best = k;
            assert_true(best >= 0);
            const tow_ssi_mode_t *x = &r.mode[best];
            printf("ERA case %d mode %d: f %.5f (true %.5f), zeta %.4f [%.4f, %.4f] (true %.3f), found in %d of %d\n",
                   cse, m, x->f_hz, 1 / P[m], x->zeta, x->zeta_lo, x->zeta_hi, z[m], x->boot_found, o.boot_n);
            CHECK_REL(x->f_hz, 1 / P[m], 0.02, "case %d mode %d frequency", cse, m);
            CHECK_REL(x->zeta, z[m], 0.10, "case %d mode %d damping", cse, m);
            assert_true(x->decay && x->status == TOW_SSI_OK);
            assert_true(x->zeta_lo <= x->zeta && x->zeta <= x->zeta_hi && x->zeta_lo < x->zeta_hi);
            assert_true(x->f_lo_hz <= x->f_hz && x->f_hz <= x->f_hi_hz);
            assert_true(x->zeta_lo <= z[m] && z[m] <= x->zeta_hi); /* each of the five holds the truth */
        }
        tow_ssi_free(&r);
        for (int d = 0; d < 3; ++d) free(buf[d]);
    }
    /* decays that run on for 12 time constants of their mode: measured, and "not enough data"
     * (TOW_ERA_SPAN), with no interval (no bootstrap: no mode within its span); without
     * intervals asked for, the same */
    for (int boot = 0; boot < 2; ++boot) {
        const double P[1] = {5.0}, z[1] = {0.1};
        double *buf[3];
        size_t len[3];
        assert_int_equal(decays(1, P, z, 0.25, 0.03, 12.0, buf, len, 7u), 0);
        tow_ssi_opt_t o;
        tow_ssi_defaults(&o, 0.03, 1.0, 12);
        o.order_max = 12;
        o.boot_n = boot ? 200 : 0;
        tow_ssi_result_t r;
        char why[128];
        const double *yy[3] = {buf[0], buf[1], buf[2]};
        assert_int_equal(tow_era_identify(yy, len, 3, 2, 0.25, &o, &r, why, sizeof why), 0);
        assert_true(r.n_modes >= 1);
        assert_true(r.mode[0].decay && r.mode[0].status == TOW_SSI_SHORT);
        assert_true(isnan(r.mode[0].zeta_lo) && isnan(r.mode[0].zeta_hi));
        CHECK_REL(r.mode[0].zeta, z[0], 0.10, "the long decays' damping, boot %d", boot);
        tow_ssi_free(&r);
        for (int d = 0; d < 3; ++d) free(buf[d]);
    }
    /* a decay too short for the block rows */
    double y1[20] = {0};
    const double *yy[1] = {y1};
    size_t n1[1] = {10};
    tow_ssi_opt_t o;
    tow_ssi_result_t r;
    char why[128];
    tow_ssi_defaults(&o, 0.03, 1.0, 12);
    assert_int_equal(tow_era_identify(yy, n1, 1, 2, 0.25, &o, &r, why, sizeof why), -1);
    assert_non_null(strstr(why, "too few"));
}

static void test_au_law(void **st)
{
    (void)st;
    CHECK_REL(tow_ssi_au_cov(0.05, 100), 1 / sqrt(2 * M_PI * 5), 1e-12, "Au's law");
    assert_true(isinf(tow_ssi_au_cov(0, 100)));
}

static void test_ssi_refusals(void **st)
{
    (void)st;
    enum { N = 4000 };
    double *y = calloc(N, sizeof(double));
    assert_non_null(y);
    for (int k = 0; k < N; ++k) y[k] = sin(0.3 * k);
    tow_ssi_opt_t o;
    tow_ssi_result_t r;
    char why[128];
    tow_ssi_defaults(&o, 0.01, 0.2, 20);
    assert_int_equal(tow_ssi_identify(y, N, 0, 1.0, &o, &r, why, sizeof why), -1);
    assert_non_null(strstr(why, "options"));
    assert_int_equal(tow_ssi_identify(y, 100, 1, 1.0, &o, &r, why, sizeof why), -1);
    assert_non_null(strstr(why, "too few"));
    y[1234] = NAN;
    assert_int_equal(tow_ssi_identify(y, N, 1, 1.0, &o, &r, why, sizeof why), -1);
    assert_string_equal(why, "sample 1234 is not finite");
    y[1234] = 0;
    o.order_max = 7; /* odd */
    assert_int_equal(tow_ssi_identify(y, N, 1, 1.0, &o, &r, why, sizeof why), -1);
    assert_null(r.poles);
    free(y);
}

/* the verdict (tow_verdict.h): models weighed on the modes all of them
 * predict. Each measurement 0.2 in [0.1, 0.3] (one deviation 0.1 / 1.645). */
static void test_verdict(void **st)
{
    (void)st;
    /* four models weighed, the fifth (keys NULL) not: its predictions, 0, count nowhere */
    static const char *const keys[TOW_VD_MODELS] = {"paper", "lumped_quasi_static", "lumped_full_drag", "heavy_wire", NULL};
    static const int family[TOW_VD_MODELS] = {0, 0, 1, 0, 1};
    const double sd = 0.1 / 1.645;
    tow_vd_obs_t o[8];
    tow_vd_t v;
    /* six modes full drag fits (0.25) and the quasi-static law does not
     * (0.05), and two only the heavy wire predicts, where it fits (0.19):
     * full drag, on the six; counting all of a model's modes instead, the
     * heavy wire's eight would have been weighed against the others' six */
    for (int i = 0; i < 8; ++i) {
        const int own = i >= 6;
        o[i] = (tow_vd_obs_t){0.2, 0.1, 0.3, {own ? NAN : 0.05, own ? NAN : 0.05, own ? NAN : 0.25, own ? 0.19 : 0.05}};
    }
    tow_vd_decide(o, 8, keys, family, &v);
    assert_string_equal(v.verdict, "lumped_full_drag");
    assert_int_equal(v.compared, 6);
    assert_int_equal(v.dof[3], 8);
    assert_int_equal(v.dof[2], 6);
    CHECK_REL(v.chi2_compared[2], 6 * pow(0.05 / sd, 2), 1e-12, "full drag on the six");
    CHECK_REL(v.chi2_compared[3], 6 * pow(0.15 / sd, 2), 1e-12, "the heavy wire on the six");
    CHECK_REL(v.chi2[3], 6 * pow(0.15 / sd, 2) + 2 * pow(0.01 / sd, 2), 1e-12, "the heavy wire on its eight");
    CHECK_REL(v.limit99[3], tow_vd_chi2_99(8), 1e-15, "its 99 %% point");
    assert_int_equal(v.dof[4], 0);
    /* the best on the compared modes fits badly on its own: neither */
    for (int i = 0; i < 6; ++i) o[i].pred[2] = 0.5;
    tow_vd_decide(o, 6, keys, family, &v);
    assert_string_equal(v.verdict, "neither");
    assert_int_equal(v.best, 0);
    /* the best on the compared modes (the paper, 0.19) misses the two only it predicts (0.6):
     * the best of its family that fits its own modes is named (the lumped quasi-static wire,
     * 0.185, before the heavy wire's 0.3, which fits too); full drag (0.45) stays apart */
    for (int i = 0; i < 8; ++i) {
        const int own = i >= 6;
        o[i] = (tow_vd_obs_t){0.2, 0.1, 0.3, {own ? 0.6 : 0.19, own ? NAN : 0.185, own ? NAN : 0.45, own ? NAN : 0.3}};
    }
    tow_vd_decide(o, 8, keys, family, &v);
    assert_string_equal(v.verdict, "lumped_quasi_static");
    assert_int_equal(v.best, 1);
    assert_true(v.chi2_compared[0] < v.chi2_compared[1] && v.chi2[0] > v.limit99[0]);
    assert_true(v.chi2[3] <= v.limit99[3] && v.chi2_compared[3] > v.chi2_compared[1]);
    /* no other of its family fits its own: neither, though full drag fits (another family) */
    for (int i = 0; i < 6; ++i) o[i].pred[1] = o[i].pred[3] = 0.45, o[i].pred[2] = 0.3;
    tow_vd_decide(o, 8, keys, family, &v);
    assert_true(v.chi2_compared[0] < v.chi2_compared[2] && v.chi2[2] <= v.limit99[2]);
    assert_string_equal(v.verdict, "neither");
    /* the lumped quasi-static wire best on the six (2 deviations each) and above its 99 % point;
     * the paper worse there (2.24 each, 30 in all) but within its own 99 % point over 26 modes, its
     * 20 lateral ones spot on: it does not fit the six that weigh, so neither */
    tow_vd_obs_t w[26];
    for (int i = 0; i < 26; ++i) {
        const int own = i >= 6;
        w[i] = (tow_vd_obs_t){0.2, 0.1, 0.3, {own ? 0.2 : 0.2 + sqrt(5.0) * sd, own ? NAN : 0.2 + 2 * sd,
                                              own ? NAN : 0.6, own ? NAN : 0.6}};
    }
    tow_vd_decide(w, 26, keys, family, &v);
    assert_int_equal(v.best, 1);
    assert_true(v.chi2[1] > v.limit99[1] && v.chi2[0] <= v.limit99[0] && v.chi2_compared[0] > tow_vd_chi2_99(6));
    assert_string_equal(v.verdict, "neither");
    /* the drag laws as close as each other (0.25 and 0.15): not enough data */
    for (int i = 0; i < 6; ++i) o[i].pred[0] = o[i].pred[1] = o[i].pred[3] = 0.15, o[i].pred[2] = 0.25;
    tow_vd_decide(o, 6, keys, family, &v);
    assert_string_equal(v.verdict, "not enough data");
    /* within a family the best is named, the drag laws apart */
    for (int i = 0; i < 6; ++i) o[i].pred[0] = 0.05, o[i].pred[1] = 0.19, o[i].pred[3] = 0.17, o[i].pred[2] = 0.5;
    tow_vd_decide(o, 6, keys, family, &v);
    assert_string_equal(v.verdict, "lumped_quasi_static");
    /* no mode every model predicts: not enough data, whatever each fits */
    for (int i = 0; i < 6; ++i)
        for (int m = 0; m < TOW_VD_MODELS; ++m) o[i].pred[m] = m == i % TOW_VD_MODELS ? 0.2 : NAN;
    tow_vd_decide(o, 6, keys, family, &v);
    assert_string_equal(v.verdict, "not enough data");
    assert_int_equal(v.compared, 0);
    assert_int_equal(v.best, -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resample_line_and_gap), cmocka_unit_test(test_detrend_removes_a_line),
        cmocka_unit_test(test_lowpass_gain),          cmocka_unit_test(test_synth_variance),
        cmocka_unit_test(test_ssi_two_modes),         cmocka_unit_test(test_era_decays),
        cmocka_unit_test(test_au_law),
        cmocka_unit_test(test_ssi_refusals),           cmocka_unit_test(test_verdict),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
