/* test_advisor.c - the advisory: the example body's values (README), the safety property
 * against the exact double path over random bodies, bad input, staleness,
 * hysteresis, limits, V_min, sensor checks. */
#include "tcheck.h"

#include <stdlib.h>
#include <string.h>

#include "example_config.h"
#include "same_record.h"
#include "tow_advisor.h"
#include "ref_advise.h"

static tow_adv_t adv;
static tow_advisory_t out;

/* set airspeed and cable (and optionally air data) at t and evaluate */
static void run_at(const tow_config_t *c, float tas, float cable, uint32_t t)
{
    assert_int_equal(tow_adv_init(&adv, c, NULL), TOW_OK);
    tow_adv_set_input(&adv, TOW_IN_TAS, tas, t);
    tow_adv_set_input(&adv, TOW_IN_CABLE, cable, t);
    assert_int_equal(tow_adv_update(&adv, t, &out), TOW_OK);
}

/* docs/interface.md: k_D 0.0496, z_w 0.496, m_q 1.49, mu m_w 100.0 at sea level;
 * s_min by (51) 69.7 m at 40 m/s and 31.8 m at 60 m/s. */
static void test_spec_example(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    tow_chain_t ch;
    assert_int_equal(tow_chain_eval(&c, 100.0f, 40.0f, 1.225f, &ch), TOW_OK);
    CHECK_NEAR(ch.body.k_d, 0.0496, 0.00005, "k_D");
    CHECK_NEAR(ch.body.z_w, 0.496, 0.0005, "z_w");
    CHECK_NEAR(ch.body.m_q, 1.49, 0.005, "m_q");
    CHECK_NEAR(ch.body.mu_mw, 100.0, 0.05, "mu m_w");
    /* k_D, z_w, m_q independent of V and ~ sqrt(rho); mu m_w of neither */
    tow_chain_t ch2;
    assert_int_equal(tow_chain_eval(&c, 100.0f, 90.0f, 1.225f / 4.0f, &ch2), TOW_OK);
    CHECK_REL(ch2.body.k_d, ch.body.k_d / 2.0, 1e-5, "k_D ~ sqrt(rho)");
    CHECK_REL(ch2.body.z_w, ch.body.z_w / 2.0, 1e-5, "z_w ~ sqrt(rho)");
    CHECK_REL(ch2.body.m_q, ch.body.m_q / 2.0, 1e-5, "m_q ~ sqrt(rho)");
    CHECK_REL(ch2.body.mu_mw, ch.body.mu_mw, 1e-5, "mu m_w constant");
    run_at(&c, 40.0f, 100.0f, 1000u);
    CHECK_NEAR(out.s_min51_m, 69.7, 0.05, "s_min (51) at 40 m/s");
    run_at(&c, 60.0f, 100.0f, 1000u);
    CHECK_NEAR(out.s_min51_m, 31.8, 0.05, "s_min (51) at 60 m/s");
    assert_true(out.flags & TOW_F_ISA_RHO);
    CHECK_NEAR(out.rho_kgm3, 1.225, 1e-6, "ISA density");
}

/* against the exact path at several speeds and margins */
static void test_against_exact(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    const float speeds[] = {30, 40, 55, 70, 90, 120};
    for (size_t i = 0; i < sizeof speeds / sizeof speeds[0]; ++i) {
        for (int m = 0; m < 3; ++m) {
            c.margin = 0.15f * (float)m;
            run_at(&c, speeds[i], 150.0f, 1000u);
            ref_advice_t x;
            assert_int_equal(ref_advise(&c, 150.0, speeds[i], 1.225, &x), 0);
            CHECK_REL(out.s_min51_m, x.s_min51_m, 1e-3, "s_min51 at %g m/s", (double)speeds[i]);
            assert_true(out.s_min_exact_m >= x.s_min_exact_m);
            CHECK_REL(out.s_min_exact_m, x.s_min_exact_m, 3e-3, "s_min exact at %g", (double)speeds[i]);
            assert_true(out.s_min_m >= x.s_min_m * (1.0 - 1e-5));
            CHECK_REL(out.s_min_m, x.s_min_m, 3e-3, "s_min at %g", (double)speeds[i]);
            CHECK_REL(out.s_max_m, x.s_max_m, 1e-4, "s_max at %g", (double)speeds[i]);
            CHECK_REL(out.margin, x.margin, 1e-4, "margin at %g", (double)speeds[i]);
            CHECK_REL(out.p_b_s, x.p_b_s, 1e-4, "P_B at %g", (double)speeds[i]);
            CHECK_REL(out.p_a_s, x.p_a_s, 1e-4, "P_A at %g", (double)speeds[i]);
            CHECK_REL(out.p_l_s, x.p_l_s, 1e-4, "P_L at %g", (double)speeds[i]);
            assert_int_equal(out.exact_stable, x.exact_stable);
            if (isfinite(x.v_min_mps)) {
                CHECK_REL(out.v_min_mps, x.v_min_mps, 5e-3, "V_min at %g", (double)speeds[i]);
                assert_true(out.v_min_mps >= x.v_min_mps * (1.0 - 1e-4));
            }
        }
    }
}

