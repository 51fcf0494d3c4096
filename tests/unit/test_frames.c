/* test_frames.c - CANaerospace codec, decoder checks, tow_app's schedule and
 * the daemon loop over the RAM fake driver (hal/fake) with a simulated clock. */
#include "tcheck.h"

#include <errno.h>
#include <string.h>

#include "example_config.h"
#include "same_record.h"
#include "hal_fake.h"
#include "tow_app.h"
#include "tow_bit.h"
#include "tow_table.h"
#include "tow_loop.h"

static uint32_t sim_ms;
static uint32_t sim_now(void) { return sim_ms; }

static tow_can_frame_t in_frame(uint32_t id, uint8_t code, float v)
{
    tow_can_frame_t f;
    tow_encode_float(&f, id, 10u, code, v);
    return f;
}

static void test_codec(void **state)
{
    (void)state;
    tow_can_frame_t f = in_frame(TOW_ID_TAS, 7u, 42.5f);
    /* layout: node, type FLOAT, service 0, code, big-endian IEEE value */
    const uint8_t want[8] = {10, 2, 0, 7, 0x42, 0x2A, 0x00, 0x00};
    assert_int_equal(f.id, 316);
    assert_int_equal(f.dlc, 8);
    assert_memory_equal(f.data, want, 8);
    assert_true(tow_decode_float(&f) == 42.5f);
    tow_encode_ulong(&f, TOW_ID_STATUS, 0x50u, 255u, 0x00123402u);
    const uint8_t w2[8] = {0x50, 4, 0, 255, 0x00, 0x12, 0x34, 0x02};
    assert_memory_equal(f.data, w2, 8);
    assert_int_equal(tow_decode_ulong(&f), 0x00123402u);
    /* the advisory set: TOW_OUT_FRAMES frames, ids 200.., one message code */
    tow_advisory_t a;
    memset(&a, 0, sizeof a);
    a.s_min_m = 69.7f;
    a.s_max_m = 400.0f;
    a.margin = NAN;
    a.command = TOW_CMD_HOLD;
    a.flags = TOW_F_ISA_RHO | TOW_F_NO_RADIO;
    a.v_min_mps = 31.0f;
    a.p_b_s = 4.9f;
    a.p_a_s = 16.0f;
    tow_can_frame_t set[TOW_OUT_FRAMES];
    tow_encode_advisory(&a, 0x50u, 9u, set);
    for (int i = 0; i < TOW_OUT_FRAMES; ++i) {
        assert_int_equal(set[i].id, 200u + (uint32_t)i);
        assert_int_equal(set[i].data[3], 9);
        assert_int_equal(set[i].data[1], i == 3 ? TOW_CA_ULONG : TOW_CA_FLOAT);
    }
    assert_true(tow_decode_float(&set[0]) == 69.7f);
    assert_true(isnan(tow_decode_float(&set[2])));
    assert_int_equal(tow_decode_ulong(&set[3]), (uint32_t)TOW_CMD_HOLD | ((TOW_F_ISA_RHO | TOW_F_NO_RADIO) << 8));
}

