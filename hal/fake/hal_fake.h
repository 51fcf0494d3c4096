/* hal_fake.h - a RAM loopback hal_can_t for unit tests: frames sent are
 * queued for the next recv (as a bus with one node that hears itself), the
 * test can inject frames, read back what was sent, and take the link down. */
#ifndef HAL_FAKE_H
#define HAL_FAKE_H

#include "hal.h"

#define HAL_FAKE_DEPTH 64

typedef struct {
    hal_can_t base;
    tow_can_frame_t rxq[HAL_FAKE_DEPTH]; /* to be received */
    uint32_t rx_head, rx_count;
    tow_can_frame_t sent[HAL_FAKE_DEPTH]; /* what the code under test sent */
    uint32_t sent_count;
    int up;       /* link state the test sets */
    int loopback; /* sent frames also go to the receive queue */
} hal_fake_t;

void hal_fake_init(hal_fake_t *h, int loopback);
/* queue a frame for reception; -ENOBUFS (and rx_overflows++) when full */
int hal_fake_inject(hal_fake_t *h, const tow_can_frame_t *f);

#endif
