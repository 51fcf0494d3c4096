/* hal.h - the platform interface: CAN send and receive-with-timeout, and the
 * counters a driver keeps. Implementations: hal/linux/hal_socketcan.c (a
 * SocketCAN raw socket) and hal/fake/hal_fake.c (a RAM loopback for unit
 * tests). The core (firmware/) never includes this: the caller moves frames
 * between a hal_can_t and tow_app. No allocation after open.
 */
#ifndef HAL_H
#define HAL_H

#include <stdint.h>

#include "tow_frames.h"

typedef struct {
    uint32_t rx_frames;    /* data frames delivered */
    uint32_t rx_error_frames; /* CAN error frames (bus errors, controller state) */
    uint32_t rx_overflows; /* frames the kernel dropped: receive queue full (SO_RXQ_OVFL) */
    uint32_t tx_frames;
    uint32_t tx_dropped;   /* sends that failed (interface down, queue full) */
    uint32_t down_events;  /* times the interface was seen going down */
} hal_can_stats_t;

typedef struct hal_can_s hal_can_t;

struct hal_can_s {
    /* send: 0, or -errno (-ENETDOWN while the interface is down, -ENOBUFS ...) */
    int (*send)(hal_can_t *h, const tow_can_frame_t *f);
    /* recv: wait at most timeout_ms (0: poll); 1 and a frame (*t_us: kernel
     * receive time stamp, microseconds of CLOCK_REALTIME, or 0 if none),
     * 0 on timeout, or -errno (-EINTR on a signal, -ENETDOWN when the
     * interface went down). Error frames are counted, not returned. */
    int (*recv)(hal_can_t *h, tow_can_frame_t *f, int timeout_ms, uint64_t *t_us);
    /* is_up: 1 interface up, 0 down, -errno if it cannot be read */
    int (*is_up)(hal_can_t *h);
    hal_can_stats_t stats;
};

#endif
