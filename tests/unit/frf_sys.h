/* frf_sys.h - linear modal systems of known modes driven by towsim's
 * multisine payout (tow_fly_multisine) and, far more strongly, by white
 * forcing of their own modes (the turbulence's part in a flight), with
 * sensor noise: the records tests/unit/test_frf.c and
 * tests/host/frf_accuracy.c identify, and their frequency response in
 * closed form. Header-only: static functions for the one test that
 * includes it. */
#ifndef FRF_SYS_H
#define FRF_SYS_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "tow_fly.h"
#include "tow_rng.h"

#define DT_S 0.02
#define CH 3

typedef struct {
    int n_modes;
    double f_hz[2], zeta[2];
    double b[2];           /* the input's push on each mode */
    double g[CH][2], h[CH][2], d[CH]; /* y_c = sum g x + h x' + d u */
    double ambient;        /* the white forcing's density on each mode */
    double noise[CH];      /* sensor noise sd */
    double rms_mps;        /* the multisine's */
} sys_t;

/* the multisine at every half step (the same in every record) */
#define MAX_N 15000
static inline double ms_at(double rms_mps, size_t half_steps)
{
    static double tab[2 * MAX_N + 2], rms = NAN;
    if (rms != rms_mps) {
        for (size_t k = 0; k < sizeof tab / sizeof tab[0]; ++k) tab[k] = tow_fly_multisine(rms_mps, 0.5 * DT_S * (double)k);
        rms = rms_mps;
    }
    return tab[half_steps];
}

/* n (at most MAX_N) samples of u and y (n x CH) of sys, seed; RK4 over
 * each step, the white forcing held over it */
static inline void simulate(const sys_t *s, uint64_t seed, size_t n, double *u, double *y)
{
    tow_rng_t rng;
    tow_rng_seed(&rng, seed);
    double x[2] = {0, 0}, v[2] = {0, 0};
    for (size_t k = 0; k < n; ++k) {
        u[k] = ms_at(s->rms_mps, 2 * k);
        for (int c = 0; c < CH; ++c) {
            double o = s->d[c] * u[k] + s->noise[c] * tow_rng_normal(&rng);
            for (int j = 0; j < s->n_modes; ++j) o += s->g[c][j] * x[j] + s->h[c][j] * v[j];
            y[k * CH + (size_t)c] = o;
        }
        for (int j = 0; j < s->n_modes; ++j) {
            const double w = 2 * M_PI * s->f_hz[j], z = s->zeta[j];
            const double e = s->ambient * tow_rng_normal(&rng) / sqrt(DT_S);
            double kx[4], kv[4], xx = x[j], vv = v[j];
            const size_t ts[4] = {2 * k, 2 * k + 1, 2 * k + 1, 2 * k + 2};
            for (int q = 0; q < 4; ++q) {
                const double xa = q == 0 ? xx : xx + (q == 3 ? 1.0 : 0.5) * DT_S * kx[q - 1];
                const double va = q == 0 ? vv : vv + (q == 3 ? 1.0 : 0.5) * DT_S * kv[q - 1];
                kx[q] = va;
                kv[q] = s->b[j] * ms_at(s->rms_mps, ts[q]) + e - 2 * z * w * va - w * w * xa;
            }
            x[j] = xx + DT_S / 6 * (kx[0] + 2 * kx[1] + 2 * kx[2] + kx[3]);
            v[j] = vv + DT_S / 6 * (kv[0] + 2 * kv[1] + 2 * kv[2] + kv[3]);
        }
    }
}

/* the system's frequency response of channel c at f_hz (closed form) */
static inline void response(const sys_t *s, int c, double f_hz, double *re, double *im)
{
    const double w = 2 * M_PI * f_hz;
    *re = s->d[c], *im = 0;
    for (int j = 0; j < s->n_modes; ++j) {
        const double wn = 2 * M_PI * s->f_hz[j], z = s->zeta[j];
        /* x = b / (wn^2 - w^2 + 2 i z wn w); y = (g + i w h) x */
        const double ar = wn * wn - w * w, ai = 2 * z * wn * w, dd = ar * ar + ai * ai;
        const double xr = s->b[j] * ar / dd, xi = -s->b[j] * ai / dd;
        *re += s->g[c][j] * xr - w * s->h[c][j] * xi, *im += s->g[c][j] * xi + w * s->h[c][j] * xr;
    }
}

/* full drag's example, 350 m and 70 m/s: pendulum 0.085 Hz / 0.47, bowing 0.198 Hz / 0.42 */
static const sys_t frf_heavy = {2, {0.085, 0.198}, {0.466, 0.420}, {1.0, 1.0},
                            {{0.3, 1.5}, {0.004, -0.01}, {40, 60}}, {{0.2, 0.5}, {0.001, 0.004}, {10, 20}},
                            {-0.2, 0.0, 5.0}, 0.4, {0.05, 0.002, 0.3}, 0.4};
/* the quasi-static wire's: pendulum 0.069 Hz / 0.042, bowing 0.172 Hz / 0.031 */
static const sys_t frf_light = {2, {0.069, 0.172}, {0.042, 0.031}, {0.3, 0.3},
                            {{0.3, 1.5}, {0.004, -0.01}, {40, 60}}, {{0.2, 0.5}, {0.001, 0.004}, {10, 20}},
                            {-0.2, 0.0, 5.0}, 0.06, {0.05, 0.002, 0.3}, 0.4};

#endif
