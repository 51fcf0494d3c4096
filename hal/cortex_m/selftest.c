/* selftest.c - the firmware core on the target, over the embedded vectors:
 * every output must equal the host build's bit for bit (same IEEE single
 * operations; see README "Target"). Reports over semihosting; the exit
 * status is the verdict (0 all equal, 1 a mismatch, 2 the stack guard). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "semihost.h"
#include "selftest_vectors.h"
#include "tow_advisor.h"

uint32_t stack_unused_bytes(void);
int stack_guard_intact(void);

static tow_adv_t adv; /* .bss: the advisor's whole state */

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

/* tow_port.h's hook: an internal invariant of the core failed */
void tow_assert_failed(const char *file, int line)
{
    sh_puts("internal invariant failed at ");
    sh_puts(file);
    sh_puts(":");
    sh_put_u32((uint32_t)line);
    sh_puts("\n");
    sh_exit(3);
}

int main(void)
{
    uint32_t pass = 0, fail = 0, worst = 0, shown = 0;
    sh_puts("towadvisor target self-test (Cortex-M4F)\n");
    for (uint32_t n = 0; n < st_nvectors; ++n) {
        const st_vector_t *v = &st_vectors[n];
        tow_advisory_t o;
        const bool cfg_ok = tow_adv_init(&adv, &st_configs[v->cfg], 0) == TOW_OK;
        for (int k = 0; k < TOW_IN_COUNT; ++k)
            if (ST_SENDS(v, k)) (void)tow_adv_set_input(&adv, (tow_input_t)k, v->in[k], 1000u);
        (void)tow_adv_update(&adv, 1000u, &o);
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
    uint32_t unused = stack_unused_bytes();
    sh_puts("stack high-water mark: ");
    sh_put_u32(4096u - unused);
    sh_puts(" bytes of 4096 (self-test frame included); guard ");
    int guard = stack_guard_intact();
    sh_puts(guard ? "intact\n" : "OVERWRITTEN\n");
    sh_puts("sizeof(tow_adv_t) = ");
    sh_put_u32((uint32_t)sizeof(tow_adv_t));
    sh_puts(" bytes\n");
    sh_put_u32(pass);
    sh_puts(" passed, ");
    sh_put_u32(fail);
    sh_puts(" failed\n");
    return !guard ? 2 : (fail ? 1 : 0);
}
