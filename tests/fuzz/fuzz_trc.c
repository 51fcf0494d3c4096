/* fuzz_trc - the trc reader (fuzz_log.h) */
#define FUZZ_FORMAT "trc"
#define FUZZ_RECS_PER_BYTE 1u
#include "fuzz_log.h"
