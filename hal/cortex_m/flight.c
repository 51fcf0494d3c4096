/* flight.c - the whole application on the target over a recorded flight:
 * the example sortie's frames, read from the host through
 * semihosting, fed to tow_app on the daemon's schedule (tow_app_feed, the
 * code towreplay runs), every advisory set written back. tests/target/flight_io.py
 * turns the sets into candump lines, which must equal towreplay
 * --candump-out byte for byte.
 *
 * In  (FLIGHT_IN):  records of 22 bytes, little-endian: u64 microseconds
 *                   since the log's first frame, u32 id, u8 dlc, u8 0,
 *                   8 data bytes.
 * Out (FLIGHT_OUT): per set, u32 log time in ms, then TOW_OUT_FRAMES
 *                   frames of u32 id, u8 dlc, 8 data bytes.
 * Exit status 0, or 1 (a file), 3 (an invariant).
 */
#include <stdint.h>
#include <string.h>

#include "semihost.h"
#include "tow_app.h"

#define FLIGHT_IN "build/target/flight_in.bin"
#define FLIGHT_OUT "build/target/flight_out.bin"
#define REC_IN 22u
#define REC_OUT (4u + (uint32_t)TOW_OUT_FRAMES * 13u)

extern const tow_config_t flight_cfg; /* examples/sortie.ini (gen_vectors --config) */

static tow_app_t app;      /* .bss: the application's whole state */
static tow_app_clock_t clk;
static uint8_t inbuf[REC_IN * 256u];
static uint8_t outbuf[REC_OUT * 64u];
static uint32_t out_n, sets;
static int32_t out_h = -1;
static int out_bad;

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

static uint32_t get32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static void flush(void)
{
    if (out_n > 0u && sh_write(out_h, outbuf, out_n) != 0) out_bad = 1;
    out_n = 0u;
}

static void on_set(void *ctx, uint32_t t_ms, const tow_app_t *a, const tow_can_frame_t set[TOW_OUT_FRAMES])
{
    (void)ctx;
    (void)a;
    if (out_n + REC_OUT > sizeof outbuf) flush();
    put32(&outbuf[out_n], t_ms);
    out_n += 4u;
    for (int32_t k = 0; k < TOW_OUT_FRAMES; ++k) {
        put32(&outbuf[out_n], set[k].id);
        outbuf[out_n + 4u] = set[k].dlc;
        memcpy(&outbuf[out_n + 5u], set[k].data, 8u);
        out_n += 13u;
    }
    ++sets;
}

int main(void)
{
    uint32_t frames = 0u, got;
    sh_puts("towadvisor target flight (Cortex-M4F): the example sortie through tow_app\n");
    const int32_t in_h = sh_open(FLIGHT_IN, "rb");
    out_h = sh_open(FLIGHT_OUT, "wb");
    if (in_h < 0 || out_h < 0) {
        sh_puts("cannot open " FLIGHT_IN " or " FLIGHT_OUT "\n");
        return 1;
    }
    if (tow_app_init(&app, &flight_cfg, 0x50u, 0) != TOW_OK) {
        sh_puts("configuration refused\n");
        return 1;
    }
    clk.have_group = false;
    clk.group_us = 0u;
    while ((got = sh_read(in_h, inbuf, sizeof inbuf)) > 0u) {
        for (uint32_t off = 0u; off + REC_IN <= got; off += REC_IN) {
            const uint8_t *r = &inbuf[off];
            const uint64_t t_us = (uint64_t)get32(r) | ((uint64_t)get32(r + 4) << 32);
            tow_can_frame_t f;
            tow_rx_dec_t d;
            f.id = get32(r + 8);
            f.dlc = r[12];
            memcpy(f.data, r + 14, 8u);
            (void)tow_rx_decode(&f, &d);
            tow_app_feed(&app, &clk, &d, t_us, on_set, 0);
            ++frames;
        }
        if (got % REC_IN != 0u) {
            sh_puts("input is not whole records\n");
            return 1;
        }
    }
    tow_app_feed_end(&app, &clk, on_set, 0);
    flush();
    if (sh_close(out_h) != 0 || out_bad) {
        sh_puts("writing " FLIGHT_OUT " failed\n");
        return 1;
    }
    (void)sh_close(in_h);
    sh_puts("frames in ");
    sh_put_u32(frames);
    sh_puts(", advisory sets out ");
    sh_put_u32(sets);
    sh_puts(", built-in test passes ");
    sh_put_u32(app.adv.bit.passes);
    sh_puts(app.adv.bit.failed ? " FAILED\n" : " clean\n");
    return 0;
}
