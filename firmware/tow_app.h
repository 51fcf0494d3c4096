/* tow_app.h - frames in, advisory sets out: what the daemon, the replay and
 * the target self-test share, so that the same timed frames give the same
 * advisories everywhere.
 *
 * Schedule: the first tow_app_tick evaluates and sends; then one set every
 * period_ms = round(1000 / rate_hz) ms of the caller's clock (a caller that
 * falls a whole period behind resumes from now, it does not burst). Between
 * those, an input frame that changes a value, makes a stale input fresh
 * again, or is refused makes the next
 * tick evaluate (at most every TOW_APP_MIN_GAP_MS, half a period at 10 Hz)
 * and send only if the command changed: docs/interface.md's "and whenever inputs change
 * the command". The same value again changes nothing, so steady inputs at
 * 50 Hz cost no evaluation beyond the schedule. The body IMU's frames
 * (which the advisory does not read) make no evaluation: they go to the
 * damping watch.
 */
#ifndef TOW_APP_H
#define TOW_APP_H

#include "tow_advisor.h"
#include "tow_frames.h"
#include "tow_port.h"
#include "tow_watch.h"

#define TOW_APP_MIN_GAP_MS 50u

typedef struct {
    tow_adv_t adv;
    tow_rx_state_t rx;
    uint8_t node_id;
    uint8_t code;          /* message code of the next set */
    uint32_t period_ms;
    uint32_t next_due_ms;
    uint32_t last_eval_ms;
    bool started, input_pending;
    tow_cmd_t last_sent_cmd;
    uint32_t bit_slice_bytes; /* the built-in test's slice per scheduled set (tow_bit.h);
                                 TOW_BIT_SLICE_BYTES from init, 0: off */
    uint32_t sets_sent;    /* sets on schedule + on command change */
    uint32_t sets_on_change;
    tow_advisory_t last;   /* the latest evaluation (one that sent no set has
                              no V_min: v_min_mps NaN, see tow_adv_update_partial) */
    /* the damping watch ([watch], tow_watch.h): the body IMU's normal
     * acceleration in or, while no IMU is heard, the tension; tuned at
     * each evaluation to the advisory's bowing period; its estimate and
     * flag 22 go into every evaluation */
    tow_watch_t watch;
    tow_input_t watch_src; /* TOW_IN_BODY_AZ, TOW_IN_TENSION, or TOW_IN_COUNT: none yet */
} tow_app_t;

/* tow_app_init: as tow_adv_init (TOW_ERR_CONFIG with *err on a bad config;
 * the app then sends INVALID sets), and the built-in test at start: the
 * whole wire table against towgen's CRC (a mismatch: app->adv.bit.failed,
 * every set INVALID with flag 20; about 350,000 instructions). node_id goes
 * into byte 0 of each frame. */
TOW_CHECKRETURN tow_status_t tow_app_init(tow_app_t *app, const tow_config_t *cfg, uint8_t node_id,
                          tow_cfg_err_t *err);

/* tow_app_reconfigure: a new configuration while running (tow_adv_reconfigure:
 * validated first, nothing changes on an error). The schedule, the message
 * codes, the receive state and the counters carry on; a new rate_hz sets
 * the period from the next set on. node_id stays (it names the sender). */
TOW_CHECKRETURN tow_status_t tow_app_reconfigure(tow_app_t *app, const tow_config_t *cfg, tow_cfg_err_t *err);

/* tow_app_rx: one received frame at now_ms; see tow_rx_frame for results.
 * The same as tow_rx_decode then tow_app_rx_decoded. */
tow_rx_t tow_app_rx(tow_app_t *app, const tow_can_frame_t *f, uint32_t now_ms);

/* tow_app_rx_decoded: one frame decoded by tow_rx_decode (on any thread:
 * decoding needs no state), at now_ms; results as tow_rx_apply. NULL app or
 * d: TOW_RX_UNKNOWN_ID, nothing changed. */
tow_rx_t tow_app_rx_decoded(tow_app_t *app, const tow_rx_dec_t *d, uint32_t now_ms);

/* tow_app_tick
 * Call after every received frame and whenever the time to the next set
 * (tow_app_ms_to_next) has passed. Returns the number of frames written to
 * out: 0, or TOW_OUT_FRAMES for a set (app->last holds its evaluation). */
int32_t tow_app_tick(tow_app_t *app, uint32_t now_ms, tow_can_frame_t out[TOW_OUT_FRAMES]);

/* tow_app_set_failed: the set just returned by tow_app_tick could not be
 * sent; its message code is given back, so the codes on the bus run
 * without gaps (the next set carries it). */
void tow_app_set_failed(tow_app_t *app);

/* ms until the next scheduled set (0 if due, or before the first tick) */
uint32_t tow_app_ms_to_next(const tow_app_t *app, uint32_t now_ms);

/* ---- a recorded flight on the daemon's schedule (the replay, the target's flight) ----
 * Frames with one time stamp form a group (as a logger writes a burst);
 * when a later stamp arrives, the previous group is complete: the app
 * ticks at its time, then at every scheduled set up to the new one, as
 * the daemon's clock would have. Times are microseconds since the log's
 * first record and must not decrease (the caller refuses those). */
typedef struct {
    bool have_group;
    uint64_t group_us;
} tow_app_clock_t;

/* A set the app sent at t_ms (log time), frames in set. */
typedef void (*tow_app_emit_fn)(void *ctx, uint32_t t_ms, const tow_app_t *app,
                                const tow_can_frame_t set[TOW_OUT_FRAMES]);

/* tow_app_feed: one decoded frame d at t_us: the ticks its arrival makes
 * due (emit for each set sent), then tow_app_rx_decoded. NULL app, clock,
 * d or emit: nothing. tow_app_feed_end: the last group's tick. */
void tow_app_feed(tow_app_t *app, tow_app_clock_t *clock, const tow_rx_dec_t *d, uint64_t t_us,
                  tow_app_emit_fn emit, void *ctx);
void tow_app_feed_end(tow_app_t *app, tow_app_clock_t *clock, tow_app_emit_fn emit, void *ctx);

#endif
