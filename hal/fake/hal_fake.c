/* hal_fake.c - RAM loopback driver (see hal_fake.h). */
#include "hal_fake.h"

#include <errno.h>
#include <string.h>

int hal_fake_inject(hal_fake_t *h, const tow_can_frame_t *f)
{
    if (h->rx_count == HAL_FAKE_DEPTH) {
        h->base.stats.rx_overflows++;
        return -ENOBUFS;
    }
    h->rxq[(h->rx_head + h->rx_count) % HAL_FAKE_DEPTH] = *f;
    h->rx_count++;
    return 0;
}

static int fk_send(hal_can_t *b, const tow_can_frame_t *f)
{
    hal_fake_t *h = (hal_fake_t *)b;
    if (!h->up) {
        b->stats.tx_dropped++;
        return -ENETDOWN;
    }
    if (h->sent_count < HAL_FAKE_DEPTH) h->sent[h->sent_count++] = *f;
    b->stats.tx_frames++;
    if (h->loopback) (void)hal_fake_inject(h, f);
    return 0;
}

static int fk_recv(hal_can_t *b, tow_can_frame_t *f, int timeout_ms, uint64_t *t_us)
{
    hal_fake_t *h = (hal_fake_t *)b;
    (void)timeout_ms; /* RAM: nothing arrives while we would wait */
    *t_us = 0;
    if (!h->up) return -ENETDOWN;
    if (h->rx_count == 0) return 0;
    *f = h->rxq[h->rx_head];
    h->rx_head = (h->rx_head + 1) % HAL_FAKE_DEPTH;
    h->rx_count--;
    b->stats.rx_frames++;
    return 1;
}

static int fk_is_up(hal_can_t *b)
{
    return ((hal_fake_t *)b)->up;
}

void hal_fake_init(hal_fake_t *h, int loopback)
{
    memset(h, 0, sizeof *h);
    h->base.send = fk_send;
    h->base.recv = fk_recv;
    h->base.is_up = fk_is_up;
    h->up = 1;
    h->loopback = loopback;
}
