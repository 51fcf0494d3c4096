/* test_criteria_edges.c - the table's and the criteria's edges that the
 * other unit tests did not hold (found by mutation runs,
 * tests/bench/mutate.py): lookups at the envelope's edges, a column's
 * contract, the Routh tests at their boundaries, the periods' guards,
 * (51)'s k_D, the wire's derived quantities at their edges. */
#include "tcheck.h"

#include <math.h>
#include <string.h>

#include "example_config.h"
#include "same_record.h"
#include "ref_advise.h"
#include "tow_criteria.h"
#include "tow_table.h"
#include "tow_app.h"

/* the lookup at the envelope's top and bottom edges against the exact
 * path, and beta NaN after a lookup (its contract: the caller derives it) */
static void test_lookup_edges(void **state)
{
    (void)state;
    const float sig[] = {TOW_TBL_SIGMA_LO, 0.31f, 250.0f, 290.0f, TOW_TBL_SIGMA_HI};
    const float phid[] = {1.0f, 30.0f, 59.5f};
    for (size_t i = 0; i < sizeof sig / sizeof sig[0]; ++i) {
        for (size_t j = 0; j < sizeof phid / sizeof phid[0]; ++j) {
            tow_wire_t w;
            ref_wire_t x;
            const float phi = phid[j] * 3.14159265f / 180.0f;
            assert_int_equal(tow_table_lookup(phi, sig[i], &w), TOW_OK);
            assert_int_equal(ref_wire_from_sigma((double)phi, (double)sig[i], &x), 0);
            assert_true(isnan(w.beta));
            CHECK_REL(w.B, x.B, 3e-4, "B at sigma %g, phi %g", (double)sig[i], (double)phid[j]);
            CHECK_REL(w.a1, x.a1, 3e-4, "a1 at sigma %g, phi %g", (double)sig[i], (double)phid[j]);
        }
    }
}

/* tow_table_column off the table: TOW_ERR_RANGE, every output NaN and
 * nothing written past them; the sigma of column 0 is the table's first */
static void test_column_contract(void **state)
{
    (void)state;
    tow_phi_w_t pw;
    float g[TOW_TBL_NQ + 1];
    assert_int_equal(tow_table_phi_weights(0.3f, &pw), TOW_OK);
    for (int i = 0; i <= TOW_TBL_NQ; ++i) g[i] = 7.0f;
    assert_int_equal(tow_table_column(&pw, -1, g), TOW_ERR_RANGE);
    for (int i = 0; i < TOW_TBL_NQ; ++i) assert_true(isnan(g[i]));
    assert_true(g[TOW_TBL_NQ] == 7.0f);
    assert_int_equal(tow_table_column(&pw, TOW_TBL_NU, g), TOW_ERR_RANGE);
    CHECK_REL(tow_table_sigma_of_col(0), exp((double)TOW_TBL_U0), 1e-6, "sigma of column 0");
    assert_true(isnan(tow_table_sigma_of_col(-1)) && isnan(tow_table_sigma_of_col(TOW_TBL_NU)));
}

/* The Routh tests at their boundary: a root exactly on the imaginary axis
 * (or at 0) is not stable, a polynomial moved off it by a hundredth is;
 * and the sextic's test is the same for its coefficients times 1e18 or
 * 1e-18 (it normalises by c6: unnormalised, the Routh products overflow
 * or vanish in float). Small integers: every coefficient is exact. */
static void test_routh_boundaries(void **state)
{
    (void)state;
    const float marg4[5] = {1.0f, 1.0f, 2.0f, 1.0f, 1.0f};       /* (s^2 + 1)(s^2 + s + 1) */
    const float off4[5] = {1.0f, 1.01f, 2.01f, 1.01f, 1.0f};     /* (s^2 + 0.01 s + 1)(s^2 + s + 1) */
    const float zero4[5] = {0.0f, 1.0f, 2.0f, 1.0f, 1.0f};       /* s (s^3 + s^2 + 2 s + 1) */
    const float marg6[7] = {1.0f, 3.0f, 5.0f, 6.0f, 5.0f, 3.0f, 1.0f};       /* (s^2 + 1)(s^2 + s + 1)(s + 1)^2 */
    const float off6[7] = {1.0f, 3.01f, 5.03f, 6.04f, 5.03f, 3.01f, 1.0f};   /* (s^2 + 0.01 s + 1)(s^2 + s + 1)(s + 1)^2 */
    const float zero6[7] = {0.0f, 1.0f, 3.0f, 5.0f, 6.0f, 5.0f, 3.0f};       /* not 1: c6 = 3, a root at 0 */
    float big[7], small[7];
    assert_false(tow_routh_stable(marg4, 4));
    assert_true(tow_routh_stable(off4, 4));
    assert_false(tow_routh_stable(zero4, 4));
    for (int i = 0; i < 5; ++i) { /* any coefficient 0: not stable (a root at 0, or a degree dropped) */
        float z[5];
        memcpy(z, off4, sizeof z);
        z[i] = 0.0f;
        assert_false(tow_routh_stable(z, 4));
    }
    assert_false(tow_routh_stable(marg6, 6));
    assert_true(tow_routh_stable(off6, 6));
    assert_false(tow_routh_stable(zero6, 6));
    for (int i = 0; i < 7; ++i) {
        big[i] = off6[i] * 1e18f;
        small[i] = off6[i] * 1e-18f;
    }
    assert_true(tow_routh_stable(big, 6));
    assert_true(tow_routh_stable(small, 6));
    for (int i = 0; i < 7; ++i) {
        big[i] = marg6[i] * 1e18f;
        small[i] = marg6[i] * 1e-18f;
    }
    assert_false(tow_routh_stable(big, 6));
    assert_false(tow_routh_stable(small, 6));
}