/* every reason a frame is refused, counted */
static void test_decoder(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    tow_adv_t a;
    tow_rx_state_t rx;
    assert_int_equal(tow_adv_init(&a, &c, NULL), TOW_OK);
    tow_rx_init(&rx);
    tow_can_frame_t f = in_frame(TOW_ID_TAS, 0u, 40.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 100u), TOW_RX_OK);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 110u), TOW_RX_REPEAT); /* same code again */
    f = in_frame(TOW_ID_TAS, 1u, 40.0f);
    f.dlc = 4;
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 120u), TOW_RX_BAD_DLC);
    f = in_frame(TOW_ID_TAS, 1u, 40.0f);
    f.data[1] = TOW_CA_ULONG;
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 130u), TOW_RX_BAD_TYPE);
    f = in_frame(TOW_ID_TAS, 1u, 40.0f);
    f.data[2] = 3;
    assert_true(a.in[TOW_IN_TAS].failed); /* the wrong length and type failed it already */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 140u), TOW_RX_BAD_SERVICE);
    assert_true(a.in[TOW_IN_TAS].failed);
    f = in_frame(TOW_ID_TAS, 1u, NAN);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 150u), TOW_RX_NOT_FINITE);
    f = in_frame(TOW_ID_TAS, 2u, INFINITY);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 155u), TOW_RX_NOT_FINITE);
    f = in_frame(TOW_ID_TAS, 3u, -5.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 160u), TOW_RX_RANGE);
    f = in_frame(TOW_ID_TAS, 9u, 41.0f); /* codes 4..8 lost */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 170u), TOW_RX_OK);
    assert_false(a.in[TOW_IN_TAS].failed); /* a good reading ends it */
    assert_int_equal(rx.gaps, 5u);
    f = in_frame(TOW_ID_TAS, 10u, 41.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 180u), TOW_RX_OK);
    assert_int_equal(rx.gaps, 5u);
    f = in_frame(0x555u, 0u, 1.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 190u), TOW_RX_UNKNOWN_ID);
    /* wrap 255 -> 0 is not a gap */
    tow_can_frame_t g = in_frame(TOW_ID_CABLE, 255u, 50.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &g, 200u), TOW_RX_OK);
    g = in_frame(TOW_ID_CABLE, 0u, 50.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &g, 210u), TOW_RX_OK);
    assert_int_equal(rx.gaps, 5u);
    const uint32_t want[TOW_RX_COUNT] = {5, 1, 1, 1, 1, 1, 2, 1};
    for (int i = 0; i < TOW_RX_COUNT; ++i) assert_int_equal(rx.count[i], want[i]);
    /* NaN, Inf, -5 refused by the advisor; the wrong length, type and
     * service code failed the input through tow_adv_fail_input */
    assert_int_equal(a.rejected[TOW_IN_TAS], 6u);
}

static tow_can_frame_t node_frame(uint32_t id, uint8_t node, uint8_t code, float v)
{
    tow_can_frame_t f;
    tow_encode_float(&f, id, node, code, v);
    return f;
}

/* sources (docs/interface.md): a bound input ignores other nodes; an unbound one takes
 * the first node, and a second one within stale_ms is a conflict that fails
 * it until one node has been alone for stale_ms */
