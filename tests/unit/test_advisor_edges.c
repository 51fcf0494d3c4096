/* test_advisor_edges.c - the advisor's and the app's edges that the other
 * unit tests did not hold (found by mutation runs, tests/bench/mutate.py):
 * init resets every field, cd_implied's value, the frozen-length check's
 * payout-rate thresholds, hysteresis on reel-in, the lateral body, the
 * ground limit's edge, node-ID 1, the box's V_min corners, reconfigure,
 * refused inputs, independence of earlier memory, the disagree flag. */
#include "tcheck.h"

#include <math.h>
#include <string.h>

#include "example_config.h"
#include "same_record.h"
#include "ref_advise.h"
#include "tow_criteria.h"
#include "tow_table.h"
#include "tow_app.h"

static tow_adv_t clean_a, dirty_a;

static tow_app_t clean_app, dirty_app;

/* the same timed inputs into an advisor: every input, the length moving
 * and frozen, the tension off the model, a refused value, a foreign node */
static void drive(tow_adv_t *a, uint32_t t, tow_advisory_t *out)
{
    const float k = (float)(t / 100u);
    const float cable = 60.0f + 0.2f * ((t < 7000u) ? k : 70.0f); /* moving, then frozen from 7 s */
    (void)tow_adv_set_input(a, TOW_IN_TAS, 50.0f + 0.05f * k, t);
    (void)tow_adv_set_input(a, TOW_IN_P_STATIC, 950.0f, t);
    (void)tow_adv_set_input(a, TOW_IN_SAT, 280.0f, t);
    (void)tow_adv_set_input(a, TOW_IN_RADIO_HEIGHT, 900.0f, t);
    (void)tow_adv_set_input(a, TOW_IN_CABLE, cable, t);
    (void)tow_adv_set_input(a, TOW_IN_PAYOUT_RATE, 2.0f, t);
    (void)tow_adv_set_input(a, TOW_IN_TENSION, (t < 1500u) ? 200.0f : 320.0f, t); /* off the model */
    if (t == 2500u) (void)tow_adv_set_input(a, TOW_IN_SAT, 0.0f, t); /* refused */
    if (t == 5000u) (void)tow_adv_foreign(a, TOW_IN_TAS, false, t);
    (void)tow_adv_update(a, t, out);
}

static bool same_all(const tow_advisory_t *x, const tow_advisory_t *y)
{
    uint32_t u[4];
    memcpy(&u[0], &x->cd_implied, 4);
    memcpy(&u[1], &y->cd_implied, 4);
    memcpy(&u[2], &x->s_min_nominal_m, 4);
    memcpy(&u[3], &y->s_min_nominal_m, 4);
    return same_record(x, y) && u[0] == u[1] && u[2] == u[3];
}

/* tow_adv_init resets every field: an advisor whose memory held garbage
 * gives the same records as a zeroed one, and so does a tow_app_t */
