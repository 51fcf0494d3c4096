/* test_contracts.c - what each header promises for bad arguments: NULL,
 * NaN, Inf, out of range; the special values of tow_math; each one checked
 * against the documented result, not just "does not crash". */
#include "tcheck.h"

#include <float.h>
#include <string.h>

#include "example_config.h"
#include "tow_app.h"
#include "tow_math.h"

static void test_math_specials(void **state)
{
    (void)state;
    assert_true(isnan(tow_exp(NAN)));
    assert_true(tow_exp(100.0f) == INFINITY);
    assert_true(tow_exp(-100.0f) == 0.0f);
    assert_true(tow_exp(0.0f) == 1.0f);
    CHECK_REL(tow_exp(88.0f), exp(88.0), 3e-7, "exp near overflow");
    CHECK_REL(tow_exp(-87.0f), exp(-87.0), 3e-7, "exp near underflow");
    /* the lane versions: the scalar ones bit for bit over their ranges
     * (a sweep of 2^21 points each), NaN outside */
    {
        float v[8], ref[8];
        unsigned bad = 0;
        for (int32_t i = 0; i < (1 << 21); i += 8) {
            for (int k = 0; k < 8; ++k) {
                v[k] = -87.3f + 175.6f * (float)(i + k) / (float)(1 << 21);
                ref[k] = tow_exp(v[k]);
            }
            tow_exp_lanes(v, 2);
            for (int k = 0; k < 8; ++k) bad += memcmp(&v[k], &ref[k], sizeof v[k]) != 0;
            for (int k = 0; k < 8; ++k) {
                v[k] = expf(-87.0f + 175.0f * (float)(i + k) / (float)(1 << 21)); /* 1.6e-38 .. 1e38 */
                ref[k] = tow_ln(v[k]);
            }
            tow_ln_lanes(v, 2);
            for (int k = 0; k < 8; ++k) bad += memcmp(&v[k], &ref[k], sizeof v[k]) != 0;
        }
        assert_int_equal(bad, 0);
        const float outside[8] = {NAN, INFINITY, -INFINITY, 88.31f, -87.31f, 1e30f, -1e30f, 88.3f};
        memcpy(v, outside, sizeof v);
        tow_exp_lanes(v, 2);
        for (int k = 0; k < 7; ++k) assert_true(isnan(v[k]));
        assert_true(v[7] == tow_exp(88.3f));
        const float nonpos[8] = {0.0f, -1.0f, NAN, INFINITY, 1e-40f, -INFINITY, -0.0f, 1.0f};
        memcpy(v, nonpos, sizeof v);
        tow_ln_lanes(v, 2);
        for (int k = 0; k < 7; ++k) assert_true(isnan(v[k]));
        assert_true(v[7] == 0.0f);
        tow_exp_lanes(v, 0); /* nothing */
        assert_true(v[7] == 0.0f);
    }
    assert_true(isnan(tow_ln(NAN)));
    assert_true(isnan(tow_ln(-1.0f)));
    assert_true(tow_ln(0.0f) == -INFINITY);
    assert_true(tow_ln(INFINITY) == INFINITY);
    CHECK_REL(tow_ln(1e-40f), log(1e-40), 3e-7, "log of a subnormal");
    CHECK_REL(tow_ln(FLT_MAX), log((double)FLT_MAX), 3e-7, "log of FLT_MAX");
    assert_true(tow_ln(1.0f) == 0.0f);
    CHECK_REL(tow_log1p(1e-6f), log1p(1e-6), 3e-7, "log1p small");
    CHECK_REL(tow_log1p(3.0f), log(4.0), 3e-7, "log1p large");
    CHECK_REL(tow_log1p(-0.5f), log(0.5), 3e-7, "log1p negative");
    assert_true(isnan(tow_atan(NAN)));
    CHECK_REL(tow_atan(1e30f), M_PI / 2, 3e-7, "atan large");
    CHECK_REL(tow_atan(-3.0f), atan(-3.0), 3e-7, "atan negative, outer range");
    CHECK_REL(tow_atan(0.7f), atan(0.7), 3e-7, "atan middle range");
    assert_true(tow_atan(0.0f) == 0.0f);
    assert_true(isnan(tow_asinh(NAN)));
    CHECK_REL(tow_asinh(-2.0f), asinh(-2.0), 3e-7, "asinh negative");
    CHECK_REL(tow_asinh(1e20f), asinh(1e20), 3e-7, "asinh huge");
    assert_true(isnan(tow_sinh(NAN)));
    CHECK_REL(tow_sinh(-0.3f), sinh(-0.3), 3e-7, "sinh small negative");
    CHECK_REL(tow_sinh(-3.0f), sinh(-3.0), 3e-7, "sinh negative");
    assert_true(tow_sinh(100.0f) == INFINITY);
}

