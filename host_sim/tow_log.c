/* tow_log.c - log readers and the advisory CSV writer (see tow_log.h). */
#include "tow_log.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* C-locale classes without the locale lookup of <ctype.h>, as one table:
 * the candump parser looks at every character of millions of lines */
enum { CC_HEX = 0x1F, CC_DIGIT = 0x20, CC_SPACE = 0x40, CC_NUL = 0x80 };
#define HX(c, v) [c] = ((v) + 1)                /* hex digit: its value + 1 in the low bits */
#define HD(c, v) [c] = (((v) + 1) | CC_DIGIT)   /* decimal digit, a hex digit too */
static const uint8_t cclass[256] = {
    [0] = CC_NUL, ['\t'] = CC_SPACE, ['\n'] = CC_SPACE, ['\v'] = CC_SPACE, ['\f'] = CC_SPACE,
    ['\r'] = CC_SPACE, [' '] = CC_SPACE,
    HD('0', 0), HD('1', 1), HD('2', 2), HD('3', 3),
    HD('4', 4), HD('5', 5), HD('6', 6), HD('7', 7),
    HD('8', 8), HD('9', 9),
    HX('a', 10), HX('b', 11), HX('c', 12), HX('d', 13), HX('e', 14), HX('f', 15),
    HX('A', 10), HX('B', 11), HX('C', 12), HX('D', 13), HX('E', 14), HX('F', 15),
};
#undef HX
#undef HD
static bool is_digit(char c)
{
    return (cclass[(unsigned char)c] & CC_DIGIT) != 0u;
}
static bool is_space(char c)
{
    return (cclass[(unsigned char)c] & CC_SPACE) != 0u;
}
static bool is_space_or_nul(char c)
{
    return (cclass[(unsigned char)c] & (CC_SPACE | CC_NUL)) != 0u;
}
/* a hex digit's value + 1; 0 for any other character */
static unsigned hex1(char c)
{
    return cclass[(unsigned char)c] & CC_HEX;
}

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