static void test_init_resets_everything(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    c.tension_accuracy_n = 1.0f;
    c.tol_cd = 0.1f; /* the box's state too */
    memset(&clean_a, 0, sizeof clean_a);
    memset(&dirty_a, 0xA5, sizeof dirty_a);
    assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
    assert_int_equal(tow_adv_init(&dirty_a, &c, NULL), TOW_OK);
    uint32_t flags_seen = 0u;
    for (uint32_t t = 1000u; t <= 9500u; t += 100u) {
        tow_advisory_t x, y;
        drive(&clean_a, t, &x);
        drive(&dirty_a, t, &y);
        if (!same_all(&x, &y)) {
            print_error("at %u ms: clean %s 0x%06x s_min %g, dirty %s 0x%06x s_min %g\n", (unsigned)t,
                        tow_cmd_name(x.command), (unsigned)x.flags, (double)x.s_min_m, tow_cmd_name(y.command),
                        (unsigned)y.flags, (double)y.s_min_m);
            fail();
        }
        flags_seen |= x.flags;
    }
    print_message("init from garbage: flags seen 0x%06x\n", (unsigned)flags_seen);
    /* the scenario reached what it is for */
    assert_true((flags_seen & (TOW_F_LENGTH_FROZEN | TOW_F_IMPLAUSIBLE | TOW_F_TENSION_MODEL |
                               TOW_F_FOREIGN_SOURCE)) ==
                (TOW_F_LENGTH_FROZEN | TOW_F_IMPLAUSIBLE | TOW_F_TENSION_MODEL | TOW_F_FOREIGN_SOURCE));
    /* the app: decoder state, schedule and sets, from garbage or zero */
    memset(&clean_app, 0, sizeof clean_app);
    memset(&dirty_app, 0x5A, sizeof dirty_app);
    assert_int_equal(tow_app_init(&clean_app, &c, 0x50u, NULL), TOW_OK);
    assert_int_equal(tow_app_init(&dirty_app, &c, 0x50u, NULL), TOW_OK);
    uint8_t code = 0u;
    int sets = 0;
    for (uint32_t t = 1000u; t <= 8000u; t += 50u) {
        tow_can_frame_t f, o1[TOW_OUT_FRAMES], o2[TOW_OUT_FRAMES];
        const uint8_t node = (t == 3000u) ? 11u : 10u; /* one frame of a second node */
        tow_encode_float(&f, TOW_ID_TAS, node, code, 55.0f);
        assert_int_equal(tow_app_rx(&clean_app, &f, t), tow_app_rx(&dirty_app, &f, t));
        tow_encode_float(&f, TOW_ID_CABLE, 10u, code, 80.0f);
        assert_int_equal(tow_app_rx(&clean_app, &f, t), tow_app_rx(&dirty_app, &f, t));
        code = (uint8_t)(code + ((t % 200u == 0u) ? 2u : 1u)); /* some codes lost */
        const int32_t n1 = tow_app_tick(&clean_app, t, o1), n2 = tow_app_tick(&dirty_app, t, o2);
        assert_int_equal(n1, n2);
        if (n1 > 0) {
            ++sets;
            for (int k = 0; k < TOW_OUT_FRAMES; ++k) { /* field by field: the struct has padding */
                assert_int_equal(o1[k].id, o2[k].id);
                assert_int_equal(o1[k].dlc, o2[k].dlc);
                assert_memory_equal(o1[k].data, o2[k].data, sizeof o1[k].data);
            }
        }
    }
    assert_memory_equal(clean_app.rx.count, dirty_app.rx.count, sizeof clean_app.rx.count);
    assert_int_equal(clean_app.rx.gaps, dirty_app.rx.gaps);
    assert_int_equal(clean_app.rx.n_foreign, dirty_app.rx.n_foreign);
    assert_int_equal(clean_app.adv.bit.passes, dirty_app.adv.bit.passes);
    assert_true(sets > 60 && clean_app.rx.gaps > 0u && clean_app.rx.n_foreign == 1u);
}

/* cd_implied = sqrt(T^2 - W^2) / (q S_ref), computed here in double */
static void test_cd_implied_value(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    c.tension_accuracy_n = 1.0f; /* a 1 N load cell */
    const float tas = 60.0f, tension = 320.0f;
    assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
    (void)tow_adv_set_input(&clean_a, TOW_IN_TAS, tas, 1000u);
    (void)tow_adv_set_input(&clean_a, TOW_IN_CABLE, 100.0f, 1000u);
    (void)tow_adv_set_input(&clean_a, TOW_IN_TENSION, tension, 1000u);
    tow_advisory_t o;
    assert_int_equal(tow_adv_update(&clean_a, 1000u, &o), TOW_OK);
    const double w = (double)c.mass_kg * 9.80665, q = 0.5 * 1.225 * (double)tas * (double)tas;
    const double want = sqrt((double)tension * tension - w * w) / (q * (double)c.ref_area_m2);
    CHECK_REL(o.cd_implied, want, 2e-6, "cd_implied");
    /* where the tension cannot determine it (the default 40 N accuracy): empty */
    example_config(&c);
    assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
    (void)tow_adv_set_input(&clean_a, TOW_IN_TAS, tas, 1000u);
    (void)tow_adv_set_input(&clean_a, TOW_IN_CABLE, 100.0f, 1000u);
    (void)tow_adv_set_input(&clean_a, TOW_IN_TENSION, tension, 1000u);
    assert_int_equal(tow_adv_update(&clean_a, 1000u, &o), TOW_OK);
    assert_true(isnan(o.cd_implied));
}

