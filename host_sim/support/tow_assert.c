/* tow_assert.c - the host programs' tow_assert_failed (tow_port.h): an
 * internal invariant of the core failed; say where and abort, so that a
 * test or a fuzzer sees it at once and a core dump shows the state. */
#include <stdio.h>
#include <stdlib.h>

#include "tow_port.h"

void tow_assert_failed(const char *file, int line)
{
    fprintf(stderr, "towadvisor: internal invariant failed at %s:%d\n", file, line);
    abort();
}