static double urand(unsigned *s, double lo, double hi)
{
    *s = *s * 1664525u + 1013904223u;
    return lo + (hi - lo) * ((*s >> 8) & 0xFFFFFF) / 16777216.0;
}

/* V_min against the exact path's (a 0.1 m/s scan down from tas_max, then
 * bisection) over lengths, present airspeeds (the start of the search),
 * margins and two bodies: never below it (1e-4 for the tables), and at
 * most 3e-3 above (the claim lies within VMIN_ABOVE 2e-3 of the root by
 * the slope, plus the table's 1e-4). */
static void test_vmin_vs_exact(void **state)
{
    (void)state;
    const float lens[] = {25, 40, 70, 120, 200, 350};
    const float speeds[] = {35, 60, 85};
    double lo = 1.0, hi = -1.0;
    int n = 0;
    for (int body = 0; body < 2; ++body) {
        for (int m = 0; m < 2; ++m) {
            tow_config_t c;
            example_config(&c);
            c.margin = 0.15f * (float)m;
            c.drum_length_m = 2000.0f;
            /* the exact path scans down from tas_max and needs it inside the
             * tables (phi <= 60 deg; at 200 m/s a 25 m wire is at 65 deg) */
            c.tas_max_mps = 150.0f;
            if (body == 1) c.cma *= 0.45f; /* mu m_w 45: the exact limit binds */
            for (size_t i = 0; i < sizeof lens / sizeof lens[0]; ++i) {
                ref_advice_t x;
                assert_int_equal(ref_advise(&c, lens[i], 60.0, 1.225, &x), 0);
                for (size_t k = 0; k < sizeof speeds / sizeof speeds[0]; ++k) {
                    run_at(&c, speeds[k], lens[i], 1000u);
                    if (isfinite(x.v_min_mps) && x.v_min_mps > c.tas_min_mps) {
                        const double e = out.v_min_mps / x.v_min_mps - 1.0;
                        lo = fmin(lo, e);
                        hi = fmax(hi, e);
                        ++n;
                    } else {
                        /* none in the airspeed range, or at its floor */
                        assert_true(isnan(out.v_min_mps) || out.v_min_mps <= c.tas_min_mps * 1.25f);
                    }
                }
            }
        }
    }
    printf("V_min vs exact: %d cases, relative error %.2g .. %.2g\n", n, lo, hi);
    assert_true(n >= 50);
    assert_true(lo >= -1e-4);
    assert_true(hi <= 3e-3);
}

/* The safety property over random bodies, speeds, densities, lengths:
 * the advised s_min is never below the exact longitudinal lower limit,
 * and HOLD is never advised where the exact tests say unstable. */
/* tow_adv_update_partial on a copy of the advisor as it was before the
 * full update: the same record but V_min, the same command state, and with
 * tow_adv_complete the full record bit for bit; a second complete changes
 * nothing */
static void assert_partial_same(tow_adv_t *copy, uint32_t t, const tow_advisory_t *full)
{
    tow_advisory_t p;
    assert_int_equal(tow_adv_update_partial(copy, t, &p), TOW_OK);
    assert_true(isnan(p.v_min_mps) && (p.flags & TOW_F_VMIN_NONE) == 0u);
    assert_int_equal(p.flags | (full->flags & TOW_F_VMIN_NONE), full->flags);
    assert_int_equal(copy->last_cmd, adv.last_cmd);
    assert_int_equal(tow_adv_complete(copy, &p), TOW_OK);
    assert_true(same_record(&p, full));
    assert_int_equal(tow_adv_complete(copy, &p), TOW_OK);
    assert_true(same_record(&p, full));
}

