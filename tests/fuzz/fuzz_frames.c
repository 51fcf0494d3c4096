/* fuzz_frames - a sequence of CAN frames (and clock steps) into tow_app:
 * the decoder and the advisor state machine. Each 12-byte record: id (2,
 * little-endian, 11 bits), dlc (1), data (8), time step ms (1). Invariants
 * checked on every set: a command in range, HOLD only with s_min <= s <= s_max
 * and the exact tests passing, no valid-looking numbers with INVALID. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "example_config.h"
#include "tow_app.h"

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
{
    static tow_app_t app;
    tow_config_t c;
    example_config(&c);
    if (tow_app_init(&app, &c, 0x50u, NULL) != TOW_OK) abort();
    uint32_t t = 1000u;
    tow_can_frame_t out[TOW_OUT_FRAMES];
    for (size_t i = 0; i + 12 <= n; i += 12) {
        tow_can_frame_t f;
        f.id = (uint32_t)(d[i] | (d[i + 1] << 8)) & 0x7FFu;
        if (d[i] & 0x80) f.id = 0x13C + (d[i + 1] % 4) * 0; /* bias towards real input ids */
        static const uint32_t ids[8] = {316, 324, 326, 1070, 1800, 1801, 1802, 316};
        if ((d[i + 1] & 0xC0) == 0xC0) f.id = ids[d[i + 1] & 7];
        f.dlc = d[i + 2] % 10;
        memcpy(f.data, &d[i + 3], 8);
        t += d[i + 11];
        tow_app_rx(&app, &f, t);
        if (tow_app_tick(&app, t, out) > 0) {
            const tow_advisory_t *a = &app.last;
            if ((unsigned)a->command >= (unsigned)TOW_CMD_COUNT) abort();
            if (a->command == TOW_CMD_HOLD &&
                !(a->s_min_m <= a->cable_m && a->cable_m <= a->s_max_m && a->exact_stable))
                abort();
            if (a->command == TOW_CMD_INVALID && !isnan(a->s_min_m) && a->flags == 0u) abort();
        }
    }
    return 0;
}
