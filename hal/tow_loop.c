/* tow_loop.c - see tow_loop.h */
#include "tow_loop.h"

#include <errno.h>

static void send_set(tow_app_t *app, hal_can_t *can, uint32_t now, tow_loop_stats_t *st)
{
    tow_can_frame_t out[TOW_OUT_FRAMES];
    int32_t n = tow_app_tick(app, now, out);
    if (n > 0) {
        int bad = 0;
        for (int32_t i = 0; i < n; ++i) {
            int r = can->send(can, &out[i]);
            if (r < 0) {
                bad = 1;
                st->last_err = r;
                if (r == -ENETDOWN) st->link_down = 1;
            }
        }
        if (bad) {
            st->sets_failed++;
            tow_app_set_failed(app); /* the next set carries this message code */
        } else {
            st->sets_sent++;
            st->link_down = 0;
        }
    }
}

int tow_loop_once(tow_app_t *app, hal_can_t *can, uint32_t (*now_ms)(void), int max_wait_ms,
                  tow_loop_stats_t *st)
{
    uint32_t now = now_ms();
    uint32_t wait = tow_app_ms_to_next(app, now);
    if (!app->started) wait = 0;
    if ((int)wait > max_wait_ms) wait = (uint32_t)max_wait_ms;
    tow_can_frame_t f;
    uint64_t ts;
    int r = can->recv(can, &f, (int)wait, &ts);
    now = now_ms();
    if (r == 1) {
        (void)tow_app_rx(app, &f, now);
    } else if (r < 0) {
        st->last_err = r;
        if (r == -ENETDOWN) st->link_down = 1;
    }
    send_set(app, can, now, st); /* due, or a changed command after this frame */
    return r;
}
