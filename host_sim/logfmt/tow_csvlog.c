/* tow_csvlog.c - see tow_csvlog.h. */
#include "tow_csvlog.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tow_lines.h"
#include "tow_logrd.h"

/* column c's name: t_s, then the inputs' CSV columns (tow_signals.h) */
static const char *colname(int c)
{
    return c == C_T ? "t_s" : tow_inputs[c - C_IN0].csv;
}

/* split on commas into cells (trimmed); returns the count or -1 over max */
static int split(char *s, char **cells, int max)
{
    int n = 0;
    char *p = s;
    for (;;) {
        if (n == max) return -1;
        char *c = strchr(p, ',');
        if (c) *c = '\0';
        while (tow_is_space(*p)) ++p;
        char *e = p + strlen(p);
        while (e > p && tow_is_space(e[-1])) *--e = '\0';
        cells[n++] = p;
        if (!c) break;
        p = c + 1;
    }
    return n;
}

int tow_csvlog_header(const char *line, tow_csv_header_t *h, char *why, size_t whylen)
{
    char buf[1024], *cells[32];
    const size_t len = strlen(line);
    if (len >= sizeof buf) {
        snprintf(why, whylen, "header line too long");
        return -1;
    }
    memcpy(buf, line, len + 1);
    int n = split(buf, cells, 32);
    if (n < 0) {
        snprintf(why, whylen, "more than 32 columns");
        return -1;
    }
    for (int c = 0; c < C_COUNT; ++c) h->index[c] = -1;
    for (int i = 0; i < n; ++i) {
        int c = 0;
        while (c < C_COUNT && strcmp(cells[i], colname(c)) != 0) ++c;
        if (c == C_COUNT) {
            snprintf(why, whylen, "unknown column '%.40s'", cells[i]);
            return -1;
        }
        if (h->index[c] >= 0) {
            snprintf(why, whylen, "column '%s' given twice", colname(c));
            return -1;
        }
        h->index[c] = i;
    }
    for (int c = 0; c < C_COUNT; ++c) {
        if (h->index[c] < 0 && (c == C_T || tow_inputs[c - C_IN0].required)) {
            char need[128] = "t_s";
            size_t k = strlen(need);
            for (int i = 0; i < TOW_IN_COUNT; ++i) {
                if (tow_inputs[i].required) k += (size_t)snprintf(need + k, sizeof need - k, ",%s", tow_inputs[i].csv);
            }
            snprintf(why, whylen, "required column '%s' missing (need %s)", colname(c), need);
            return -1;
        }
    }
    h->ncols = n;
    return 0;
}

int tow_csvlog_row(const char *line, const tow_csv_header_t *h, tow_csv_row_t *r, char *why,
                   size_t whylen)
{
    char buf[1024], *cells[32];
    const size_t len = strlen(line);
    if (len >= sizeof buf) {
        snprintf(why, whylen, "line too long");
        return -1;
    }
    memcpy(buf, line, len + 1);
    int n = split(buf, cells, 32);
    if (n != h->ncols) {
        snprintf(why, whylen, "%d cells, the header has %d", n < 0 ? 33 : n, h->ncols);
        return -1;
    }
    for (int c = 0; c < C_COUNT; ++c) {
        r->v[c] = NAN;
        if (h->index[c] < 0) continue;
        const char *s = cells[h->index[c]];
        if (*s == '\0') {
            if (c == C_T) {
                snprintf(why, whylen, "t_s is empty");
                return -1;
            }
            continue;
        }
        char *end;
        errno = 0;
        double d = strtod(s, &end);
        if (end == s || *end != '\0') {
            snprintf(why, whylen, "%s: '%.30s' is not a number", colname(c), s);
            return -1;
        }
        if (!isfinite(d) || errno == ERANGE) {
            snprintf(why, whylen, "%s: '%.30s' is not finite", colname(c), s);
            return -1;
        }
        if (c != C_T && fabs(d) > 3.0e38) { /* finite as a double, Inf as a float */
            snprintf(why, whylen, "%s: '%.30s' is outside the float range", colname(c), s);
            return -1;
        }
        if (c == C_T) {
            r->t_s = d;
        } else {
            r->v[c] = (float)d;
        }
    }
    return 0;
}

/* ---- the log format (tow_logrd.h) ---- */

/* any text: the CSV reader is the last one asked, and its header check
 * says what is wrong with a text that is no log */
static bool csv_probe(const char *head, size_t n)
{
    return memchr(head, '\0', n) == NULL;
}

static bool csv_next(tow_logrd_t *r, tow_rec_t *rec)
{
    size_t len;
    const char *line = tow_logrd_line(r, rec, &len);
    if (line != NULL && rec->kind != TOW_REC_BAD && len > 0) {
        if (!r->st.csv.have_header) {
            if (tow_csvlog_header(line, &r->st.csv.h, r->why, sizeof r->why) != 0) {
                rec->kind = TOW_REC_BAD;
                rec->fatal = true; /* without a header nothing can be read */
            }
            r->st.csv.have_header = true;
        } else {
            tow_csv_row_t row;
            if (tow_csvlog_row(line, &r->st.csv.h, &row, r->why, sizeof r->why) != 0) {
                rec->kind = TOW_REC_BAD;
            } else {
                int i;
                rec->kind = TOW_REC_ROW;
                rec->t_s = row.t_s;
                rec->t_us = (uint64_t)llround(fmax(row.t_s, 0.0) * 1e6);
                for (i = 0; i < TOW_IN_COUNT; ++i) rec->u.in[i] = row.v[C_IN0 + i];
            }
        }
    }
    return line != NULL;
}

const tow_log_format_t tow_fmt_csv = {"csv", "CSV", "line", csv_probe, csv_next, NULL};
