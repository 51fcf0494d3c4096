/* tow_display.h - what the operator display (towview, docs/interface.md) knows: the
 * advisory sets heard on the bus, assembled from frames 200-209 of one
 * message code, the inputs it also shows, and a fixed trend ring; and the
 * JSON it serves. No I/O, no threads, no allocation: the caller owns one
 * tow_display_t and serialises access to it.
 */
#ifndef TOW_DISPLAY_H
#define TOW_DISPLAY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "tow_advisor.h"
#include "tow_frames.h"

/* 15 minutes at 10 Hz */
#define TOW_DISP_HIST 9000

/* one advisory set as heard, with the inputs in force when it completed */
typedef struct {
    uint64_t t_us;   /* when its last frame was heard (CLOCK_REALTIME, us) */
    uint8_t code;    /* its message code */
    uint32_t command, flags;
    float s_min_m, s_max_m, margin, v_min_mps, p_b_s, p_a_s;
    float zeta_bowing, zeta_bowing_lo, f_bowing_hz; /* the damping watch's (NaN: no estimate) */
    float cable_m, tas_mps, tension_n, radio_height_m; /* NaN: not heard */
} tow_dset_t;

/* a set with nothing in it: every value NaN (what the JSON gives before any set) */
extern const tow_dset_t tow_dset_none;

typedef struct {
    /* the set being assembled: frames 200.. in order, one message code */
    tow_dset_t cur;
    int32_t cur_n;
    /* the latest value of each input heard (NaN: none yet) */
    float in[TOW_IN_COUNT];
    /* the latest complete set, and how many there have been */
    tow_dset_t last;
    uint64_t sets;
    uint32_t incomplete; /* sets broken off (a frame missing or out of order) */
    /* the trend: the latest TOW_DISP_HIST sets */
    tow_dset_t hist[TOW_DISP_HIST];
    size_t head, count;
} tow_display_t;

void tow_display_init(tow_display_t *d);

/* tow_display_frame: one frame heard at t_us. Inputs (TOW_INPUT_LIST, FLOAT,
 * service code 0) update their latest value; output frames assemble a set,
 * which on its last frame becomes d->last and enters the trend. Returns
 * true when f completed a set. Anything else is ignored. O(1). */
bool tow_display_frame(tow_display_t *d, const tow_can_frame_t *f, uint64_t t_us);

/* live within stale_ms of the last set, stale after, nodata before any */
const char *tow_display_state(const tow_display_t *d, uint64_t now_us, uint32_t stale_ms);

/* tow_display_json: the /api/state object (docs/interface.md) of set s (d->last for /api/state and
 * each event) at now_us into buf: state, age_ms, message_code, command,
 * flags (names), flags_hex, the SI values (null for NaN), and t_frame_ms
 * (s's time in ms since the epoch: the page measures its latency by it).
 * Returns the length, or -1 when buf is too small (then buf is ""). */
int tow_display_json(const tow_display_t *d, const tow_dset_t *s, uint64_t now_us, uint32_t stale_ms,
                     char *buf, size_t len);

/* tow_display_history_json: {"sets": [[t_s_ago, cable_m, s_min_m, s_max_m,
 * tas_mps, command], ...]} for the sets of the last `seconds` (at most the
 * ring), oldest first; -1 when buf is too small. */
int tow_display_history_json(const tow_display_t *d, uint64_t now_us, double seconds, char *buf,
                             size_t len);

#endif
