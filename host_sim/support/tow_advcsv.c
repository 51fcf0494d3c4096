/* tow_advcsv.c - see tow_advcsv.h. */
#include "tow_advcsv.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

void tow_advcsv_write_header(FILE *out)
{
    fputs("t_s"
#define TOW_X_CSV(col, field, kind) "," col
          TOW_CSV_LIST(TOW_X_CSV)
#undef TOW_X_CSV
          "\n",
          out);
}

/* ---- number formatting: printf's "%.7g" and "%.3f", byte for byte, at a
 * fraction of its cost (glibc converts through multi-precision arithmetic;
 * the replay writes 20 numbers per evaluation). The value is scaled by an
 * exact power of ten in double, where a float times 10^k is off by at most
 * 2^-53 relative, so the integer it rounds to is certain unless the
 * fraction lies within 1e-6 of one half: those cases, and magnitudes the
 * exact powers do not reach, go to snprintf. tests/unit/test_logfmt.c compares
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

/* ",COMMAND" and ",0x%06x" without printf (one row per evaluation) */
static int cell_cmd(char *p, tow_cmd_t c)
{
    const char *name = tow_cmd_name(c);
    int n = 0;
    p[n++] = ',';
    while (*name != '\0') p[n++] = *name++;
    return n;
}

static int cell_flags(char *p, uint32_t flags)
{
    static const char hex[] = "0123456789abcdef";
    int n = 0, nd = 6, i;
    p[n++] = ',';
    p[n++] = '0';
    p[n++] = 'x';
    while (nd < 8 && (flags >> (4 * nd)) != 0u) ++nd; /* %06x: six digits or more */
    for (i = nd - 1; i >= 0; --i) p[n++] = hex[(flags >> (4 * i)) & 0xFu];
    return n;
}

static int cell_bool(char *p, bool v)
{
    p[0] = ',';
    p[1] = v ? '1' : '0';
    return 2;
}

/* the cell writer of each TOW_CSV_LIST kind */
#define CSV_CELL_G7 cell
#define CSV_CELL_CMD cell_cmd
#define CSV_CELL_FLAGS cell_flags
#define CSV_CELL_BOOL cell_bool

void tow_advcsv_write_row(FILE *out, double t_s, const tow_advisory_t *a)
{
    char row[640];
    int n = tow_fmt_f3(row, t_s);
#define TOW_X_CSV(col, field, kind) n += CSV_CELL_##kind(row + n, a->field);
    TOW_CSV_LIST(TOW_X_CSV)
#undef TOW_X_CSV
    row[n++] = '\n';
    fwrite(row, 1, (size_t)n, out);
}
