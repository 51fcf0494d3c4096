/* fuzz_candump - one candump log line into the parser, and into the
 * previous parser (tests/unit/ref_candump.c): both must give the same. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "ref_candump.h"
#include "tow_candump.h"

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
{
    char line[512], why[128];
    if (n >= sizeof line) n = sizeof line - 1;
    memcpy(line, d, n);
    line[n] = '\0';
    uint64_t t = 0, t2 = 0;
    tow_can_frame_t f, f2;
    char why2[128];
    memset(&f, 0, sizeof f);
    memset(&f2, 0, sizeof f2);
    why[0] = why2[0] = '\0';
    tow_cd_t k = tow_candump_parse(line, &t, &f, why, sizeof why);
    tow_cd_t k2 = ref_parse_candump(line, &t2, &f2, why2, sizeof why2);
    if (k != k2 || t != t2 || strcmp(why, why2) != 0 || memcmp(&f, &f2, sizeof f) != 0) abort();
    if (k == TOW_CD_FRAME && (f.dlc > 8 || f.id > 0x7FF)) abort();
    if (k == TOW_CD_BAD && why[0] == '\0') abort(); /* every refusal says why */
    return 0;
}