static void test_chain_contracts(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    tow_chain_t ch;
    assert_int_equal(tow_chain_eval(NULL, 1, 40, 1.2f, &ch), TOW_ERR_ARG);
    assert_int_equal(tow_chain_eval(&c, 1, 40, 1.2f, NULL), TOW_ERR_ARG);
    assert_int_equal(tow_chain_eval(&c, NAN, 40, 1.2f, &ch), TOW_ERR_ARG);
    assert_true(isnan(ch.sigma) && isnan(ch.body.mu_mw));
    assert_int_equal(tow_chain_eval(&c, 1, INFINITY, 1.2f, &ch), TOW_ERR_ARG);
    assert_int_equal(tow_chain_eval(&c, 1, 40, NAN, &ch), TOW_ERR_ARG);
    assert_int_equal(tow_chain_eval(&c, -1, 40, 1.2f, &ch), TOW_ERR_RANGE);
    assert_int_equal(tow_chain_eval(&c, 1, 0, 1.2f, &ch), TOW_ERR_RANGE);
    assert_int_equal(tow_chain_eval(&c, 1, 40, 0, &ch), TOW_ERR_RANGE);
    assert_true(isnan(ch.c_m));
    /* the closed-form airspeed for a sigma, and its refusals */
    assert_int_equal(tow_chain_eval(&c, 100, 50, 1.225f, &ch), TOW_OK);
    CHECK_REL(tow_chain_tas_for_sigma(&c, 100, 1.225f, ch.sigma), 50.0, 1e-5, "V for sigma inverts the chain");
    assert_true(isnan(tow_chain_tas_for_sigma(NULL, 100, 1.225f, 1)));
    assert_true(isnan(tow_chain_tas_for_sigma(&c, 0, 1.225f, 1)));
    assert_true(isnan(tow_chain_tas_for_sigma(&c, 100, -1, 1)));
    assert_true(isnan(tow_chain_tas_for_sigma(&c, 100, 1.225f, NAN)));
    assert_true(isnan(tow_chain_tas_for_sigma(&c, 100, 1.225f, 1e6f))); /* beyond the high-speed limit */
}

