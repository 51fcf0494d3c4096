/* tow_logrd.h - the flight-log reader interface: every log format is one
 * tow_log_format_t (a file of its own) and one line in the registry
 * (tow_logrd.c); towreplay reads any of them the same way.
 *
 * A reader gives records in the log's order: frames with their time
 * stamps (candump and the binary CAN formats), rows of input values (CSV),
 * records that are well-formed but not ours, and malformed ones with the
 * reason and where they stand (a line number, or a byte offset for a
 * binary format: the format's pos_unit). Memory is the tow_logrd_t the
 * caller owns: nothing is allocated per record.
 */
#ifndef TOW_LOGRD_H
#define TOW_LOGRD_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "tow_port.h"

#include "tow_csvlog.h"
#include "tow_frames.h"
#include "tow_lines.h"

typedef enum {
    TOW_REC_FRAME = 0, /* a classic 11-bit data frame at t_us: u.dec (tow_rx_decode's verdict) */
    TOW_REC_ROW,       /* input values at t_us (u.in by tow_input_t; NaN: no new value) */
    TOW_REC_OTHER,     /* well-formed, not ours (29-bit, RTR, CAN FD, error frame, ...) at t_us */
    TOW_REC_BAD,       /* malformed: why; fatal when nothing after it can be read */
    TOW_REC_NONE       /* nothing to use (an empty line, a header) */
} tow_rec_kind_t;

#define TOW_WHY_MAX 200

typedef struct {
    tow_rec_kind_t kind;
    bool fatal;       /* TOW_REC_BAD: the log cannot be read on (e.g. a CSV header) */
    long long pos;    /* where the record starts: line number (1 = first) or byte offset */
    uint64_t t_us;    /* FRAME, OTHER, ROW: time stamp, microseconds of the log's clock */
    double t_s;       /* ROW: the row's t_s as written (t_us is it rounded) */
    tow_can_frame_t frame; /* FRAME: the frame itself (a display shows any frame of ours) */
    union {
        tow_rx_dec_t dec;
        float in[TOW_IN_COUNT];
    } u;
} tow_rec_t;

typedef struct tow_logrd tow_logrd_t;

/* One log format. Callback rules:
 * 1. probe(head, n): whether a log starting with these n bytes (n may be
 *    less than asked for: a short file) is of this format. Pure. Probes are
 *    tried in registry order; the first that says yes is taken.
 * 2. next(r, rec): fills *rec with the next record and returns true, or
 *    returns false at the end of the log or on a read error (ferror on
 *    r->f tells). A malformed record is a TOW_REC_BAD record with r->why
 *    set, never an end: the caller decides whether to go on.
 * 3. Neither allocates; state lives in r->st. */
typedef struct {
    const char *name;     /* for --format and the summary ("candump") */
    const char *label;    /* how the summary names it ("candump", "CSV") */
    const char *pos_unit; /* "line" or "byte" */
    bool (*probe)(const char *head, size_t n);
    bool (*next)(tow_logrd_t *r, tow_rec_t *rec);
} tow_log_format_t;

struct tow_logrd {
    const tow_log_format_t *fmt;
    FILE *f;
    tow_lines_t lines; /* text formats read lines through it */
    long long lineno;  /* lines taken so far */
    char why[TOW_WHY_MAX]; /* the reason of the last TOW_REC_BAD */
    union {            /* the formats' own state */
        struct {
            bool have_header;
            tow_csv_header_t h;
        } csv;
    } st;
};

/* tow_logrd_open: read f (from its start) as format `name`, or, name NULL,
 * as the format its first bytes show. -1 with why when the name is
 * unknown or no format matches. */
TOW_CHECKRETURN int tow_logrd_open(tow_logrd_t *r, FILE *f, const char *name, char *why, size_t whylen);

/* the next record (format rule 2) */
static inline bool tow_logrd_next(tow_logrd_t *r, tow_rec_t *rec)
{
    return r->fmt->next(r, rec);
}

/* bytes of the log consumed so far (a progress bar) */
long long tow_logrd_offset(const tow_logrd_t *r);

/* the names of the registered formats, ", "-separated, for --help */
const char *tow_logrd_names(void);

/* the formats (each in its own file) */
extern const tow_log_format_t tow_fmt_candump, tow_fmt_csv;

/* for the text formats: the next line (NULL at the end) with r->lineno
 * counted; an over-long line gives a TOW_REC_BAD record in *rec and an
 * empty line. */
char *tow_logrd_line(tow_logrd_t *r, tow_rec_t *rec, size_t *len);

#endif
