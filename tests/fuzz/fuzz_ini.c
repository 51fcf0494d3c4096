/* fuzz_ini - a configuration file into the INI loader (through fmemopen). */
#define _GNU_SOURCE
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tow_ini.h"

int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)
{
    if (n == 0) return 0;
    FILE *f = fmemopen((void *)d, n, "r");
    if (f == NULL) return 0;
    tow_config_t c;
    char err[512];
    int rc = tow_ini_parse(f, "fuzz.ini", &c, err, sizeof err);
    fclose(f);
    if (rc == 0 && tow_config_validate(&c) != TOW_CFG_OK) abort(); /* accepted means valid */
    if (rc != 0 && strncmp(err, "fuzz.ini:", 9) != 0) abort();   /* every error names file:line */
    return 0;
}
