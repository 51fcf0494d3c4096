/* fuzz_sqlite - the sqlite reader (fuzz_log.h) */
#define FUZZ_FORMAT "sqlite"
#define FUZZ_RECS_PER_BYTE 1u
#include "fuzz_log.h"
