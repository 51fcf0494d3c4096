/* fuzz_log.h - one harness for every log reader (tow_logrd.h): the input
 * as a file (a memfd, so SQLite can open it by name) read by the format
 * FUZZ_FORMAT names (NULL: detected, as for compressed logs) to its end.
 * Aborts on a broken contract: a frame that is not an 11-bit classic
 * frame, a malformed record without a reason, or more records than the
 * input can hold (a reader that does not move on). Each fuzz_FORMAT.c
 * defines FUZZ_FORMAT and FUZZ_RECS_PER_BYTE and includes this. */
#define _GNU_SOURCE
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "tow_logrd.h"

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
{
    static tow_logrd_t r;
    static int mfd = -1;
    char path[64], why[256];
    if (mfd < 0 && (mfd = memfd_create("fuzz_log", 0)) < 0) abort();
    if (ftruncate(mfd, 0) != 0 || pwrite(mfd, d, n, 0) != (ssize_t)n) abort();
    const int fd = dup(mfd);
    if (fd < 0 || lseek(fd, 0, SEEK_SET) != 0) abort();
    FILE *f = fdopen(fd, "r");
    if (f == NULL) abort();
    snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
    if (tow_logrd_open(&r, f, path, FUZZ_FORMAT, why, sizeof why) == 0) {
        tow_rec_t rec;
        unsigned long long k = 0;
        const unsigned long long most = (unsigned long long)n * FUZZ_RECS_PER_BYTE + 16u;
        while (tow_logrd_next(&r, &rec)) {
            if (rec.kind == TOW_REC_FRAME) {
                if (rec.frame.id > 0x7FFu || rec.frame.dlc > 8u) abort();
                for (unsigned i = rec.frame.dlc; i < 8u; ++i)
                    if (rec.frame.data[i] != 0u) abort();
            }
            if (rec.kind == TOW_REC_BAD && r.why[0] == '\0') abort();
            if (++k > most) abort();
        }
        tow_logrd_close(&r);
    } else if (why[0] == '\0') {
        abort();
    }
    fclose(f);
    return 0;
}
