/* fuzz_blf - the blf reader (fuzz_log.h) */
#define FUZZ_FORMAT "blf"
#define FUZZ_RECS_PER_BYTE 1100u
#include "fuzz_log.h"
