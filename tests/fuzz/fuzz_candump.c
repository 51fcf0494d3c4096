/* fuzz_candump - one candump log line into the parser. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tow_log.h"

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
{
    char line[512], why[128];
    if (n >= sizeof line) n = sizeof line - 1;
    memcpy(line, d, n);
    line[n] = '\0';
    uint64_t t;
    tow_can_frame_t f;
    tow_cd_t k = tow_log_parse_candump(line, &t, &f, why, sizeof why);
    if (k == TOW_CD_FRAME && (f.dlc > 8 || f.id > 0x7FF)) abort();
    if (k == TOW_CD_BAD && why[0] == '\0') abort(); /* every refusal says why */
    return 0;
}