static void test_property_random(void **state)
{
    (void)state;
    unsigned seed = 20261213u;
    int cases = 0, holds = 0, exact_binds = 0, low_mu = 0;
    for (int n = 0; n < 2000; ++n) {
        tow_config_t c;
        example_config(&c);
        c.mass_kg = (float)urand(&seed, 5, 80);
        c.ref_length_m = (float)urand(&seed, 0.4, 3.0);
        c.pitch_inertia_kgm2 = (float)(c.mass_kg * urand(&seed, 0.03, 0.2) * c.ref_length_m * c.ref_length_m);
        c.ref_area_m2 = (float)urand(&seed, 0.01, 0.25);
        c.cd = (float)urand(&seed, 0.08, 1.2);
        c.czw = (float)urand(&seed, 0.8, 6.0);
        c.cma = (float)-urand(&seed, 0.03, 2.0);
        c.cmq = (float)-urand(&seed, 0.05, 4.0);
        c.wire_diameter_m = (float)urand(&seed, 0.001, 0.006);
        c.wire_cd_normal = (float)urand(&seed, 1.0, 1.3);
        c.wire_mass_per_m_kg = 0.0f;
        c.drum_length_m = 3000.0f;
        c.min_length_m = 0.0f;
        c.margin = (float)urand(&seed, 0.0, 0.3);
        c.tas_max_mps = 200.0f;
        float v = (float)urand(&seed, 15, 150), rho = (float)urand(&seed, 0.4, 1.3);
        float s = (float)urand(&seed, 0.0, 1000.0);
        if (n % 2) {
            /* every other case: draw the non-dimensional body (36) directly,
             * low drag and small mu m_w included, where (51) can be many
             * times too short (pendulum-mode instability), and set the
             * dimensional coefficients that give it at this V and rho */
            double kd = exp(urand(&seed, log(0.005), log(0.2))), zw = urand(&seed, 0.1, 2.0);
            double mq = urand(&seed, 0.2, 4.0), mu = exp(urand(&seed, log(3.0), log(400.0)));
            double R = 0.5 * c.wire_cd_normal * c.wire_diameter_m * rho * v * v;
            double tau = sqrt(c.mass_kg / R), hr = 0.5 * rho * v * c.ref_area_m2;
            c.cd = (float)(kd * c.mass_kg * v / tau / (0.5 * rho * v * v * c.ref_area_m2));
            c.czw = (float)(zw * c.mass_kg / (hr * tau));
            c.cmq = (float)(-mq * c.pitch_inertia_kgm2 / (hr * c.ref_length_m * c.ref_length_m * tau));
            c.cma = (float)(-mu * c.pitch_inertia_kgm2 / (v * hr * c.ref_length_m * tau * tau));
            c.margin = (n % 4 == 1) ? 0.0f : c.margin;
            s = (float)exp(urand(&seed, log(2.0), log(2500.0)));
        }
        assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
        tow_adv_set_input(&adv, TOW_IN_TAS, v, 5000u);
        tow_adv_set_input(&adv, TOW_IN_CABLE, s, 5000u);
        /* density from pressure and temperature: p = rho R T */
        tow_adv_set_input(&adv, TOW_IN_SAT, 260.0f, 5000u);
        tow_adv_set_input(&adv, TOW_IN_P_STATIC, rho * 287.053f * 260.0f / 100.0f, 5000u);
        static tow_adv_t adv2;
        adv2 = adv;
        assert_int_equal(tow_adv_update(&adv, 5000u, &out), TOW_OK);
        assert_partial_same(&adv2, 5000u, &out);
        ref_chain_t ch;
        assert_int_equal(ref_chain(&c, s, v, out.rho_kgm3, &ch), 0);
        if (ch.phi_rad > 60.0 * M_PI / 180.0) {
            assert_int_equal(out.command, TOW_CMD_INVALID);
            assert_true(out.flags & TOW_F_OUT_OF_ENVELOPE);
            continue;
        }
        assert_int_not_equal(out.command, TOW_CMD_INVALID);
        double s51, sex;
        ref_long_limits(ch.phi_rad, &ch.body, c.margin, 3000, &s51, &sex);
        double lim = sex * ch.c_m;
        if (isfinite(lim)) {
            if (!(out.s_min_m >= lim)) {
                print_error("case %d: s_min %.6g below exact limit %.6g (mu m_w %.4g, phi %.3g deg)\n", n,
                            (double)out.s_min_m, lim, ch.body.mu_mw, ch.phi_rad * 180 / M_PI);
                fail();
            }
            if (sex * ch.c_m > (double)out.s_min51_m || !isfinite(out.s_min51_m)) ++exact_binds;
        } else if (isinf(sex)) {
            /* unstable at the table's top: no stable length, never HOLD */
            assert_true(isinf(out.s_min_m) || out.command != TOW_CMD_HOLD);
        }
        if (ch.body.mu_mw < 50.0) ++low_mu;
        if (out.command == TOW_CMD_HOLD) {
            ++holds;
            bool ok = ref_long_stable(ch.phi_rad, ch.sigma, &ch.body) && ref_lat_stable(ch.phi_rad, ch.sigma, &ch.body);
            if (!ok) {
                print_error("case %d: HOLD at s %.6g where the exact test is unstable\n", n, (double)s);
                fail();
            }
        }
        ++cases;
    }
    printf("property: %d cases, %d HOLD, exact limit binding in %d, mu m_w < 50 in %d\n", cases, holds,
           exact_binds, low_mu);
    assert_true(cases > 1500 && holds > 200 && exact_binds > 20 && low_mu > 300);
}