static void test_sources(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c); /* stale_ms 500 */
    tow_adv_t a;
    tow_rx_state_t rx;
    tow_can_frame_t f;
    /* ---- bound: node_tas = 10 ---- */
    c.node_in[TOW_IN_TAS] = 10.0f;
    assert_int_equal(tow_adv_init(&a, &c, NULL), TOW_OK);
    tow_rx_init(&rx);
    f = node_frame(TOW_ID_TAS, 10u, 0u, 60.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 100u), TOW_RX_OK);
    f = node_frame(TOW_ID_TAS, 11u, 0u, 30.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 150u), TOW_RX_FOREIGN);
    assert_true(a.in[TOW_IN_TAS].value == 60.0f && !a.in[TOW_IN_TAS].failed);
    f = node_frame(TOW_ID_TAS, 11u, 1u, 30.0f);
    f.data[2] = 5u; /* a foreign node's "not OK" does not fail our input */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 160u), TOW_RX_FOREIGN);
    assert_false(a.in[TOW_IN_TAS].failed);
    f.dlc = 0u; /* no node byte: never the source */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 170u), TOW_RX_FOREIGN);
    f = node_frame(TOW_ID_TAS, 10u, 1u, 61.0f); /* the bound node's codes run on */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 200u), TOW_RX_OK);
    assert_int_equal(rx.gaps, 0u);
    assert_int_equal(rx.count[TOW_RX_FOREIGN], 3u);
    assert_int_equal(rx.n_foreign, 2u); /* (TAS, 11) and (TAS, none) */
    assert_int_equal(rx.foreign[0].node, 11u);
    assert_int_equal(rx.foreign[0].count, 2u);
    assert_false(rx.foreign[0].conflict);
    assert_int_equal(rx.foreign[1].node, 256u);
    tow_advisory_t out;
    f = node_frame(TOW_ID_CABLE, 10u, 0u, 80.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 200u), TOW_RX_OK);
    assert_int_equal(tow_adv_update(&a, 200u, &out), TOW_OK);
    assert_true((out.flags & TOW_F_FOREIGN_SOURCE) != 0u && out.command != TOW_CMD_INVALID);
    f = node_frame(TOW_ID_TAS, 10u, 2u, 61.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 680u), TOW_RX_OK);
    f = node_frame(TOW_ID_CABLE, 10u, 1u, 80.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 680u), TOW_RX_OK);
    assert_int_equal(tow_adv_update(&a, 680u, &out), TOW_OK); /* 510 ms after the last foreign frame */
    assert_true((out.flags & TOW_F_FOREIGN_SOURCE) == 0u);

    /* ---- unbound: the first node is taken ---- */
    c.node_in[TOW_IN_TAS] = 0.0f;
    assert_int_equal(tow_adv_init(&a, &c, NULL), TOW_OK);
    tow_rx_init(&rx);
    f = node_frame(TOW_ID_TAS, 10u, 0u, 60.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 100u), TOW_RX_OK);
    f = node_frame(TOW_ID_TAS, 11u, 0u, 30.0f); /* a second node: conflict, the input fails */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 150u), TOW_RX_CONFLICT);
    assert_true(a.in[TOW_IN_TAS].failed && a.in[TOW_IN_TAS].value == 60.0f);
    assert_true(rx.foreign[0].conflict && rx.foreign[0].node == 11u && rx.src[TOW_IN_TAS].node == 10u);
    f = node_frame(TOW_ID_TAS, 10u, 1u, 60.0f); /* the taken node too, while the other is heard */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 200u), TOW_RX_CONFLICT);
    assert_true(a.in[TOW_IN_TAS].failed);
    f = node_frame(TOW_ID_CABLE, 10u, 0u, 80.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 200u), TOW_RX_OK);
    assert_int_equal(tow_adv_update(&a, 200u, &out), TOW_OK);
    assert_int_equal(out.command, TOW_CMD_INVALID);
    assert_true((out.flags & (TOW_F_FOREIGN_SOURCE | TOW_F_STALE_TAS)) == (TOW_F_FOREIGN_SOURCE | TOW_F_STALE_TAS));
    /* node 11 falls silent: at 650 ms node 10 has been alone for 500 ms */
    f = node_frame(TOW_ID_TAS, 10u, 2u, 60.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 640u), TOW_RX_CONFLICT);
    f = node_frame(TOW_ID_TAS, 10u, 3u, 60.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 660u), TOW_RX_OK);
    assert_false(a.in[TOW_IN_TAS].failed);
    /* node 10 falls silent, node 11 goes on: after 500 ms it is the source */
    f = node_frame(TOW_ID_TAS, 11u, 1u, 30.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 700u), TOW_RX_CONFLICT);
    f = node_frame(TOW_ID_TAS, 11u, 2u, 30.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 1100u), TOW_RX_CONFLICT);
    f = node_frame(TOW_ID_TAS, 11u, 3u, 31.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 1170u), TOW_RX_OK); /* 510 ms after node 10's last */
    assert_int_equal(rx.src[TOW_IN_TAS].node, 11u);
    assert_true(a.in[TOW_IN_TAS].value == 31.0f && !a.in[TOW_IN_TAS].failed);
    assert_int_equal(rx.gaps, 0u); /* the new source's own message codes */
    assert_int_equal(rx.n_foreign, 1u);
    assert_int_equal(rx.foreign[0].count, 3u);
    assert_int_equal(rx.count[TOW_RX_CONFLICT], 5u);
}

