/* fuzz_csv - a header line and data lines into the CSV log parser. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tow_csvlog.h"
#include "tow_lines.h"

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
{
    char buf[2048], why[128];
    if (n >= sizeof buf) n = sizeof buf - 1;
    memcpy(buf, d, n);
    buf[n] = '\0';
    char *save = NULL, *line = strtok_r(buf, "\n", &save);
    tow_csv_header_t h;
    if (line == NULL || tow_csvlog_header(line, &h, why, sizeof why) != 0) return 0;
    while ((line = strtok_r(NULL, "\n", &save)) != NULL) {
        tow_csv_row_t r;
        if (tow_csvlog_row(line, &h, &r, why, sizeof why) == 0) {
            if (!isfinite(r.t_s)) abort();
            for (int c = 1; c < C_COUNT; ++c)
                if (!isnan(r.v[c]) && !isfinite(r.v[c])) abort();
        } else if (why[0] == '\0') {
            abort();
        }
    }
    return 0;
}
