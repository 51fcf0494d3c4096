/* tow_sig.c - resampling, detrending, low-pass and decimation (tow_sig.h). */
#include "tow_sig.h"

#include <math.h>
#include <stdlib.h>

size_t tow_sig_resample(const double *t_s, const double *v, size_t n, double t0_s, double dt_s,
                        double gap_s, double *out, size_t m)
{
    size_t k = 0, nan = 0;
    for (size_t j = 0; j < m; ++j) {
        const double t = t0_s + (double)j * dt_s;
        while (k + 1 < n && t_s[k + 1] <= t) ++k;
        if (n < 2 || t < t_s[0] || k + 1 >= n || t > t_s[n - 1]) {
            out[j] = (n >= 1 && t == t_s[n - 1]) ? v[n - 1] : NAN;
        } else {
            const double a = t_s[k], b = t_s[k + 1];
            out[j] = t == a ? v[k] : b - a > gap_s ? NAN : v[k] + (v[k + 1] - v[k]) * (t - a) / (b - a);
        }
        nan += isnan(out[j]) != 0;
    }
    return nan;
}

void tow_sig_detrend(double *x, size_t n, size_t stride)
{
    if (n < 2) return;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t k = 0; k < n; ++k) {
        const double t = (double)k, y = x[k * stride];
        sx += t, sy += y, sxx += t * t, sxy += t * y;
    }
    const double d = (double)n * sxx - sx * sx, b = ((double)n * sxy - sx * sy) / d, a = (sy - b * sx) / (double)n;
    for (size_t k = 0; k < n; ++k) x[k * stride] -= a + b * (double)k;
}

/* one pass of one biquad, direct form II transposed, started at rest from
 * the first sample's steady state (no start-up transient from a step) */
static void biquad(double *x, size_t n, size_t stride, const double b[3], const double a[3], int backwards)
{
    const double x0 = x[backwards ? (n - 1) * stride : 0];
    const double y0 = x0 * (b[0] + b[1] + b[2]) / (1 + a[1] + a[2]);
    double s2 = b[2] * x0 - a[2] * y0, s1 = b[1] * x0 - a[1] * y0 + s2;
    for (size_t i = 0; i < n; ++i) {
        const size_t k = backwards ? n - 1 - i : i;
        const double in = x[k * stride], y = b[0] * in + s1;
        s1 = b[1] * in - a[1] * y + s2;
        s2 = b[2] * in - a[2] * y;
        x[k * stride] = y;
    }
}

int tow_sig_lowpass(double *x, size_t n, size_t stride, double dt_s, double fc_hz)
{
    if (!(fc_hz > 0 && fc_hz < 0.5 / dt_s) || n < 2) return -1;
    static const double q[2] = {0.54119610014619698, 1.3065629648763766}; /* 4th-order Butterworth's poles */
    const double K = tan(M_PI * fc_hz * dt_s);
    for (int pass = 0; pass < 2; ++pass) {
        for (int s = 0; s < 2; ++s) {
            const double norm = 1.0 / (1.0 + K / q[s] + K * K);
            const double b[3] = {K * K * norm, 2 * K * K * norm, K * K * norm};
            const double a[3] = {1.0, 2.0 * (K * K - 1.0) * norm, (1.0 - K / q[s] + K * K) * norm};
            biquad(x, n, stride, b, a, pass);
        }
    }
    return 0;
}

size_t tow_sig_decimate(double *x, size_t n, int ch, double dt_s, int factor)
{
    if (factor < 1 || ch < 1 || n < 2) return 0;
    if (factor == 1) return n;
    const double fc = 0.8 * 0.5 / (dt_s * factor);
    for (int c = 0; c < ch; ++c)
        if (tow_sig_lowpass(x + c, n, (size_t)ch, dt_s, fc) != 0) return 0;
    const size_t m = n / (size_t)factor;
    for (size_t j = 0; j < m; ++j)
        for (int c = 0; c < ch; ++c) x[j * (size_t)ch + (size_t)c] = x[j * (size_t)factor * (size_t)ch + (size_t)c];
    return m;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void tow_sig_sort(double *v, size_t n)
{
    if (n > 1) qsort(v, n, sizeof(double), cmp_double);
}

double tow_sig_median(double *v, size_t n)
{
    tow_sig_sort(v, n);
    return n ? (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2])) : NAN;
}

