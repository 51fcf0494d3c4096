/* test_table.c - the float tables against the exact path, off the nodes,
 * and the lookup's envelope and bad-input behaviour. */
#include "tcheck.h"

#include <stdlib.h>

#include "tow_search.h"
#include "ref_advise.h"
#include "ref_exact.h"

#define DEG (M_PI / 180.0)

/* Dense grid placed between the nodes: 241 phi values (not multiples of
 * 2.5 deg) x 733 ln-sigma values (not multiples of DU) over the envelope. */
#define NPHI 241
#define NSIG 733

static double grid_phi(int i) { return (double)(float)(60.0 * i / NPHI * DEG); }
static double grid_sigma(int j)
{
    double s = exp(log(0.3) + log(1000.0) * j / NSIG);
    return (double)(float)fmin(fmax(s, 0.3), 300.0);
}

/* B, p, q, beta, RHS(51) within 1e-4 relative. p and q pass through zero
 * (b1 changes sign for long wires above ~12 deg), so their error is judged
 * against B - A = p + q, the scale of the pair; RHS(51) = B (1 + w t/(2-t))
 * passes through zero too when w = (z_w - k_D)/k_D is large (the low-drag
 * body, w = 30, where t < 0), so it is judged against max(|RHS|, B). */
static void test_interp_accuracy(void **state)
{
    (void)state;
    /* bodies: the paper's (w = 9), a low-drag one (w = 30) and w = 1 */
    const ref_body_t bodies[3] = {{0.05, 0.5, 1.5, 100}, {0.016, 0.5, 1.5, 100}, {0.25, 0.5, 1.5, 100}};
    double worst[5] = {0}, at_phi[5] = {0}, at_sig[5] = {0};
    const char *name[5] = {"B", "p", "q", "beta", "RHS(51)"};
    for (int i = 0; i <= NPHI; ++i) {
        for (int j = 0; j <= NSIG; ++j) {
            double phi = grid_phi(i), sg = grid_sigma(j);
            tow_wire_t w;
            ref_wire_t x;
            assert_int_equal(tow_table_lookup((float)phi, (float)sg, &w), TOW_OK);
            assert_int_equal(ref_wire_from_sigma(phi, sg, &x), 0);
            float beta = tow_beta_of_sigma(tanf((float)phi), (float)sg);
            double scale = x.B - x.A;
            double e[5] = {fabs(w.B - x.B) / x.B, fabs(w.p - x.p) / fmax(fabs(x.p), scale),
                           fabs(w.q - x.q) / fmax(fabs(x.q), scale), fabs(beta - x.beta) / x.beta, 0};
            for (int b = 0; b < 3; ++b) {
                tow_body_nd_t fb = {(float)bodies[b].k_d, (float)bodies[b].z_w, (float)bodies[b].m_q, 100.0f};
                double r = ref_rhs51(&x, &bodies[b]);
                e[4] = fmax(e[4], fabs(tow_rhs51(&w, &fb) - r) / fmax(fabs(r), x.B));
            }
            for (int k = 0; k < 5; ++k) {
                if (e[k] > worst[k]) {
                    worst[k] = e[k];
                    at_phi[k] = phi / DEG;
                    at_sig[k] = sg;
                }
            }
        }
    }
    for (int k = 0; k < 5; ++k) {
        printf("interpolation: %-8s max rel error %.3g at phi %.2f deg, sigma %.4g\n", name[k],
               worst[k], at_phi[k], at_sig[k]);
        CHECK_NEAR(worst[k], 0.0, 1e-4, "%s over the envelope", name[k]);
    }
}

/* The scans' columns (phi interpolation only, at the column's sigma)
 * against the exact path. */
