/* tow_port.h - the one header of the firmware core that includes system
 * headers. Everything in firmware/ includes this instead of <...> headers,
 * so a port to another toolchain touches one file.
 *
 * The core is C99, freestanding-friendly: no heap, no stdio, no OS, no
 * recursion, float arithmetic (Cortex-M4F single-precision FPU). It calls
 * no library at all: sqrtf and fabsf compile to instructions, and the rest
 * of the elementary functions are its own (tow_math.c).
 */
#ifndef TOW_PORT_H
#define TOW_PORT_H

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Keeps a rarely taken helper out of its caller's frame, so the stack
 * depth is the caller plus the deepest helper, not the sum of all of them
 * (the stack budget is 1 KiB). Only a hint: other compilers ignore it. */
#if defined(__GNUC__)
#define TOW_NOINLINE __attribute__((noinline))
#else
#define TOW_NOINLINE
#endif

/* TOW_CHECKRETURN on a function whose status the caller must read: the
 * compiler warns (an error under -Werror) when a call drops it. GCC warns
 * even through a (void) cast, so it marks only the calls that have no
 * reason to be ignored: configuration, initialisation, lookups. */
#if defined(__GNUC__)
#define TOW_CHECKRETURN __attribute__((warn_unused_result))
#else
#define TOW_CHECKRETURN
#endif

/* TOW_ASSERT(cond): an internal invariant of the core (never bad input:
 * that gets a status or a flag). Override it by defining TOW_ASSERT
 * before this header (e.g. -D'TOW_ASSERT(c)=...'). Otherwise, with
 * TOW_ASSERT_HOOK defined, a failed invariant calls the platform's
 * tow_assert_failed(file, line), which must not return (the host programs
 * print and abort; the target self-test reports over semihosting and
 * exits 1); without it the check compiles to nothing. O(1) each. */
#ifndef TOW_ASSERT
#ifdef TOW_ASSERT_HOOK
void tow_assert_failed(const char *file, int line);
#define TOW_ASSERT(c) ((c) ? (void)0 : tow_assert_failed(__FILE__, __LINE__))
#else
#define TOW_ASSERT(c) ((void)sizeof(c)) /* not evaluated; its variables count as used */
#endif
#endif

/* a float and its bits through a union: defined in C99 (6.5.2.3, note 82),
 * unlike a pointer cast; the codec and the elementary functions share it */
typedef union {
    float f;
    uint32_t u;
} tow_f32_bits_t;

#define TOW_PI_F 3.14159265358979f
#define TOW_G_MPS2 9.80665f     /* standard gravity */
#define TOW_R_AIR 287.053f      /* J/(kg K), rho = p / (R T) */
#define TOW_RHO_ISA 1.225f      /* kg/m^3, ISA sea level */

/* Status codes shared by every module; 0 is success, errors negative. */
typedef enum {
    TOW_OK = 0,
    TOW_ERR_ARG = -1,        /* NULL pointer or argument not finite */
    TOW_ERR_RANGE = -2,      /* finite but outside the valid range */
    TOW_ERR_SIGMA_LOW = -3,  /* sigma below the table envelope */
    TOW_ERR_SIGMA_HIGH = -4, /* sigma above the table envelope */
    TOW_ERR_PHI = -5,        /* phi outside the table envelope */
    TOW_ERR_CONFIG = -6      /* configuration invalid (see tow_config.h) */
} tow_status_t;

/* true when x is neither NaN nor infinite (no reliance on isfinite, which
 * -ffast-math style flags may fold away): |x| <= FLT_MAX fails for both,
 * one compare without a branch. */
static inline bool tow_finite(float x)
{
    return fabsf(x) <= FLT_MAX;
}

#endif
