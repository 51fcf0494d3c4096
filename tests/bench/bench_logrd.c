/* bench_logrd LOG [FORMAT] - a log reader alone (tow_logrd.h: read, parse,
 * decode; no advisor), one thread: prints "records frames seconds" for
 * tests/bench/bench_formats.sh, which pairs it with python-can's reader. */
#include <stdio.h>
#include <time.h>

#include "tow_logrd.h"

int main(int argc, char **argv)
{
    static tow_logrd_t r;
    char why[256];
    struct timespec a, b;
    tow_rec_t rec;
    unsigned long long n = 0, frames = 0;
    FILE *f = argc > 1 ? fopen(argv[1], "r") : NULL;
    if (f == NULL) {
        fprintf(stderr, "usage: bench_logrd LOG [FORMAT]\n");
        return 2;
    }
    clock_gettime(CLOCK_MONOTONIC, &a);
    if (tow_logrd_open(&r, f, argv[1], argc > 2 ? argv[2] : NULL, why, sizeof why) != 0) {
        fprintf(stderr, "bench_logrd: %s\n", why);
        return 1;
    }
    while (tow_logrd_next(&r, &rec)) {
        n += rec.kind != TOW_REC_NONE;
        frames += rec.kind == TOW_REC_FRAME;
    }
    tow_logrd_close(&r);
    clock_gettime(CLOCK_MONOTONIC, &b);
    printf("%llu %llu %.6f\n", n, frames, (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec));
    return 0;
}
