/* tow_logrd.h - the flight-log reader interface: every log format is one
 * tow_log_format_t (a file of its own) and one line in the registry
 * (tow_logrd.c); towreplay reads any of them the same way. A log
 * compressed with gzip or xz is read through its decompressor as it
 * streams (tow_zlog.h), never unpacked to disk, whatever its format.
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
#include "tow_zlog.h"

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
 * 3. State lives in r->st, fixed in size; a library a reader uses may
 *    allocate once, when the log is opened (zlib's inflate state, an
 *    SQLite connection), and close() frees it.
 * 4. close(r), when not NULL: frees what the reader holds (tow_logrd_close). */
typedef struct {
    const char *name;     /* for --format and the summary ("candump") */
    const char *label;    /* how the summary names it ("candump", "CSV") */
    const char *pos_unit; /* "line", "byte" or "row": how FILE:POS messages count */
    bool (*probe)(const char *head, size_t n);
    bool (*next)(tow_logrd_t *r, tow_rec_t *rec);
    void (*close)(tow_logrd_t *r);
} tow_log_format_t;

/* the binary container's state (tow_blf.c): a container's objects,
 * inflated, with the tail of an object that runs on into the next */
#define TOW_BLF_UBUF (1u << 19)
typedef struct {
    bool have_header;
    uint64_t start_us;   /* the file header's start time (UTC), microseconds */
    long long cont_pos;  /* byte offset of the container being read */
    uint32_t upos, ulen; /* the next object in ubuf; the bytes in ubuf */
    bool zinit;
    z_stream zs;
    uint8_t ubuf[TOW_BLF_UBUF];
} tow_blf_state_t;

struct tow_logrd {
    const tow_log_format_t *fmt;
    FILE *f;           /* the log, or its decompressed stream */
    FILE *raw;         /* the file as opened */
    const char *path;  /* its name, NULL for a pipe (SQLite needs a name) */
    tow_zlog_t z;      /* the decompressor, z.kind TOW_Z_NONE for none */
    unsigned long long skipped; /* objects of other kinds (BLF: not CAN) skipped */
    bool ended;        /* a fatal record was given: nothing more is read */
    tow_lines_t lines; /* text formats read lines through it */
    long long lineno;  /* lines taken so far */
    char why[TOW_WHY_MAX]; /* the reason of the last TOW_REC_BAD */
    union {            /* the formats' own state */
        struct {
            bool have_header;
            tow_csv_header_t h;
        } csv;
        struct {
            int base;         /* 16 or 10 (the header's "base") */
            bool relative;    /* "timestamps relative": each from the last event */
            uint64_t start_us; /* the "date" line (UTC), microseconds; 0 without */
            uint64_t last_us; /* the last event's time since the start */
        } asc;
        struct {
            int version;      /* 10, 11, 12, 13, 20 or 21 (1.0 .. 2.1); 0 before the first line that says */
            uint64_t start_us; /* $STARTTIME, microseconds (UTC); 0 without */
            int ncol;
            char col[12];     /* 2.0, 2.1: the $COLUMNS letters in order */
        } trc;
        tow_blf_state_t blf;
        struct {
            struct sqlite3 *db;
            struct sqlite3_stmt *q;
            bool opened;
            long long row;
        } sql;
    } st;
};

/* tow_logrd_open: read f (from its start; path its name, or NULL for a
 * pipe) as format `name`, or, name NULL, as the format its first bytes
 * show; gzip and xz are recognised by their magic and unpacked as read.
 * -1 with why when the name is unknown, no format matches or the
 * decompressor cannot start. r is the caller's; tow_logrd_close frees
 * what the reader holds (f stays open). */
TOW_CHECKRETURN int tow_logrd_open(tow_logrd_t *r, FILE *f, const char *path, const char *name, char *why,
                                   size_t whylen);
void tow_logrd_close(tow_logrd_t *r);

/* after next() returned false with ferror(r->f): what went wrong
 * (the decompressor's error at its compressed offset, or errno's text) */
const char *tow_logrd_read_error(const tow_logrd_t *r);

/* how the summary names the log: "candump", "BLF (gzip)", ... */
const char *tow_logrd_label(const tow_logrd_t *r, char *buf, size_t len);

/* the next record (format rule 2); after a fatal one, false: the reader
 * does not go on where it cannot find its place */
static inline bool tow_logrd_next(tow_logrd_t *r, tow_rec_t *rec)
{
    bool more = !r->ended && r->fmt->next(r, rec);
    if (more && rec->kind == TOW_REC_BAD && rec->fatal) r->ended = true;
    return more;
}

/* bytes of the log file consumed so far (a progress bar; the compressed
 * bytes of a compressed log) */
long long tow_logrd_offset(const tow_logrd_t *r);

/* the names of the registered formats, ", "-separated, for --help */
const char *tow_logrd_names(void);

/* the formats (each in its own file) */
extern const tow_log_format_t tow_fmt_candump, tow_fmt_csv, tow_fmt_asc, tow_fmt_trc, tow_fmt_blf, tow_fmt_sqlite;

/* a reader's frame record: kind TOW_REC_FRAME, the 11-bit frame (dlc <= 8
 * bytes of data, NULL for none; the rest zero) and tow_rx_decode's verdict,
 * which needs no state, so the reader thread does it */
void tow_rec_frame(tow_rec_t *rec, uint32_t id, uint8_t dlc, const uint8_t *data);

/* for the text formats: the next line (NULL at the end) with r->lineno
 * counted; an over-long line gives a TOW_REC_BAD record in *rec and an
 * empty line. */
char *tow_logrd_line(tow_logrd_t *r, tow_rec_t *rec, size_t *len);

#endif