/* Bad input: each gives its flag and INVALID, never a valid-looking number. */
static void test_bad_input(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    struct {
        tow_input_t in;
        float v;
        tow_status_t st;
    } rows[] = {
        {TOW_IN_TAS, NAN, TOW_ERR_ARG},          {TOW_IN_TAS, INFINITY, TOW_ERR_ARG},
        {TOW_IN_TAS, -40.0f, TOW_ERR_RANGE},     {TOW_IN_TAS, 0.0f, TOW_ERR_RANGE},
        {TOW_IN_TAS, 500.0f, TOW_ERR_RANGE},     {TOW_IN_CABLE, NAN, TOW_ERR_ARG},
        {TOW_IN_CABLE, -5.0f, TOW_ERR_RANGE},    {TOW_IN_CABLE, 1e5f, TOW_ERR_RANGE},
        {TOW_IN_CABLE, -INFINITY, TOW_ERR_ARG},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; ++i) {
        assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
        /* the other input is fine; the bad one arrives instead of a good one */
        tow_adv_set_input(&adv, rows[i].in == TOW_IN_TAS ? TOW_IN_CABLE : TOW_IN_TAS,
                          rows[i].in == TOW_IN_TAS ? 100.0f : 50.0f, 1000u);
        assert_int_equal(tow_adv_set_input(&adv, rows[i].in, rows[i].v, 1000u), rows[i].st);
        assert_int_equal(adv.rejected[rows[i].in], 1u);
        assert_int_equal(tow_adv_update(&adv, 1000u, &out), TOW_OK);
        assert_int_equal(out.command, TOW_CMD_INVALID);
        assert_true(out.flags & TOW_F_IMPLAUSIBLE);
        assert_true(out.flags & (rows[i].in == TOW_IN_TAS ? TOW_F_STALE_TAS : TOW_F_STALE_CABLE));
        assert_true(isnan(out.s_min_m) && isnan(out.s_max_m) && isnan(out.margin) && isnan(out.v_min_mps));
    }
    /* a bad value after a good one fails the input at once (docs/interface.md): the
     * last good value is not used after it, until the next good one */
    assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 1000u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 100.0f, 1000u);
    tow_adv_update(&adv, 1050u, &out);
    assert_int_not_equal(out.command, TOW_CMD_INVALID);
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_TAS, NAN, 1100u), TOW_ERR_ARG);
    tow_adv_update(&adv, 1100u, &out);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    assert_true((out.flags & TOW_F_IMPLAUSIBLE) && (out.flags & TOW_F_STALE_TAS));
    assert_true(isnan(out.tas_mps) && isnan(out.s_min_m));
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 1200u); /* the next good reading */
    tow_adv_update(&adv, 1200u, &out);
    assert_int_not_equal(out.command, TOW_CMD_INVALID);
    assert_false(out.flags & TOW_F_STALE_TAS);
    tow_adv_update(&adv, 1701u, &out);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    assert_true(out.flags & TOW_F_STALE_TAS);
    /* the sender marks a reading unusable (service code, type, length) */
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 1800u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 100.0f, 1800u);
    assert_int_equal(tow_adv_fail_input(&adv, TOW_IN_CABLE, 1810u), TOW_OK);
    tow_adv_update(&adv, 1810u, &out);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    assert_true(out.flags & TOW_F_STALE_CABLE);
    assert_int_equal(tow_adv_fail_input(&adv, (tow_input_t)42, 1810u), TOW_ERR_ARG);
    assert_int_equal(tow_adv_fail_input(NULL, TOW_IN_TAS, 1810u), TOW_ERR_ARG);
    /* bad air data: pressure and temperature out of range or NaN */
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_P_STATIC, -3.0f, 1500u), TOW_ERR_RANGE);
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_SAT, NAN, 1500u), TOW_ERR_ARG);
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_SAT, 20.0f, 1500u), TOW_ERR_RANGE); /* degC, not K */
    assert_int_equal(tow_adv_set_input(&adv, (tow_input_t)42, 1.0f, 1500u), TOW_ERR_ARG);
    assert_int_equal(tow_adv_set_input(NULL, TOW_IN_TAS, 1.0f, 1500u), TOW_ERR_ARG);
    assert_int_equal(tow_adv_update(NULL, 0u, &out), TOW_ERR_ARG);
    assert_int_equal(tow_adv_update(&adv, 0u, NULL), TOW_ERR_ARG);
    /* tension: NaN, Inf and readings below -0.1 x the working load are
     * refused like any other input (counted, flag 4) and never reach the
     * monitor; a small negative reading (a load cell's zero offset with no
     * body on the wire) is a reading, and a low one */
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_TENSION, NAN, 1500u), TOW_ERR_ARG);
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_TENSION, INFINITY, 1500u), TOW_ERR_ARG);
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_TENSION, -0.11f * c.wire_working_load_n, 1500u),
                     TOW_ERR_RANGE);
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_TENSION, 10.5f * c.wire_working_load_n, 1500u),
                     TOW_ERR_RANGE);
    assert_int_equal(adv.rejected[TOW_IN_TENSION], 4u);
    assert_false(adv.mon.low);
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_CABLE, 100.0f, 1500u), TOW_OK);
    assert_int_equal(tow_adv_set_input(&adv, TOW_IN_TENSION, -5.0f, 1500u), TOW_OK);
    assert_true(adv.mon.low);
    /* no ISA allowed: without air data, INVALID */
    c.allow_isa = false;
    run_at(&c, 50.0f, 100.0f, 1000u);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    assert_true((out.flags & TOW_F_STALE_AIR) && !(out.flags & TOW_F_ISA_RHO));
    /* invalid configuration: every update INVALID */
    example_config(&c);
    c.cma = 0.3f;
    tow_cfg_err_t e;
    assert_int_equal(tow_adv_init(&adv, &c, &e), TOW_ERR_CONFIG);
    assert_int_equal(e, TOW_CFG_CMA_UNSTABLE);
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 1000u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 100.0f, 1000u);
    tow_adv_update(&adv, 1000u, &out);
    assert_int_equal(out.command, TOW_CMD_INVALID);
}