/* the built-in test's continuous pass: a clean pass in 52 scheduled sets
 * (26,400 table bytes and the configuration in 512-byte slices); a bit of
 * the configuration flipped in RAM is caught within the next pass: flag 20
 * and INVALID from then on (latched) */
static void test_bit_config(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    static tow_app_t app;
    tow_can_frame_t out[TOW_OUT_FRAMES];
    assert_int_equal(tow_app_init(&app, &c, 0x50u, NULL), TOW_OK);
    assert_false(app.adv.bit.failed); /* the table as generated: the check at init holds */
    uint32_t t = 0u;
    uint8_t code = 0u;
    const uint32_t pass_sets = (uint32_t)((sizeof tow_wire_tbl + sizeof c + TOW_BIT_SLICE_BYTES - 1u) /
                                          TOW_BIT_SLICE_BYTES);
    assert_int_equal(pass_sets, 52u);
    for (uint32_t k = 0; k < pass_sets; ++k, t += 100u) {
        tow_can_frame_t f = in_frame(TOW_ID_TAS, code, 60.0f);
        (void)tow_app_rx(&app, &f, t);
        f = in_frame(TOW_ID_CABLE, code++, 60.0f);
        (void)tow_app_rx(&app, &f, t);
        assert_int_equal(tow_app_tick(&app, t, out), TOW_OUT_FRAMES);
        assert_int_equal(app.last.command, TOW_CMD_HOLD);
    }
    assert_int_equal(app.adv.bit.passes, 1u);
    assert_false(app.adv.bit.failed);
    /* one bit of the margin's mantissa, as a RAM upset would flip it */
    uint32_t u;
    memcpy(&u, &app.adv.cfg.margin, sizeof u);
    u ^= 1u;
    memcpy(&app.adv.cfg.margin, &u, sizeof u);
    uint32_t caught = 0u;
    for (uint32_t k = 0; k < pass_sets + 1u; ++k, t += 100u) {
        tow_can_frame_t f = in_frame(TOW_ID_TAS, code, 60.0f);
        (void)tow_app_rx(&app, &f, t);
        f = in_frame(TOW_ID_CABLE, code++, 60.0f);
        (void)tow_app_rx(&app, &f, t);
        assert_int_equal(tow_app_tick(&app, t, out), TOW_OUT_FRAMES);
        if (caught == 0u && app.adv.bit.failed) caught = k + 1u;
        if (caught != 0u && k + 1u > caught) {
            /* the set after the one that found it */
            assert_int_equal(app.last.command, TOW_CMD_INVALID);
            assert_true((app.last.flags & TOW_F_BIT_FAILED) != 0u);
            assert_int_equal(tow_decode_ulong(&out[TOW_OUT_STATUS]) & 0xFFu, TOW_CMD_INVALID);
        }
    }
    assert_true(caught == pass_sets); /* at the end of the pass that read it */
    print_message("built-in test: clean pass in %u sets; a flipped configuration bit caught at set %u of the next pass\n",
                  (unsigned)pass_sets, (unsigned)caught);
}

/* the schedule: first set at once, then every 100 ms, message code +1 per set */
static void test_app_schedule(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    static tow_app_t app;
    assert_int_equal(tow_app_init(&app, &c, 0x50u, NULL), TOW_OK);
    tow_can_frame_t out[TOW_OUT_FRAMES];
    int sets = 0;
    uint8_t code = 0;
    for (uint32_t t = 0; t <= 10000u; t += 5u) {
        if (t % 50u == 0u) {
            tow_can_frame_t f = in_frame(TOW_ID_TAS, (uint8_t)(t / 50u), 40.0f);
            tow_app_rx(&app, &f, t);
            f = in_frame(TOW_ID_CABLE, (uint8_t)(t / 50u), 150.0f);
            tow_app_rx(&app, &f, t);
        }
        int32_t n = tow_app_tick(&app, t, out);
        if (n > 0) {
            assert_int_equal(n, TOW_OUT_FRAMES);
            assert_int_equal(out[0].data[3], code);
            code = (uint8_t)(code + 1u);
            ++sets;
        }
    }
    /* 10 s at 10 Hz, plus the first at t = 0, plus one set on the change INVALID -> HOLD */
    assert_int_equal(app.sets_on_change, 0u);
    assert_int_equal(sets, 101);
    assert_int_equal(app.last.command, TOW_CMD_HOLD);
}

