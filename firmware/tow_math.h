/* tow_math.h - the one elementary function the core's hot loops need, from
 * float +, * and integer bit operations only.
 *
 * Why not expf: glibc's costs ~50 x86-64 instructions a call and the scans
 * make ~200 calls an update; newlib's (the target's) rounds differently,
 * so host and target would not agree bit for bit. tow_exp is the same
 * sequence of IEEE single operations everywhere (no FMA contraction in
 * ISO C mode), so the host build and the Cortex-M4F build agree exactly.
 */
#ifndef TOW_MATH_H
#define TOW_MATH_H

#include "tow_port.h"

/* tow_exp
 * e^x for |x| <= 80, relative error below 2e-7 (measured 1.02e-7, 1.7 ulp,
 * on 4 million points of |x| < 20; tests/test_table.c checks it); the
 * tables themselves carry 5e-5. Outside
 * |x| <= 80, and for NaN, it returns expf(x) (Inf, 0, NaN as libm does).
 * O(1): 1 multiply for the range reduction, degree-7 polynomial, 1 scale. */
float tow_exp(float x);

#endif