/* the frozen-length check's edges: a payout rate of exactly
 * TOW_LEN_FROZEN_RATE_MPS counts as moving, just below it does not; the
 * flag needs TOW_LEN_FROZEN_MS both of an unchanged length and of the rate */
static void test_frozen_edges(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    const float rates[2] = {TOW_LEN_FROZEN_RATE_MPS, nextafterf(TOW_LEN_FROZEN_RATE_MPS, 0.0f)};
    for (int r = 0; r < 2; ++r) {
        assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
        for (uint32_t t = 1000u; t <= 6000u; t += 100u) {
            tow_advisory_t o;
            /* the length unchanged from 1000; the winch reports the rate from 2000 */
            (void)tow_adv_set_input(&clean_a, TOW_IN_TAS, 50.0f, t);
            (void)tow_adv_set_input(&clean_a, TOW_IN_CABLE, 80.0f, t);
            (void)tow_adv_set_input(&clean_a, TOW_IN_PAYOUT_RATE, (t >= 2000u) ? -rates[r] : 0.0f, t);
            (void)tow_adv_update(&clean_a, t, &o);
            const bool want = r == 0 && t >= 2000u + TOW_LEN_FROZEN_MS;
            if (((o.flags & TOW_F_LENGTH_FROZEN) != 0u) != want) {
                print_error("rate %.9g at %u ms: frozen %d, want %d\n", (double)rates[r], (unsigned)t,
                            (o.flags & TOW_F_LENGTH_FROZEN) != 0u, want);
                fail();
            }
        }
    }
}

/* one evaluation of clean_a (its configuration: the caller's init) at V,
 * s, sea-level ISA (no static pressure: allow_isa), radio height r (NaN:
 * none) */
static void eval_at(float tas, float s, float r, uint32_t t, tow_advisory_t *o)
{
    (void)tow_adv_set_input(&clean_a, TOW_IN_TAS, tas, t);
    (void)tow_adv_set_input(&clean_a, TOW_IN_CABLE, s, t);
    if (!isnan(r)) (void)tow_adv_set_input(&clean_a, TOW_IN_RADIO_HEIGHT, r, t);
    (void)tow_adv_update(&clean_a, t, o);
}

static void lateral_body(tow_config_t *c)
{
    example_config(c);
    c->mass_kg = 56.0f;
    c->pitch_inertia_kgm2 = 5.1f;
    c->ref_area_m2 = 0.098f;
    c->ref_length_m = 0.7f;
    c->cd = 0.12f;
    c->czw = 6.3f;
    c->cma = -0.07f;
    c->cmq = -0.032f;
    c->drum_length_m = 1500.0f;
}

/* a fresh advisor for c at V and s: its record in *o, and its lateral
 * lower limit against the exact path's (which must have one when want) */
static void lateral_vs_exact(const tow_config_t *c, float v, float s, bool want, tow_advisory_t *o)
{
    ref_advice_t x;
    assert_int_equal(tow_adv_init(&clean_a, c, NULL), TOW_OK);
    eval_at(v, s, NAN, 1000u, o);
    assert_int_equal(ref_advise(c, (double)s, (double)v, 1.225, &x), 0);
    if (want) assert_true(isfinite(x.s_min_lateral_m));
    CHECK_REL(o->s_min_lateral_m, x.s_min_lateral_m, 1e-4, "lateral lower limit at %g m/s", (double)v);
}