static void test_columns(void **state)
{
    (void)state;
    double worst = 0;
    for (int i = 0; i <= NPHI; ++i) {
        tow_phi_w_t pw;
        double phi = grid_phi(i);
        assert_int_equal(tow_table_phi_weights((float)phi, &pw), TOW_OK);
        for (int col = TOW_TBL_COL_LO; col <= TOW_TBL_COL_HI; ++col) {
            float v[TOW_TBL_NQ];
            ref_wire_t x;
            assert_int_equal(tow_table_column(&pw, col, v), TOW_OK);
            for (int q = 0; q < TOW_Q_T; ++q) v[q] = expf(v[q]);
            ref_wire_from_sigma(phi, (double)tow_table_sigma_of_col(col), &x);
            worst = fmax(worst, fabs(v[TOW_Q_A1] - x.a1) / x.a1);
            worst = fmax(worst, fabs(v[TOW_Q_B2] - x.b2) / x.b2);
            worst = fmax(worst, fabs(v[TOW_Q_P] - x.P) / x.P);
            worst = fmax(worst, fabs(v[TOW_Q_B] - x.B) / x.B);
        }
    }
    printf("columns: max rel error %.3g\n", worst);
    CHECK_NEAR(worst, 0.0, 1e-4, "columns a1, b2, P, B");
}

/* s_min by (51) within 1e-3 of the exact path, and the exact lower limit
 * never below the exact path's (and within 0.3 % above it). */
static void test_limits_vs_exact(void **state)
{
    (void)state;
    const ref_body_t bodies[4] = {
        {0.0496, 0.496, 1.49, 100.0}, {0.03, 0.6, 1.2, 250.0}, {0.08, 0.4, 2.0, 40.0}, {0.05, 0.5, 1.5, 20.0}};
    double worst51 = 0, worst_ex = 0;
    int n51 = 0, nex = 0;
    for (int b = 0; b < 4; ++b) {
        tow_body_nd_t fb = {(float)bodies[b].k_d, (float)bodies[b].z_w, (float)bodies[b].m_q,
                            (float)bodies[b].mu_mw};
        for (int i = 0; i <= 60; ++i) {
            double phi = (double)(float)(i * 0.98 * DEG);
            for (int m = 0; m < 3; ++m) {
                double margin = 0.25 * m;
                tow_long_limits_t L;
                double s51, sex;
                assert_int_equal(tow_long_limits((float)phi, &fb, (float)margin, &L), TOW_OK);
                ref_long_limits(phi, &bodies[b], margin, 4000, &s51, &sex);
                if (isfinite(s51)) {
                    assert_true(isfinite(L.sigma51));
                    worst51 = fmax(worst51, fabs(L.sigma51 - s51) / s51);
                    ++n51;
                } else {
                    /* same verdict: none inside (NaN) or none stable (INF) */
                    assert_int_equal(isnan(s51), isnan(L.sigma51));
                    assert_int_equal(isinf(s51), isinf(L.sigma51));
                }
                if (isfinite(sex)) {
                    assert_true(isfinite(L.sigma_exact));
                    assert_true(L.sigma_exact >= sex); /* never below the exact limit */
                    worst_ex = fmax(worst_ex, (L.sigma_exact - sex) / sex);
                    ++nex;
                } else {
                    assert_int_equal(isnan(sex), isnan(L.sigma_exact));
                    assert_int_equal(isinf(sex), isinf(L.sigma_exact));
                }
            }
        }
    }
    printf("limits: (51) %d cases, worst %.3g rel; exact %d cases, at most %.3g above\n", n51,
           worst51, nex, worst_ex);
    assert_true(n51 > 400 && nex > 400);
    CHECK_NEAR(worst51, 0.0, 1e-3, "s_min by (51)");
    CHECK_NEAR(worst_ex, 0.0, 3e-3, "exact lower limit above the exact path");
}

/* Out of the envelope and bad input: a status, NaN out, never a clamp. */
/* The scan against a dense exact scan on random bodies: low drag and small
 * mu m_w included, where the sextic has several crossings and bands of
 * instability narrower than a table cell. The advised exact limit is never
 * below the exact path's last crossing; both agree on "none" and "none
 * stable". Also: the table's logarithms stay inside the range that
 * tow_exp_lanes computes exactly (+-40, see tow_math.h). */