static void test_table_contracts(void **state)
{
    (void)state;
    tow_wire_t w;
    float g[TOW_TBL_NQ] = {1, 1, 1, 1, 0.5f};
    assert_int_equal(tow_wire_derive(NULL, &w), TOW_ERR_ARG);
    assert_int_equal(tow_wire_derive(g, NULL), TOW_ERR_ARG);
    g[TOW_Q_T] = 1.5f; /* t outside [-1, 1]: not a wire */
    assert_int_equal(tow_wire_derive(g, &w), TOW_ERR_RANGE);
    assert_true(isnan(w.B) && isnan(w.p));
    g[TOW_Q_T] = 0.5f;
    g[TOW_Q_P] = 5.0f; /* A = P / B above B: B - A < 0 */
    g[TOW_Q_B] = 0.0f;
    assert_int_equal(tow_wire_derive(g, &w), TOW_ERR_RANGE);
    g[TOW_Q_P] = NAN;
    assert_int_equal(tow_wire_derive(g, &w), TOW_ERR_RANGE);
    float g4[TOW_TBL_NQ][TOW_BLK];
    memset(g4, 0, sizeof g4);
    assert_int_equal(tow_table_cell(NULL, 1.5f, &w), TOW_ERR_ARG);
    assert_int_equal(tow_table_cell(g4, 3.5f, &w), TOW_ERR_ARG);
    assert_int_equal(tow_table_cell(g4, -0.1f, &w), TOW_ERR_ARG);
    tow_phi_w_t pw = {0, {1, 0, 0, 0}};
    float col[TOW_TBL_NQ];
    assert_int_equal(tow_table_column(NULL, 3, col), TOW_ERR_ARG);
    assert_int_equal(tow_table_column(&pw, 3, NULL), TOW_ERR_ARG);
    float blk[TOW_TBL_NQ][TOW_BLK];
    assert_int_equal(tow_table_block(NULL, 0, blk), TOW_ERR_ARG);
    assert_int_equal(tow_table_block(&pw, 0, NULL), TOW_ERR_ARG);
    assert_int_equal(tow_table_block(&pw, -1, blk), TOW_ERR_RANGE);
    assert_true(isnan(blk[0][0]) && isnan(blk[TOW_TBL_NQ - 1][TOW_BLK - 1]));
    assert_int_equal(tow_table_block(&pw, TOW_TBL_NU - TOW_BLK + 1, blk), TOW_ERR_RANGE);
    /* the block is the four columns */
    assert_int_equal(tow_table_block(&pw, TOW_TBL_NU - TOW_BLK, blk), TOW_OK);
    for (int k = 0; k < TOW_BLK; ++k) {
        assert_int_equal(tow_table_column(&pw, TOW_TBL_NU - TOW_BLK + k, col), TOW_OK);
        for (int q = 0; q < TOW_TBL_NQ; ++q) assert_true(col[q] == blk[q][k]);
    }
    pw.row0 = TOW_TBL_NP; /* not a stencil of the table */
    assert_int_equal(tow_table_column(&pw, 3, col), TOW_ERR_RANGE);
    assert_int_equal(tow_table_block(&pw, 0, blk), TOW_ERR_RANGE);
    float B, t;
    assert_int_equal(tow_table_lookup_bt(0.1f, 2.0f, NULL, &t, NULL), TOW_ERR_ARG);
    assert_int_equal(tow_table_lookup_bt(0.1f, 2.0f, &B, NULL, NULL), TOW_ERR_ARG);
    /* the slopes are optional: the same B and t with or without them */
    float B2, t2, gr[4];
    assert_int_equal(tow_table_lookup_bt(0.1f, 2.0f, &B, &t, NULL), TOW_OK);
    assert_int_equal(tow_table_lookup_bt(0.1f, 2.0f, &B2, &t2, gr), TOW_OK);
    assert_true(B == B2 && t == t2 && B > 0.0f && isfinite(gr[0]) && isfinite(gr[3]));
    assert_true(isnan(tow_beta_of_sigma(NAN, 1.0f)));
    assert_true(isnan(tow_beta_of_sigma(0.1f, 0.0f)));
    assert_true(isnan(tow_sigma_of_beta(0.1f, 0.99f, -1.0f)));
    assert_true(isnan(tow_sigma_of_beta(0.1f, 0.0f, 1.0f)));
    assert_true(isnan(tow_sigma_of_beta(NAN, 0.99f, 1.0f)));
    g[TOW_Q_P] = 1.0f;
    g[TOW_Q_B] = 1.0f;
    g[TOW_Q_T] = -1.5f; /* t below -1: not a wire either */
    assert_int_equal(tow_wire_derive(g, &w), TOW_ERR_RANGE);
    g[TOW_Q_T] = 0.5f;
    g[TOW_Q_A1] = 200.0f; /* e^200 overflows float: refused, not passed on as Inf */
    assert_int_equal(tow_wire_derive(g, &w), TOW_ERR_RANGE);
    assert_true(isnan(tow_table_sigma_of_col(-1)));
    CHECK_REL(tow_table_sigma_of_col(TOW_TBL_COL_HI), 300.0, 2e-6, "top column is sigma 300");
    CHECK_REL(tow_table_sigma_of_col(TOW_TBL_COL_LO), 0.3, 2e-6, "bottom column is sigma 0.3");
    /* the stencil at the table's edges: the envelope's corners interpolate */
    assert_int_equal(tow_table_lookup((float)(60.0 * M_PI / 180.0), 300.0f, &w), TOW_OK);
    assert_int_equal(tow_table_lookup(0.0f, 0.3f, &w), TOW_OK);
    assert_true(w.B > 0.0f && w.A > 0.0f);
    assert_true(isnan(tow_beta_of_sigma(INFINITY, 1.0f)));
    assert_true(isnan(tow_sigma_of_beta(0.1f, 0.99f, NAN)));
    assert_int_equal(tow_table_phi_weights(INFINITY, &pw), TOW_ERR_ARG);
    /* beta and sigma of (5) and (8) invert each other */
    const float tp = 0.3f, sp = tp / sqrtf(1 + tp * tp), cp = 1 / sqrtf(1 + tp * tp);
    CHECK_REL(tow_sigma_of_beta(sp, cp, tow_beta_of_sigma(tp, 2.5f)), 2.5, 2e-6, "(5) and (8)");
}