/* the envelope: short cable PAY_OUT + flag, phi beyond 60 deg INVALID,
 * sigma beyond 300 REEL_IN + flag */
static void test_envelope(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    run_at(&c, 50.0f, 0.0f, 1000u); /* every sortie starts at s = 0 */
    assert_int_equal(out.command, TOW_CMD_PAY_OUT);
    assert_true(out.flags & TOW_F_OUT_OF_ENVELOPE);
    assert_true(isnan(out.margin));
    assert_true(out.s_min_m > 10.0f && out.s_min_m < out.s_max_m);
    run_at(&c, 50.0f, 5.0f, 1000u);
    assert_int_equal(out.command, TOW_CMD_PAY_OUT);
    assert_true(out.flags & TOW_F_OUT_OF_ENVELOPE);
    /* light body, high speed: D/W > tan 60 */
    c.mass_kg = 2.0f;
    c.pitch_inertia_kgm2 = 0.2f;
    run_at(&c, 150.0f, 100.0f, 1000u);
    assert_true(out.phi_deg > 60.0f);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    assert_true(out.flags & TOW_F_OUT_OF_ENVELOPE);
    assert_true(isnan(out.s_min_m));
    /* sigma above 300: c ~ 2 m at 150 m/s with a thick wire, 600 m paid out */
    example_config(&c);
    c.wire_diameter_m = 0.02f;
    c.wire_cd_normal = 1.3f;
    c.mass_kg = 60.0f;
    c.pitch_inertia_kgm2 = 6.0f;
    c.tas_max_mps = 250.0f;
    run_at(&c, 150.0f, 600.0f, 1000u);
    if (out.phi_deg <= 60.0f) {
        assert_true(out.sigma > 300.0f);
        assert_int_equal(out.command, TOW_CMD_REEL_IN);
        assert_true(out.flags & TOW_F_OUT_OF_ENVELOPE);
        CHECK_REL(out.s_max_m, 300.0 * out.c_m, 1e-6, "s_max at the envelope top");
    }
}

static void test_stale_and_time(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    run_at(&c, 50.0f, 100.0f, 1000u);
    assert_int_not_equal(out.command, TOW_CMD_INVALID);
    tow_adv_update(&adv, 1500u, &out); /* exactly stale_ms old: still fresh */
    assert_int_not_equal(out.command, TOW_CMD_INVALID);
    tow_adv_update(&adv, 1501u, &out);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    assert_true((out.flags & TOW_F_STALE_TAS) && (out.flags & TOW_F_STALE_CABLE));
    /* a time stamp from the future is not fresh */
    run_at(&c, 50.0f, 100.0f, 5000u);
    tow_adv_update(&adv, 4000u, &out);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    /* the 32-bit clock wraps: freshness survives the wrap */
    run_at(&c, 50.0f, 100.0f, 0xFFFFFF00u);
    tow_adv_update(&adv, 0x00000010u, &out);
    assert_int_not_equal(out.command, TOW_CMD_INVALID);
}

