/* tow_feed.h - a log's records, read, parsed and (frames) decoded on a
 * second thread by its format's reader (tow_logrd.h), handed over in
 * order in fixed batches.
 *
 * Reading, parsing and decoding a record (tow_rx_decode: no state) take
 * about as long as applying it and advising; on a machine with two cores
 * the reader thread takes them off the advisor's. Order is kept exactly:
 * the consumer sees every record, empty lines and malformed ones included,
 * as the reader gives them. Memory is fixed at start-up (TOW_FEED_NB
 * batches); nothing is allocated per record.
 */
#ifndef TOW_FEED_H
#define TOW_FEED_H

#include <pthread.h>

#include "tow_logrd.h"

#define TOW_FEED_RECS 2048         /* lines per batch */
#define TOW_FEED_TEXT (1 << 16)    /* bytes of reasons (malformed records) per batch */
#define TOW_FEED_NB 3              /* batches in flight */
#define TOW_FEED_CACHE_LINE 64     /* bytes (x86-64, Cortex-A) */

typedef struct {
    tow_rec_t rec;
    uint32_t why; /* TOW_REC_BAD: the reason, NUL-terminated, at batch text + why */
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
    tow_logrd_t *rd;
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

/* tow_feed_start: read rd's records on a new thread (rd is the thread's
 * until tow_feed_stop). -1 when the thread cannot be started (then
 * nothing is running). */
TOW_CHECKRETURN int tow_feed_start(tow_feed_t *fd, tow_logrd_t *rd);
/* tow_feed_next: the next record, or NULL at the end. Inline for the
 * records within a batch; the batch hand-over is the call. */
const tow_feed_rec_t *tow_feed_next_batch(tow_feed_t *fd);
static inline const tow_feed_rec_t *tow_feed_next(tow_feed_t *fd)
{
    const tow_feed_batch_t *b = &fd->b[fd->tail];
    const tow_feed_rec_t *r;
    if (fd->have && fd->pos < b->n) {
        r = &b->rec[fd->pos++];
    } else {
        r = tow_feed_next_batch(fd);
    }
    return r;
}
/* tow_feed_offset: bytes of the log read up to the end of the batch being
 * consumed (for a progress bar) */
long long tow_feed_offset(const tow_feed_t *fd);
/* tow_feed_reason: the reason of a malformed record (TOW_REC_BAD). */
const char *tow_feed_reason(const tow_feed_t *fd, const tow_feed_rec_t *r);
/* tow_feed_stop: stop reading (early or at the end) and join the thread. */
void tow_feed_stop(tow_feed_t *fd);

#endif