static void test_stability_contracts(void **state)
{
    (void)state;
    tow_body_nd_t b = {0.05f, 0.5f, 1.5f, 100.0f};
    tow_wire_t w;
    assert_true(isnan(tow_rhs51(NULL, &b)));
    assert_true(isnan(tow_rhs51_bt(10, 0.5f, NULL)));
    assert_true(isnan(tow_rhs51_bt(10, 2.5f, &b))); /* t >= 2 is no wire */
    assert_true(isnan(tow_rhs52(NULL, &b)));
    assert_false(tow_long_stable(NULL, &b));
    assert_false(tow_lat_stable(0.0f, &b));
    assert_false(tow_lat_stable(NAN, &b));
    assert_int_equal(tow_table_lookup(0.0f, 2.0f, &w), TOW_OK);
    CHECK_REL(tow_rhs52(&w, &b), w.b2 * 0.5 / 0.05, 1e-6, "(52)");
    b.k_d = 0.0f; /* no drag: (51) and (52) undefined */
    assert_true(isnan(tow_rhs51(&w, &b)) && isnan(tow_rhs52(&w, &b)));
    float lo, hi;
    assert_int_equal(tow_lateral_band(NULL, &lo, &hi), TOW_ERR_ARG);
    b.k_d = NAN;
    assert_int_equal(tow_lateral_band(&b, &lo, &hi), TOW_ERR_ARG);
    /* z_w below k_D: the band reaches to infinite beta (an upper lateral limit) */
    tow_body_nd_t low = {0.3f, 0.1f, 1.5f, 20.0f};
    assert_int_equal(tow_lateral_band(&low, &lo, &hi), TOW_OK);
    tow_periods_t per;
    tow_periods(NULL, 1.0f, 10.0f, &per);
    assert_true(isnan(per.p_a_s) && isnan(per.p_b_s) && isnan(per.p_l_s));
    tow_periods(&w, 0.0f, 10.0f, &per);
    assert_true(isnan(per.p_b_s));
    tow_periods(&w, 1.0f, 10.0f, NULL); /* no crash, nothing to fill */
    tow_long_limits_t L;
    tow_body_nd_t ok = {0.05f, 0.5f, 1.5f, 100.0f};
    assert_int_equal(tow_long_limits(0.1f, NULL, 0.0f, &L), TOW_ERR_ARG);
    assert_int_equal(tow_long_limits(0.1f, &ok, NAN, &L), TOW_ERR_ARG);
    assert_int_equal(tow_long_limits(0.1f, &ok, 0.0f, NULL), TOW_ERR_ARG);
    /* each body coefficient: non-finite, and k_D, mu m_w not positive */
    for (int f = 0; f < 6; ++f) {
        tow_body_nd_t bad = ok;
        if (f == 0) bad.k_d = NAN;
        if (f == 1) bad.z_w = INFINITY;
        if (f == 2) bad.m_q = NAN;
        if (f == 3) bad.mu_mw = NAN;
        if (f == 4) bad.k_d = 0.0f;
        if (f == 5) bad.mu_mw = -1.0f;
        L.sigma51 = L.sigma_exact = 1.0f;
        assert_int_equal(tow_long_limits(0.1f, &bad, 0.0f, &L), TOW_ERR_ARG);
        assert_true(isnan(L.sigma51) && isnan(L.sigma_exact));
    }
    /* a body that is stable nowhere in the table: INF; one stable everywhere: NaN */
    tow_body_nd_t weak = {0.05f, 0.5f, 1.5f, 0.5f}, stiff = {0.05f, 0.5f, 1.5f, 1e6f};
    assert_int_equal(tow_long_limits(0.1f, &weak, 0.0f, &L), TOW_OK);
    assert_true(isinf(L.sigma51));
    assert_int_equal(tow_long_limits(0.1f, &stiff, 0.0f, &L), TOW_OK);
    assert_true(isnan(L.sigma51));
}