/* hysteresis on the way into HOLD from above too: REEL_IN holds until
 * s_max - hysteresis_m; leaving HOLD past s_max is immediate */
static void test_reel_in_hysteresis(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    c.hysteresis_m = 3.0f;
    assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
    tow_advisory_t o;
    eval_at(50.0f, 100.0f, NAN, 500u, &o);
    const float smax = o.s_max_m; /* the light-wire limit, 500 m */
    assert_true(smax > 300.0f && o.command == TOW_CMD_HOLD);
    /* s_max - 3 m exactly: out of REEL_IN (the band is s <= s_max - hysteresis) */
    const float path[] = {-5.0f, -0.5f, 1.0f, -1.0f, -2.5f, -3.0f, -0.1f, 0.0f, 0.5f};
    const tow_cmd_t want[] = {TOW_CMD_HOLD, TOW_CMD_HOLD, TOW_CMD_REEL_IN, TOW_CMD_REEL_IN, TOW_CMD_REEL_IN,
                              TOW_CMD_HOLD, TOW_CMD_HOLD, TOW_CMD_HOLD, TOW_CMD_REEL_IN};
    uint32_t t = 60000u; /* 400 m from 100 m takes a minute: no length jump */
    for (size_t i = 0; i < sizeof path / sizeof path[0]; ++i, t += 500u) {
        eval_at(50.0f, smax + path[i], NAN, t, &o);
        assert_true(o.s_max_m == smax);
        if (o.command != want[i]) {
            print_error("s_max %+.1f m: %s, want %s\n", (double)path[i], tow_cmd_name(o.command),
                        tow_cmd_name(want[i]));
            fail();
        }
    }
}

/* examples/lateral.ini's body, whose lateral limit binds from 60 to 105
 * m/s at sea level: the lateral lower limit against the exact path, the
 * flag that says it binds, and a length stable by (51) and the sextic but
 * not laterally is never HOLD */
static void test_lateral_body(void **state)
{
    (void)state;
    tow_config_t c;
    lateral_body(&c);
    int binds = 0;
    for (float v = 60.0f; v <= 150.0f; v += 10.0f) {
        tow_advisory_t o;
        lateral_vs_exact(&c, v, 1000.0f, false, &o);
        const bool lat = o.s_min_lateral_m > o.s_min_exact_m && o.s_min_lateral_m > o.s_min51_m;
        assert_true(((o.flags & TOW_F_MIN_BY_LATERAL) != 0u) == lat);
        if (lat) {
            ++binds;
            assert_true(o.s_min_m == o.s_min_lateral_m);
            /* halfway between the longitudinal limits and the lateral one */
            const float lon = (o.s_min51_m > o.s_min_exact_m) ? o.s_min51_m : o.s_min_exact_m;
            const float s = 0.5f * (lon + o.s_min_lateral_m);
            assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
            eval_at(v, s, NAN, 2000u, &o);
            assert_false(o.exact_stable);
            assert_true(o.flags & TOW_F_EXACT_UNSTABLE);
            assert_int_equal(o.command, TOW_CMD_PAY_OUT);
        }
    }
    assert_true(binds >= 4);
}

/* a binding to node-ID 1, the lowest there is, binds (0 is "unbound") */
static void test_node_one(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    c.node_in[TOW_IN_TAS] = 1.0f;
    tow_rx_state_t rx;
    tow_can_frame_t f;
    assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
    tow_rx_init(&rx);
    tow_encode_float(&f, TOW_ID_TAS, 1u, 0u, 60.0f);
    assert_int_equal(tow_rx_frame(&rx, &clean_a, &f, 100u), TOW_RX_OK);
    tow_encode_float(&f, TOW_ID_TAS, 2u, 0u, 30.0f);
    assert_int_equal(tow_rx_frame(&rx, &clean_a, &f, 110u), TOW_RX_FOREIGN);
    tow_encode_float(&f, TOW_ID_TAS, 1u, 1u, 61.0f);
    assert_int_equal(tow_rx_frame(&rx, &clean_a, &f, 120u), TOW_RX_OK);
    assert_true(clean_a.in[TOW_IN_TAS].value == 61.0f);
}

