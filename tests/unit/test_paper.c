/* test_paper.c - the exact path and the float core against R&M 1312's tables.
 *
 * Rule for a printed value: it agrees when |exact - printed| <= max(half a
 * unit of the last printed digit, 1 % of the value). The 1 % is the
 * working accuracy of Glauert's 1930 hand computation (three figures; the
 * paper warns Delta is hard to get accurately below sigma = 1): judged by
 * half a unit alone, about 70 of Table 3's 168 cells are 0.1 to 0.5 % off,
 * uniformly, which is slide-rule rounding, not a formula difference. Every
 * cell outside the rule is listed below with what is known of it; the
 * listing test asserts the deviation itself, so neither a wrong formula
 * nor a changed table can pass silently.
 */
#include "tcheck.h"

#include <stdlib.h>
#include <string.h>

#include "paper_tables.h"
#include "tow_search.h"
#include "ref_exact.h"

#define DEG (M_PI / 180.0)

static double half_unit(const char *s)
{
    const char *d = strchr(s, '.');
    int n = d ? (int)strlen(d + 1) : 0;
    return 0.5 * pow(10.0, -n);
}

static double rule_tol(const char *printed)
{
    return fmax(half_unit(printed), 0.01 * fabs(atof(printed)));
}

static void t3_exact(int row, double v[10])
{
    ref_wire_t w;
    assert_int_equal(ref_wire_from_beta(atof(paper_t3[row][0]) * DEG, atof(paper_t3[row][1]), &w), 0);
    v[0] = v[1] = 0.0;
    v[2] = w.alpha;
    v[3] = w.sigma;
    v[4] = w.a1;
    v[5] = w.b1;
    v[6] = w.a2;
    v[7] = w.b2;
    v[8] = w.S;
    v[9] = w.P;
}

/* Table 3 cells outside the rule. exact: an independent value where one is
 * published (the configuration's reproductions), else NAN (then only the deviation is
 * asserted, from this file's exact path). */
typedef struct {
    int row, col;
    double exact, dev_lo, dev_hi; /* deviation (printed - exact)/exact, in % */
    const char *why;
} slip_t;

static const slip_t t3_slips[] = {
    {3, 4, 3.363, -3.0, -2.6, "phi 0, b/c 1.25, a1 printed 3.27: misprint (the paper, docs/design.md: exact 3.363)"},
    {20, 5, 1.49, 890.0, 910.0, "phi 10, b/c 2.00, b1 printed 14.9: misprint (the paper, docs/design.md: exact 1.49)"},
    {8, 9, 49.92, 6.6, 6.9, "phi 5, b/c 0.75, P printed 53.3: slip (the paper, docs/design.md: exact 49.92)"},
    {7, 9, NAN, -1.9, -1.6, "phi 5, b/c 0.50, P printed 217.6: slip in a small difference (SPEC: 'mostly P')"},
    {9, 9, NAN, 2.1, 2.4, "phi 5, b/c 1.00, P printed 18.9: slip"},
    {15, 9, NAN, 1.7, 2.0, "phi 10, b/c 0.75, P printed 53.5: slip"},
};
#define N_T3_SLIPS (sizeof t3_slips / sizeof t3_slips[0])
/* the paper, docs/design.md counts "seven more cells 1-7 % off" at phi 5 and 10 deg; beside the
 * four above, the exact path finds phi 5 b/c 0.75 a1 (0.99 %) and phi 5
 * b/c 1.50 P (0.98 %) at the 1 % line: they pass the rule and are not listed. */

static bool is_t3_slip(int row, int col)
{
    for (size_t i = 0; i < N_T3_SLIPS; ++i)
        if (t3_slips[i].row == row && t3_slips[i].col == col) return true;
    return false;
}