static double urand01(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return (double)((*s >> 8) & 0xFFFFFFu) / 16777216.0;
}

static void test_limits_random_bodies(void **state)
{
    (void)state;
    /* TOW_RANDOM_BODIES / TOW_RANDOM_SEED run a longer search (the README's
     * 4 x 30,000: seeds 777, 991, 424242, 5150) */
    const char *en = getenv("TOW_RANDOM_BODIES"), *es = getenv("TOW_RANDOM_SEED");
    const int cases = en ? atoi(en) : 1200;
    unsigned seed = es ? (unsigned)strtoul(es, NULL, 10) : 20261213u;
    int n = 0, finite = 0, multi = 0, finite51 = 0, finite51w = 0;
    double worst = 0.0, worst51 = 0.0, worst51w = 0.0;
    for (int i = 0; i < TOW_TBL_NP; ++i)
        for (int q = TOW_Q_A1; q <= TOW_Q_B; ++q)
            for (int j = 0; j < TOW_TBL_NU; ++j) assert_true(fabsf(tow_wire_tbl[i][q][j]) < 40.0f);
    for (int c = 0; c < cases; ++c) {
        ref_body_t xb = {exp(log(0.005) + urand01(&seed) * log(40.0)), 0.1 + 1.9 * urand01(&seed),
                        0.2 + 3.8 * urand01(&seed), exp(log(3.0) + urand01(&seed) * log(400.0 / 3.0))};
        double phi = (double)(float)(60.0 * urand01(&seed) * DEG), s51, sex;
        tow_body_nd_t fb = {(float)xb.k_d, (float)xb.z_w, (float)xb.m_q, (float)xb.mu_mw};
        tow_long_limits_t L;
        xb.k_d = fb.k_d; /* the same body in both paths */
        xb.z_w = fb.z_w;
        xb.m_q = fb.m_q;
        xb.mu_mw = fb.mu_mw;
        assert_int_equal(tow_long_limits((float)phi, &fb, 0.0f, &L), TOW_OK);
        ref_long_limits(phi, &xb, 0.0, 3000, &s51, &sex);
        ++n;
        /* (51) too: within 1e-3 of the exact path, reported apart for low-drag
         * bodies (w = (z_w - k_D) / k_D of 25 and more), where RHS(51) = B (1
         * + w t / (2 - t)) passes zero near the crossing and crossing_direct
         * must leave the log margin to crossing() (TOW_LOG_SPAN) */
        if (isfinite(s51)) {
            const double e51 = fabs(L.sigma51 - s51) / s51, w = (xb.z_w - xb.k_d) / xb.k_d;
            if (!(e51 <= 1e-3)) {
                print_error("case %d: (51) limit %.6g vs the exact path's %.6g (k_D %.4g z_w %.4g m_q %.4g mu %.4g phi %.4g deg)\n",
                            c, (double)L.sigma51, s51, xb.k_d, xb.z_w, xb.m_q, xb.mu_mw, phi / DEG);
                fail();
            }
            if (w < 25.0) {
                worst51 = fmax(worst51, e51);
                ++finite51;
            } else {
                worst51w = fmax(worst51w, e51);
                ++finite51w;
            }
        } else {
            assert_int_equal(isnan(s51), isnan(L.sigma51));
            assert_int_equal(isinf(s51), isinf(L.sigma51));
        }
        if (isfinite(sex)) {
            if (!(L.sigma_exact >= sex)) {
                print_error("case %d: exact limit %.6g below the exact path's %.6g (k_D %.4g z_w %.4g m_q %.4g mu %.4g phi %.4g deg)\n",
                            c, (double)L.sigma_exact, sex, xb.k_d, xb.z_w, xb.m_q, xb.mu_mw, phi / DEG);
                fail();
            }
            worst = fmax(worst, (L.sigma_exact - sex) / sex);
            ++finite;
            if (sex > 1.5 * s51 || xb.mu_mw < 50.0) ++multi;
        } else {
            assert_int_equal(isnan(sex), isnan(L.sigma_exact));
            assert_int_equal(isinf(sex), isinf(L.sigma_exact));
        }
    }
    printf("random bodies: %d cases, %d with an exact limit in the table (%d with mu m_w < 50 or the exact limit "
           "far above (51)), advised at most %.3g above\n",
           n, finite, multi, worst);
    printf("random bodies: (51) limit within %.3g in %d cases with w < 25, within %.3g in %d with w >= 25\n",
           worst51, finite51, worst51w, finite51w);
    assert_true(finite > cases / 2 && multi > cases / 6);
    CHECK_NEAR(worst, 0.0, 3e-3, "exact lower limit above the exact path");
}