/* the app's evaluations against a shadow advisor fed the same values and
 * updated in full at the same times: every set sent is the shadow's record
 * bit for bit (an evaluation between scheduled sets is partial, completed
 * only when its command changed and it goes out); one that sends nothing
 * differs only in V_min (NaN) */
static void test_app_partial_evaluations(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    static tow_app_t app;
    static tow_adv_t shadow;
    assert_int_equal(tow_app_init(&app, &c, 0x50u, NULL), TOW_OK);
    assert_int_equal(tow_adv_init(&shadow, &c, NULL), TOW_OK);
    tow_can_frame_t out[TOW_OUT_FRAMES];
    int sent = 0, on_change = 0, quiet = 0;
    for (uint32_t t = 0; t <= 60000u; t += 10u) {
        if (t % 20u == 0u) {
            /* airspeed and length sweep s_min across the present length both ways */
            const float tas = 40.0f + 15.0f * sinf((float)t * 2e-4f);
            const float cable = 60.0f + 0.5f * (float)(t % 7000u) * 0.01f;
            const uint8_t code = (uint8_t)(t / 20u);
            tow_can_frame_t f = in_frame(TOW_ID_TAS, code, tas);
            assert_int_equal(tow_app_rx(&app, &f, t), TOW_RX_OK);
            (void)tow_adv_set_input(&shadow, TOW_IN_TAS, tas, t);
            f = in_frame(TOW_ID_CABLE, code, cable);
            assert_int_equal(tow_app_rx(&app, &f, t), TOW_RX_OK);
            (void)tow_adv_set_input(&shadow, TOW_IN_CABLE, cable, t);
        }
        const uint32_t changes = app.sets_on_change;
        const int32_t n = tow_app_tick(&app, t, out);
        if (app.last_eval_ms == t && app.started) {
            tow_advisory_t ref;
            assert_int_equal(tow_adv_update(&shadow, t, &ref), TOW_OK);
            if (n > 0) {
                assert_true(same_record(&app.last, &ref));
                assert_true(tow_decode_float(&out[4]) == ref.v_min_mps || isnan(ref.v_min_mps));
                ++sent;
                on_change += app.sets_on_change != changes;
            } else {
                tow_advisory_t p = app.last;
                assert_true(isnan(p.v_min_mps));
                p.v_min_mps = ref.v_min_mps;
                p.flags |= ref.flags & TOW_F_VMIN_NONE;
                assert_true(same_record(&p, &ref));
                ++quiet;
            }
        }
    }
    printf("app: %d sets (%d on a change of command), %d evaluations that sent nothing\n", sent, on_change,
           quiet);
    assert_true(sent > 600 && on_change >= 4 && quiet > 500);
}

