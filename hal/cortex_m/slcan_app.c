/* slcan_app.c - the whole application on the target behind an SLCAN line:
 * tow_app on the daemon's loop (hal/tow_loop.c, the code towadvd runs),
 * its CAN the host's bus over SLCAN on UART0 at 115200 bit/s
 * (hal_slcan_uart.h): the inputs arrive as the host's t lines, every
 * advisory set leaves as its TOW_OUT_FRAMES lines. Semihosting says when
 * it starts and, each time the host closes the channel (C), the counters:
 *   slcan: lines L frames F refused R malformed M overflows O rx_overruns U
 *   not_core N sent S dropped D closed C sets S2 failed F2 max_txq Q
 * (closed: frames of the sets tried before the host's O, each set failed)
 * and it runs until the emulator is stopped. The configuration is
 * examples/sortie.ini's (gen_vectors --config, as the flight image's). */
#include <stdint.h>

#include "hal_slcan_uart.h"
#include "semihost.h"
#include "tow_app.h"
#include "tow_loop.h"

#define LINE_BAUD 115200u

extern const tow_config_t flight_cfg;

static hal_slcan_uart_t uart; /* .bss: the driver and the codec */
static tow_app_t app;
static tow_loop_stats_t st;

static void say(const char *k, uint32_t v)
{
    sh_puts(" ");
    sh_puts(k);
    sh_puts(" ");
    sh_put_u32(v);
}

static void report(void)
{
    const tow_slcan_stats_t *c = &uart.sl.stats;
    sh_puts("slcan:");
    say("lines", c->lines), say("frames", c->frames), say("refused", c->refused), say("malformed", c->malformed);
    say("overflows", c->overflows), say("rx_overruns", uart.can.stats.rx_overflows), say("not_core", uart.not_core);
    say("sent", uart.can.stats.tx_frames), say("dropped", uart.can.stats.tx_dropped), say("closed", uart.tx_closed);
    say("sets", st.sets_sent);
    say("failed", st.sets_failed), say("max_txq", uart.max_txq);
    sh_puts("\n");
}

int main(void)
{
    if (hal_slcan_uart_open(&uart, CMSDK_UART0_BASE, LINE_BAUD) != 0 ||
        tow_app_init(&app, &flight_cfg, 0x50u, 0) != TOW_OK) {
        sh_puts("slcan: set-up refused\n");
        return 1;
    }
    sh_puts("slcan: towadvisor on UART0 at 115200 bit/s, waiting for the host's O\n");
    uint8_t was_open = 0u;
    for (;;) {
        (void)tow_loop_once(&app, &uart.can, hal_slcan_now_ms, 10, &st);
        if (was_open && !uart.sl.open) report();
        was_open = uart.sl.open;
    }
}