/* A body for the tests below: the scan's limits against the dense exact
 * scan (4000 points). Where the exact path finds a limit: the exact limit
 * never below it and at most 3e-3 above, (51) within 1e-3; where it finds
 * none (NaN) or none stable (INF), the scan says the same. The exact
 * path's values go to *s51, *sex. */
typedef struct {
    float k_d, z_w, m_q, mu, phi;
} limit_case_t;

static void check_limits(const char *what, int c, const limit_case_t *lc, double *s51, double *sex)
{
    tow_body_nd_t fb = {lc->k_d, lc->z_w, lc->m_q, lc->mu};
    ref_body_t xb = {lc->k_d, lc->z_w, lc->m_q, lc->mu};
    tow_long_limits_t L;
    assert_int_equal(tow_long_limits(lc->phi, &fb, 0.0f, &L), TOW_OK);
    ref_long_limits(lc->phi, &xb, 0.0, 4000, s51, sex);
    printf("%s %d: (51) %.6g vs %.6g, exact %.6g vs %.6g\n", what, c, (double)L.sigma51, *s51,
           (double)L.sigma_exact, *sex);
    if (isfinite(*sex)) {
        assert_true(L.sigma_exact >= *sex);
        CHECK_NEAR((L.sigma_exact - *sex) / *sex, 0.0, 3e-3, "exact limit above the exact path");
    } else {
        assert_int_equal(isnan(*sex), isnan(L.sigma_exact));
        assert_int_equal(isinf(*sex), isinf(L.sigma_exact));
    }
    if (isfinite(*s51)) {
        CHECK_NEAR((L.sigma51 - *s51) / *s51, 0.0, 1e-3, "(51) limit");
    } else {
        assert_int_equal(isnan(*s51), isnan(L.sigma51));
        assert_int_equal(isinf(*s51), isinf(L.sigma51));
    }
}

/* Bodies (found by searching random ones) that take the scan's rarer
 * paths, each against the dense exact scan: A, the sextic's measures dip
 * in a cell whose ends both hold; B, the four samples around the cubic's
 * root miss the sextic's crossing, so the cell is worked out from scratch;
 * C, the (51) margin dips in a cell whose ends hold (the sextic is stable
 * over the whole table there); D, a band of the sextic 1.7 % wide that ends
 * just below a column (found by the 30,000-body run: the cubic puts its
 * least value on the column itself); E, D5 only touching zero inside a
 * cell (least value -2e-7: marginal, but unstable by the exact path).
 * They print as cases 0 to 4. */
