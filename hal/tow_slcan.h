/* tow_slcan.h - the serial-line CAN protocol (SLCAN, Lawicel's CAN232 and
 * CANUSB ASCII protocol, which Linux's slcan driver and can-utils' slcand
 * speak) from the adapter's side: the lines a host sends are taken a byte
 * at a time and become events (a frame to put on the bus, open, close, a
 * bit rate), and a frame from the bus becomes the line the host receives.
 * Shared by the Cortex-M image behind a UART and the host tests; C99,
 * freestanding: no library, no heap, fixed memory, O(1) a byte.
 *
 * The grammar, written once (every line ends in CR, 0x0D; i, d, hex
 * digits, either case; L, a digit 0-8):
 *   tiiiL{dd}   a data frame, 11-bit id (000-7FF), L data bytes
 *   TiiiiiiiiL{dd}  the same, 29-bit id (00000000-1FFFFFFF)
 *   riiiL / RiiiiiiiiL  a remote frame (RTR) of length L, no data
 *   Sn          bit rate n: 0..8 = 10k 20k 50k 100k 125k 250k 500k 800k 1M
 *   O           open (normal)     L   open, listen only
 *   C           close             V   version       N   serial number
 *   F           status flags      Z0 / Z1   time stamps off / on (only off
 *               is done: Z1 gets BEL)
 * Replies, as the protocol gives them: CR for a command done, "z" CR
 * after a t or r sent, "Z" CR after T or R, "Vhhss" CR, "Nxxxx" CR,
 * "Fxx" CR; BEL (0x07) for an error: an unknown command, a malformed
 * line, a frame while closed, S or Z while open, O or L while open.
 * A malformed line (a wrong length for its DLC, a non-hex digit, an id out
 * of range, a DLC above 8) is never decoded: the whole line is refused and
 * counted. A line longer than TOW_SLCAN_LINE_MAX is an overflow: its bytes
 * are dropped up to its CR, which gets BEL, and it is counted. An LF
 * (0x0A) before a line's first byte is ignored (hosts that send CR LF).
 */
#ifndef TOW_SLCAN_H
#define TOW_SLCAN_H

#include <stdint.h>

#include "tow_frames.h"

/* the longest line: T, 8 id digits, the DLC, 16 data digits (26), and
 * room for a 4-digit time stamp a host might add (which is malformed) */
#define TOW_SLCAN_LINE_MAX 32
/* the longest reply or frame line, CR included */
#define TOW_SLCAN_OUT_MAX 28

#define TOW_SLCAN_EXT 0x01u /* 29-bit identifier */
#define TOW_SLCAN_RTR 0x02u /* remote frame: no data */

typedef struct {
    uint32_t id;    /* 0..0x7FF, or 0..0x1FFFFFFF with TOW_SLCAN_EXT */
    uint8_t dlc;    /* 0..8 */
    uint8_t flags;  /* TOW_SLCAN_EXT, TOW_SLCAN_RTR */
    uint8_t data[8];
} tow_slcan_frame_t;

typedef enum {
    TOW_SLCAN_NONE = 0, /* the byte taken; no line ended */
    TOW_SLCAN_FRAME,    /* a t, T, r or R line: the frame is in the decoder's frame */
    TOW_SLCAN_OPEN,     /* O (listen_only 0) or L (1) */
    TOW_SLCAN_CLOSE,    /* C */
    TOW_SLCAN_BITRATE,  /* Sn: bitrate_bps set */
    TOW_SLCAN_QUERY,    /* V, N, F or Z0: answered, nothing else to do */
    TOW_SLCAN_REFUSED,  /* a well-formed command the state forbids (a frame while closed, ...) */
    TOW_SLCAN_MALFORMED,/* a line that is no command of the grammar */
    TOW_SLCAN_OVERFLOW  /* a line longer than TOW_SLCAN_LINE_MAX, dropped */
} tow_slcan_event_t;

typedef struct {
    uint32_t lines;     /* lines ended (CR), every kind */
    uint32_t frames;    /* TOW_SLCAN_FRAME events */
    uint32_t refused;   /* TOW_SLCAN_REFUSED */
    uint32_t malformed; /* TOW_SLCAN_MALFORMED */
    uint32_t overflows; /* TOW_SLCAN_OVERFLOW */
} tow_slcan_stats_t;

typedef struct {
    char line[TOW_SLCAN_LINE_MAX]; /* the line so far */
    uint8_t len;
    uint8_t overflow;     /* the line ran past TOW_SLCAN_LINE_MAX: dropping to its CR */
    uint8_t open;         /* 1 after O or L, 0 after C (the state at start: closed) */
    uint8_t listen_only;  /* opened by L */
    uint32_t bitrate_bps; /* the last Sn's, 0 before any */
    uint8_t status_flags; /* what F reports: the caller's (bit 3: data overrun, as Lawicel's) */
    tow_slcan_frame_t frame; /* the last FRAME event's */
    char reply[TOW_SLCAN_OUT_MAX]; /* the last line's reply (reply_len bytes, not NUL-terminated) */
    uint8_t reply_len;
    tow_slcan_stats_t stats;
} tow_slcan_t;

/* tow_slcan_init: closed, no bit rate, counters zero. O(1). */
void tow_slcan_init(tow_slcan_t *s);

/* tow_slcan_take: one byte from the host. At a CR the line is judged and
 * the event returned; s->reply holds what the adapter must send back
 * (reply_len > 0 for every event but NONE). Any byte value is taken:
 * NUL and other control bytes inside a line make it malformed. O(1), and
 * O(line) at its CR. */
tow_slcan_event_t tow_slcan_take(tow_slcan_t *s, uint8_t byte);

/* tow_slcan_encode: the line for a frame received from the bus (what the
 * host reads as a frame), CR included, into out (TOW_SLCAN_OUT_MAX bytes).
 * Returns its length, or 0 for a frame no line can carry (an id out of
 * range for its kind, a DLC above 8, unknown flags): nothing written. */
int tow_slcan_encode(const tow_slcan_frame_t *f, char out[TOW_SLCAN_OUT_MAX]);

/* tow_slcan_from_core: the core's frame (an 11-bit data frame) as the
 * protocol's, for tow_slcan_encode. O(1); inline: it is on every frame's path. */
static inline void tow_slcan_from_core(const tow_can_frame_t *f, tow_slcan_frame_t *s)
{
    s->id = f->id, s->dlc = f->dlc, s->flags = 0u;
    for (int k = 0; k < 8; ++k) s->data[k] = f->data[k];
}

/* tow_slcan_to_core: s as the core's frame: 1, or 0 for an extended or a
 * remote frame (not the core's; *f not written). O(1), inline. */
static inline int tow_slcan_to_core(const tow_slcan_frame_t *s, tow_can_frame_t *f)
{
    if (s->flags != 0u) return 0;
    f->id = s->id, f->dlc = s->dlc;
    for (int k = 0; k < 8; ++k) f->data[k] = s->data[k];
    return 1;
}

/* the bit rate of Sn, bits/s (0 for n outside 0..8) */
uint32_t tow_slcan_bitrate(int n);

#endif
