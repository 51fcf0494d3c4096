/* fuzz_slcan - any bytes into the SLCAN adapter's decoder (hal/tow_slcan.c),
 * as a host would send them. Checked at every line's end: a reply of 1 to
 * TOW_SLCAN_OUT_MAX bytes; a frame only from a line of the grammar, whose
 * re-encoding is that very line (less the case of its hex digits) and
 * whose id, DLC and flags are in range; the counters add up to the lines.
 * Seeds (tests/fuzz/corpus/slcan): two sessions written by hand from the
 * grammar in tow_slcan.h. */
#include <stdint.h>
#include <stdlib.h>

#include "tow_slcan.h"

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
{
    tow_slcan_t s;
    tow_slcan_init(&s);
    unsigned long others = 0;
    size_t start = 0; /* where the current line began in d */
    for (size_t i = 0; i < n; ++i) {
        const tow_slcan_event_t e = tow_slcan_take(&s, d[i]);
        if (d[i] != '\r') {
            if (e != TOW_SLCAN_NONE || s.reply_len != 0) abort();
            if (d[i] == '\n' && i == start) start = i + 1; /* an LF before a line is skipped */
            continue;
        }
        if (e == TOW_SLCAN_NONE || s.reply_len < 1 || s.reply_len > TOW_SLCAN_OUT_MAX) abort();
        if (e == TOW_SLCAN_FRAME) {
            const tow_slcan_frame_t *f = &s.frame;
            const int ext = (f->flags & TOW_SLCAN_EXT) != 0;
            if (f->dlc > 8 || (f->flags & ~3u) || f->id > (ext ? 0x1FFFFFFFu : 0x7FFu)) abort();
            char out[TOW_SLCAN_OUT_MAX];
            const int m = tow_slcan_encode(f, out);
            if (m <= 0 || (size_t)m != i + 1 - start) abort();
            for (int k = 0; k < m; ++k) {
                const char a = (char)d[start + (size_t)k], b = out[k];
                if (a != b && !(a >= 'a' && a <= 'f' && a - 'a' + 'A' == b)) abort();
            }
        } else if (e == TOW_SLCAN_OPEN || e == TOW_SLCAN_CLOSE || e == TOW_SLCAN_BITRATE || e == TOW_SLCAN_QUERY) {
            ++others;
        }
        start = i + 1;
    }
    const tow_slcan_stats_t *st = &s.stats;
    if ((unsigned long)st->frames + st->refused + st->malformed + st->overflows + others != st->lines) abort();
    return 0;
}