static void test_limits_rare_paths(void **state)
{
    (void)state;
    const limit_case_t cs[5] = {{0.0186308622f, 0.280184656f, 1.02528477f, 24.0494099f, 0.282011837f},
                                {0.0104637295f, 0.704366267f, 0.893790185f, 377.083649f, 1.00722861f},
                                {0.13740699f, 0.659006953f, 3.75373483f, 4.63465834f, 0.0599102639f},
                                {0.173239604f, 0.188261375f, 0.613535583f, 298.429535f, 0.0159593672f},
                                {0.0471504331f, 0.20828785f, 2.25558233f, 307.423126f, 1.01426399f}};
    for (int c = 0; c < 5; ++c) {
        double s51, sex;
        check_limits("rare path", c, &cs[c], &s51, &sex);
        assert_true(isfinite(s51));
        if (c != 2) {
            assert_true(isfinite(sex));
        } else {
            assert_true(isnan(sex)); /* C: the sextic holds over the table */
        }
    }
}

/* Bodies outside what the certificate of the table's top assumes (z_w or
 * m_q negative: a coefficient of the sextic no longer grows with a1, b2)
 * are scanned column by column, and still agree with the dense exact
 * scan; and the envelope's edges: phi 0 and 60 deg. */
static void test_limits_unusual_bodies(void **state)
{
    (void)state;
    /* the last: z_w below k_D (w < 0), where the (51) certificate bounds
     * F at t = -1 */
    const limit_case_t cs[6] = {{0.05f, 0.5f, -0.3f, 100.0f, 0.2f},
                                {0.05f, -0.1f, 1.5f, 100.0f, 0.2f},
                                {0.02f, 0.3f, 1.0f, 30.0f, 0.0f},
                                {0.05f, 0.5f, 1.5f, 100.0f, (float)(60.0 * DEG)},
                                {0.01f, 0.2f, 0.5f, 8.0f, 0.5f},
                                {0.3f, 0.2f, 1.5f, 20.0f, 0.3f}};
    for (int c = 0; c < 6; ++c) {
        double s51, sex;
        check_limits("unusual body", c, &cs[c], &s51, &sex);
    }
}

/* What the scan's top-of-table certificate (tow_search.c) rests on:
 * a1, b2, P and B, as the interpolated table gives them, fall strictly
 * with sigma at every phi: checked on 1201 phi values (0.05 deg apart) at
 * nine points per cell of every column stencil. */
static void test_table_monotone(void **state)
{
    (void)state;
    long n = 0;
    double least = 1e30;
    for (int i = 0; i <= 1200; ++i) {
        tow_phi_w_t pw;
        float g4[TOW_TBL_NQ][TOW_BLK];
        assert_int_equal(tow_table_phi_weights((float)(i * 0.05 * DEG), &pw), TOW_OK);
        for (int q = TOW_Q_A1; q <= TOW_Q_B; ++q) {
            double prev = INFINITY;
            for (int j = TOW_TBL_COL_LO; j < TOW_TBL_NU - 2; ++j) { /* cell [j, j + 1], stencil j - 1 .. j + 2 */
                assert_int_equal(tow_table_block(&pw, j - 1, g4), TOW_OK);
                for (int k = (j == TOW_TBL_COL_LO) ? 0 : 1; k <= 8; ++k) {
                    float w[4];
                    tow_lagrange4(1.0f + 0.125f * (float)k, w);
                    const double v = w[0] * g4[q][0] + w[1] * g4[q][1] + w[2] * g4[q][2] + w[3] * g4[q][3];
                    if (!(v < prev)) {
                        print_error("quantity %d not falling at phi %.2f deg, cell %d, eighth %d\n", q, i * 0.05, j, k);
                        fail();
                    }
                    if (prev < INFINITY) least = fmin(least, prev - v);
                    prev = v;
                    ++n;
                }
            }
        }
    }
    printf("table monotone: %ld points, least fall per eighth of a cell %.3g (in ln)\n", n, least);
    /* t = p / (p + q) along sigma, at every phi: it falls, or falls and
     * then rises, never the other way round, so over any range its largest
     * value is at an end (the (51) certificate in tow_search.c) */
    long nt = 0;
    for (int i = 0; i <= 1200; ++i) {
        tow_phi_w_t pw;
        float g4[TOW_TBL_NQ][TOW_BLK];
        assert_int_equal(tow_table_phi_weights((float)(i * 0.05 * DEG), &pw), TOW_OK);
        double prev = NAN;
        bool rising = false;
        for (int j = TOW_TBL_COL_LO; j < TOW_TBL_NU - 2; ++j) {
            assert_int_equal(tow_table_block(&pw, j - 1, g4), TOW_OK);
            for (int k = (j == TOW_TBL_COL_LO) ? 0 : 1; k <= 8; ++k) {
                float w[4];
                tow_lagrange4(1.0f + 0.125f * (float)k, w);
                const float v = w[0] * g4[TOW_Q_T][0] + w[1] * g4[TOW_Q_T][1] +
                                w[2] * g4[TOW_Q_T][2] + w[3] * g4[TOW_Q_T][3];
                if (v > prev) rising = true;
                if (rising && v < prev) {
                    print_error("t has a maximum at phi %.2f deg, cell %d, eighth %d\n", i * 0.05, j, k);
                    fail();
                }
                prev = v;
                ++nt;
            }
        }
    }
    printf("t falls, or falls then rises, along sigma: %ld points\n", nt);
}

