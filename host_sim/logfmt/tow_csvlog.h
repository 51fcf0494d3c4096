/* tow_csvlog.h - the input CSV log (docs/interface.md): a header naming columns, t_s
 * and the inputs' csv names (TOW_INPUT_LIST: those it marks required must
 * be present, tas_mps and cable_m; the others optional), then one row per
 * time; an empty cell means "no new value";
 * unknown columns are an error.
 */
#ifndef TOW_CSVLOG_H
#define TOW_CSVLOG_H

#include <stddef.h>

#include "tow_advisor.h"

/* CSV columns: t_s, then one per input (TOW_INPUT_LIST's csv names, in
 * its order): column C_IN0 + i is input i. */
enum { C_T = 0, C_IN0 = 1, C_COUNT = C_IN0 + TOW_IN_COUNT };

typedef struct {
    int index[C_COUNT]; /* column position of each quantity, -1 if absent */
    int ncols;
} tow_csv_header_t;

typedef struct {
    double t_s;
    float v[C_COUNT]; /* v[C_IN0 + i]: input i; NaN where the cell is empty */
} tow_csv_row_t;

/* tow_csvlog_header: parse the header line; -1 with why on unknown,
 * duplicate or missing required columns. */
int tow_csvlog_header(const char *line, tow_csv_header_t *h, char *why, size_t whylen);
/* tow_csvlog_row: parse a data line; -1 with why on a wrong column count,
 * a cell that is not a number, a missing t_s, non-finite values. */
int tow_csvlog_row(const char *line, const tow_csv_header_t *h, tow_csv_row_t *r, char *why,
                    size_t whylen);


#endif
