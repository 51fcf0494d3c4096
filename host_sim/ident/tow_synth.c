/* tow_synth.c - synthetic modal records (tow_synth.h). */
#include "tow_synth.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tow_rng.h"

#define NS_MAX 4          /* states per mode: Dryden's two and the mode's two */
#define FINE 4            /* the simulation runs FINE steps per sample */

/* ---- dense helpers (row-major, size d <= 2 NS_MAX) ---- */
static void mat_mul(int d, const double *a, const double *b, double *c)
{
    for (int i = 0; i < d; ++i)
        for (int j = 0; j < d; ++j) {
            double s = 0;
            for (int k = 0; k < d; ++k) s += a[i * d + k] * b[k * d + j];
            c[i * d + j] = s;
        }
}

/* e^M by scaling and squaring with a 20-term Taylor series (M small after
 * scaling: |M| / 2^s <= 0.25, the truncation below 1e-30) */
static void expm(int d, const double *m, double *e)
{
    double norm = 0, a[64] = {0}, t[64] = {0}, p[64] = {0};
    for (int i = 0; i < d; ++i) {
        double r = 0;
        for (int j = 0; j < d; ++j) r += fabs(m[i * d + j]);
        if (r > norm) norm = r;
    }
    int sq = 0;
    while (norm > 0.25) norm *= 0.5, ++sq;
    const double sc = ldexp(1.0, -sq);
    for (int k = 0; k < d * d; ++k) a[k] = m[k] * sc, e[k] = 0, t[k] = 0;
    for (int i = 0; i < d; ++i) e[i * d + i] = 1, t[i * d + i] = 1;
    for (int n = 1; n <= 20; ++n) {
        mat_mul(d, t, a, p);
        for (int k = 0; k < d * d; ++k) t[k] = p[k] / n, e[k] += t[k];
    }
    for (int s = 0; s < sq; ++s) {
        mat_mul(d, e, e, p);
        memcpy(e, p, sizeof(double) * (size_t)(d * d));
    }
}

/* the mode's continuous model: states [g1 g2] x v (Dryden) or x v (white),
 * forced by unit white noise on the last filter state */
static int mode_model(const tow_synth_t *s, int md, double *A, double *G)
{
    const double w = 2 * M_PI * s->f_hz[md], z = s->zeta[md], tau = s->dryden_tau_s;
    const int ns = tau > 0 ? 4 : 2;
    memset(A, 0, sizeof(double) * 16);
    memset(G, 0, sizeof(double) * 4);
    const int x = ns - 2;
    A[x * ns + x + 1] = 1;
    A[(x + 1) * ns + x] = -w * w;
    A[(x + 1) * ns + x + 1] = -2 * z * w;
    if (tau > 0) {
        const double K = sqrt(tau / M_PI) / (tau * tau);
        A[0 * ns + 1] = 1;
        A[1 * ns + 0] = -1 / (tau * tau);
        A[1 * ns + 1] = -2 / tau;
        A[(x + 1) * ns + 0] = K;
        A[(x + 1) * ns + 1] = K * sqrt(3.0) * tau;
        G[1] = 1;
    } else {
        G[1] = 1;
    }
    return ns;
}

/* Van Loan: Phi = e^(A h), Qd = int_0^h e^(A t) G G' e^(A' t) dt, and L
 * with L L' = Qd (Cholesky; a vanishing pivot leaves its column zero) */
static void discretise(int ns, const double *A, const double *G, double h, double *Phi, double *Lq)
{
    const int d = 2 * ns;
    double M[64] = {0}, E[64], Q[16];
    for (int i = 0; i < ns; ++i)
        for (int j = 0; j < ns; ++j) {
            M[i * d + j] = -A[i * ns + j] * h;
            M[i * d + ns + j] = G[i] * G[j] * h;
            M[(ns + i) * d + ns + j] = A[j * ns + i] * h;
        }
    expm(d, M, E);
    for (int i = 0; i < ns; ++i)
        for (int j = 0; j < ns; ++j) Phi[i * ns + j] = E[(ns + j) * d + ns + i];
    for (int i = 0; i < ns; ++i)
        for (int j = 0; j < ns; ++j) {
            double v = 0;
            for (int k = 0; k < ns; ++k) v += Phi[i * ns + k] * E[k * d + ns + j];
            Q[i * ns + j] = v;
        }
    memset(Lq, 0, sizeof(double) * 16);
    for (int j = 0; j < ns; ++j) {
        double dd = Q[j * ns + j];
        for (int k = 0; k < j; ++k) dd -= Lq[j * ns + k] * Lq[j * ns + k];
        if (dd <= 1e-300) continue;
        Lq[j * ns + j] = sqrt(dd);
        for (int i = j + 1; i < ns; ++i) {
            double v = 0.5 * (Q[i * ns + j] + Q[j * ns + i]);
            for (int k = 0; k < j; ++k) v -= Lq[i * ns + k] * Lq[j * ns + k];
            Lq[i * ns + j] = v / Lq[j * ns + j];
        }
    }
}

