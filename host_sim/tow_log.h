/* tow_log.h - flight-log readers (candump -l / canplayer format and the
 * header-named CSV of SPEC 5) and the advisory CSV writer.
 *
 * candump line: "(SECONDS.USEC) IFACE ID#DATA", ID 3 hex digits (11-bit)
 * or 8 (29-bit), DATA 0-8 hex byte pairs, '.' separators allowed; "ID#R"
 * (remote) and "ID##F..." (CAN FD) are valid lines but not frames of ours.
 * CSV: a header naming columns: t_s and the inputs' csv names
 * (TOW_INPUT_LIST: tas_mps and cable_m required, p_static_hpa, sat_k,
 * radio_height_m, tension_n, payout_rate_mps optional); an empty cell
 * means "no new value"; unknown columns are an error.
 */
#ifndef TOW_LOG_H
#define TOW_LOG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "tow_advisor.h"
#include "tow_frames.h"

typedef enum {
    TOW_CD_FRAME = 0, /* a classic 11-bit data frame in *f */
    TOW_CD_OTHER = 1, /* well-formed but not ours: 29-bit, RTR, FD, error frame */
    TOW_CD_BAD = -1   /* malformed: why[] says what */
} tow_cd_t;

/* Lines of a file through one fixed buffer (no per-line copy, no stdio
 * line calls): tow_lines_next returns the next line without its '\n' or
 * "\r\n", NUL-terminated in place, and its length; NULL at the end of the
 * file or on a read error (ferror(f) tells). A line longer than
 * TOW_LINE_MAX characters comes back empty with *too_long set (the rest
 * of it is skipped). *offset: bytes consumed so far. */
#define TOW_LINE_MAX 4094
typedef struct {
    FILE *f;
    size_t beg, end;
    long long offset;
    bool eof;
    char buf[1 << 18];
} tow_lines_t;
void tow_lines_init(tow_lines_t *r, FILE *f);
char *tow_lines_next(tow_lines_t *r, size_t *len, bool *too_long);

/* tow_log_parse_candump: one line (with or without '\n'). */
tow_cd_t tow_log_parse_candump(const char *line, uint64_t *t_us, tow_can_frame_t *f, char *why,
                               size_t whylen);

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

/* tow_log_csv_header: parse the header line; -1 with why on unknown,
 * duplicate or missing required columns. */
int tow_log_csv_header(const char *line, tow_csv_header_t *h, char *why, size_t whylen);
/* tow_log_csv_row: parse a data line; -1 with why on a wrong column count,
 * a cell that is not a number, a missing t_s, non-finite values. */
int tow_log_csv_row(const char *line, const tow_csv_header_t *h, tow_csv_row_t *r, char *why,
                    size_t whylen);


/* one candump -l line: "(SECONDS.USEC) IFACE ID#DATA" */
void tow_log_write_candump(FILE *out, uint64_t t_us, const char *iface, const tow_can_frame_t *f);

/* printf's "%.7g" and "%.3f" of v into buf (at least 32 and 40 bytes),
 * byte for byte, without its multi-precision path; return the length. */
int tow_fmt_g7(char *buf, double v);
int tow_fmt_f3(char *buf, double v);

/* The advisory CSV (SPEC 5): header and one row. */
void tow_log_write_header(FILE *out);
void tow_log_write_row(FILE *out, double t_s, const tow_advisory_t *a);

#endif
