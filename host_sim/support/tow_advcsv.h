/* tow_advcsv.h - the advisory CSV (docs/interface.md) the replay writes: its
 * columns are TOW_CSV_LIST (tow_signals.h), after t_s.
 */
#ifndef TOW_ADVCSV_H
#define TOW_ADVCSV_H

#include <stdio.h>

#include "tow_advisor.h"

/* printf's "%.7g" and "%.3f" of v into buf (at least 32 and 40 bytes),
 * byte for byte, without its multi-precision path; return the length. */
int tow_fmt_g7(char *buf, double v);
int tow_fmt_f3(char *buf, double v);

/* The advisory CSV (docs/interface.md): header and one row. */
void tow_advcsv_write_header(FILE *out);
void tow_advcsv_write_row(FILE *out, double t_s, const tow_advisory_t *a);

#endif