/* a body whose lateral band lies above beta = 1 (1.13 .. 3.37): its
 * lateral lower limit against the exact path (the band's existence test
 * must not ask for more than g2 > 0) */
static void test_lateral_band_above_one(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    c.mass_kg = 56.352f;
    c.pitch_inertia_kgm2 = 6.162f;
    c.ref_area_m2 = 0.039f;
    c.ref_length_m = 0.534f;
    c.cd = 0.515f;
    c.czw = 4.607f;
    c.cma = -0.022f;
    c.cmq = -3.717f;
    c.drum_length_m = 5000.0f;
    int n = 0;
    for (float v = 30.0f; v <= 90.0f; v += 20.0f) {
        tow_advisory_t o;
        lateral_vs_exact(&c, v, 500.0f, true, &o);
        ++n;
    }
    assert_int_equal(n, 4);
}

/* the ground limit at its edge: radio height just above the clearance
 * gives a small s_max, just below none */
static void test_ground_edge(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c); /* clearance 60 m */
    tow_advisory_t o;
    assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
    eval_at(50.0f, 20.0f, c.ground_clearance_m + 0.5f, 1000u, &o);
    assert_true(o.s_max_ground_m > 0.4f && o.s_max_ground_m < 10.0f && o.s_max_m == o.s_max_ground_m);
    assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
    eval_at(50.0f, 20.0f, c.ground_clearance_m - 0.5f, 1000u, &o);
    assert_true(o.s_max_ground_m == 0.0f && o.command == TOW_CMD_NO_SAFE_RANGE);
}

/* V_min over the tolerance box is at least every corner body's own V_min
 * (each corner is a body of the box; 0.5 % for the two searches' tolerances) */
static void box_vmin_corners(int body, float tas, float s, float tol)
{
    tow_config_t c;
    if (body == 0) {
        example_config(&c);
    } else {
        lateral_body(&c);
    }
    c.tol_cd = c.tol_czw = c.tol_cma = c.tol_cmq = c.tol_inertia = tol;
    tow_advisory_t o;
    assert_int_equal(tow_adv_init(&clean_a, &c, NULL), TOW_OK);
    eval_at(tas, s, NAN, 1000u, &o);
    const float vbox = o.v_min_mps;
    assert_true(isfinite(vbox));
    float vmax = 0.0f;
    for (int k = 0; k < 32; ++k) {
        tow_config_t b = c;
        b.tol_cd = b.tol_czw = b.tol_cma = b.tol_cmq = b.tol_inertia = 0.0f;
        b.cd *= (k & 1) ? 1.0f + tol : 1.0f - tol;
        b.czw *= (k & 2) ? 1.0f + tol : 1.0f - tol;
        b.cma *= (k & 4) ? 1.0f + tol : 1.0f - tol;
        b.cmq *= (k & 8) ? 1.0f + tol : 1.0f - tol;
        b.pitch_inertia_kgm2 *= (k & 16) ? 1.0f + tol : 1.0f - tol;
        assert_int_equal(tow_adv_init(&clean_a, &b, NULL), TOW_OK);
        eval_at(tas, s, NAN, 1000u, &o);
        assert_true(isfinite(o.v_min_mps));
        if (o.v_min_mps > vmax) vmax = o.v_min_mps;
        if (!(vbox >= 0.995f * o.v_min_mps)) {
            print_error("corner %d: V_min %g above the box's %g\n", k, (double)o.v_min_mps, (double)vbox);
            fail();
        }
    }
    /* and not far above the worst corner: the box is those corners' hull */
    assert_true(vbox <= 1.1f * vmax);
    print_message("box V_min %.3f m/s, the worst of 32 corners %.3f m/s\n", (double)vbox, (double)vmax);
}