/* Routh: a stable polynomial refused when any one coefficient is made
 * non-positive, NaN or infinite (every coefficient of a stable polynomial
 * is > 0; the header refuses every non-finite entry) */
static void test_routh_each_coefficient(void **state)
{
    (void)state;
    /* (x + 1)^6 and (x + 1)^4: stable */
    const float s6[7] = {1, 6, 15, 20, 15, 6, 1}, s4[5] = {1, 4, 6, 4, 1};
    assert_true(tow_routh_stable(s6, 6));
    assert_true(tow_routh_stable(s4, 4));
    const float bad[4] = {0.0f, -1.0f, NAN, INFINITY};
    for (int k = 0; k <= 6; ++k) {
        for (int j = 0; j < 4; ++j) {
            float c[7];
            memcpy(c, s6, sizeof c);
            c[k] = bad[j];
            assert_false(tow_routh_stable(c, 6));
            if (k <= 4) {
                float q[5];
                memcpy(q, s4, sizeof q);
                q[k] = bad[j];
                assert_false(tow_routh_stable(q, 4));
            }
        }
    }
    /* all coefficients positive but unstable: x^6 + x^5 + ... + 1 fails at the Routh rows */
    const float u6[7] = {1, 1, 1, 1, 1, 1, 1}, u4[5] = {1, 1, 1, 1, 1};
    assert_false(tow_routh_stable(u6, 6));
    assert_false(tow_routh_stable(u4, 4));
    /* (x^2 + 0.01 x + 1)(x + 1)^4: stable but barely (Routh entries small, positive) */
    const float m6[7] = {1.0f, 4.01f, 7.04f, 8.06f, 7.04f, 4.01f, 1.0f};
    assert_true(tow_routh_stable(m6, 6));
}

