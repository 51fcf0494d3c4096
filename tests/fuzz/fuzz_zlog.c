/* fuzz_zlog - compressed logs: the gzip and xz streams under format detection (fuzz_log.h) */
#define FUZZ_FORMAT NULL
#define FUZZ_RECS_PER_BYTE 1100u
#include "fuzz_log.h"