/* the example body at 120 m (+-15 %), and the lateral body at 1,000 m
 * (+-2 %), where the lateral limit sets the box's V_min (81 m/s) */
static void test_box_vmin_corners(void **state)
{
    (void)state;
    box_vmin_corners(0, 50.0f, 120.0f, 0.15f);
    box_vmin_corners(1, 80.0f, 1000.0f, 0.02f); /* a marginal body: +-5 % leaves no stable length */
}

/* A running app's new configuration (the daemon's SIGHUP): a good one is in
 * force at once (the period, the margin), the message codes and the inputs
 * carry on, so the next set is valid and follows the last one's code; a bad
 * one changes nothing and says why; NULL is refused. */
static void test_reconfigure(void **state)
{
    (void)state;
    static tow_app_t app;
    tow_config_t c, c2, bad;
    tow_cfg_err_t e = TOW_CFG_OK;
    tow_can_frame_t out[TOW_OUT_FRAMES];
    example_config(&c);
    assert_int_equal(tow_app_init(&app, &c, 0x50u, NULL), TOW_OK);
    (void)tow_adv_set_input(&app.adv, TOW_IN_TAS, 50.0f, 0u);
    (void)tow_adv_set_input(&app.adv, TOW_IN_CABLE, 150.0f, 0u);
    assert_true(tow_app_tick(&app, 0u, out) > 0);
    const uint8_t code0 = out[0].data[3];
    assert_int_equal(app.period_ms, 100u);
    c2 = c;
    c2.rate_hz = 20.0f;
    c2.margin = 0.2f;
    assert_int_equal(tow_app_reconfigure(&app, &c2, &e), TOW_OK);
    assert_int_equal(e, TOW_CFG_OK);
    assert_int_equal(app.period_ms, 50u);
    assert_true(app.adv.cfg.margin == 0.2f);
    assert_true(app.adv.in[TOW_IN_TAS].seen && app.adv.in[TOW_IN_TAS].value == 50.0f);
    (void)tow_adv_set_input(&app.adv, TOW_IN_TAS, 50.0f, 90u);
    (void)tow_adv_set_input(&app.adv, TOW_IN_CABLE, 150.0f, 90u);
    assert_true(tow_app_tick(&app, 100u, out) > 0);
    assert_int_equal(out[0].data[3], (uint8_t)(code0 + 1u));
    assert_true(app.last.command != TOW_CMD_INVALID);
    bad = c2;
    bad.margin = -1.0f;
    assert_int_equal(tow_app_reconfigure(&app, &bad, &e), TOW_ERR_CONFIG);
    assert_int_equal(e, TOW_CFG_MARGIN);
    assert_true(app.adv.cfg.margin == 0.2f);
    assert_int_equal(app.period_ms, 50u);
    assert_int_equal(tow_app_reconfigure(NULL, &c2, &e), TOW_ERR_ARG);
    assert_int_equal(tow_app_reconfigure(&app, NULL, &e), TOW_ERR_ARG);
    assert_int_equal(tow_adv_reconfigure(NULL, &c2, NULL), TOW_ERR_ARG);
    assert_int_equal(tow_adv_reconfigure(&app.adv, NULL, NULL), TOW_ERR_ARG);
}

/* An input index one past the last is refused, not read beyond the array. */
static void test_fail_input_bounds(void **state)
{
    (void)state;
    static tow_adv_t a;
    tow_config_t c;
    example_config(&c);
    assert_int_equal(tow_adv_init(&a, &c, NULL), TOW_OK);
    assert_int_equal(tow_adv_fail_input(&a, (tow_input_t)TOW_IN_COUNT, 0u), TOW_ERR_ARG);
    assert_int_equal(tow_adv_fail_input(&a, TOW_IN_TAS, 0u), TOW_OK);
}