static void test_app_contracts(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    static tow_app_t app;
    tow_can_frame_t out[TOW_OUT_FRAMES];
    assert_int_equal(tow_app_init(NULL, &c, 1, NULL), TOW_ERR_ARG);
    assert_int_equal(tow_app_init(&app, NULL, 1, NULL), TOW_ERR_ARG);
    assert_int_equal(tow_app_rx(NULL, NULL, 0), TOW_RX_UNKNOWN_ID);
    assert_int_equal(tow_app_tick(NULL, 0, out), 0);
    assert_int_equal(tow_app_ms_to_next(NULL, 0), 0u);
    tow_app_set_failed(NULL);
    c.rate_hz = 0.0f; /* invalid: the app still runs, every set INVALID */
    tow_cfg_err_t e;
    assert_int_equal(tow_app_init(&app, &c, 1, &e), TOW_ERR_CONFIG);
    assert_int_equal(e, TOW_CFG_RATE);
    assert_int_equal(tow_app_tick(&app, 0, out), TOW_OUT_FRAMES);
    assert_int_equal(app.last.command, TOW_CMD_INVALID);
    assert_int_equal(tow_app_ms_to_next(&app, 0), 100u);
    /* a caller a whole period late resumes from now instead of bursting */
    assert_int_equal(tow_app_tick(&app, 1000, out), TOW_OUT_FRAMES);
    assert_int_equal(tow_app_tick(&app, 1001, out), 0);
    assert_int_equal(tow_app_ms_to_next(&app, 1001), 99u);
    tow_rx_init(NULL); /* documented as a no-op */
    tow_adv_t adv;
    assert_int_equal(tow_adv_init(NULL, &c, NULL), TOW_ERR_ARG);
    tow_config_defaults(NULL);
    example_config(&c);
    assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
    tow_advisory_t rec;
    assert_int_equal(tow_adv_update_partial(NULL, 0, &rec), TOW_ERR_ARG);
    assert_int_equal(tow_adv_update_partial(&adv, 0, NULL), TOW_ERR_ARG);
    assert_int_equal(tow_adv_complete(NULL, &rec), TOW_ERR_ARG);
    assert_int_equal(tow_adv_complete(&adv, NULL), TOW_ERR_ARG);
    /* inputs missing: INVALID, no limits, so no V_min owed: complete changes nothing */
    assert_int_equal(tow_adv_update_partial(&adv, 0, &rec), TOW_OK);
    assert_int_equal(rec.command, TOW_CMD_INVALID);
    const uint32_t fl = rec.flags;
    assert_int_equal(tow_adv_complete(&adv, &rec), TOW_OK);
    assert_true(isnan(rec.v_min_mps) && rec.flags == fl);

    /* the split decoder */
    tow_rx_dec_t d;
    tow_rx_state_t rx;
    tow_rx_init(&rx);
    assert_int_equal(tow_rx_decode(NULL, &d), TOW_RX_UNKNOWN_ID);
    assert_int_equal(d.r, TOW_RX_UNKNOWN_ID);
    tow_can_frame_t f;
    tow_encode_float(&f, TOW_ID_TAS, 1, 7, 40.0f);
    assert_int_equal(tow_rx_decode(&f, NULL), TOW_RX_UNKNOWN_ID);
    assert_int_equal(tow_rx_decode(&f, &d), TOW_RX_OK);
    assert_int_equal(d.which, TOW_IN_TAS);
    assert_int_equal(d.code, 7);
    assert_true(d.value == 40.0f);
    assert_int_equal(tow_rx_apply(NULL, &adv, &d, 0), TOW_RX_UNKNOWN_ID);
    assert_int_equal(tow_rx_apply(&rx, NULL, &d, 0), TOW_RX_UNKNOWN_ID);
    assert_int_equal(tow_rx_apply(&rx, &adv, NULL, 0), TOW_RX_UNKNOWN_ID);
    assert_int_equal(rx.count[TOW_RX_UNKNOWN_ID], 2u); /* counted where there is a counter */
    tow_rx_dec_t junk = d;
    junk.which = TOW_IN_COUNT; /* not an input: refused, not an index */
    assert_int_equal(tow_rx_apply(&rx, &adv, &junk, 0), TOW_RX_UNKNOWN_ID);
    junk = d;
    junk.r = TOW_RX_COUNT;
    assert_int_equal(tow_rx_apply(&rx, &adv, &junk, 0), TOW_RX_UNKNOWN_ID);
    assert_int_equal(tow_rx_apply(&rx, &adv, &d, 0), TOW_RX_OK);
    assert_true(adv.in[TOW_IN_TAS].value == 40.0f);
    assert_int_equal(tow_rx_apply(&rx, &adv, &d, 1), TOW_RX_REPEAT);
    assert_int_equal(tow_app_rx_decoded(NULL, &d, 0), TOW_RX_UNKNOWN_ID);
    assert_int_equal(tow_app_rx_decoded(&app, NULL, 0), TOW_RX_UNKNOWN_ID);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_math_specials),      cmocka_unit_test(test_chain_contracts),
        cmocka_unit_test(test_table_contracts),    cmocka_unit_test(test_stability_contracts),
        cmocka_unit_test(test_app_contracts),      cmocka_unit_test(test_routh_each_coefficient),
    };
    return cmocka_run_group_tests_name("contracts", tests, NULL, NULL);
}