static void test_hysteresis(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    c.hysteresis_m = 3.0f;
    assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
    uint32_t t = 1000u;
    tow_adv_set_input(&adv, TOW_IN_TAS, 40.0f, t);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 60.0f, t);
    tow_adv_update(&adv, t, &out);
    const float smin = out.s_min_m;
    assert_int_equal(out.command, TOW_CMD_PAY_OUT);
    /* paying out at 1 m per 100 ms: stays PAY_OUT until s_min + 3 m */
    for (float s = 60.0f; s < smin + 6.0f; s += 0.5f) {
        t += 100u;
        tow_adv_set_input(&adv, TOW_IN_TAS, 40.0f, t);
        tow_adv_set_input(&adv, TOW_IN_CABLE, s, t);
        tow_adv_update(&adv, t, &out);
        if (s < smin + 3.0f) {
            assert_int_equal(out.command, TOW_CMD_PAY_OUT);
        } else {
            assert_int_equal(out.command, TOW_CMD_HOLD);
        }
    }
    /* back down: HOLD until below s_min, then PAY_OUT at once (no hysteresis into danger) */
    for (float s = smin + 5.0f; s > smin - 2.0f; s -= 0.5f) {
        t += 100u;
        tow_adv_set_input(&adv, TOW_IN_TAS, 40.0f, t);
        tow_adv_set_input(&adv, TOW_IN_CABLE, s, t);
        tow_adv_update(&adv, t, &out);
        assert_int_equal(out.command, s < smin ? TOW_CMD_PAY_OUT : TOW_CMD_HOLD);
    }
}

/* s_max parts: drum, light wire, ground clearance from radio height,
 * tension over working load; NO_SAFE_RANGE and V_min */
static void test_limits(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    c.drum_length_m = 300.0f;
    c.wire_mass_per_m_kg = 0.05f; /* light wire: 0.5 * 20 / 0.05 = 200 m */
    run_at(&c, 50.0f, 250.0f, 1000u);
    CHECK_NEAR(out.s_max_light_m, 200.0, 1e-3, "light-wire limit");
    CHECK_NEAR(out.s_max_m, 200.0, 1e-3, "s_max = light-wire limit");
    assert_int_equal(out.command, TOW_CMD_REEL_IN);
    assert_true(out.flags & TOW_F_LIGHT_WIRE);
    assert_true(out.flags & TOW_F_NO_RADIO);
    /* radio height 120 m, clearance 50 m: depth b = beta c must stay below 70 m */
    assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 1000u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 100.0f, 1000u);
    tow_adv_set_input(&adv, TOW_IN_RADIO_HEIGHT, 120.0f, 1000u);
    tow_adv_update(&adv, 1000u, &out);
    assert_false(out.flags & TOW_F_NO_RADIO);
    double phi = out.phi_deg * M_PI / 180.0;
    double beta = ref_beta_of_sigma(phi, out.s_max_ground_m / out.c_m);
    CHECK_NEAR(beta * out.c_m, 70.0, 0.01, "depth at the ground-clearance limit");
    CHECK_NEAR(out.s_max_m, out.s_max_ground_m, 0.0, "ground limit binds");
    /* radio height below the clearance: s_max 0 */
    tow_adv_set_input(&adv, TOW_IN_RADIO_HEIGHT, 30.0f, 1100u);
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 1100u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 100.0f, 1100u);
    tow_adv_update(&adv, 1100u, &out);
    CHECK_NEAR(out.s_max_m, 0.0, 0.0, "no payout below the clearance");
    assert_int_equal(out.command, TOW_CMD_NO_SAFE_RANGE);
    /* tension: measured above working load */
    example_config(&c);
    assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 1000u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 100.0f, 1000u);
    tow_adv_set_input(&adv, TOW_IN_TENSION, 2500.0f, 1000u);
    tow_adv_update(&adv, 1000u, &out);
    assert_true(out.flags & TOW_F_TENSION_OVER);
    tow_adv_set_input(&adv, TOW_IN_TENSION, 300.0f, 1050u);
    tow_adv_update(&adv, 1050u, &out);
    assert_false(out.flags & TOW_F_TENSION_OVER);
    /* computed tension above working load (T = sqrt(W^2 + D^2) > 150 N) */
    c.wire_working_load_n = 150.0f;
    run_at(&c, 50.0f, 100.0f, 1000u);
    assert_true(out.flags & TOW_F_TENSION_OVER);
    /* NO_SAFE_RANGE: drum shorter than s_min; V_min is then above V and
     * makes the present length stable */
    example_config(&c);
    c.drum_length_m = 40.0f;
    run_at(&c, 40.0f, 39.0f, 1000u);
    assert_int_equal(out.command, TOW_CMD_NO_SAFE_RANGE);
    assert_true(out.v_min_mps > 40.0f);
    ref_advice_t x;
    ref_advise(&c, 39.0, 40.0, 1.225, &x);
    CHECK_REL(out.v_min_mps, x.v_min_mps, 5e-3, "V_min");
    run_at(&c, out.v_min_mps * 1.001f, 39.0f, 1000u);
    assert_true(out.margin >= 0.0f && out.exact_stable);
}