/* The periods (13), (29) against their formulas with every argument below
 * 1, and NaN at each guard's boundary (0). */
static void test_periods_guards(void **state)
{
    (void)state;
    tow_wire_t w;
    tow_periods_t p;
    memset(&w, 0, sizeof w);
    w.A = 0.5f;
    w.B = 0.7f;
    w.beta = 0.6f;
    tow_periods(&w, 0.5f, 0.8f, &p);
    const double k = 2.0 * 3.14159265358979 * sqrt(0.8 / 9.80665);
    assert_true(fabs(p.p_l_s - k * sqrt(0.6)) < 1e-5 * k);
    assert_true(fabs(p.p_a_s - k * sqrt(0.5 / 0.5)) < 1e-5 * k);
    assert_true(fabs(p.p_b_s - k * sqrt(0.5 / 0.7)) < 1e-5 * k);
    tow_periods(&w, 0.0f, 0.8f, &p);
    assert_true(isnan(p.p_a_s) && isnan(p.p_l_s));
    tow_periods(&w, 0.5f, 0.0f, &p);
    assert_true(isnan(p.p_l_s));
    w.A = 0.0f;
    tow_periods(&w, 0.5f, 0.8f, &p);
    assert_true(isnan(p.p_a_s));
    w.A = 0.5f;
    w.B = 0.0f;
    tow_periods(&w, 0.5f, 0.8f, &p);
    assert_true(isnan(p.p_b_s));
    w.B = 0.7f;
    w.beta = 0.0f;
    tow_periods(&w, 0.5f, 0.8f, &p);
    assert_true(isnan(p.p_l_s));
}

/* (51)'s right-hand side needs k_D > 0: finite for k_D = 0.5, NaN at 0. */
static void test_rhs51_kd(void **state)
{
    (void)state;
    tow_body_nd_t b;
    memset(&b, 0, sizeof b);
    b.z_w = 2.0f;
    b.k_d = 0.5f;
    assert_true(tow_finite(tow_rhs51_bt(1.0f, 0.5f, &b)));
    b.k_d = 0.0f;
    assert_true(isnan(tow_rhs51_bt(1.0f, 0.5f, &b)));
}

/* The wire's derivation at its edges: d = B - A in (0, 1) and t = 1 are
 * valid, d = 0 exactly is not; the cell's stencil takes x = 3 exactly. */
static void test_wire_derive_edges(void **state)
{
    (void)state;
    float g[TOW_TBL_NQ] = {0.0f, 0.0f, 0.2f, 0.5f, 1.0f}; /* P = e^0.2, B = e^0.5: d = 0.908, t = 1 */
    float g4[TOW_TBL_NQ][TOW_BLK];
    tow_wire_t w;
    assert_int_equal(tow_wire_derive(g, &w), TOW_OK);
    assert_true(w.B - w.A > 0.0f && w.B - w.A < 1.0f);
    for (int q = 0; q < TOW_TBL_NQ; ++q)
        for (int k = 0; k < TOW_BLK; ++k) g4[q][k] = g[q];
    assert_int_equal(tow_table_cell(g4, 3.0f, &w), TOW_OK);
    assert_int_equal(tow_table_cell(g4, 3.0001f, &w), TOW_ERR_ARG);
    g[TOW_Q_P] = 0.0f; /* P = B = A = 1: d = 0 exactly */
    g[TOW_Q_B] = 0.0f;
    assert_int_equal(tow_wire_derive(g, &w), TOW_ERR_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lookup_edges),
        cmocka_unit_test(test_column_contract),
        cmocka_unit_test(test_routh_boundaries),
        cmocka_unit_test(test_periods_guards),
        cmocka_unit_test(test_rhs51_kd),
        cmocka_unit_test(test_wire_derive_edges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