static void test_table3_cells(void **state)
{
    (void)state;
    int checked = 0;
    double worst = 0.0;
    for (int r = 0; r < 21; ++r) {
        double v[10];
        t3_exact(r, v);
        for (int c = 2; c < 10; ++c) {
            if (is_t3_slip(r, c)) continue;
            double p = atof(paper_t3[r][c]);
            CHECK_NEAR(v[c], p, rule_tol(paper_t3[r][c]), "Table 3 phi %s b/c %s %s",
                       paper_t3[r][0], paper_t3[r][1], paper_t3_cols[c]);
            worst = fmax(worst, fabs(v[c] - p) / fabs(p));
            ++checked;
        }
    }
    assert_int_equal(checked, 21 * 8 - (int)N_T3_SLIPS);
    printf("Table 3: %d cells within the rule, worst %.2f %%; %zu listed slips\n", checked,
           100.0 * worst, N_T3_SLIPS);
}

static void test_table3_slips(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_T3_SLIPS; ++i) {
        const slip_t *s = &t3_slips[i];
        double v[10];
        t3_exact(s->row, v);
        double p = atof(paper_t3[s->row][s->col]);
        double dev = 100.0 * (p - v[s->col]) / v[s->col];
        if (!isnan(s->exact)) {
            /* the published exact value, to the digits it is given with */
            char buf[32];
            snprintf(buf, sizeof buf, "%g", s->exact);
            CHECK_NEAR(v[s->col], s->exact, half_unit(buf), "%s", s->why);
        }
        if (!(dev >= s->dev_lo && dev <= s->dev_hi)) {
            print_error("%s: deviation %.3f %% outside [%g, %g]\n", s->why, dev, s->dev_lo, s->dev_hi);
            fail();
        }
        /* and it really is outside the rule */
        assert_true(fabs(v[s->col] - p) > rule_tol(paper_t3[s->row][s->col]));
    }
}

/* Identities from the paper that the exact path must satisfy to 1e-12:
 * (11), the two forms of Delta (21), P = a1 b2 - a2 b1 against SPEC's
 * closed form, b1 = a2 at phi = 0, and A B = P, A + B = S (27). */
static void test_wire_identities(void **state)
{
    (void)state;
    for (int d = 0; d <= 60; d += 5) {
        for (double beta = 0.02; beta < 7.0; beta *= 1.3) {
            double phi = d * DEG, s = sin(phi), c = cos(phi);
            ref_wire_t w;
            assert_int_equal(ref_wire_from_beta(phi, beta, &w), 0);
            double sg = w.sigma, al = w.alpha;
            CHECK_REL((sg * sg - al * al) * c, 2.0 * (al - sg * s), 1e-11, "(11) phi %d beta %g", d, beta);
            double d1 = (sg - al * s) * beta - 2.0 * (al - sg * s);
            double d0 = (beta * sinh(beta) - 2.0 * (cosh(beta) - 1.0)) * c;
            if (beta > 0.3) CHECK_REL(d1, d0, 1e-9, "Delta (21) phi %d beta %g", d, beta);
            CHECK_REL(w.a1 * w.b2 - w.a2 * w.b1, w.P, 1e-9, "P (23) phi %d beta %g", d, beta);
            CHECK_REL(w.A * w.B, w.P, 1e-12, "A B = P phi %d beta %g", d, beta);
            CHECK_REL(w.A + w.B, w.S, 1e-12, "A + B = S phi %d beta %g", d, beta);
            CHECK_REL(w.p, w.b2 - w.A, 1e-9 * w.B / fabs(w.p), "p = b2 - A phi %d beta %g", d, beta);
            CHECK_REL(w.q, w.B - w.b2, 1e-9 * w.B / fabs(w.q), "q = B - b2 phi %d beta %g", d, beta);
            if (d == 0) CHECK_REL(w.b1, w.a2, 1e-14, "b1 = a2 at phi 0, beta %g", beta);
        }
    }
}

/* Small beta: the series path against an independent truncated series of
 * Delta at phi = 0 (b2 = sinh beta / Delta), where literal (21) in double
 * would lose eps / beta^4 (1e-4 at beta 1e-3). */