/* sensor faults from incident patterns: frozen length counter while the
 * winch pays out, a length jump */
static void test_length_sensor(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
    uint32_t t = 1000u;
    for (int i = 0; i < 40; ++i, t += 100u) { /* paying out 2 m/s, counter frozen at 80 m */
        tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, t);
        tow_adv_set_input(&adv, TOW_IN_PAYOUT_RATE, 2.0f, t);
        tow_adv_set_input(&adv, TOW_IN_CABLE, 80.0f, t);
        tow_adv_update(&adv, t, &out);
        if (t - 1000u >= TOW_LEN_FROZEN_MS) {
            assert_true(out.flags & TOW_F_LENGTH_FROZEN);
            assert_int_equal(out.command, TOW_CMD_INVALID);
        } else {
            assert_false(out.flags & TOW_F_LENGTH_FROZEN);
        }
    }
    /* the counter moves again: fine */
    tow_adv_set_input(&adv, TOW_IN_CABLE, 80.2f, t);
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, t);
    tow_adv_update(&adv, t, &out);
    assert_false(out.flags & TOW_F_LENGTH_FROZEN);
    /* stationary winch, constant length: not frozen */
    assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
    for (int i = 0; i < 40; ++i, t += 100u) {
        tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, t);
        tow_adv_set_input(&adv, TOW_IN_PAYOUT_RATE, 0.0f, t);
        tow_adv_set_input(&adv, TOW_IN_CABLE, 80.0f, t);
        tow_adv_update(&adv, t, &out);
        assert_false(out.flags & TOW_F_LENGTH_FROZEN);
    }
    /* a jump of 50 m in 100 ms */
    tow_adv_set_input(&adv, TOW_IN_CABLE, 130.0f, t);
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, t);
    tow_adv_update(&adv, t, &out);
    assert_true(out.flags & TOW_F_LENGTH_JUMP);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    t += 600u; /* after stale_ms the jump flag clears */
    tow_adv_set_input(&adv, TOW_IN_CABLE, 130.0f, t);
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, t);
    tow_adv_update(&adv, t, &out);
    assert_false(out.flags & TOW_F_LENGTH_JUMP);
    assert_int_not_equal(out.command, TOW_CMD_INVALID);
}

/* Airspeeds so small that the dynamic pressure underflows (found by
 * fuzz_frames: 4e-34 m/s passed "tas > 0" and the chain went on with
 * R = 0, c = inf and a NaN body): INVALID with the envelope flag, never
 * an advisory, and the smallest normal airspeed the same. */
static void test_underflowing_airspeed(void **state)
{
    tow_config_t c;
    tow_chain_t ch;
    (void)state;
    example_config(&c);
    static const float tiny[] = {4.06345346e-34f, 1.0e-30f, 1.17549435e-38f, 1.0e-44f};
    for (size_t i = 0; i < sizeof tiny / sizeof tiny[0]; ++i) {
        run_at(&c, tiny[i], 136.0f, 1000u);
        assert_int_equal(out.command, TOW_CMD_INVALID);
        assert_true(out.flags & TOW_F_OUT_OF_ENVELOPE);
        assert_true(isnan(out.s_min_m) && isnan(out.s_max_m) && isnan(out.margin));
        assert_int_equal(tow_chain_eval(&c, 136.0f, tiny[i], 1.225f, &ch), TOW_ERR_RANGE);
        assert_true(isnan(ch.c_m) && isnan(ch.body.mu_mw));
    }
    /* a slow but real airspeed is still advised */
    run_at(&c, 20.0f, 136.0f, 1000u);
    assert_int_not_equal(out.command, TOW_CMD_INVALID);
}

/* The tension monitor at its boundaries (the paper, docs/design.md, flags 17 and 18): the
 * low run is judged from its first sample; 17 latches until the tension
 * has been back as long; with min_length_m or less out it does not count;
 * without fresh tension the monitor is off. */
