/* tow_logrd.c - the registry of log formats and what they share (see
 * tow_logrd.h). A new format: its file, and one line in `formats`. */
#include "tow_logrd.h"

#include <errno.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* probed in this order: the first that recognises the log's start reads it */
static const tow_log_format_t *const formats[] = {
    &tow_fmt_blf,     /* "LOGG" */
    &tow_fmt_sqlite,  /* "SQLite format 3" */
    &tow_fmt_candump, /* '(' */
    &tow_fmt_asc,     /* "date" or "base" */
    &tow_fmt_trc,     /* ';' */
    &tow_fmt_csv,     /* last: it takes any text the others did not */
};
#define NFORMATS (sizeof formats / sizeof formats[0])

#define PROBE_BYTES 4096

int tow_logrd_open(tow_logrd_t *r, FILE *f, const char *path, const char *name, char *why, size_t whylen)
{
    size_t i, n;
    const char *head;
    r->f = r->raw = f;
    r->path = path;
    r->fmt = NULL;
    r->lineno = 0;
    r->skipped = 0;
    r->ended = false;
    r->why[0] = '\0';
    r->z.kind = TOW_Z_NONE;
    r->z.inited = false;
    memset(&r->st, 0, sizeof r->st); /* half a MiB, once a log */
    tow_lines_init(&r->lines, f);
    /* compressed: the bytes read so far go to the decompressor first */
    head = tow_lines_peek(&r->lines, PROBE_BYTES, &n);
    const tow_zkind_t zk = tow_zlog_kind(head, n);
    if (zk != TOW_Z_NONE) {
        FILE *zf = tow_zlog_open(&r->z, zk, f, head, r->lines.end - r->lines.beg, why, whylen);
        if (zf == NULL) return -1;
        r->f = zf;
        tow_lines_init(&r->lines, zf);
        head = tow_lines_peek(&r->lines, PROBE_BYTES, &n);
    }
    if (name != NULL) {
        for (i = 0; i < NFORMATS && r->fmt == NULL; ++i) {
            if (strcmp(formats[i]->name, name) == 0) r->fmt = formats[i];
        }
        if (r->fmt == NULL) snprintf(why, whylen, "unknown log format '%s' (known: %s)", name, tow_logrd_names());
    } else if (ferror(r->f)) {
        snprintf(why, whylen, "%s", tow_logrd_read_error(r));
    } else {
        for (i = 0; i < NFORMATS && r->fmt == NULL; ++i) {
            if (formats[i]->probe(head, n)) r->fmt = formats[i];
        }
        if (r->fmt == NULL) snprintf(why, whylen, "not a log format towreplay reads (known: %s)", tow_logrd_names());
    }
    if (r->fmt == NULL) tow_logrd_close(r);
    return r->fmt != NULL ? 0 : -1;
}

void tow_logrd_close(tow_logrd_t *r)
{
    if (r->fmt != NULL && r->fmt->close != NULL) r->fmt->close(r);
    if (r->f != r->raw) {
        fclose(r->f);
        r->f = r->raw;
    }
    tow_zlog_close(&r->z);
    r->fmt = NULL;
}

const char *tow_logrd_read_error(const tow_logrd_t *r)
{
    static char buf[64];
    if (r->z.failed) return r->z.why;
    snprintf(buf, sizeof buf, "read error: %s", strerror(errno != 0 ? errno : EIO));
    return buf;
}

const char *tow_logrd_label(const tow_logrd_t *r, char *buf, size_t len)
{
    if (r->z.kind == TOW_Z_NONE) {
        snprintf(buf, len, "%s", r->fmt->label);
    } else {
        snprintf(buf, len, "%s (%s)", r->fmt->label, tow_zlog_name(r->z.kind));
    }
    return buf;
}

long long tow_logrd_offset(const tow_logrd_t *r)
{
    return r->z.kind != TOW_Z_NONE ? r->z.in_bytes : r->lines.offset;
}

const char *tow_logrd_names(void)
{
    static char names[256];
    size_t i, k = 0;
    names[0] = '\0';
    for (i = 0; i < NFORMATS; ++i) {
        k += (size_t)snprintf(names + k, sizeof names - k, "%s%s", i ? ", " : "", formats[i]->name);
    }
    return names;
}

void tow_rec_frame(tow_rec_t *rec, uint32_t id, uint8_t dlc, const uint8_t *data)
{
    rec->kind = TOW_REC_FRAME;
    rec->frame.id = id;
    rec->frame.dlc = dlc;
    memset(rec->frame.data, 0, sizeof rec->frame.data);
    if (dlc > 0u) memcpy(rec->frame.data, data, dlc);
    (void)tow_rx_decode(&rec->frame, &rec->u.dec);
}

char *tow_logrd_line(tow_logrd_t *r, tow_rec_t *rec, size_t *len)
{
    bool too_long;
    char *line = tow_lines_next(&r->lines, len, &too_long);
    rec->kind = TOW_REC_NONE;
    rec->fatal = false;
    if (line != NULL) {
        rec->pos = ++r->lineno;
        if (too_long) {
            rec->kind = TOW_REC_BAD;
            snprintf(r->why, sizeof r->why, "line longer than %d characters", TOW_LINE_MAX);
        }
    }
    return line;
}
