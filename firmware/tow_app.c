/* tow_app.c - the shared frame-in / set-out loop body (see tow_app.h). */
#include "tow_app.h"

#include "tow_bit.h"
#include "tow_table.h"

/* the watch with the configuration's [watch] keys on channel src (the
 * body IMU's normal acceleration or the tension; TOW_IN_COUNT: none yet),
 * at its nominal rate (1000 / the cycle TOW_INPUT_LIST gives it; the
 * watch refuses a block at another rate); off when the configuration is
 * invalid (tow_watch_init refuses NaN) */
static void watch_init(tow_app_t *app, tow_input_t src)
{
#define TOW_X_CYCLE(name, id, csv, msg, sig, sender, unit, lo, hi, scale, lo_open, stale, req, dmin, dmax, \
                    cyc)                                                                                  \
    (float)(cyc),
    static const float cycle_ms[TOW_IN_COUNT] = {TOW_INPUT_LIST(TOW_X_CYCLE)};
#undef TOW_X_CYCLE
    const tow_config_t *c = &app->adv.cfg;
    const float fs = ((uint32_t)src < (uint32_t)TOW_IN_COUNT) ? 1000.0f / cycle_ms[src] : 1.0f;
    app->watch_src = src;
    if (tow_watch_init(&app->watch, fs, c->watch_window_s, c->watch_zeta_alarm, c->watch_min_cycles) != TOW_OK) {
        app->watch.fs_hz = 0.0f; /* never tunes */
    }
}

/* a reading of input `which` (r its result) for the watch: the IMU's
 * normal acceleration always; the tension only while no IMU is heard (the
 * first IMU reading takes the watch over, a new window) */
static void watch_take(tow_app_t *app, tow_input_t which, tow_rx_t r, float value, uint32_t now_ms)
{
    const bool imu = which == TOW_IN_BODY_AZ;
    if ((imu || which == TOW_IN_TENSION) && r != TOW_RX_REPEAT && r != TOW_RX_FOREIGN) {
        if (r == TOW_RX_OK && app->watch_src != which && (imu || app->watch_src == TOW_IN_COUNT)) {
            const bool tuned = app->watch.tuned;
            const float f_t = app->watch.f_t_hz;
            watch_init(app, which);
            if (tuned) {
                (void)tow_watch_tune(&app->watch, f_t); /* as it was tuned: the next tick retunes if need be */
            }
        }
        if (app->watch_src == which) {
            /* a refused reading (type, service code, NaN, range, two sources) is a fault */
            (void)tow_watch_sample(&app->watch, (r == TOW_RX_OK) ? value : NAN, now_ms);
        }
    }
}

/* after an evaluation at now_ms: the watch follows the model's bowing
 * frequency, and its estimate and alarm go into the record */
static void watch_fill(tow_app_t *app, uint32_t now_ms)
{
    tow_watch_t *w = &app->watch;
    tow_advisory_t *o = &app->last;
    if (app->adv.cfg_ok && app->adv.cfg.watch_enabled && o->p_b_s > 0.0f && tow_finite(o->p_b_s)) {
        (void)tow_watch_tune(w, 1.0f / o->p_b_s); /* a frequency out of its range keeps the tuning */
    }
    const uint32_t gaps = w->resets[TOW_WATCH_GAP];
    tow_watch_check_missing(w, now_ms, (uint32_t)app->adv.cfg.stale_ms);
    if (w->resets[TOW_WATCH_GAP] != gaps) {
        app->watch_src = TOW_IN_COUNT; /* its channel is gone: the next IMU or tension reading takes the watch */
    }
    o->zeta_bowing = w->zeta;
    o->zeta_bowing_lo = w->zeta_lo;
    o->f_bowing_hz = w->f_hz;
    if (tow_watch_alarm(w)) {
        o->flags |= (uint32_t)TOW_F_WATCH_ALARM;
    }
}

/* the set period of a valid configuration: 1000 / rate_hz ms, rounded, at least 1 */
static uint32_t period_of(const tow_config_t *cfg)
{
    const uint32_t p = (uint32_t)(1000.0f / cfg->rate_hz + 0.5f);
    return (p > 0u) ? p : 1u;
}

