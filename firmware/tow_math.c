/* tow_math.c - tow_exp (see tow_math.h). */
#include "tow_math.h"

float tow_exp(float x)
{
    float r;
    if (!(x >= -80.0f && x <= 80.0f)) {
        r = expf(x); /* NaN, +-Inf and extreme arguments: libm's answer */
    } else {
        /* x = n ln2 + f ln2 with |f| <= 1/2; ln2 split hi + lo so the
         * reduction is exact to float precision (Cody-Waite) */
        const float t = x * 1.44269504f;
        const int32_t n = (int32_t)(t + ((t >= 0.0f) ? 0.5f : -0.5f));
        const float nf = (float)n;
        const float y = (x - nf * 0.693145752f) - nf * 1.42860677e-6f; /* |y| <= 0.347 */
        /* e^y, Taylor to y^7: truncation 0.347^8 / 8! = 5e-9 */
        float p = 1.0f / 5040.0f;
        union {
            float f;
            uint32_t u;
        } scale;
        p = p * y + 1.0f / 720.0f;
        p = p * y + 1.0f / 120.0f;
        p = p * y + 1.0f / 24.0f;
        p = p * y + 1.0f / 6.0f;
        p = p * y + 0.5f;
        p = p * y + 1.0f;
        p = p * y + 1.0f;
        scale.u = (uint32_t)(n + 127) << 23; /* 2^n, n in [-116, 116]: a normal float */
        r = p * scale.f;
    }
    return r;
}
