/* ref_candump.h - the previous candump parser, the tests' oracle (see .c). */
#ifndef REF_CANDUMP_H
#define REF_CANDUMP_H

#include "tow_candump.h"

tow_cd_t ref_parse_candump(const char *line, uint64_t *t_us, tow_can_frame_t *f, char *why,
                           size_t whylen);

#endif
