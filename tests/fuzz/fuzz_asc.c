/* fuzz_asc - the asc reader (fuzz_log.h) */
#define FUZZ_FORMAT "asc"
#define FUZZ_RECS_PER_BYTE 1u
#include "fuzz_log.h"