tow_cd_t tow_log_parse_candump(const char *line, uint64_t *t_us, tow_can_frame_t *f, char *why,
                               size_t whylen)
{
    const char *p = line;
    const char *end;
    if (*p != '(') {
        snprintf(why, whylen, "expected '(' and a time stamp at the start");
        return TOW_CD_BAD;
    }
    ++p;
    if (!is_digit(*p)) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return TOW_CD_BAD;
    }
    unsigned long long sec = 0;
    bool over = false;
    for (end = p; is_digit(*end); ++end) sec = sec * 10u + (unsigned)(*end - '0');
    if (end - p > 19) { /* 19 digits cannot overflow; more may: strtoull's range, again with the check */
        sec = 0;
        for (const char *q = p; q < end; ++q) {
            const unsigned d = (unsigned)(*q - '0');
            if (sec > (~0ULL - d) / 10u) over = true;
            sec = sec * 10u + d;
        }
    }
    if (over || *end != '.' || !is_digit(end[1])) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return TOW_CD_BAD;
    }
    p = end + 1;
    /* exactly six digits: p[0] is one (above); the && stops at the first
     * non-digit, NUL included, so nothing past the string is read */
    if (!(is_digit(p[1]) && is_digit(p[2]) && is_digit(p[3]) && is_digit(p[4]) && is_digit(p[5])) ||
        p[6] != ')' || sec > 4000000000ULL) {
        snprintf(why, whylen, "time stamp needs 6 digits of microseconds and ')'");
        return TOW_CD_BAD;
    }
    {
        const unsigned long long usec =
            (unsigned)(p[0] - '0') * 100000u + (unsigned)(p[1] - '0') * 10000u + (unsigned)(p[2] - '0') * 1000u +
            (unsigned)(p[3] - '0') * 100u + (unsigned)(p[4] - '0') * 10u + (unsigned)(p[5] - '0');
        *t_us = sec * 1000000ULL + usec;
    }
    p += 7;
    if (*p != ' ') {
        snprintf(why, whylen, "expected ' IFACE' after the time stamp");
        return TOW_CD_BAD;
    }
    while (*p == ' ') ++p;
    const char *ifs = p;
    while (!is_space_or_nul(*p)) ++p;
    if (p == ifs || p - ifs > 15) {
        snprintf(why, whylen, "missing or over-long interface name");
        return TOW_CD_BAD;
    }
    while (*p == ' ') ++p;
    const char *fr = p;
    /* the identifier's hex digits up to the first '#'; anything else there
     * takes the slow path below, which finds the first '#' and says why */
    uint32_t id = 0;
    const char *hash = fr;
    while (hex1(*hash) != 0u) id = (id << 4) | (uint32_t)(hex1(*hash++) - 1u);
    int idlen = (int)(hash - fr);
    if (*hash != '#' || (idlen != 3 && idlen != 8)) {
        while (*hash != '\0' && *hash != '#') ++hash;
        if (*hash == '\0') {
            snprintf(why, whylen, "frame has no '#'");
            return TOW_CD_BAD;
        }
        idlen = (int)(hash - fr);
        if (idlen != 3 && idlen != 8) {
            snprintf(why, whylen, "identifier must be 3 (11-bit) or 8 (29-bit) hex digits");
        } else {
            snprintf(why, whylen, "identifier is not hexadecimal");
        }
        return TOW_CD_BAD;
    }
    if (idlen == 3 && id > 0x7FFu) {
        snprintf(why, whylen, "11-bit identifier above 7FF");
        return TOW_CD_BAD;
    }
    p = hash + 1;
    tow_cd_t kind = TOW_CD_FRAME;
    if (idlen == 8) kind = TOW_CD_OTHER; /* 29-bit (or error frame): none of ours */
    if (*p == '#') {                     /* CAN FD: flags nibble then data */
        kind = TOW_CD_OTHER;
        ++p;
        if (hex1(*p) == 0u) {
            snprintf(why, whylen, "CAN FD frame without its flags digit");
            return TOW_CD_BAD;
        }
        ++p;
    } else if (*p == 'R' || *p == 'r') {
        kind = TOW_CD_OTHER;
        ++p;
        if (is_digit(*p)) ++p;
        goto tail;
    }
    {
        int n = 0;
        const int maxn = (kind == TOW_CD_FRAME) ? 8 : 64;
        uint8_t data[64];
        memset(data, 0, 8);
        /* plain pairs first (what candump writes); the loop below takes any
         * rest: dots, errors, FD lengths */
        while (n < 8) {
            const unsigned hi = hex1(p[0]), lo = (hi != 0u) ? hex1(p[1]) : 0u;
            if (lo == 0u) break;
            data[n++] = (uint8_t)((hi - 1u) << 4 | (lo - 1u));
            p += 2;
        }
        while (!is_space_or_nul(*p)) {
            if (*p == '.') {
                ++p;
                continue;
            }
            const unsigned hi = hex1(p[0]), lo = (hi != 0u) ? hex1(p[1]) : 0u;
            if (hi == 0u || lo == 0u) {
                snprintf(why, whylen, "data is not pairs of hex digits");
                return TOW_CD_BAD;
            }
            if (n >= maxn) {
                snprintf(why, whylen, "more than %d data bytes", maxn);
                return TOW_CD_BAD;
            }
            data[n++] = (uint8_t)((hi - 1u) << 4 | (lo - 1u));
            p += 2;
        }
        if (kind == TOW_CD_FRAME) {
            f->id = id;
            f->dlc = (uint8_t)n;
            memcpy(f->data, data, 8); /* the bytes after n are zero */
        }
    }
tail:
    while (*p == ' ' || *p == '\t') ++p;
    /* newer candump may mark direction with a trailing R or T */
    if ((*p == 'R' || *p == 'T') && is_space_or_nul(p[1])) ++p;
    while (is_space(*p)) ++p;
    if (*p != '\0') {
        snprintf(why, whylen, "unexpected text after the frame");
        return TOW_CD_BAD;
    }
    return kind;
}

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
        while (is_space(*p)) ++p;
        char *e = p + strlen(p);
        while (e > p && is_space(e[-1])) *--e = '\0';
        cells[n++] = p;
        if (!c) break;
        p = c + 1;
    }
    return n;
}