/* What init and the decoders leave does not depend on what the memory held
 * before (a daemon's static state is zero, a stack or a reused buffer is
 * not): every field of tow_rx_init's and tow_adv_init's state, the same
 * inputs then giving the same advisories, an update's record and a
 * decoded frame are the same over zeroed and over 0xA5-filled memory. */
static void test_independent_of_prior_memory(void **state)
{
    (void)state;
    static tow_rx_state_t r1, r2;
    static tow_adv_t a1, a2;
    tow_config_t c, bad;
    tow_advisory_t o1, o2;
    tow_rx_dec_t d1, d2;
    memset(&r1, 0, sizeof r1);
    memset(&r2, 0xA5, sizeof r2);
    tow_rx_init(&r1);
    tow_rx_init(&r2);
    for (int i = 0; i < TOW_IN_COUNT; ++i) {
        assert_int_equal(r1.last_code[i], r2.last_code[i]);
        assert_int_equal(r1.seen[i], r2.seen[i]);
        assert_int_equal(r1.src[i].node, r2.src[i].node);
        assert_int_equal(r1.src[i].seen, r2.src[i].seen);
        assert_int_equal(r1.src[i].other_seen, r2.src[i].other_seen);
        assert_int_equal(r1.src[i].t_ms, r2.src[i].t_ms);
        assert_int_equal(r1.src[i].other_t_ms, r2.src[i].other_t_ms);
    }
    for (int i = 0; i < TOW_RX_COUNT; ++i) assert_int_equal(r1.count[i], r2.count[i]);
    for (int i = 0; i < TOW_RX_FOREIGN_MAX; ++i) {
        assert_int_equal(r1.foreign[i].which, r2.foreign[i].which);
        assert_int_equal(r1.foreign[i].node, r2.foreign[i].node);
        assert_int_equal(r1.foreign[i].conflict, r2.foreign[i].conflict);
        assert_int_equal(r1.foreign[i].count, r2.foreign[i].count);
    }
    assert_int_equal(r1.gaps, r2.gaps);
    assert_int_equal(r1.n_foreign, r2.n_foreign);
    assert_int_equal(r1.foreign_unlisted, r2.foreign_unlisted);

    example_config(&c);
    memset(&a1, 0, sizeof a1);
    memset(&a2, 0xA5, sizeof a2);
    assert_int_equal(tow_adv_init(&a1, &c, NULL), TOW_OK);
    assert_int_equal(tow_adv_init(&a2, &c, NULL), TOW_OK);
    for (int i = 0; i < TOW_IN_COUNT; ++i) {
        assert_true(isnan(a1.in[i].value) && isnan(a2.in[i].value));
        assert_int_equal(a1.in[i].t_ms, a2.in[i].t_ms);
        assert_int_equal(a1.in[i].seen, a2.in[i].seen);
        assert_int_equal(a1.in[i].failed, a2.in[i].failed);
        assert_int_equal(a1.rejected[i], a2.rejected[i]);
    }
    assert_int_equal(a1.last_cmd, a2.last_cmd);
    assert_int_equal(a1.rate_on_t_ms, a2.rate_on_t_ms);
    assert_int_equal(a1.len_jump_seen, a2.len_jump_seen);
    assert_int_equal(a1.vmin_due, a2.vmin_due);
    assert_int_equal(a1.foreign_seen, a2.foreign_seen);
    /* the same inputs, the same advisories, into records that held zeros and 0xA5 */
    for (uint32_t t = 0; t <= 3000u; t += 100u) {
        const float cable = (t < 1500u) ? 150.0f : 150.0f + 0.6f * (float)(t - 1500u) / 1000.0f;
        (void)tow_adv_set_input(&a1, TOW_IN_TAS, 50.0f, t);
        (void)tow_adv_set_input(&a2, TOW_IN_TAS, 50.0f, t);
        (void)tow_adv_set_input(&a1, TOW_IN_CABLE, cable, t);
        (void)tow_adv_set_input(&a2, TOW_IN_CABLE, cable, t);
        (void)tow_adv_set_input(&a1, TOW_IN_PAYOUT_RATE, t < 1500u ? 0.0f : 0.6f, t);
        (void)tow_adv_set_input(&a2, TOW_IN_PAYOUT_RATE, t < 1500u ? 0.0f : 0.6f, t);
        memset(&o1, 0, sizeof o1);
        memset(&o2, 0xA5, sizeof o2);
        (void)tow_adv_update(&a1, t, &o1);
        (void)tow_adv_update(&a2, t, &o2);
        assert_true(same_record(&o1, &o2));
        assert_true(o1.command != TOW_CMD_INVALID);
    }
    /* a refused configuration: nothing is fresh in either */
    bad = c;
    bad.margin = -1.0f;
    memset(&a1, 0, sizeof a1);
    memset(&a2, 0xA5, sizeof a2);
    assert_int_equal(tow_adv_init(&a1, &bad, NULL), TOW_ERR_CONFIG);
    assert_int_equal(tow_adv_init(&a2, &bad, NULL), TOW_ERR_CONFIG);
    assert_true(a1.cfg.stale_ms == 0.0f && a2.cfg.stale_ms == 0.0f);
    /* a decoded frame: an input's and an unknown id's */
    for (int k = 0; k < 2; ++k) {
        tow_can_frame_t f;
        memset(&f, 0, sizeof f);
        f.id = k == 0 ? 0x13Cu : 0x555u;
        f.dlc = 8u;
        f.data[0] = 0x0A;
        f.data[1] = 0x02;
        f.data[3] = 0x07;
        f.data[4] = 0x42;
        f.data[5] = 0x48;
        memset(&d1, 0, sizeof d1);
        memset(&d2, 0xA5, sizeof d2);
        assert_int_equal(tow_rx_decode(&f, &d1), tow_rx_decode(&f, &d2));
        assert_int_equal(d1.r, d2.r);
        assert_int_equal(d1.which, d2.which);
        assert_int_equal(d1.node, d2.node);
        assert_int_equal(d1.code, d2.code);
        assert_true(d1.value == d2.value);
    }
}