static void test_small_beta_series(void **state)
{
    (void)state;
    for (double beta = 1e-3; beta < 0.2; beta *= 2.0) {
        ref_wire_t w;
        assert_int_equal(ref_wire_from_beta(0.0, beta, &w), 0);
        /* b2 = sinh b / (b^4/12 + b^6/180 + ...): relative correction ~ beta^2 */
        double approx = sinh(beta) / (pow(beta, 4) / 12.0 + pow(beta, 6) / 180.0 + pow(beta, 8) / 6720.0);
        /* the next series term is 8 beta^10 / 10!, relative 2.6e-5 beta^6 */
        CHECK_REL(w.b2, approx, 1e-4 * pow(beta, 6) + 1e-14, "b2 series at beta %g", beta);
    }
}

/* Table 4 cells outside the rule (with the paper's cos-phi formula). */
static const struct {
    int row, col;
    const char *why;
} t4_slips[] = {
    {7, 3, "phi 5, b/c 0.50, p_A printed 4.4: follows the Table 3 P slip of that row"},
    {8, 3, "phi 5, b/c 0.75, p_A printed 5.2: follows the Table 3 P slip (53.3)"},
    {8, 4, "phi 5, b/c 0.75, p_B printed 1.04: follows the Table 3 P slip (53.3)"},
    {15, 3, "phi 10, b/c 0.75, p_A printed 5.1: follows the Table 3 P slip (53.5)"},
    {19, 1, "phi 10, s/c printed 3.13: misprint of 3.18 (the paper, docs/design.md; Table 3 has 3.180)"},
};

static void test_table4(void **state)
{
    (void)state;
    int checked = 0, listed = 0;
    for (int r = 0; r < 21; ++r) {
        double phi = atof(paper_t4[r][0]) * DEG, beta = 0.5 + 0.25 * (r % 7), cp = cos(phi);
        ref_wire_t w;
        assert_int_equal(ref_wire_from_beta(phi, beta, &w), 0);
        /* (29) is 2 pi sqrt(cos phi / A); the paper multiplied by cos phi
         * instead of sqrt(cos phi) (the paper, docs/design.md): compare the print with its own
         * formula, and check what the correct one differs by */
        double correct_a = 2 * M_PI * sqrt(cp / w.A), correct_b = 2 * M_PI * sqrt(cp / w.B);
        double v[5] = {0, w.sigma, 2 * M_PI * sqrt(w.beta), 2 * M_PI * cp / sqrt(w.A),
                       2 * M_PI * cp / sqrt(w.B)};
        CHECK_REL(correct_a / v[3], 1.0 / sqrt(cp), 1e-12, "p_A cos variant");
        CHECK_REL(correct_b / v[4], 1.0 / sqrt(cp), 1e-12, "p_B cos variant");
        for (int c = 1; c < 5; ++c) {
            bool slip = false;
            for (size_t i = 0; i < sizeof t4_slips / sizeof t4_slips[0]; ++i)
                if (t4_slips[i].row == r && t4_slips[i].col == c) slip = true;
            double p = atof(paper_t4[r][c]);
            if (slip) {
                assert_true(fabs(v[c] - p) > rule_tol(paper_t4[r][c]));
                assert_true(fabs(v[c] - p) < 0.02 * p); /* all within 2 % */
                ++listed;
            } else {
                CHECK_NEAR(v[c], p, rule_tol(paper_t4[r][c]), "Table 4 phi %s row %d col %d",
                           paper_t4[r][0], r, c);
                ++checked;
            }
        }
    }
    /* the s/c misprint against the published correction */
    ref_wire_t w;
    ref_wire_from_beta(10 * DEG, 1.75, &w);
    CHECK_NEAR(w.sigma, 3.18, 0.005, "Table 4 phi 10: s/c 3.13 should be 3.18");
    /* at 10 deg the correct p_A, p_B are sqrt(1/cos 10) - 1 = 0.77 % above the print's formula */
    CHECK_NEAR(100.0 * (1.0 / sqrt(cos(10 * DEG)) - 1.0), 0.77, 0.01, "cos vs sqrt(cos) at 10 deg");
    assert_int_equal(checked + listed, 84);
    printf("Table 4: %d cells within the rule, %d listed\n", checked, listed);
}