int tow_log_csv_header(const char *line, tow_csv_header_t *h, char *why, size_t whylen)
{
    char buf[1024], *cells[32];
    if (strlen(line) >= sizeof buf) {
        snprintf(why, whylen, "header line too long");
        return -1;
    }
    strcpy(buf, line);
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

int tow_log_csv_row(const char *line, const tow_csv_header_t *h, tow_csv_row_t *r, char *why,
                    size_t whylen)
{
    char buf[1024], *cells[32];
    if (strlen(line) >= sizeof buf) {
        snprintf(why, whylen, "line too long");
        return -1;
    }
    strcpy(buf, line);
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

void tow_log_write_candump(FILE *out, uint64_t t_us, const char *iface, const tow_can_frame_t *f)
{
    fprintf(out, "(%010llu.%06llu) %s %03X#", (unsigned long long)(t_us / 1000000u),
            (unsigned long long)(t_us % 1000000u), iface, (unsigned)f->id);
    for (int i = 0; i < f->dlc && i < 8; ++i) fprintf(out, "%02X", f->data[i]);
    fputc('\n', out);
}

void tow_log_write_header(FILE *out)
{
    fputs("t_s,cable_m,tas_mps,rho_kgm3,phi_deg,c_m,sigma,s_min_m,s_max_m,margin,command,flags,"
          "v_min_mps,p_b_s,p_a_s,exact_stable,s_min51_m,s_min_exact_m,s_min_lateral_m,"
          "s_max_lateral_m\n",
          out);
}

/* ---- number formatting: printf's "%.7g" and "%.3f", byte for byte, at a
 * fraction of its cost (glibc converts through multi-precision arithmetic;
 * the replay writes 20 numbers per evaluation). The value is scaled by an
 * exact power of ten in double, where a float times 10^k is off by at most
 * 2^-53 relative, so the integer it rounds to is certain unless the
 * fraction lies within 1e-6 of one half: those cases, and magnitudes the
 * exact powers do not reach, go to snprintf. tests/test_logfmt.c compares
 * both on millions of values. */

static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* round x >= 0 to the nearest integer; false when x is within 1e-6 of a
 * tie, where the exact decimal value decides and only printf knows it */
static bool round_sure(double x, uint64_t *r)
{
    /* x >= 0 and below 1e10 here (both callers): truncation is floor */
    const double f = (double)(uint64_t)x, frac = x - f;
    *r = (uint64_t)f + (frac > 0.5 ? 1u : 0u);
    return !(fabs(frac - 0.5) < 1e-6);
}

static int put_uint(char *p, uint64_t v, int mindigits)
{
    char tmp[24];
    int n = 0, i;
    do {
        tmp[n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    while (n < mindigits) tmp[n++] = '0';
    for (i = 0; i < n; ++i) p[i] = tmp[n - 1 - i];
    return n;
}

int tow_fmt_g7(char *buf, double v)
{
    int n = -1;
    const double a = fabs(v);
    if (v == 0.0 && !signbit(v)) {
        buf[0] = '0';
        n = 1;
    } else if (a >= 1e-15 && a < 1e15) {
        /* decimal exponent X of a, 10^X <= a < 10^(X+1) */
        int X = 0, k;
        uint64_t R = 0;
        double sc;
        while (X < 15 && a >= p10[X + 1]) ++X;
        while (X > -15 && a < ((X >= 0) ? p10[X] : 1.0 / p10[-X])) --X;
        k = 6 - X; /* R = a 10^k in [1e6, 1e7) */
        sc = (k >= 0) ? a * p10[k] : a / p10[-k];
        if (sc < 999999.5) { /* the estimate of X was one too high */
            --X;
            ++k;
            sc = (k >= 0) ? a * p10[k] : a / p10[-k];
        }
        if (k >= -15 && k <= 22 && sc >= 999999.5 && round_sure(sc, &R)) {
            /* the seven digits, two at a time; d is padded with '0' so
             * that fixed-size copies below never read past it */
            static const char pairs[201] = "00010203040506070809101112131415161718192021222324"
                                           "25262728293031323334353637383940414243444546474849"
                                           "50515253545556575859606162636465666768697071727374"
                                           "75767778798081828384858687888990919293949596979899";
            char d[16] = "0000000000000000";
            int nd = 7, i, m = 0;
            uint32_t r32, hi, lo;
            if (R >= 10000000u) { /* rounding carried into a new digit */
                R /= 10u;
                ++X;
            }
            r32 = (uint32_t)R; /* below 10^7 */
            hi = r32 / 10000u;  /* d[0..2] */
            lo = r32 % 10000u;  /* d[3..6] */
            d[0] = (char)('0' + (int)(hi / 100u));
            memcpy(d + 1, pairs + 2u * (hi % 100u), 2);
            memcpy(d + 3, pairs + 2u * (lo / 100u), 2);
            memcpy(d + 5, pairs + 2u * (lo % 100u), 2);
            while (nd > 1 && d[nd - 1] == '0') --nd; /* %g drops trailing zeros */
            if (v < 0.0) buf[m++] = '-';
            if (X < -4 || X >= 7) {
                buf[m++] = d[0];
                if (nd > 1) {
                    buf[m++] = '.';
                    for (i = 1; i < nd; ++i) buf[m++] = d[i];
                }
                buf[m++] = 'e';
                buf[m++] = (X < 0) ? '-' : '+';
                m += put_uint(buf + m, (uint64_t)((X < 0) ? -X : X), 2);
            } else if (X >= 0) {
                /* d[0 .. X] (the stripped zeros are still '0' in d), then
                 * the fraction d[X + 1 .. nd - 1]: fixed copies of eight */
                memcpy(buf + m, d, 8);
                m += X + 1;
                if (nd > X + 1) {
                    buf[m++] = '.';
                    memcpy(buf + m, d + X + 1, 8);
                    m += nd - X - 1;
                }
            } else {
                buf[m++] = '0';
                buf[m++] = '.';
                for (i = 0; i < -X - 1; ++i) buf[m++] = '0';
                memcpy(buf + m, d, 8);
                m += nd;
            }
            n = m;
        }
    }
    if (n < 0) n = snprintf(buf, 32, "%.7g", v);
    return n;
}

int tow_fmt_f3(char *buf, double v)
{
    uint64_t R = 0;
    int n = -1;
    /* below 1e6, v * 1000 is within 1.1e-7 of its exact value */
    if (v >= 0.0 && v < 1e6 && round_sure(v * 1000.0, &R)) {
        int m = put_uint(buf, R / 1000u, 1);
        buf[m++] = '.';
        m += put_uint(buf + m, R % 1000u, 3);
        n = m;
    }
    if (n < 0) n = snprintf(buf, 40, "%.3f", v);
    return n;
}

/* a value, or an empty cell where it does not exist */
static int cell(char *p, float v)
{
    int n = 1;
    p[0] = ',';
    if (!isnan(v)) n += tow_fmt_g7(p + 1, (double)v);
    return n;
}

/* ",COMMAND,0x%06x" without printf (one row per evaluation) */
static int cmd_flags(char *p, tow_cmd_t c, uint32_t flags)
{
    static const char hex[] = "0123456789abcdef";
    const char *name = tow_cmd_name(c);
    int n = 0, nd = 6, i;
    p[n++] = ',';
    while (*name != '\0') p[n++] = *name++;
    p[n++] = ',';
    p[n++] = '0';
    p[n++] = 'x';
    while (nd < 8 && (flags >> (4 * nd)) != 0u) ++nd; /* %06x: six digits or more */
    for (i = nd - 1; i >= 0; --i) p[n++] = hex[(flags >> (4 * i)) & 0xFu];
    return n;
}

void tow_log_write_row(FILE *out, double t_s, const tow_advisory_t *a)
{
    char row[640];
    int n = tow_fmt_f3(row, t_s);
    n += cell(row + n, a->cable_m);
    n += cell(row + n, a->tas_mps);
    n += cell(row + n, a->rho_kgm3);
    n += cell(row + n, a->phi_deg);
    n += cell(row + n, a->c_m);
    n += cell(row + n, a->sigma);
    n += cell(row + n, a->s_min_m);
    n += cell(row + n, a->s_max_m);
    n += cell(row + n, a->margin);
    n += cmd_flags(row + n, a->command, a->flags);
    n += cell(row + n, a->v_min_mps);
    n += cell(row + n, a->p_b_s);
    n += cell(row + n, a->p_a_s);
    row[n++] = ',';
    row[n++] = a->exact_stable ? '1' : '0';
    n += cell(row + n, a->s_min51_m);
    n += cell(row + n, a->s_min_exact_m);
    n += cell(row + n, a->s_min_lateral_m);
    n += cell(row + n, a->s_max_lateral_m);
    row[n++] = '\n';
    fwrite(row, 1, (size_t)n, out);
}