/* a change of command is sent at once, not at the next period */
static void test_app_command_change(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    static tow_app_t app;
    assert_int_equal(tow_app_init(&app, &c, 0x50u, NULL), TOW_OK);
    tow_can_frame_t out[TOW_OUT_FRAMES], f;
    f = in_frame(TOW_ID_TAS, 0u, 40.0f);
    tow_app_rx(&app, &f, 0u);
    f = in_frame(TOW_ID_CABLE, 0u, 70.5f); /* s_min is 69.7 m at 40 m/s */
    tow_app_rx(&app, &f, 0u);
    assert_int_equal(tow_app_tick(&app, 0u, out), TOW_OUT_FRAMES); /* HOLD */
    assert_int_equal(app.last.command, TOW_CMD_HOLD);
    f = in_frame(TOW_ID_CABLE, 1u, 69.0f); /* 1.5 m shorter (a winch can do that in 40 ms): too short */
    tow_app_rx(&app, &f, 40u);
    assert_int_equal(tow_app_tick(&app, 40u, out), 0); /* within TOW_APP_MIN_GAP_MS of the last */
    assert_int_equal(tow_app_tick(&app, 50u, out), TOW_OUT_FRAMES); /* 50 ms before the period */
    assert_int_equal(app.sets_on_change, 1u);
    assert_int_equal(tow_decode_ulong(&out[3]) & 0xFFu, TOW_CMD_PAY_OUT);
    assert_int_equal(out[3].data[3], 1); /* next message code */
    assert_int_equal(tow_app_tick(&app, 60u, out), 0);
    assert_int_equal(tow_app_tick(&app, 99u, out), 0);
    assert_int_equal(tow_app_tick(&app, 100u, out), TOW_OUT_FRAMES); /* schedule unchanged */
}

/* the loop over the fake driver: frames in, sets out; the link goes down
 * (sends fail, counted; evaluation goes on) and comes back (sends resume) */
static void test_loop_fake(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    static tow_app_t app;
    static hal_fake_t fk;
    tow_loop_stats_t st = {0};
    assert_int_equal(tow_app_init(&app, &c, 0x50u, NULL), TOW_OK);
    hal_fake_init(&fk, 0);
    uint8_t code = 0;
    for (sim_ms = 0; sim_ms < 3000u; sim_ms += 10u) {
        if (sim_ms % 50u == 0u) {
            tow_can_frame_t f = in_frame(TOW_ID_TAS, code, 40.0f);
            hal_fake_inject(&fk, &f);
            f = in_frame(TOW_ID_CABLE, code, 150.0f);
            hal_fake_inject(&fk, &f);
            ++code;
        }
        fk.up = !(sim_ms >= 1000u && sim_ms < 1800u);
        while (tow_loop_once(&app, &fk.base, sim_now, 0, &st) == 1) {
        }
        if (sim_ms == 1700u) assert_true(st.link_down);
        /* nothing is received while down either: the inputs go stale */
        if (sim_ms == 1790u) assert_true(app.last.command == TOW_CMD_INVALID && (app.last.flags & TOW_F_STALE_TAS));
    }
    assert_false(st.link_down);
    /* 3 s at 10 Hz: 30 sets on schedule, plus one per change of command
     * between them: INVALID -> HOLD 50 ms after the start, and again 50 ms
     * after the link is back (the set due at 1.8 s saw only the first queued
     * frame: cable still stale). The 8 due while down (1.0 .. 1.7 s) failed;
     * the inputs went stale meanwhile (INVALID from 1.5 s). */
    assert_int_equal(st.sets_sent + st.sets_failed, 30u + app.sets_on_change);
    assert_int_equal(app.sets_on_change, 2u);
    assert_int_equal(st.sets_failed, 8u);
    assert_int_equal(fk.base.stats.tx_dropped, 8u * TOW_OUT_FRAMES);
    assert_int_equal(st.last_err, -ENETDOWN);
    assert_int_equal(app.last.command, TOW_CMD_HOLD);
    /* the fake's queue overflows visibly, never silently */
    hal_fake_t q;
    hal_fake_init(&q, 0);
    tow_can_frame_t f = in_frame(TOW_ID_TAS, 0u, 40.0f);
    for (int i = 0; i < HAL_FAKE_DEPTH; ++i) assert_int_equal(hal_fake_inject(&q, &f), 0);
    assert_int_equal(hal_fake_inject(&q, &f), -ENOBUFS);
    assert_int_equal(q.base.stats.rx_overflows, 1u);
}


