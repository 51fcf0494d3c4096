/* tow_math.c - elementary functions from exact IEEE operations (see tow_math.h). */
#include "tow_math.h"

float tow_exp(float x)
{
    float r;
    if (x != x) {
        r = x;
    } else if (x > 88.7f) {
        r = INFINITY;
    } else if (x < -87.3f) {
        r = 0.0f;
    } else if (x > 88.3f) {
        r = tow_exp_core(0.5f * x); /* 2^n would not fit one exponent field */
        r = r * r;
    } else {
        r = tow_exp_core(x);
    }
    return r;
}

/* ln(1 + f) for f in [sqrt(1/2) - 1, sqrt(2) - 1]: with s = f / (2 + f),
 * ln(1 + f) = 2 atanh(s) = 2 (s + s^3/3 + ... + s^11/11), |s| <= 0.1716:
 * next term 2 s^13 / 13 = 1.7e-11 */
static inline float log1p_core(float f)
{
    const float s = f / (2.0f + f);
    const float z = s * s;
    float p = 1.0f / 11.0f;
    p = p * z + 1.0f / 9.0f;
    p = p * z + 1.0f / 7.0f;
    p = p * z + 1.0f / 5.0f;
    p = p * z + 1.0f / 3.0f;
    p = p * z + 1.0f;
    return 2.0f * s * p;
}

/* ln x for a normal positive x, times 2^-k as ef's offset scale = -k:
 * mantissa in [sqrt(1/2), sqrt(2)), ln = e ln2 + ln(1 + f). Without
 * branches, shared by tow_ln and its lanes. */
static inline float log_normal(float x, float scale)
{
    tow_f32_bits_t b;
    int32_t e;
    float m, ef;
    b.f = x;
    e = (int32_t)(b.u >> 23) - 127;
    b.u = (b.u & 0x007FFFFFu) | 0x3F800000u; /* mantissa in [1, 2) */
    m = (b.f > 1.41421356f) ? 0.5f * b.f : b.f;
    e = (b.f > 1.41421356f) ? e + 1 : e;
    ef = (float)e + scale;
    return (ef * TOW_LN2_LO + log1p_core(m - 1.0f)) + ef * TOW_LN2_HI;
}

void tow_ln_lanes(float *v, int32_t groups)
{
    int32_t i, k;
    float *vi = v;
    for (i = 0; i < groups; ++i, vi += 4) {
        for (k = 0; k < 4; ++k) {
            const float x = vi[k];
            const bool ok = (x >= FLT_MIN) & tow_finite(x); /* NaN fails */
            const float r = log_normal(ok ? x : 1.0f, 0.0f);
            vi[k] = ok ? r : NAN;
        }
    }
}

float tow_ln(float x)
{
    float r;
    if (x != x || x < 0.0f) {
        r = NAN;
    } else if (x == 0.0f) {
        r = -INFINITY;
    } else if (x == INFINITY) {
        r = INFINITY;
    } else if (x < FLT_MIN) {
        r = log_normal(x * 16777216.0f, -24.0f); /* subnormal: make it normal first */
    } else {
        r = log_normal(x, 0.0f);
    }
    return r;
}

float tow_log1p(float u)
{
    float r;
    if (u > -0.29289322f && u < 0.41421356f) {
        r = log1p_core(u); /* 1 + u in [sqrt(1/2), sqrt(2)]: u itself is exact */
    } else {
        r = tow_ln(1.0f + u);
    }
    return r;
}

float tow_atan(float x)
{
    float r;
    if (x != x) {
        r = x;
    } else {
        const float ax = fabsf(x);
        float y, base, z, p;
        /* reduce to |y| <= tan(pi/8) (Cephes): above tan(3 pi/8) use
         * pi/2 - atan(1/x), above tan(pi/8) use pi/4 + atan((x-1)/(x+1)) */
        if (ax > 2.41421356f) {
            y = -1.0f / ax;
            base = 1.57079633f;
        } else if (ax > 0.41421356f) {
            y = (ax - 1.0f) / (ax + 1.0f);
            base = 0.78539816f;
        } else {
            y = ax;
            base = 0.0f;
        }
        z = y * y;
        /* minimax polynomial of Cephes atanf for |y| <= tan(pi/8) */
        p = 8.05374449538e-2f;
        p = p * z - 1.38776856032e-1f;
        p = p * z + 1.99777106478e-1f;
        p = p * z - 3.33329491539e-1f;
        r = base + (p * z * y + y);
        if (x < 0.0f) r = -r;
    }
    return r;
}

float tow_asinh(float x)
{
    float r;
    if (x != x) {
        r = x;
    } else {
        const float ax = fabsf(x);
        if (ax > 1.0e18f) {
            r = tow_ln(ax) + 0.693147181f; /* x^2 would overflow: asinh = ln 2x */
        } else {
            /* asinh x = ln(1 + x + x^2 / (1 + sqrt(1 + x^2))): no cancellation for small x */
            const float x2 = ax * ax;
            r = tow_log1p(ax + x2 / (1.0f + sqrtf(1.0f + x2)));
        }
        if (x < 0.0f) r = -r;
    }
    return r;
}

float tow_sinh(float x)
{
    float r;
    if (x != x) {
        r = x;
    } else {
        const float ax = fabsf(x);
        if (ax < 0.5f) {
            /* series: the exponentials' difference would cancel; x^11/11! = 1.2e-11 at 0.5 */
            const float z = ax * ax;
            float p = 1.0f / 362880.0f;
            p = p * z + 1.0f / 5040.0f;
            p = p * z + 1.0f / 120.0f;
            p = p * z + 1.0f / 6.0f;
            r = ax + ax * z * p;
        } else {
            const float e = tow_exp(ax);
            r = 0.5f * (e - 1.0f / e);
        }
        if (x < 0.0f) r = -r;
    }
    return r;
}