static void feed(tow_config_t *c, float tension, uint32_t t)
{
    (void)c;
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, t);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 150.0f, t);
    tow_adv_set_input(&adv, TOW_IN_TENSION, tension, t);
}

static void test_tension_monitor(void **state)
{
    tow_config_t c;
    uint32_t t;
    (void)state;
    example_config(&c);
    const float w = c.mass_kg * 9.80665f;
    assert_int_equal(tow_adv_init(&adv, &c, NULL), TOW_OK);
    for (t = 1000u; t < 2000u; t += 100u) feed(&c, 1.02f * w, t);
    tow_adv_update(&adv, 1950u, &out);
    assert_int_equal(out.command, TOW_CMD_HOLD);
    const float t_exp = out.tension_n;
    for (t = 2000u; t <= 3000u; t += 100u) {
        feed(&c, 0.02f * w, t); /* parted at 2000 */
        tow_adv_update(&adv, t, &out);
        if (t < 3000u) {
            assert_false(out.flags & TOW_F_TENSION_LOW);
            assert_int_not_equal(out.command, TOW_CMD_INVALID);
        }
    }
    assert_true(out.flags & TOW_F_TENSION_LOW); /* at 3000: 1000 ms after the first low sample */
    assert_int_equal(out.command, TOW_CMD_INVALID);
    assert_true(isnan(out.s_min_m)); /* no advice without a body */
    for (t = 3100u; t < 4100u; t += 100u) { /* back at 3100: still latched for 1000 ms */
        feed(&c, t_exp, t);
        tow_adv_update(&adv, t, &out);
        assert_true(out.flags & TOW_F_TENSION_LOW);
    }
    feed(&c, t_exp, 4100u);
    tow_adv_update(&adv, 4100u, &out);
    assert_false(out.flags & TOW_F_TENSION_LOW);
    assert_int_equal(out.command, TOW_CMD_HOLD);
    /* 18: 30 % over the model for tension_persist_ms, then the advisory goes
     * on, flagged */
    for (t = 4200u; t <= 9200u; t += 100u) {
        feed(&c, 1.3f * t_exp, t);
        tow_adv_update(&adv, t, &out);
        assert_true(((out.flags & TOW_F_TENSION_MODEL) != 0u) == (t >= 9200u));
    }
    assert_int_equal(out.command, TOW_CMD_HOLD);
    /* reeled in to min_length_m: low tension is the body stowed, not lost */
    for (t = 10000u; t <= 12000u; t += 100u) {
        tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, t);
        tow_adv_set_input(&adv, TOW_IN_CABLE, c.min_length_m, t);
        tow_adv_set_input(&adv, TOW_IN_TENSION, 0.0f, t);
        tow_adv_update(&adv, t, &out);
        assert_false(out.flags & TOW_F_TENSION_LOW);
    }
    /* the load cell falls silent: the monitor is off (flag 14 only) */
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 12600u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 150.0f, 12600u);
    tow_adv_update(&adv, 13300u, &out); /* the jump from min_length_m back to 150 m has passed */
    tow_adv_set_input(&adv, TOW_IN_TAS, 50.0f, 13300u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, 150.0f, 13300u);
    tow_adv_update(&adv, 13300u, &out);
    assert_true(out.flags & TOW_F_STALE_TENSION);
    assert_false(out.flags & (TOW_F_TENSION_LOW | TOW_F_TENSION_MODEL));
    assert_int_equal(out.command, TOW_CMD_HOLD);
}

static void test_names(void **state)
{
    (void)state;
    assert_string_equal(tow_cmd_name(TOW_CMD_PAY_OUT), "PAY_OUT");
    assert_string_equal(tow_cmd_name(TOW_CMD_HOLD), "HOLD");
    assert_string_equal(tow_cmd_name(TOW_CMD_REEL_IN), "REEL_IN");
    assert_string_equal(tow_cmd_name(TOW_CMD_NO_SAFE_RANGE), "NO_SAFE_RANGE");
    assert_string_equal(tow_cmd_name(TOW_CMD_INVALID), "INVALID");
    assert_string_equal(tow_cmd_name((tow_cmd_t)77), "INVALID");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spec_example),   cmocka_unit_test(test_against_exact),
        cmocka_unit_test(test_vmin_vs_exact),
        cmocka_unit_test(test_property_random), cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_envelope),        cmocka_unit_test(test_stale_and_time),
        cmocka_unit_test(test_hysteresis),      cmocka_unit_test(test_limits),
        cmocka_unit_test(test_length_sensor),   cmocka_unit_test(test_names),
        cmocka_unit_test(test_underflowing_airspeed), cmocka_unit_test(test_tension_monitor),
    };
    return cmocka_run_group_tests_name("advisor", tests, NULL, NULL);
}
