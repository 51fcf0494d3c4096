/* hal_slcan_uart.c - see hal_slcan_uart.h */
#include "hal_slcan_uart.h"

#include <errno.h>

// ---- the registers ----
#define REG(base, off) (*(volatile uint32_t *)((base) + (off)))
#define UART_DATA 0x00u
#define UART_STATE 0x04u /* bit 0 TX full, 1 RX full, 2 TX overrun, 3 RX overrun (write 1: clear) */
#define UART_CTRL 0x08u  /* bit 0 TX enable, 1 RX enable */
#define UART_BAUDDIV 0x10u
#define ST_TXFULL 0x1u
#define ST_RXFULL 0x2u
#define ST_RXOVR 0x8u
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u) /* bit 0 enable, 2 processor clock */
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

/* contents */
static void poll_clock(void);
static void drain(hal_slcan_uart_t *u);
static int queue(hal_slcan_uart_t *u, const char *p, uint32_t n);
static int take_rx(hal_slcan_uart_t *u, tow_can_frame_t *f);
static int drv_send(hal_can_t *h, const tow_can_frame_t *f);
static int drv_recv(hal_can_t *h, tow_can_frame_t *f, int timeout_ms, uint64_t *t_us);
static int drv_is_up(hal_can_t *h);

static uint32_t ms_now;

// ---- the clock ----
/* SysTick counts down from 2^24 - 1 at MPS2_SYSCLK_HZ and wraps: the cycles
 * between two reads are their difference modulo 2^24, exact while reads come
 * less than 2^24 cycles (0.67 s) apart. */
static uint32_t last_cvr, cycles;

static void poll_clock(void)
{
    const uint32_t now = SYST_CVR & 0xFFFFFFu;
    cycles += (last_cvr - now) & 0xFFFFFFu;
    last_cvr = now;
    ms_now += cycles / (MPS2_SYSCLK_HZ / 1000u);
    cycles %= MPS2_SYSCLK_HZ / 1000u;
}

uint32_t hal_slcan_now_ms(void)
{
    poll_clock();
    return ms_now;
}

// ---- the line ----

/* as many queued bytes as the UART takes now */
static void drain(hal_slcan_uart_t *u)
{
    while (u->tx_head != u->tx_tail && !(REG(u->base, UART_STATE) & ST_TXFULL)) {
        REG(u->base, UART_DATA) = u->txq[u->tx_tail % HAL_SLCAN_TXQ];
        ++u->tx_tail;
    }
}

/* n bytes, whole or not at all: 0 or -1 */
static int queue(hal_slcan_uart_t *u, const char *p, uint32_t n)
{
    if (HAL_SLCAN_TXQ - (u->tx_head - u->tx_tail) < n) return -1;
    for (uint32_t i = 0; i < n; ++i) u->txq[(u->tx_head + i) % HAL_SLCAN_TXQ] = (uint8_t)p[i];
    u->tx_head += n;
    if (u->tx_head - u->tx_tail > u->max_txq) u->max_txq = u->tx_head - u->tx_tail;
    return 0;
}

/* the bytes the UART holds, at most RX_BURST a call (a host that never
 * stops sending lines that are no frame must not hold recv() past its
 * timeout, nor the advisory's tick): each to the codec, its reply queued;
 * 1 and *f at the first 11-bit data frame, else 0 */
#define RX_BURST (2u * TOW_SLCAN_LINE_MAX)
static int take_rx(hal_slcan_uart_t *u, tow_can_frame_t *f)
{
    for (uint32_t k = 0; k < RX_BURST; ++k) {
        const uint32_t st = REG(u->base, UART_STATE);
        if (st & ST_RXOVR) {
            REG(u->base, UART_STATE) = ST_RXOVR;
            ++u->can.stats.rx_overflows;
        }
        if (!(st & ST_RXFULL)) return 0;
        const tow_slcan_event_t e = tow_slcan_take(&u->sl, (uint8_t)REG(u->base, UART_DATA));
        if (e == TOW_SLCAN_NONE) continue;
        if (queue(u, u->sl.reply, u->sl.reply_len) != 0) ++u->can.stats.tx_dropped;
        if (e != TOW_SLCAN_FRAME) continue;
        if (!tow_slcan_to_core(&u->sl.frame, f)) {
            ++u->not_core;
            continue;
        }
        ++u->can.stats.rx_frames;
        return 1;
    }
    return 0;
}

// ---- hal.h ----

static int drv_send(hal_can_t *h, const tow_can_frame_t *f)
{
    hal_slcan_uart_t *u = (hal_slcan_uart_t *)h;
    if (!u->sl.open) {
        ++u->tx_closed;
        return -ENETDOWN;
    }
    tow_slcan_frame_t s;
    tow_slcan_from_core(f, &s);
    char line[TOW_SLCAN_OUT_MAX];
    const int n = tow_slcan_encode(&s, line);
    if (n <= 0 || queue(u, line, (uint32_t)n) != 0) {
        ++h->stats.tx_dropped;
        drain(u);
        return n <= 0 ? -EINVAL : -ENOBUFS;
    }
    ++h->stats.tx_frames;
    drain(u);
    return 0;
}

static int drv_recv(hal_can_t *h, tow_can_frame_t *f, int timeout_ms, uint64_t *t_us)
{
    hal_slcan_uart_t *u = (hal_slcan_uart_t *)h;
    const uint32_t t0 = hal_slcan_now_ms();
    *t_us = 0u; /* no receive time stamp: the caller's clock */
    for (;;) {
        drain(u);
        if (take_rx(u, f)) return 1;
        if (hal_slcan_now_ms() - t0 >= (uint32_t)(timeout_ms > 0 ? timeout_ms : 0)) return 0;
    }
}

static int drv_is_up(hal_can_t *h) { return ((hal_slcan_uart_t *)h)->sl.open ? 1 : 0; }

int hal_slcan_uart_open(hal_slcan_uart_t *u, uintptr_t base, uint32_t baud)
{
    if (baud == 0u || MPS2_SYSCLK_HZ / baud < 16u) return -1;
    u->can.send = drv_send, u->can.recv = drv_recv, u->can.is_up = drv_is_up;
    u->base = base;
    u->tx_head = u->tx_tail = 0u;
    u->not_core = u->max_txq = u->tx_closed = 0u;
    tow_slcan_init(&u->sl);
    REG(base, UART_CTRL) = 0u;
    REG(base, UART_BAUDDIV) = MPS2_SYSCLK_HZ / baud;
    REG(base, UART_STATE) = 0xCu; /* clear both overruns */
    REG(base, UART_CTRL) = 0x3u;  /* TX and RX on, no interrupts */
    SYST_RVR = 0xFFFFFFu;
    SYST_CVR = 0u;
    SYST_CSR = 0x5u; /* on, processor clock, no interrupt */
    last_cvr = SYST_CVR & 0xFFFFFFu;
    ms_now = cycles = 0u;
    return 0;
}
