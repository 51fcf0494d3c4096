/* tow_lines.c - see tow_lines.h. */
#include "tow_lines.h"

#include <string.h>

/* the character classes of tow_lines.h */
#define HX(c, v) [c] = ((v) + 1)                /* hex digit: its value + 1 in the low bits */
#define HD(c, v) [c] = (((v) + 1) | TOW_CC_DIGIT)   /* decimal digit, a hex digit too */
const uint8_t tow_cclass[256] = {
    [0] = TOW_CC_NUL,          ['\t'] = TOW_CC_SPACE, ['\n'] = TOW_CC_SPACE, ['\v'] = TOW_CC_SPACE,
    ['\f'] = TOW_CC_SPACE,     ['\r'] = TOW_CC_SPACE, [' '] = TOW_CC_SPACE,
    HD('0', 0), HD('1', 1), HD('2', 2), HD('3', 3),
    HD('4', 4), HD('5', 5), HD('6', 6), HD('7', 7),
    HD('8', 8), HD('9', 9),
    HX('a', 10), HX('b', 11), HX('c', 12), HX('d', 13), HX('e', 14), HX('f', 15),
    HX('A', 10), HX('B', 11), HX('C', 12), HX('D', 13), HX('E', 14), HX('F', 15),
};
#undef HX
#undef HD

void tow_lines_init(tow_lines_t *r, FILE *f)
{
    r->f = f;
    r->beg = r->end = 0;
    r->offset = 0;
    r->eof = false;
}

/* the line of n characters at the read position, consuming n + nl bytes
 * (nl: its '\n'); empty when it is, or ends, an over-long line */
static char *take_line(tow_lines_t *r, size_t n, size_t nl, bool skipping, size_t *len,
                       bool *too_long)
{
    char *start = r->buf + r->beg;
    r->offset += (long long)(n + nl);
    r->beg += n + nl;
    if (skipping || n > TOW_LINE_MAX) {
        *too_long = true;
        n = 0;
    }
    while (n > 0 && start[n - 1] == '\r') --n;
    start[n] = '\0'; /* room even for a last line: fread leaves one byte free */
    *len = n;
    return start;
}

char *tow_lines_next(tow_lines_t *r, size_t *len, bool *too_long)
{
    char *line = NULL;
    bool skipping = false, at_end = false;
    *too_long = false;
    while (line == NULL && !at_end) {
        char *nl = (r->end > r->beg) ? memchr(r->buf + r->beg, '\n', r->end - r->beg) : NULL;
        if (nl != NULL) {
            line = take_line(r, (size_t)(nl - (r->buf + r->beg)), 1u, skipping, len, too_long);
        } else if (r->eof) {
            /* a last line without '\n', or the end of an over-long one */
            if (r->end > r->beg || skipping) {
                line = take_line(r, r->end - r->beg, 0u, skipping, len, too_long);
            }
            at_end = true;
        } else {
            size_t got;
            if (r->end - r->beg > TOW_LINE_MAX) { /* no '\n' in sight: over long */
                skipping = true;
                r->offset += (long long)(r->end - r->beg);
                r->beg = r->end;
            }
            memmove(r->buf, r->buf + r->beg, r->end - r->beg);
            r->end -= r->beg;
            r->beg = 0;
            got = fread(r->buf + r->end, 1, sizeof r->buf - 1 - r->end, r->f);
            r->end += got;
            if (got == 0) r->eof = true;
        }
    }
    return line;
}

const char *tow_lines_peek(tow_lines_t *r, size_t n, size_t *got)
{
    if (n > sizeof r->buf - 1) n = sizeof r->buf - 1;
    if (r->end - r->beg < n && !r->eof) {
        memmove(r->buf, r->buf + r->beg, r->end - r->beg);
        r->end -= r->beg;
        r->beg = 0;
        while (r->end < n && !r->eof) {
            const size_t k = fread(r->buf + r->end, 1, sizeof r->buf - 1 - r->end, r->f);
            r->end += k;
            if (k == 0) r->eof = true;
        }
    }
    *got = (r->end - r->beg < n) ? r->end - r->beg : n;
    return r->buf + r->beg;
}

const uint8_t *tow_lines_take(tow_lines_t *r, size_t n, size_t *got)
{
    const uint8_t *p = (const uint8_t *)tow_lines_peek(r, n, got);
    r->beg += *got;
    r->offset += (long long)*got;
    return p;
}

unsigned long long tow_lines_skip(tow_lines_t *r, unsigned long long n)
{
    unsigned long long done = 0;
    size_t got = 1;
    while (done < n && got > 0) {
        const unsigned long long left = n - done;
        (void)tow_lines_take(r, left < TOW_LINES_TAKE_MAX ? (size_t)left : TOW_LINES_TAKE_MAX, &got);
        done += got;
    }
    return done;
}

int tow_split(char *line, char **tok, int max)
{
    int n = 0;
    char *p = line;
    for (;;) {
        while (*p == ' ' || *p == '\t') ++p;
        if (*p == '\0') return n;
        if (n == max) return max + 1;
        tok[n++] = p;
        while (*p != '\0' && *p != ' ' && *p != '\t') ++p;
        if (*p == '\0') return n;
        *p++ = '\0';
    }
}

bool tow_parse_fixed(const char *s, int frac, uint64_t *out)
{
    const uint64_t lim = 1ull << 62;
    uint64_t v = 0;
    int k = 0;
    bool any = false;
    for (; tow_is_digit(*s); ++s, any = true) {
        v = v * 10u + (unsigned)(*s - '0');
        if (v > lim) return false;
    }
    if (*s == '.') {
        ++s;
        for (; tow_is_digit(*s); ++s, any = true) {
            if (k < frac) {
                v = v * 10u + (unsigned)(*s - '0');
                if (v > lim) return false;
            } else if (k == frac && *s >= '5') {
                v += 1u; /* half up, on the first digit beyond */
            }
            ++k;
        }
    }
    if (!any || *s != '\0') return false;
    for (; k < frac; ++k) {
        v *= 10u;
        if (v > lim) return false;
    }
    *out = v;
    return true;
}

bool tow_parse_uint(const char *s, int base, uint32_t max, uint32_t *out)
{
    uint64_t v = 0;
    if (*s == '\0') return false;
    for (; *s != '\0'; ++s) {
        const unsigned d = base == 16 ? tow_hex1(*s) : (tow_is_digit(*s) ? (unsigned)(*s - '0') + 1u : 0u);
        if (d == 0u) return false;
        v = v * (unsigned)base + (d - 1u);
        if (v > max) return false;
    }
    *out = (uint32_t)v;
    return true;
}