tow_status_t tow_app_init(tow_app_t *app, const tow_config_t *cfg, uint8_t node_id,
                          tow_cfg_err_t *err)
{
    tow_status_t st = TOW_ERR_ARG;
    if (app != NULL && cfg != NULL) {
        st = tow_adv_init(&app->adv, cfg, err);
        /* the built-in test at start: the whole table against towgen's CRC */
        app->adv.bit.failed = tow_table_crc32() != tow_wire_tbl_crc32;
        tow_rx_init(&app->rx);
        app->node_id = node_id;
        app->code = 0u;
        app->period_ms = (st == TOW_OK) ? period_of(cfg) : 100u;
        app->next_due_ms = app->last_eval_ms = 0u;
        app->started = app->input_pending = false;
        app->last_sent_cmd = TOW_CMD_INVALID;
        app->sets_sent = app->sets_on_change = 0u;
        app->bit_slice_bytes = TOW_BIT_SLICE_BYTES;
        watch_init(app, TOW_IN_COUNT);
        /* an INVALID record, all NaN (the two steps: as in tow_app_tick) */
        (void)tow_adv_update_partial(&app->adv, 0u, &app->last);
        (void)tow_adv_complete(&app->adv, &app->last);
    }
    return st;
}

tow_status_t tow_app_reconfigure(tow_app_t *app, const tow_config_t *cfg, tow_cfg_err_t *err)
{
    tow_status_t st = TOW_ERR_ARG;
    if (app != NULL && cfg != NULL) {
        /* new [watch] keys start the watch again; otherwise its window carries on */
        const tow_config_t *was = &app->adv.cfg;
        const bool same_watch = app->adv.cfg_ok && cfg->watch_enabled == was->watch_enabled &&
                                cfg->watch_window_s == was->watch_window_s &&
                                cfg->watch_zeta_alarm == was->watch_zeta_alarm &&
                                cfg->watch_min_cycles == was->watch_min_cycles;
        st = tow_adv_reconfigure(&app->adv, cfg, err);
        if (st == TOW_OK) {
            app->period_ms = period_of(cfg);
            if (!same_watch) {
                watch_init(app, TOW_IN_COUNT);
            }
        }
    } else {
        if (err != NULL) {
            *err = TOW_CFG_NOT_FINITE; /* (tow_adv_reconfigure's answer to a NULL configuration) */
        }
    }
    return st;
}

tow_rx_t tow_app_rx_decoded(tow_app_t *app, const tow_rx_dec_t *d, uint32_t now_ms)
{
    tow_rx_t r = TOW_RX_UNKNOWN_ID;
    if (app != NULL && d != NULL) {
        const bool ours = d->r != TOW_RX_UNKNOWN_ID && (unsigned)d->which < (unsigned)TOW_IN_COUNT;
        const tow_in_slot_t *slot = &app->adv.in[ours ? d->which : TOW_IN_TAS];
        const float before = slot->value;
        /* stale (or never seen) before this frame: fresh again is a change too */
        const bool was_stale =
            !slot->seen || (uint32_t)(now_ms - slot->t_ms) > (uint32_t)app->adv.cfg.stale_ms;
        r = tow_rx_apply(&app->rx, &app->adv, d, now_ms);
        if (ours) {
            watch_take(app, d->which, r, slot->value, now_ms);
        }
        /* only a new value, an input fresh again, or a refused frame (which
         * sets a flag) of an input the advisory reads can change the
         * command between scheduled sets; the same value again cannot */
        if (ours && (int32_t)d->which < TOW_IN_ADVISORY_COUNT && r != TOW_RX_REPEAT &&
            (r != TOW_RX_OK || was_stale || !(slot->value == before))) {
            app->input_pending = true;
        }
    }
    return r;
}

tow_rx_t tow_app_rx(tow_app_t *app, const tow_can_frame_t *f, uint32_t now_ms)
{
    tow_rx_dec_t d;
    (void)tow_rx_decode(f, &d);
    return tow_app_rx_decoded(app, &d, now_ms);
}