/* The slopes tow_table_lookup_bt gives (V_min's Newton steps use them)
 * against central differences of the exact path in double: d(ln B) and
 * dt along phi and ln(sigma), on a grid off the nodes. Judged against
 * max(|slope|, 1): t's slope passes through zero. */
static double exact_lnb_t(double phi, double lns, double *t)
{
    ref_wire_t x;
    assert_int_equal(ref_wire_from_sigma(phi, exp(lns), &x), 0);
    *t = x.p / (x.p + x.q);
    return log(x.B);
}

static void test_lookup_slopes(void **state)
{
    (void)state;
    double worst[4] = {0};
    const char *name[4] = {"d ln B/d phi", "d ln B/d ln s", "dt/d phi", "dt/d ln s"};
    const double h = 1e-5;
    for (int i = 1; i < NPHI; i += 4) {
        for (int j = 1; j < NSIG; j += 6) {
            const double phi = grid_phi(i), lns = log(grid_sigma(j));
            float B, t, gr[4];
            double tp, tm, up, um, ex[4];
            assert_int_equal(tow_table_lookup_bt((float)phi, (float)exp(lns), &B, &t, gr), TOW_OK);
            ex[0] = (exact_lnb_t(phi + h, lns, &tp) - exact_lnb_t(phi - h, lns, &tm)) / (2 * h);
            ex[2] = (tp - tm) / (2 * h);
            ex[1] = (exact_lnb_t(phi, lns + h, &up) - exact_lnb_t(phi, lns - h, &um)) / (2 * h);
            ex[3] = (up - um) / (2 * h);
            for (int k = 0; k < 4; ++k) {
                worst[k] = fmax(worst[k], fabs(gr[k] - ex[k]) / fmax(fabs(ex[k]), 1.0));
            }
        }
    }
    for (int k = 0; k < 4; ++k) {
        printf("slope: %-14s max error %.3g\n", name[k], worst[k]);
        CHECK_NEAR(worst[k], 0.0, 1e-3, "%s", name[k]); /* measured 5.2e-4 */
    }
}

/* eq (5) and (8) in float against the exact path over the envelope's
 * angles and depths; tan phi < 0 takes the plain asinh difference. */
