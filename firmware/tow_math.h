/* tow_math.h - the elementary functions of the core, from IEEE single
 * +, -, *, /, sqrt and integer bit operations only: no libm.
 *
 * Why: libm implementations round differently (glibc on the host, newlib on
 * the target differ by up to 22 ulp on the self-test's vectors, measured),
 * and those differences move the scan's decisions. These functions run the
 * same sequence of correctly rounded operations everywhere (FLT_EVAL_METHOD
 * 0, no FMA contraction in ISO C mode), so the host build and the
 * Cortex-M4F build agree bit for bit. They also cost less than glibc's in
 * the hot loops, and their stack use is visible to -fstack-usage.
 * Accuracy (measured in tests/test_table.c against double libm): relative
 * error below 2e-7 for each (about 3 ulp); the tables themselves carry 5e-5.
 */
#ifndef TOW_MATH_H
#define TOW_MATH_H

#include "tow_port.h"

/* e^x. NaN -> NaN; x > 88.7 -> +Inf; x < -87.3 -> 0. */
float tow_exp(float x);
/* natural log, x > 0. x == 0 -> -Inf; x < 0 or NaN -> NaN; +Inf -> +Inf. */
float tow_log(float x);
/* ln(1 + u) accurate for small u; u <= -1 as tow_log(1 + u). */
float tow_log1p(float u);
/* arc tangent, radians in (-pi/2, pi/2). NaN -> NaN. */
float tow_atan(float x);
/* inverse hyperbolic sine. NaN -> NaN. */
float tow_asinh(float x);
/* hyperbolic sine. NaN -> NaN; overflow -> +-Inf. */
float tow_sinh(float x);

#endif
