/* hal_slcan_uart.h - hal.h's CAN over SLCAN on a CMSDK APB UART (ARM
 * DDI0479C: the MPS2 boards' UART0-4, QEMU's cmsdk-apb-uart), polled, and
 * the board's millisecond clock from SysTick: the firmware image behind an
 * SLCAN adapter's serial line (Linux's slcan, can-utils' slcand, python-can
 * on the other side: the host sends the bus's frames as t/T/r/R lines and
 * receives the image's as the same; hal/tow_slcan.h has the grammar).
 *
 * Ownership and cost: one static hal_slcan_uart_t; no heap; a receive ring
 * is the UART's one-byte buffer (it must be read at the line's byte rate),
 * a transmit ring of HAL_SLCAN_TXQ bytes. recv() polls until a frame or its
 * timeout, whatever the host sends (at most 64 bytes between two looks at
 * the clock); send() queues a frame's line and returns at once (drained as
 * the UART takes bytes, in recv() and send()).
 *
 * Errors, each counted in the driver's stats (none stops it):
 * - a frame line the transmit ring has no room for: dropped whole (never
 *   half a line on the wire), -ENOBUFS, tx_dropped;
 * - the UART's receive overrun (a byte lost): rx_overflows, and the line
 *   it was in is refused by the codec as malformed (it no longer parses)
 *   or, if it still parses, decoded from what arrived: the one case a lost
 *   byte cannot be seen, as on a real adapter;
 * - a malformed or overlong line: codec counters (tow_slcan_t.stats);
 * - an extended or remote frame: not the core's (11-bit data frames only),
 *   counted in not_core;
 * - send() while the host has not opened the channel (O): -ENETDOWN,
 *   tx_closed (not tx_dropped), and is_up() 0.
 */
#ifndef HAL_SLCAN_UART_H
#define HAL_SLCAN_UART_H

#include <stdint.h>

#include "hal.h"
#include "tow_slcan.h"

#define HAL_SLCAN_TXQ 1024u /* bytes: 36 lines of an 8-byte standard frame */

#define CMSDK_UART0_BASE 0x40004000u /* MPS2 AN385/AN386 */
#define MPS2_SYSCLK_HZ 25000000u     /* the AN386's 25 MHz: the UART's PCLK and SysTick's clock */

typedef struct {
    hal_can_t can; /* first: a hal_can_t * is this driver */
    uintptr_t base;
    tow_slcan_t sl;
    uint8_t txq[HAL_SLCAN_TXQ];
    uint32_t tx_head, tx_tail; /* bytes queued: head - tail (free-running) */
    uint32_t not_core;         /* frames on the bus that are not 11-bit data frames */
    uint32_t tx_closed;        /* frames sent while the host had the channel closed */
    uint32_t max_txq;          /* the most bytes ever queued (the line's load) */
} hal_slcan_uart_t;

/* hal_slcan_uart_open: UART at base, BAUDDIV = MPS2_SYSCLK_HZ / baud (at
 * least 16: a slower PCLK or a faster line is refused, -1), RX and TX on;
 * the codec closed until the host opens it; SysTick started for
 * hal_slcan_now_ms. 0 or -1. */
int hal_slcan_uart_open(hal_slcan_uart_t *u, uintptr_t base, uint32_t baud);

/* milliseconds since hal_slcan_uart_open, from SysTick (free-running over
 * 2^24 cycles, polled: call it at least every 0.67 s, as recv() does) */
uint32_t hal_slcan_now_ms(void);

#endif