/* Sources at the edges the main test does not reach: the foreign list names
 * the input (the cable's, not index 0's); a node that takes over after the
 * first source fell silent starts with no conflict remembered, and its own
 * codes anew, even when a third node had interjected before; a decoded
 * record whose verdict is beyond the decoder's (a repeat is the state's
 * verdict, never the decoder's) is not applied. */
static void test_sources_edges(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c); /* stale_ms 500 */
    static tow_adv_t a;
    static tow_rx_state_t rx;
    tow_can_frame_t f;
    tow_rx_dec_t d;
    assert_int_equal(tow_adv_init(&a, &c, NULL), TOW_OK);
    tow_rx_init(&rx);
    f = node_frame(TOW_ID_CABLE, 10u, 0u, 100.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 100u), TOW_RX_OK);
    f = node_frame(TOW_ID_CABLE, 11u, 0u, 30.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 150u), TOW_RX_CONFLICT);
    assert_int_equal(rx.n_foreign, 1u);
    assert_int_equal(rx.foreign[0].which, TOW_IN_CABLE);
    assert_int_equal(rx.foreign[0].node, 11u);
    f = node_frame(TOW_ID_CABLE, 11u, 1u, 30.0f); /* still within stale_ms of node 10's last */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 550u), TOW_RX_CONFLICT);
    /* node 10 silent for more than stale_ms: node 11 takes over */
    f = node_frame(TOW_ID_CABLE, 11u, 2u, 30.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 620u), TOW_RX_OK);
    f = node_frame(TOW_ID_CABLE, 11u, 3u, 31.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 700u), TOW_RX_OK); /* its own interjection is not a conflict now */
    /* a third node interjects: a conflict; the source's frames in it keep its code sequence */
    f = node_frame(TOW_ID_CABLE, 12u, 0u, 50.0f);
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 850u), TOW_RX_CONFLICT);
    /* node 12 alone after 11 falls silent: takes over, with a frame of the
     * wrong length (refused by its bytes: its codes not yet begun) */
    f = node_frame(TOW_ID_CABLE, 12u, 7u, 50.0f);
    f.dlc = 4u;
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 1400u), TOW_RX_BAD_DLC);
    f = node_frame(TOW_ID_CABLE, 13u, 0u, 60.0f); /* and a fourth: conflict */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 1450u), TOW_RX_CONFLICT);
    f = node_frame(TOW_ID_CABLE, 12u, 8u, 50.0f); /* the source in the conflict: its first code noted */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 1460u), TOW_RX_CONFLICT);
    f = node_frame(TOW_ID_CABLE, 12u, 8u, 50.0f); /* the same code again, after the conflict: a repeat */
    assert_int_equal(tow_rx_frame(&rx, &a, &f, 2100u), TOW_RX_REPEAT);
    /* a verdict beyond the decoder's is not applied */
    f = node_frame(TOW_ID_CABLE, 12u, 9u, 50.0f);
    (void)tow_rx_decode(&f, &d);
    d.r = TOW_RX_REPEAT;
    const uint32_t used = rx.count[TOW_RX_OK];
    assert_int_equal(tow_rx_apply(&rx, &a, &d, 2200u), TOW_RX_UNKNOWN_ID);
    assert_int_equal(rx.count[TOW_RX_OK], used);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_codec),        cmocka_unit_test(test_decoder), cmocka_unit_test(test_sources), cmocka_unit_test(test_sources_edges),
        cmocka_unit_test(test_bit_config),
        cmocka_unit_test(test_app_schedule),
        cmocka_unit_test(test_app_partial_evaluations), cmocka_unit_test(test_app_command_change),
        cmocka_unit_test(test_loop_fake),
    };
    return cmocka_run_group_tests_name("frames", tests, NULL, NULL);
}
