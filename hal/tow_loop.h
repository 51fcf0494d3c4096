/* tow_loop.h - one pass of the daemon's loop over any hal_can_t: wait for a
 * frame (at most until the next advisory set is due), hand it to tow_app,
 * tick, send the set. towadvd runs it on SocketCAN; the unit tests on the
 * RAM fake with a simulated clock. Fixed memory; no allocation. */
#ifndef TOW_LOOP_H
#define TOW_LOOP_H

#include "hal.h"
#include "tow_app.h"

typedef struct {
    uint32_t sets_sent, sets_failed; /* advisory sets fully sent / with a failed frame */
    int last_err;                    /* last -errno from the driver (0 none) */
    int link_down;                   /* the driver reported the link down and no send has worked since */
} tow_loop_stats_t;

/* tow_loop_once
 * now_ms(): the caller's monotonic clock (ms), read before and after the wait.
 * Waits at most max_wait_ms. Returns 1 if a frame was received, 0 on a
 * timeout, -errno when the driver failed (the caller decides; the app state
 * is intact either way). */
int tow_loop_once(tow_app_t *app, hal_can_t *can, uint32_t (*now_ms)(void), int max_wait_ms,
                  tow_loop_stats_t *st);

#endif
