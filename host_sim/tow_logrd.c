/* tow_logrd.c - the registry of log formats and what they share (see
 * tow_logrd.h). A new format: its file, and one line in `formats`. */
#include "tow_logrd.h"

#include <stdio.h>
#include <string.h>

/* probed in this order: the first that recognises the log's start reads it */
static const tow_log_format_t *const formats[] = {
    &tow_fmt_candump,
    &tow_fmt_csv, /* last: it takes any text the others did not */
};
#define NFORMATS (sizeof formats / sizeof formats[0])

#define PROBE_BYTES 4096

int tow_logrd_open(tow_logrd_t *r, FILE *f, const char *name, char *why, size_t whylen)
{
    size_t i, n;
    const char *head;
    r->f = f;
    r->fmt = NULL;
    r->lineno = 0;
    r->why[0] = '\0';
    memset(&r->st, 0, sizeof r->st);
    tow_lines_init(&r->lines, f);
    if (name != NULL) {
        for (i = 0; i < NFORMATS && r->fmt == NULL; ++i) {
            if (strcmp(formats[i]->name, name) == 0) r->fmt = formats[i];
        }
        if (r->fmt == NULL) snprintf(why, whylen, "unknown log format '%s' (known: %s)", name, tow_logrd_names());
    } else {
        head = tow_lines_peek(&r->lines, PROBE_BYTES, &n);
        for (i = 0; i < NFORMATS && r->fmt == NULL; ++i) {
            if (formats[i]->probe(head, n)) r->fmt = formats[i];
        }
        if (r->fmt == NULL) snprintf(why, whylen, "not a log format towreplay reads (known: %s)", tow_logrd_names());
    }
    return r->fmt != NULL ? 0 : -1;
}

long long tow_logrd_offset(const tow_logrd_t *r)
{
    return r->lines.offset;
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
