/* selftest.c - the firmware core on the target, over the embedded vectors:
 * every output must equal the host build's bit for bit (same IEEE single
 * operations; see README "Target"). Reports over semihosting; the exit
 * status is the verdict (0 all equal, 1 a mismatch, 2 the stack guard). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "semihost.h"
#include "selftest_vectors.h"
#include "tow_app.h"
#include "tow_table.h"

uint32_t stack_unused_bytes(void);
int stack_guard_intact(void);

static tow_app_t app; /* .bss: the application's whole state; its advisor runs the vectors */

static uint32_t bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

/* distance in units in the last place between two floats' bit patterns */
static uint32_t ulps(uint32_t a, uint32_t b)
{
    int32_t ia = (int32_t)a, ib = (int32_t)b;
    if (ia < 0) ia = (int32_t)0x80000000 - ia;
    if (ib < 0) ib = (int32_t)0x80000000 - ib;
    return (uint32_t)(ia > ib ? ia - ib : ib - ia);
}

/* one scheduled set of the app at t with airspeed and length frames */
static int32_t bit_set(uint32_t t, uint8_t code, tow_can_frame_t out[TOW_OUT_FRAMES])
{
    tow_can_frame_t f;
    tow_encode_float(&f, TOW_ID_TAS, 10u, code, 60.0f);
    (void)tow_app_rx(&app, &f, t);
    tow_encode_float(&f, TOW_ID_CABLE, 10u, code, 60.0f);
    (void)tow_app_rx(&app, &f, t);
    return tow_app_tick(&app, t, out);
}

/* The continuous built-in test on the target: a clean pass over the table
 * in flash and the configuration in RAM, then one configuration bit
 * flipped in RAM, caught within the next pass (flag 20, INVALID). 1: ok. */
static int bit_test(void)
{
    tow_can_frame_t out[TOW_OUT_FRAMES];
    uint32_t t = 0u, k, caught = 0u, u;
    uint8_t code = 0u;
    int ok = tow_app_init(&app, &st_configs[0], 0x50u, 0) == TOW_OK;
    for (k = 0u; k < 60u; ++k, t += 100u) (void)bit_set(t, code++, out);
    ok = ok && app.adv.bit.passes >= 1u && !app.adv.bit.failed && app.last.command != TOW_CMD_INVALID;
    memcpy(&u, &app.adv.cfg.margin, sizeof u);
    u ^= 1u;
    memcpy(&app.adv.cfg.margin, &u, sizeof u);
    for (k = 0u; k < 60u && caught == 0u; ++k, t += 100u) {
        (void)bit_set(t, code++, out);
        if (app.adv.bit.failed) caught = k + 1u;
    }
    (void)bit_set(t, code, out);
    ok = ok && caught > 0u && app.last.command == TOW_CMD_INVALID && (app.last.flags & TOW_F_BIT_FAILED) != 0u;
    sh_puts("built-in test: continuous pass clean in ");
    sh_put_u32(60u);
    sh_puts(" sets; a flipped configuration bit ");
    if (caught > 0u) {
        sh_puts("caught after ");
        sh_put_u32(caught);
        sh_puts(" sets, then INVALID with flag 20\n");
    } else {
        sh_puts("NOT caught\n");
    }
    return ok;
}

/* The damping watch's vectors (selftest_vectors.h): each record's reason,
 * fit count and outputs as the host build's, bit for bit. 1: all equal. */
