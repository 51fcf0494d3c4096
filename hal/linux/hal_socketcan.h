/* hal_socketcan.h - hal_can_t on a SocketCAN raw socket (see hal.h). */
#ifndef HAL_SOCKETCAN_H
#define HAL_SOCKETCAN_H

#include <stddef.h>

#include "hal.h"

typedef struct {
    hal_can_t base;   /* first: a hal_socketcan_t is a hal_can_t */
    int fd;
    int ifindex;
    char iface[16];
    uint32_t last_ovfl; /* the kernel's cumulative drop count at the last frame */
} hal_socketcan_t;

/* hal_socketcan_open
 * Raw socket bound to iface; receive filter on the given 11-bit ids (at
 * most 32); all error-frame classes enabled (CAN_RAW_ERR_FILTER); kernel
 * time stamps (SO_TIMESTAMP) and drop counts (SO_RXQ_OVFL) through recvmsg.
 * Returns 0, or -errno with msg (NUL-terminated, msglen bytes) saying which
 * step failed ("no such interface vcan9", ...). */
int hal_socketcan_open(hal_socketcan_t *h, const char *iface, const uint32_t *ids, size_t nids,
                       char *msg, size_t msglen);
void hal_socketcan_close(hal_socketcan_t *h);

#endif