/* Table 1 with the paper's coefficients k_D 0.05, z_w 0.5, m_q 1.5 at phi 0,
 * from (48), (49), (50), at Table 3's b/c 0.5, 0.75, 1.0, 1.25. */
static void test_table1(void **state)
{
    (void)state;
    ref_body_t b = {0.05, 0.5, 1.5, 0.0};
    for (int r = 0; r < 4; ++r) {
        ref_wire_t w;
        double pe, bo, lo, hi;
        ref_wire_from_beta(0.0, 0.5 + 0.25 * r, &w);
        ref_table1(&w, &b, &pe, &bo, &lo, &hi);
        CHECK_NEAR(w.sigma, atof(paper_t1[r][0]), 0.005, "Table 1 s/c row %d", r);
        double v[5] = {0, pe, bo, lo, hi};
        for (int c = 1; c < 5; ++c) {
            double p = atof(paper_t1[r][c]);
            double tol = rule_tol(paper_t1[r][c]);
            if (r == 0 && c == 2) {
                /* misprint: 935 (the paper, docs/design.md: exact 939.8). At 0.51 % it lies inside
                 * the 1 % rule, so the rule alone would not have caught it: the
                 * test holds the exact value to SPEC's published 939.8. */
                CHECK_NEAR(bo, 939.8, 0.05, "Table 1 bowing at 0.52");
                CHECK_NEAR(100.0 * (p - bo) / bo, -0.51, 0.01, "935 vs 939.8");
            } else if ((r == 0 && (c == 1 || c == 3)) || (r == 2 && c == 1)) {
                /* beyond the rule, not in SPEC's list: pendulum 2.5 (exact 2.60, 3.7 %),
                 * pitching 2.1 (2.00, 4.8 %), pendulum 2.2 at 1.18 (2.14, 2.7 %).
                 * Computing (48)-(50) from the printed Table 3 coefficients
                 * gives 2.58, 1.99, 2.14: the
                 * paper's own arithmetic, so these are slips in Table 1 itself.
                 * The paper says these small roots deserve little weight. */
                assert_true(fabs(v[c] - p) > tol);
                assert_true(fabs(v[c] - p) < 0.05 * p);
            } else {
                CHECK_NEAR(v[c], p, tol, "Table 1 s/c %s col %d", paper_t1[r][0], c);
            }
        }
    }
}

static void test_table2(void **state)
{
    (void)state;
    ref_body_t b = {0.05, 0.5, 1.5, 0.0};
    for (int r = 0; r < 4; ++r) {
        double lo, hi, bc = atof(paper_t2[r][0]);
        assert_int_equal(ref_table2(1.0 / bc, &b, &lo, &hi), 2);
        CHECK_NEAR(lo, atof(paper_t2[r][1]), rule_tol(paper_t2[r][1]), "Table 2 b/c %g lo", bc);
        if (r == 2) {
            /* misprint: 26.3 (the paper, docs/design.md: exact 36.4) */
            CHECK_NEAR(hi, 36.4, 0.05, "Table 2 b/c 0.25 upper");
            assert_true(fabs(hi - 26.3) > 1.0);
        } else {
            CHECK_NEAR(hi, atof(paper_t2[r][2]), rule_tol(paper_t2[r][2]), "Table 2 b/c %g hi", bc);
        }
    }
}

/* (63): critical gammas 0.005 and 1.27; b/c < 0.79. The "b/c > 200" branch
 * is spurious (the paper, docs/design.md): below the small gamma both mu-roots of (62) are
 * negative, so no positive mu m_w is unstable. */
static void test_gamma63(void **state)
{
    (void)state;
    ref_body_t b = {0.05, 0.5, 1.5, 0.0};
    double lo, hi;
    ref_gamma63(&b, &lo, &hi);
    CHECK_NEAR(lo, 0.005, 0.0005, "(63) small gamma");
    CHECK_NEAR(hi, 1.27, 0.005, "(63) large gamma");
    CHECK_NEAR(1.0 / hi, 0.79, 0.005, "b/c limit 0.79");
    for (double g = lo * 0.9; g > 1e-6; g *= 0.5) {
        double m1, m2;
        if (ref_table2(g, &b, &m1, &m2) == 2) {
            assert_true(m1 < 0.0 && m2 < 0.0);
        }
    }
    /* between the critical values: stable for every mu (no real root pair) */
    double m1, m2;
    assert_int_equal(ref_table2(0.5, &b, &m1, &m2), 0);
}

