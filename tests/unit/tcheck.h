/* tcheck.h - cmocka include block and value checks that say what failed. */
#ifndef TCHECK_H
#define TCHECK_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

/* |val - ref| <= tol, else print both with a label and fail the test */
#define CHECK_NEAR(val, ref, tol, ...)                                                       \
    do {                                                                                     \
        double v_ = (double)(val), r_ = (double)(ref), t_ = (double)(tol);                   \
        if (!(fabs(v_ - r_) <= t_)) {                                                        \
            print_error(__VA_ARGS__);                                                        \
            print_error(": got %.10g, want %.10g +- %.3g (off %.3g)\n", v_, r_, t_,          \
                        fabs(v_ - r_));                                                      \
            fail();                                                                          \
        }                                                                                    \
    } while (0)

/* relative: |val - ref| <= rel |ref| */
#define CHECK_REL(val, ref, rel, ...)                                                        \
    CHECK_NEAR(val, ref, (rel) * fabs((double)(ref)), __VA_ARGS__)

/* xorshift64: a test's reproducible random stream (state must not be 0) */
static inline uint32_t tc_xorshift(unsigned long long *state)
{
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    return (uint32_t)*state;
}

#endif