static void test_shape_formulas(void **state)
{
    (void)state;
    double e_beta = 0.0, e_sig = 0.0;
    for (int i = 0; i <= 120; ++i) {
        const double phi = i * 0.5 * DEG;
        for (int j = 0; j <= 200; ++j) {
            const double sg = 0.01 * pow(1e5, j / 200.0); /* 0.01 .. 1000 */
            const double bx = ref_beta_of_sigma(phi, sg);
            const float bf = tow_beta_of_sigma(tanf((float)phi), (float)sg);
            e_beta = fmax(e_beta, fabs(bf - bx) / bx);
            const double sx = ref_sigma_of_beta(phi, bx);
            const float sf = tow_sigma_of_beta(sinf((float)phi), cosf((float)phi), (float)bx);
            e_sig = fmax(e_sig, fabs(sf - sx) / sx);
        }
    }
    printf("eq (5) beta of sigma: max rel error %.3g; eq (8) sigma of beta: %.3g\n", e_beta, e_sig);
    CHECK_NEAR(e_beta, 0.0, 2e-6, "beta of sigma");
    CHECK_NEAR(e_sig, 0.0, 2e-6, "sigma of beta");
    const double bneg = asinh(2.0 - 0.5) - asinh(-0.5);
    CHECK_REL(tow_beta_of_sigma(-0.5f, 2.0f), bneg, 1e-6, "tan phi < 0");
    assert_true(tow_sigma_of_beta(0.3f, 0.95f, 0.0f) == 0.0f);
}