static int watch_test(void)
{
    uint32_t n, k, same = 0u;
    for (n = 0u; n < st_nwatch; ++n) {
        const st_watch_vector_t *v = &st_watch_vectors[n];
        int ok = st_watch_record(&app.watch, v);
        {
            const float got[ST_WATCH_NOUT] = ST_WATCH_OUTPUTS(app.watch);
            ok = ok && (uint32_t)app.watch.reason == v->reason && app.watch.fits == v->fits;
            for (k = 0u; k < (uint32_t)ST_WATCH_NOUT; ++k) ok = ok && bits(got[k]) == v->out[k];
        }
        same += (uint32_t)ok;
    }
    sh_puts("damping watch: ");
    sh_put_u32(same);
    sh_puts(" of ");
    sh_put_u32(st_nwatch);
    sh_puts(" records bit-exact with the host build (");
    sh_put_u32(ST_WATCH_SECONDS * 50u);
    sh_puts(" samples each)\n");
    return same == st_nwatch;
}

int main(void)
{
    uint32_t pass = 0, fail = 0, worst = 0, shown = 0;
    sh_puts("towadvisor target self-test (Cortex-M4F)\n");
    {
        const uint32_t crc = tow_table_crc32();
        sh_puts("built-in test at start: wire table CRC-32 ");
        sh_put_hex(crc);
        sh_puts(", recorded ");
        sh_put_hex(tow_wire_tbl_crc32);
        sh_puts(crc == tow_wire_tbl_crc32 ? ": ok\n" : ": FAILED\n");
        if (crc != tow_wire_tbl_crc32) ++fail;
    }
    for (uint32_t n = 0; n < st_nvectors; ++n) {
        const st_vector_t *v = &st_vectors[n];
        tow_advisory_t o;
        const bool cfg_ok = tow_adv_init(&app.adv, &st_configs[v->cfg], 0) == TOW_OK;
        for (int k = 0; k < TOW_IN_COUNT; ++k)
            if (ST_SENDS(v, k)) (void)tow_adv_set_input(&app.adv, (tow_input_t)k, v->in[k], 1000u);
        (void)tow_adv_update(&app.adv, 1000u, &o);
        const float out[ST_NOUT] = ST_OUTPUTS(o);
        int ok = cfg_ok && ((uint32_t)o.command == v->command) && (o.flags == v->flags);
        for (int k = 0; k < ST_NOUT; ++k) {
            uint32_t d = ulps(bits(out[k]), v->out[k]);
            if (d > worst && !(isnan(out[k]) && (v->out[k] & 0x7F800000u) == 0x7F800000u)) worst = d;
            if (bits(out[k]) != v->out[k]) {
                ok = 0;
                if (shown < 12) {
                    sh_puts("  vector ");
                    sh_put_u32(n);
                    sh_puts(" output ");
                    sh_put_u32((uint32_t)k);
                    sh_puts(": target ");
                    sh_put_hex(bits(out[k]));
                    sh_puts(" host ");
                    sh_put_hex(v->out[k]);
                    sh_puts("\n");
                    ++shown;
                }
            }
        }
        if (ok) {
            ++pass;
        } else {
            ++fail;
        }
    }
    sh_puts("vectors bit-exact with the host build: ");
    sh_put_u32(pass);
    sh_puts(" of ");
    sh_put_u32(st_nvectors);
    sh_puts("; largest difference ");
    sh_put_u32(worst);
    sh_puts(" ulp\n");
    if (!watch_test()) ++fail;
    if (!bit_test()) ++fail;
    uint32_t unused = stack_unused_bytes();
    sh_puts("stack high-water mark: ");
    sh_put_u32(4096u - unused);
    sh_puts(" bytes of 4096 (self-test frame included); guard ");
    int guard = stack_guard_intact();
    sh_puts(guard ? "intact\n" : "OVERWRITTEN\n");
    sh_puts("sizeof(tow_adv_t) = ");
    sh_put_u32((uint32_t)sizeof(tow_adv_t));
    sh_puts(" bytes, sizeof(tow_app_t) = ");
    sh_put_u32((uint32_t)sizeof(tow_app_t));
    sh_puts(" bytes\n");
    sh_put_u32(pass);
    sh_puts(" passed, ");
    sh_put_u32(fail);
    sh_puts(" failed\n");
    return !guard ? 2 : (fail ? 1 : 0);
}
