/* tow_feed.h - a log's lines, read and (for candump lines) parsed and their
 * frames decoded on a second thread, handed over in order in fixed batches.
 *
 * Reading, parsing and decoding a line (tow_rx_decode: no state) take about
 * as long as applying it and advising; on a machine with two cores the
 * reader thread takes them off the advisor's. Order is kept exactly: the
 * consumer sees every line, empty and malformed ones included, with its
 * line number, as the single-threaded reader would give them. Memory is fixed at start-up
 * (TOW_FEED_NB batches); nothing is allocated per line.
 */
#ifndef TOW_FEED_H
#define TOW_FEED_H

#include <pthread.h>

#include "tow_log.h"

#define TOW_FEED_RECS 2048         /* lines per batch */
#define TOW_FEED_TEXT (1 << 18)    /* bytes of line text per batch */
#define TOW_FEED_NB 3              /* batches in flight */
#define TOW_FEED_CACHE_LINE 64     /* bytes (x86-64, Cortex-A) */

typedef struct {
    long lineno;
    uint64_t t_us;
    tow_rx_dec_t dec;  /* kind TOW_CD_FRAME: the frame, decoded (tow_rx_decode
                          needs no state, so it runs here, on the reader) */
    uint32_t text;     /* the line (NUL-terminated) at batch text + text; a
                          parsed line reads "(" (its text is not kept) */
    uint32_t len;
    bool too_long;     /* longer than TOW_LINE_MAX (text empty) */
    bool parsed;       /* a candump line (it starts with '('): kind, t_us, dec, why */
    int8_t kind;       /* tow_cd_t */
    uint32_t why;      /* TOW_CD_BAD: the reason at batch text + why */
} tow_feed_rec_t;

typedef struct {
    _Alignas(TOW_FEED_CACHE_LINE) tow_feed_rec_t rec[TOW_FEED_RECS];
    char text[TOW_FEED_TEXT];
    int n;
    long long offset; /* bytes of the log consumed after these */
    bool last; /* end of the log (or of reading) after these */
} tow_feed_batch_t;

/* The fields each thread writes for every line lie on cache lines of their
 * own: one line written by both threads moves between the cores on every
 * line. */
typedef struct {
    /* the reader's */
    tow_lines_t rd;
    long lineno;
    pthread_t th;
    /* shared, under mu; written once a batch */
    _Alignas(TOW_FEED_CACHE_LINE) pthread_mutex_t mu;
    pthread_cond_t cv;
    int full;  /* batches filled and not yet consumed */
    int head;  /* next batch the reader fills */
    bool stop; /* the consumer wants no more */
    bool done; /* the reader has finished */
    /* the consumer's */
    _Alignas(TOW_FEED_CACHE_LINE) int tail; /* the batch the consumer reads */
    int pos;   /* next record in it */
    bool have; /* the consumer holds the tail batch */
    _Alignas(TOW_FEED_CACHE_LINE) tow_feed_batch_t b[TOW_FEED_NB];
} tow_feed_t;

/* tow_feed_start: start reading f on a new thread. -1 when the thread
 * cannot be started (then nothing is running). */
int tow_feed_start(tow_feed_t *fd, FILE *f);
/* tow_feed_next: the next line's record and its text, or NULL at the end.
 * Inline for the lines within a batch; the batch hand-over is the call. */
const tow_feed_rec_t *tow_feed_next_batch(tow_feed_t *fd, const char **text);
static inline const tow_feed_rec_t *tow_feed_next(tow_feed_t *fd, const char **text)
{
    const tow_feed_batch_t *b = &fd->b[fd->tail];
    const tow_feed_rec_t *r;
    if (fd->have && fd->pos < b->n) {
        r = &b->rec[fd->pos++];
        *text = b->text + r->text;
    } else {
        r = tow_feed_next_batch(fd, text);
    }
    return r;
}
/* tow_feed_offset: bytes of the log read up to the end of the batch being
 * consumed (for a progress bar) */
long long tow_feed_offset(const tow_feed_t *fd);
/* tow_feed_reason: the text of a record's parse error (TOW_CD_BAD). */
const char *tow_feed_reason(const tow_feed_t *fd, const tow_feed_rec_t *r);
/* tow_feed_stop: stop reading (early or at the end) and join the thread. */
void tow_feed_stop(tow_feed_t *fd);

#endif
