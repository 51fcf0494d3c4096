/* tow_math.h - the elementary functions of the core, from IEEE single
 * +, -, *, /, sqrt and integer bit operations only: no libm.
 *
 * Why: libm implementations round differently (glibc on the host and
 * newlib on the target disagree on the self-test's vectors), and those
 * differences move the scan's decisions. These functions run the
 * same sequence of correctly rounded operations everywhere (FLT_EVAL_METHOD
 * 0, no FMA contraction in ISO C mode), so the host build and the
 * Cortex-M4F build agree bit for bit. They also cost less than glibc's in
 * the hot loops, and their stack use is visible to -fstack-usage.
 * Accuracy (measured in tests/unit/test_table.c against double libm): relative
 * error below 2e-7 for each (about 3 ulp); the tables themselves carry 5e-5.
 */
#ifndef TOW_MATH_H
#define TOW_MATH_H

#include "tow_port.h"

/* e^x. NaN -> NaN; x > 88.7 -> +Inf; x < -87.3 -> 0. */
float tow_exp(float x);
/* natural log in place on 4 * groups lanes v[], without branches (packed
 * on the host): tow_ln(x) bit for bit for a normal positive x; NaN for
 * anything else (zero, negative, subnormal, Inf, NaN). */
void tow_ln_lanes(float *v, int32_t groups);

/* ln 2 split: hi has 16 significant bits, so n * hi is exact */
#define TOW_LN2_HI 0.693145752f
#define TOW_LN2_LO 1.42860677e-6f

/* The core of tow_exp for x in [-87.3, 88.3] (no checks): x = n ln2 + y,
 * |y| <= ln2 / 2 (Cody-Waite, n rounded by the 1.5 * 2^23 addition), e^y
 * by Taylor to y^7 (truncation 0.347^8 / 8! = 5e-9), 2^n for n in
 * [-126, 127] straight into the exponent field. Inline so that lane loops
 * vectorise. */
static inline float tow_exp_core(float x)
{
    tow_f32_bits_t s;
    const float nf = (x * 1.44269504f + 12582912.0f) - 12582912.0f;
    const int32_t n = (int32_t)nf;
    const float y = (x - nf * TOW_LN2_HI) - nf * TOW_LN2_LO;
    float p = 1.0f / 5040.0f;
    p = p * y + 1.0f / 720.0f;
    p = p * y + 1.0f / 120.0f;
    p = p * y + 1.0f / 24.0f;
    p = p * y + 1.0f / 6.0f;
    p = p * y + 0.5f;
    p = p * y + 1.0f;
    p = p * y + 1.0f;
    s.u = (uint32_t)(n + 127) << 23;
    return p * s.f;
}

/* e^x in place on 4 * groups lanes v[], without branches: the host
 * compiler packs each group of four into SIMD. For x in [-87.3, 88.3]
 * the result is tow_exp(x) bit for bit; anything else (NaN, Inf, a finite
 * x outside) gives NaN, which every caller treats as a failed check (they
 * pass interpolated table logarithms, which tests/unit/test_table.c checks lie
 * within +-40). groups <= 0 does nothing. Inline: the scan's loops save
 * the call. */
static inline void tow_exp_lanes(float *v, int32_t groups)
{
    int32_t i, k;
    float *vi = v;
    for (i = 0; i < groups; ++i, vi += 4) {
        for (k = 0; k < 4; ++k) {
            const float x = vi[k];
            const bool in = (x >= -87.3f) & (x <= 88.3f); /* NaN is not */
            const float r = tow_exp_core(in ? x : 0.0f);    /* the core only sees its range */
            vi[k] = in ? r : NAN;
        }
    }
}

/* natural log, x > 0. x == 0 -> -Inf; x < 0 or NaN -> NaN; +Inf -> +Inf. */
float tow_ln(float x);
/* ln(1 + u) accurate for small u; u <= -1 as tow_ln(1 + u). */
float tow_log1p(float u);
/* arc tangent, radians in (-pi/2, pi/2). NaN -> NaN. */
float tow_atan(float x);
/* inverse hyperbolic sine. NaN -> NaN. */
float tow_asinh(float x);
/* hyperbolic sine. NaN -> NaN; overflow -> +-Inf. */
float tow_sinh(float x);

#endif
