/* slcan_bench.c - the Thumb-2 instructions of the image's two paths, counted
 * by the emulator (tests/target/bench_slcan.sh: qemu-system-arm -singlestep
 * -d exec, one line per instruction executed): a received frame (its SLCAN
 * line taken byte by byte, then tow_app_rx) and an advisory set (tow_app_tick,
 * then its frames' lines encoded), each between two marker functions whose
 * names the trace shows. The frames are the vcan scenario's inputs
 * (slcan_bench_frames, generated from BUILD/vm/main.log), the clock the log's;
 * no UART: the polling the live image does between bytes is not counted. */
#include <stdint.h>

#include "semihost.h"
#include "tow_app.h"
#include "selftest_vectors.h"
#include "tow_slcan.h"
#include "tow_watch.h"

typedef struct {
    uint32_t t_ms;
    tow_can_frame_t f;
} bench_frame_t;
extern const bench_frame_t slcan_bench_frames[];
extern const uint32_t slcan_bench_n;
extern const tow_config_t flight_cfg;

/* the markers: empty, kept out of line, one name each */
__attribute__((noinline)) void mark_rx_begin(void) { __asm__ volatile(""); }
__attribute__((noinline)) void mark_rx_end(void) { __asm__ volatile(""); }
__attribute__((noinline)) void mark_set_begin(void) { __asm__ volatile(""); }
__attribute__((noinline)) void mark_set_end(void) { __asm__ volatile(""); }
__attribute__((noinline)) void mark_watch_begin(void) { __asm__ volatile(""); }
__attribute__((noinline)) void mark_watch_end(void) { __asm__ volatile(""); }

/* the damping watch per IMU sample: WATCH_N samples of a 0.15 Hz mode
 * (damping 0.03: the AR(2) of its poles at 50 Hz, driven by sums of four
 * xorshift uniforms, as bench_update's) into a watch with the shortest
 * window, 60 s, so that fit sets (9 fits after each 7.5 s block) fall in
 * the trace; each tow_watch_sample between two markers. Returns the fits. */
#define WATCH_N 6000u
static tow_watch_t watch;
static uint32_t watch_bench(void)
{
    uint32_t s = 0x2545F491u, k;
    float x1 = 0.0f, x2 = 0.0f;
    if (tow_watch_init(&watch, 50.0f, 60.0f, 0.02f, 0.0f) != TOW_OK || tow_watch_tune(&watch, 0.15f) != TOW_OK) {
        return 0u;
    }
    for (k = 0u; k < WATCH_N; ++k) {
        const float x = st_watch_next(&s, &x1, &x2, 1.99851457f, -0.998869666f); /* not counted */
        mark_watch_begin();
        (void)tow_watch_sample(&watch, x, 20u * k);
        mark_watch_end();
    }
    return watch.fits;
}

static tow_app_t app;
static tow_slcan_t sl;
static char sink[TOW_OUT_FRAMES * TOW_SLCAN_OUT_MAX];

int main(void)
{
    if (tow_app_init(&app, &flight_cfg, 0x50u, 0) != TOW_OK) return 1;
    tow_slcan_init(&sl);
    (void)tow_slcan_take(&sl, (uint8_t)'O');
    (void)tow_slcan_take(&sl, (uint8_t)'\r');
    uint32_t next_ms = 0u, frames = 0u, sets = 0u;
    for (uint32_t k = 0u; k < slcan_bench_n; ++k) {
        const bench_frame_t *b = &slcan_bench_frames[k];
        while (b->t_ms >= next_ms) { /* the sets due before this frame */
            tow_can_frame_t out[TOW_OUT_FRAMES];
            mark_set_begin();
            const int32_t n = tow_app_tick(&app, next_ms, out);
            uint32_t at = 0u;
            for (int32_t i = 0; i < n; ++i) {
                tow_slcan_frame_t s;
                tow_slcan_from_core(&out[i], &s);
                at += (uint32_t)tow_slcan_encode(&s, &sink[at]);
            }
            mark_set_end();
            sets += n > 0 ? 1u : 0u;
            next_ms += 100u;
        }
        tow_slcan_frame_t s;
        tow_slcan_from_core(&b->f, &s);
        char line[TOW_SLCAN_OUT_MAX];
        const int len = tow_slcan_encode(&s, line); /* the host's line: not counted */
        mark_rx_begin();
        for (int i = 0; i < len; ++i)
            if (tow_slcan_take(&sl, (uint8_t)line[i]) == TOW_SLCAN_FRAME) {
                tow_can_frame_t f;
                if (tow_slcan_to_core(&sl.frame, &f)) (void)tow_app_rx(&app, &f, b->t_ms);
                ++frames;
            }
        mark_rx_end();
    }
    sh_puts("slcan bench: frames ");
    sh_put_u32(frames);
    sh_puts(" sets ");
    sh_put_u32(sets);
    sh_puts("\nwatch bench: samples ");
    sh_put_u32(WATCH_N);
    sh_puts(" fits ");
    sh_put_u32(watch_bench());
    sh_puts("\n");
    return 0;
}