static void test_lookup_bad_input(void **state)
{
    (void)state;
    tow_wire_t w;
    const float phi_ok = 0.1f, sig_ok = 2.0f;
    assert_int_equal(tow_table_lookup(phi_ok, sig_ok, &w), TOW_OK);
    assert_true(w.B > 0.0f);
    struct {
        float phi, sigma;
        tow_status_t st;
    } rows[] = {
        {NAN, sig_ok, TOW_ERR_ARG},           {phi_ok, NAN, TOW_ERR_ARG},
        {INFINITY, sig_ok, TOW_ERR_ARG},      {phi_ok, -INFINITY, TOW_ERR_ARG},
        {-0.01f, sig_ok, TOW_ERR_PHI},        {(float)(60.01 * DEG), sig_ok, TOW_ERR_PHI},
        {phi_ok, 0.2999f, TOW_ERR_SIGMA_LOW}, {phi_ok, 0.0f, TOW_ERR_SIGMA_LOW},
        {phi_ok, -1.0f, TOW_ERR_SIGMA_LOW},   {phi_ok, 300.1f, TOW_ERR_SIGMA_HIGH},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; ++i) {
        w.B = 1.0f;
        assert_int_equal(tow_table_lookup(rows[i].phi, rows[i].sigma, &w), rows[i].st);
        assert_true(isnan(w.B) && isnan(w.p) && isnan(w.q) && isnan(w.A) && isnan(w.a1));
        float B = 1.0f, t = 1.0f, gr[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        assert_int_equal(tow_table_lookup_bt(rows[i].phi, rows[i].sigma, &B, &t, NULL), rows[i].st);
        assert_true(isnan(B) && isnan(t));
        B = t = 1.0f;
        assert_int_equal(tow_table_lookup_bt(rows[i].phi, rows[i].sigma, &B, &t, gr), rows[i].st);
        assert_true(isnan(B) && isnan(t) && isnan(gr[0]) && isnan(gr[1]) && isnan(gr[2]) && isnan(gr[3]));
    }
    assert_int_equal(tow_table_lookup(phi_ok, sig_ok, NULL), TOW_ERR_ARG);
    /* the envelope edges themselves are inside */
    assert_int_equal(tow_table_lookup(0.0f, TOW_TBL_SIGMA_LO, &w), TOW_OK);
    assert_int_equal(tow_table_lookup((float)(60.0 * DEG), TOW_TBL_SIGMA_HI, &w), TOW_OK);
    /* phi weights and columns */
    tow_phi_w_t pw;
    float g[TOW_TBL_NQ];
    assert_int_equal(tow_table_phi_weights(NAN, &pw), TOW_ERR_ARG);
    assert_int_equal(tow_table_phi_weights(0.1f, NULL), TOW_ERR_ARG);
    assert_int_equal(tow_table_phi_weights(2.0f, &pw), TOW_ERR_PHI);
    assert_int_equal(tow_table_phi_weights(0.1f, &pw), TOW_OK);
    assert_int_equal(tow_table_column(&pw, -1, g), TOW_ERR_RANGE);
    assert_true(isnan(g[0]));
    assert_int_equal(tow_table_column(&pw, TOW_TBL_NU, g), TOW_ERR_RANGE);
    assert_true(isnan(tow_table_sigma_of_col(TOW_TBL_NU)));
    /* limits */
    tow_long_limits_t L;
    tow_body_nd_t b = {0.05f, 0.5f, 1.5f, 100.0f};
    assert_int_equal(tow_long_limits(NAN, &b, 0.0f, &L), TOW_ERR_ARG);
    assert_true(isnan(L.sigma51) && isnan(L.sigma_exact));
    assert_int_equal(tow_long_limits(1.2f, &b, 0.0f, &L), TOW_ERR_PHI);
    b.mu_mw = NAN;
    assert_int_equal(tow_long_limits(0.1f, &b, 0.0f, &L), TOW_ERR_ARG);
}

/* Routh array against the double Hurwitz test on random polynomials with
 * known roots (products of stable and unstable factors). */
static void test_routh(void **state)
{
    (void)state;
    unsigned seed = 12345;
    int agree = 0;
    for (int n = 0; n < 20000; ++n) {
        double c[7] = {1, 0, 0, 0, 0, 0, 0}, re[3], im[3];
        bool stable = true;
        for (int k = 0; k < 3; ++k) {
            seed = seed * 1103515245u + 12345u;
            re[k] = ((seed >> 8) % 2000) / 1000.0 - 0.15; /* mostly negative real parts */
            seed = seed * 1103515245u + 12345u;
            im[k] = ((seed >> 8) % 3000) / 300.0;
            double sr = -re[k];
            if (sr <= 0) stable = false;
            /* factor x^2 + 2 sr x + (sr^2 + im^2) */
            double f[3] = {sr * sr + im[k] * im[k], 2 * sr, 1};
            double r[7] = {0};
            for (int i = 0; i <= 2 * k; ++i)
                for (int j = 0; j < 3; ++j) r[i + j] += c[i] * f[j];
            for (int i = 0; i < 7; ++i) c[i] = r[i];
        }
        if (fabs(re[0]) < 0.02 || fabs(re[1]) < 0.02 || fabs(re[2]) < 0.02) continue; /* marginal */
        float cf[7];
        for (int i = 0; i < 7; ++i) cf[i] = (float)c[i];
        assert_int_equal(tow_routh_stable(cf, 6), stable);
        assert_int_equal(ref_hurwitz_stable(c, 6), stable);
        ++agree;
    }
    assert_true(agree > 10000);
    float q[5] = {1, 2, 3, 2, 1}; /* (x^2 + x + 1)^2: stable */
    assert_true(tow_routh_stable(q, 4));
    q[1] = -2; /* (x^2 - x + 1)^2 */
    q[3] = -2;
    assert_false(tow_routh_stable(q, 4));
    assert_false(tow_routh_stable(q, 5)); /* only 4 and 6 are supported */
    assert_false(tow_routh_stable(NULL, 6));
    float nanc[7] = {1, 1, 1, NAN, 1, 1, 1};
    assert_false(tow_routh_stable(nanc, 6));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_interp_accuracy), cmocka_unit_test(test_columns),
        cmocka_unit_test(test_limits_vs_exact), cmocka_unit_test(test_limits_random_bodies),
        cmocka_unit_test(test_limits_rare_paths), cmocka_unit_test(test_limits_unusual_bodies),
        cmocka_unit_test(test_table_monotone),
        cmocka_unit_test(test_lookup_slopes), cmocka_unit_test(test_shape_formulas),
        cmocka_unit_test(test_lookup_bad_input),
        cmocka_unit_test(test_routh),
    };
    return cmocka_run_group_tests_name("table", tests, NULL, NULL);
}