/* (51) and the exact path agree on a stable body, and the advisory says so:
 * no DISAGREE flag at any length where both call it stable, including
 * those whose (51) margin lies between the configured 0.1 and 0.6. */
static void test_disagree_flag(void **state)
{
    (void)state;
    static tow_adv_t a;
    tow_config_t c;
    tow_advisory_t o;
    int both = 0, mid = 0;
    example_config(&c);
    for (float s = 40.0f; s <= 600.0f; s += 10.0f) {
        assert_int_equal(tow_adv_init(&a, &c, NULL), TOW_OK);
        (void)tow_adv_set_input(&a, TOW_IN_TAS, 50.0f, 0u);
        (void)tow_adv_set_input(&a, TOW_IN_CABLE, s, 0u);
        (void)tow_adv_update(&a, 0u, &o);
        if (o.command == TOW_CMD_INVALID || !o.exact_stable || !(o.margin >= c.margin)) continue;
        ++both;
        if (o.margin < 0.6f) ++mid;
        assert_true((o.flags & TOW_F_DISAGREE) == 0u);
    }
    assert_true(both >= 5 && mid >= 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_resets_everything),
        cmocka_unit_test(test_cd_implied_value),
        cmocka_unit_test(test_frozen_edges),
        cmocka_unit_test(test_reel_in_hysteresis),
        cmocka_unit_test(test_lateral_body),
        cmocka_unit_test(test_ground_edge),
        cmocka_unit_test(test_lateral_band_above_one),
        cmocka_unit_test(test_node_one),
        cmocka_unit_test(test_box_vmin_corners),
        cmocka_unit_test(test_reconfigure),
        cmocka_unit_test(test_fail_input_bounds),
        cmocka_unit_test(test_independent_of_prior_memory),
        cmocka_unit_test(test_disagree_flag),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