static int32_t send(tow_app_t *app, tow_can_frame_t out[TOW_OUT_FRAMES])
{
    tow_encode_advisory(&app->last, app->node_id, app->code, out);
    app->code = (uint8_t)(app->code + 1u);
    app->last_sent_cmd = app->last.command;
    app->sets_sent++;
    return TOW_OUT_FRAMES;
}

int32_t tow_app_tick(tow_app_t *app, uint32_t now_ms, tow_can_frame_t out[TOW_OUT_FRAMES])
{
    int32_t n = 0;
    if (app != NULL && out != NULL) {
        if (!app->started) {
            app->started = true;
            app->next_due_ms = now_ms;
        }
        if ((int32_t)(now_ms - app->next_due_ms) >= 0) {
            /* tow_adv_update's two steps called from here: one frame less on the stack */
            (void)tow_adv_update_partial(&app->adv, now_ms, &app->last);
            (void)tow_adv_complete(&app->adv, &app->last);
            watch_fill(app, now_ms);
            app->last_eval_ms = now_ms;
            app->input_pending = false;
            app->next_due_ms += app->period_ms;
            if ((int32_t)(now_ms - app->next_due_ms) >= 0) app->next_due_ms = now_ms + app->period_ms;
            n = send(app, out);
            tow_bit_step(&app->adv, app->bit_slice_bytes); /* the next slice of the built-in test */
        } else if (app->input_pending && (uint32_t)(now_ms - app->last_eval_ms) >= TOW_APP_MIN_GAP_MS) {
            /* for the command; V_min only if the set goes out */
            (void)tow_adv_update_partial(&app->adv, now_ms, &app->last);
            watch_fill(app, now_ms);
            app->last_eval_ms = now_ms;
            app->input_pending = false;
            if (app->last.command != app->last_sent_cmd) {
                (void)tow_adv_complete(&app->adv, &app->last);
                n = send(app, out);
                app->sets_on_change++;
            }
        } else {
            n = 0;
        }
    }
    return n;
}

void tow_app_set_failed(tow_app_t *app)
{
    if (app != NULL) app->code = (uint8_t)(app->code - 1u);
}

uint32_t tow_app_ms_to_next(const tow_app_t *app, uint32_t now_ms)
{
    uint32_t ms = 0u;
    if (app != NULL && app->started && (int32_t)(app->next_due_ms - now_ms) > 0) {
        ms = app->next_due_ms - now_ms;
    }
    return ms;
}

/* ---- a recorded flight on the daemon's schedule ---- */

static void tick_emit(tow_app_t *app, uint32_t g_ms, tow_app_emit_fn emit, void *ctx)
{
    tow_can_frame_t out[TOW_OUT_FRAMES];
    if (tow_app_tick(app, g_ms, out) > 0) emit(ctx, g_ms, app, out);
}

void tow_app_feed(tow_app_t *app, tow_app_clock_t *clock, const tow_rx_dec_t *d, uint64_t t_us,
                  tow_app_emit_fn emit, void *ctx)
{
    if (app != NULL && clock != NULL && d != NULL && emit != NULL) {
        const uint32_t now = (uint32_t)(t_us / 1000u);
        if (!clock->have_group || t_us != clock->group_us) {
            /* the previous group is complete: its tick, then the schedule up to now */
            if (clock->have_group) {
                uint32_t g = (uint32_t)(clock->group_us / 1000u);
                tick_emit(app, g, emit, ctx);
                /* bounded: each pass moves g on by a period (at least 1 ms) towards now */
                while (tow_app_ms_to_next(app, g) > 0u &&
                       (int32_t)(now - (g + tow_app_ms_to_next(app, g))) > 0) {
                    g += tow_app_ms_to_next(app, g);
                    tick_emit(app, g, emit, ctx);
                }
            }
            clock->group_us = t_us;
            clock->have_group = true;
        }
        (void)tow_app_rx_decoded(app, d, now);
    }
}

void tow_app_feed_end(tow_app_t *app, tow_app_clock_t *clock, tow_app_emit_fn emit, void *ctx)
{
    if (app != NULL && clock != NULL && emit != NULL && clock->have_group) {
        tick_emit(app, (uint32_t)(clock->group_us / 1000u), emit, ctx);
    }
}
