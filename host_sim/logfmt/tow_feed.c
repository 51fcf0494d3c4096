/* tow_feed.c - the reader thread of tow_feed.h. */
#include "tow_feed.h"

#include <stddef.h>
#include <string.h>

/* what each thread writes per line on cache lines of its own (tow_feed.h) */
#define FEED_LINE_OF(field) (offsetof(tow_feed_t, field) / TOW_FEED_CACHE_LINE)
_Static_assert(FEED_LINE_OF(rd) != FEED_LINE_OF(pos) && FEED_LINE_OF(pos) != FEED_LINE_OF(b),
               "the reader's and the consumer's per-line fields share a cache line");
#undef FEED_LINE_OF

/* fill one batch from the reader; false when the log has ended */
static bool fill(tow_feed_t *fd, tow_feed_batch_t *b)
{
    uint32_t used = 0;
    bool more = true;
    b->n = 0;
    while (b->n < TOW_FEED_RECS && used + TOW_WHY_MAX < TOW_FEED_TEXT) {
        tow_feed_rec_t *r = &b->rec[b->n];
        if (!tow_logrd_next(fd->rd, &r->rec)) {
            more = false;
            break;
        }
        if (r->rec.kind == TOW_REC_BAD) {
            const size_t wl = strlen(fd->rd->why);
            r->why = used;
            memcpy(b->text + used, fd->rd->why, wl + 1);
            used += (uint32_t)wl + 1u;
        }
        ++b->n;
    }
    b->offset = tow_logrd_offset(fd->rd);
    return more;
}

static void *reader(void *arg)
{
    tow_feed_t *fd = arg;
    bool more = true;
    while (more) {
        tow_feed_batch_t *b;
        pthread_mutex_lock(&fd->mu);
        while (fd->full == TOW_FEED_NB && !fd->stop) pthread_cond_wait(&fd->cv, &fd->mu);
        if (fd->stop) {
            pthread_mutex_unlock(&fd->mu);
            break;
        }
        b = &fd->b[fd->head];
        pthread_mutex_unlock(&fd->mu);
        more = fill(fd, b); /* outside the lock: the consumer works meanwhile */
        b->last = !more;
        pthread_mutex_lock(&fd->mu);
        fd->head = (fd->head + 1) % TOW_FEED_NB;
        ++fd->full;
        pthread_cond_broadcast(&fd->cv);
        pthread_mutex_unlock(&fd->mu);
    }
    pthread_mutex_lock(&fd->mu);
    fd->done = true;
    pthread_cond_broadcast(&fd->cv);
    pthread_mutex_unlock(&fd->mu);
    return NULL;
}

int tow_feed_start(tow_feed_t *fd, tow_logrd_t *rd)
{
    fd->rd = rd;
    fd->full = fd->head = fd->tail = fd->pos = 0;
    fd->stop = fd->done = fd->have = false;
    pthread_mutex_init(&fd->mu, NULL);
    pthread_cond_init(&fd->cv, NULL);
    return (pthread_create(&fd->th, NULL, reader, fd) == 0) ? 0 : -1;
}

const tow_feed_rec_t *tow_feed_next_batch(tow_feed_t *fd)
{
    const tow_feed_rec_t *r = NULL;
    for (;;) {
        tow_feed_batch_t *b = &fd->b[fd->tail];
        if (!fd->have) {
            /* wait for the next batch; the lock only here, once a batch */
            pthread_mutex_lock(&fd->mu);
            while (fd->full == 0 && !fd->done) pthread_cond_wait(&fd->cv, &fd->mu);
            fd->have = fd->full > 0;
            pthread_mutex_unlock(&fd->mu);
            if (!fd->have) break; /* the reader has finished and every batch is read */
        }
        if (fd->pos < b->n) {
            r = &b->rec[fd->pos++];
            break;
        }
        {
            /* this batch is used up: hand it back */
            const bool last = b->last;
            pthread_mutex_lock(&fd->mu);
            fd->tail = (fd->tail + 1) % TOW_FEED_NB;
            fd->pos = 0;
            --fd->full;
            fd->have = false;
            pthread_cond_broadcast(&fd->cv);
            pthread_mutex_unlock(&fd->mu);
            if (last) break;
        }
    }
    return r;
}

long long tow_feed_offset(const tow_feed_t *fd)
{
    return fd->b[fd->tail].offset;
}

const char *tow_feed_reason(const tow_feed_t *fd, const tow_feed_rec_t *r)
{
    /* the record lies in the batch being read */
    return fd->b[fd->tail].text + r->why;
}

void tow_feed_stop(tow_feed_t *fd)
{
    pthread_mutex_lock(&fd->mu);
    fd->stop = true;
    pthread_cond_broadcast(&fd->cv);
    pthread_mutex_unlock(&fd->mu);
    pthread_join(fd->th, NULL);
    pthread_mutex_destroy(&fd->mu);
    pthread_cond_destroy(&fd->cv);
}