/* The exact range at s/c = 1.18 (b/c = 1.0): 15.9 - 110.9 by (44),
 * 16.2 - 109.5 by (39) (the paper, docs/design.md), not the paper's "15 to 122". */
static void test_exact_range_118(void **state)
{
    (void)state;
    ref_body_t b = {0.05, 0.5, 1.5, 0.0};
    ref_wire_t w;
    double lo, hi;
    ref_wire_from_beta(0.0, 1.0, &w);
    assert_int_equal(ref_unstable_mu_range(&w, &b, true, &lo, &hi), 1);
    CHECK_NEAR(lo, 15.9, 0.05, "(44) lower");
    CHECK_NEAR(hi, 110.9, 0.05, "(44) upper");
    assert_int_equal(ref_unstable_mu_range(&w, &b, false, &lo, &hi), 1);
    CHECK_NEAR(lo, 16.2, 0.05, "(39) lower");
    CHECK_NEAR(hi, 109.5, 0.05, "(39) upper");
    assert_true(fabs(hi - 122.0) > 10.0); /* the paper's 122 is not reproduced */
}

/* The float core's sextic (39) and Routh array, fed from the float tables,
 * find the same range at s/c = sinh(1) (b/c = 1): 16.2 - 109.5. */
static void test_float_sextic_range(void **state)
{
    (void)state;
    tow_wire_t w;
    assert_int_equal(tow_table_lookup(0.0f, (float)sinh(1.0), &w), TOW_OK);
    float first_unstable = NAN, last_unstable = NAN;
    for (int i = 0; i <= 20000; ++i) {
        float mu = 10.0f + 0.01f * (float)i; /* 10 .. 210 */
        tow_body_nd_t b = {0.05f, 0.5f, 1.5f, mu};
        if (!tow_long_stable(&w, &b)) {
            if (isnan(first_unstable)) first_unstable = mu;
            last_unstable = mu;
        }
    }
    CHECK_NEAR(first_unstable, 16.22, 0.02, "float (39) lower");
    CHECK_NEAR(last_unstable, 109.45, 0.02, "float (39) upper");
}

/* Table 1's bowing column from the float tables and tow_rhs51. */
static void test_float_table1_bowing(void **state)
{
    (void)state;
    tow_body_nd_t b = {0.05f, 0.5f, 1.5f, 0.0f};
    for (int r = 0; r < 4; ++r) {
        ref_wire_t x;
        ref_wire_from_beta(0.0, 0.5 + 0.25 * r, &x);
        tow_wire_t w;
        assert_int_equal(tow_table_lookup(0.0f, (float)x.sigma, &w), TOW_OK);
        ref_body_t bd = {0.05, 0.5, 1.5, 0.0};
        CHECK_REL(tow_rhs51(&w, &b), ref_rhs51(&x, &bd), 1e-4, "float bowing row %d", r);
        if (r == 0) CHECK_NEAR(tow_rhs51(&w, &b), 939.8, 0.06, "bowing at 0.52 (the paper, docs/design.md: 939.8)");
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table3_cells),     cmocka_unit_test(test_table3_slips),
        cmocka_unit_test(test_wire_identities),  cmocka_unit_test(test_small_beta_series),
        cmocka_unit_test(test_table4),           cmocka_unit_test(test_table1),
        cmocka_unit_test(test_table2),           cmocka_unit_test(test_gamma63),
        cmocka_unit_test(test_exact_range_118),  cmocka_unit_test(test_float_sextic_range),
        cmocka_unit_test(test_float_table1_bowing),
    };
    return cmocka_run_group_tests_name("paper", tests, NULL, NULL);
}