int tow_synth_make(const tow_synth_t *s, size_t n, double *y, double *t_s)
{
    if (s->n_modes < 1 || s->n_modes > TOW_SYNTH_MAX_MODES || s->ch < 1 || s->ch > TOW_SYNTH_MAX_CH ||
        !(s->dt_s > 0) || !(s->jitter_s >= 0 && s->jitter_s < 0.5 * s->dt_s) || !(s->noise_frac >= 0) ||
        !(s->dryden_tau_s >= 0) || n < 2)
        return -1;
    for (int md = 0; md < s->n_modes; ++md)
        if (!(s->f_hz[md] > 0 && s->f_hz[md] < 0.25 / s->dt_s && s->zeta[md] > 0 && s->zeta[md] < 1)) return -1;
    const size_t nf = (n + 1) * FINE + 1;
    const double h = s->dt_s / FINE;
    double *fine = calloc(nf * (size_t)s->ch, sizeof(double));
    if (!fine) return -1;
    tow_rng_t rng;
    tow_rng_seed(&rng, s->seed);
    for (int md = 0; md < s->n_modes; ++md) {
        double A[16], G[4], Phi[16], Lq[16], q[NS_MAX] = {0}, nq[NS_MAX];
        const int ns = mode_model(s, md, A, G);
        discretise(ns, A, G, h, Phi, Lq);
        /* start from the stationary state: run 10 correlation times first */
        const long warm = (long)ceil(10.0 / (s->zeta[md] * 2 * M_PI * s->f_hz[md]) / h) +
                          (s->dryden_tau_s > 0 ? (long)ceil(10 * s->dryden_tau_s / h) : 0);
        for (long k = -warm; k < (long)nf; ++k) {
            double e[NS_MAX];
            for (int i = 0; i < ns; ++i) e[i] = tow_rng_normal(&rng);
            for (int i = 0; i < ns; ++i) {
                double v = 0;
                for (int j = 0; j < ns; ++j) v += Phi[i * ns + j] * q[j] + Lq[i * ns + j] * e[j];
                nq[i] = v;
            }
            memcpy(q, nq, sizeof(double) * (size_t)ns);
            if (k >= 0)
                for (int c = 0; c < s->ch; ++c) fine[(size_t)k * (size_t)s->ch + (size_t)c] += s->shape[md][c] * q[ns - 2];
        }
    }
    /* the sample times and values (linear between fine steps) */
    for (size_t k = 0; k < n; ++k) {
        const double jt = s->jitter_s > 0 ? (2 * tow_rng_uniform(&rng) - 1) * s->jitter_s : 0.0;
        const double t = (double)k * s->dt_s + jt, u = t / h + FINE; /* fine[0] is one sample before t = 0 */
        const size_t i = (size_t)floor(u);
        const double a = u - (double)i;
        if (t_s) t_s[k] = t;
        for (int c = 0; c < s->ch; ++c)
            y[k * (size_t)s->ch + (size_t)c] =
                (1 - a) * fine[i * (size_t)s->ch + (size_t)c] + a * fine[(i + 1) * (size_t)s->ch + (size_t)c];
    }
    free(fine);
    for (int c = 0; c < s->ch && s->noise_frac > 0; ++c) {
        double ss = 0;
        for (size_t k = 0; k < n; ++k) ss += y[k * (size_t)s->ch + (size_t)c] * y[k * (size_t)s->ch + (size_t)c];
        const double sd = s->noise_frac * sqrt(ss / (double)n);
        for (size_t k = 0; k < n; ++k) y[k * (size_t)s->ch + (size_t)c] += sd * tow_rng_normal(&rng);
    }
    return 0;
}
