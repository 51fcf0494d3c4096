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
