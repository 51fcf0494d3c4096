/* tow_ssi.c - SSI-cov, its stabilisation diagram, pole selection and the
 * block bootstrap (the references and the contract: tow_ssi.h). */
#include "tow_ssi.h"

#include <cblas.h>
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tow_rng.h"
#include "tow_sig.h"

/* ---- contents ---- */
typedef struct {
    int ch, rows, lags; /* lags 0 .. lags-1 */
    int blocks;
    double *sum;        /* [block][lag][ch][ch]: sum of z[k+lag] z[k]^T over k in the block */
    double *cnt;        /* [block][lag]: terms in that sum */
} lagged_t;
typedef struct {
    double f_hz, zeta;
    double complex shape[TOW_SSI_MAX_CH];
} pole_t;
static int lagged_make(const double *z, size_t n, int ch, int lags, int blocks, lagged_t *L);
static void lagged_cov(const lagged_t *L, const int *pick, double *R);
static int gram_svd(const double *H, int m, size_t cols, double *U, double *s);
static int toeplitz_svd(const double *R, int ch, int rows, double *U, double *s);
static int realise(const double *U, const double *s, int ch, int rows, int order, double *A, double *C);
static int poles_at(const double *U, const double *s, int ch, int rows, int order, double dt_s,
                    const tow_ssi_opt_t *o, pole_t *out);
static double mac(const pole_t *a, const pole_t *b, int ch);
static int select_modes(const tow_ssi_opt_t *o, const tow_ssi_pole_t *dg, const pole_t *dp, int np,
                        int n_orders, tow_ssi_result_t *r, pole_t *rep);
static int nearest_pole(const pole_t *pp, int np, const pole_t *rep, int ch);
static void seek_modes(const double *U, const double *s, int ch, int rows, double dt_s, const tow_ssi_opt_t *o,
                       const pole_t *rep, const tow_ssi_result_t *r, pole_t *pp, double *bf, double *bz, int *found);
static void intervals(double *bf, double *bz, const int *found, int nb, tow_ssi_result_t *r);
static int bootstrap(const lagged_t *L, double dt_s, const tow_ssi_opt_t *o, const pole_t *rep,
                     tow_ssi_result_t *r);
static int hankel_svd(const double *const *y, const size_t *n, int n_dec, int ch, int rows, size_t cols, double *H,
                      double *U, double *s);
static int era_fit(const double *const *y, const size_t *n, int n_dec, int ch, const double *U, const double *s,
                   int rows, int order, double *yh);
static int era_bootstrap(const double *const *y, const size_t *n, int n_dec, int ch, double dt_s,
                         const tow_ssi_opt_t *o, const pole_t *rep, const double *yh, tow_ssi_result_t *r,
                         size_t cols, double *H, double *U, double *s);

void tow_ssi_defaults(tow_ssi_opt_t *o, double f_min_hz, double f_max_hz, int block_rows)
{
    memset(o, 0, sizeof *o);
    o->block_rows = block_rows;
    o->order_max = 2 * ((block_rows - 1) / 2 < 10 ? (block_rows - 1) / 2 : 10); /* <= (rows - 1) x one channel */
    o->f_min_hz = f_min_hz;
    o->f_max_hz = f_max_hz;
    o->zeta_max = 0.6;
    o->stab_df = 0.02;
    o->stab_dzeta = 0.15;
    o->stab_mac = 0.95;
    o->min_stable = 0.3;
    o->boot_n = 200;
    o->boot_blocks = 20;
    o->seed = 0x5eed5eedULL;
}

double tow_ssi_au_cov(double zeta, double cycles)
{
    return (zeta > 0 && cycles > 0) ? 1.0 / sqrt(2.0 * M_PI * zeta * cycles) : INFINITY;
}

void tow_ssi_free(tow_ssi_result_t *r)
{
    free(r->poles);
    r->poles = NULL;
    r->n_poles = 0;
}

// ---- covariances ----

/* the lagged products of z (mean removed, n x ch), summed per block of
 * consecutive k: R_lag = sum over blocks / count (lagged_cov) */
static int lagged_make(const double *z, size_t n, int ch, int lags, int blocks, lagged_t *L)
{
    L->ch = ch, L->lags = lags, L->blocks = blocks;
    L->sum = calloc((size_t)blocks * (size_t)lags * (size_t)(ch * ch), sizeof(double));
    L->cnt = calloc((size_t)blocks * (size_t)lags, sizeof(double));
    if (!L->sum || !L->cnt) return -1;
    for (int b = 0; b < blocks; ++b) {
        const size_t k0 = n * (size_t)b / (size_t)blocks, k1 = n * (size_t)(b + 1) / (size_t)blocks;
        for (int lag = 0; lag < lags; ++lag) {
            double *S = L->sum + ((size_t)b * (size_t)lags + (size_t)lag) * (size_t)(ch * ch);
            size_t kend = k1;
            if (kend + (size_t)lag > n) kend = n > (size_t)lag ? n - (size_t)lag : 0;
            for (size_t k = k0; k < kend; ++k) {
                const double *a = z + (k + (size_t)lag) * (size_t)ch, *c = z + k * (size_t)ch;
                for (int i = 0; i < ch; ++i)
                    for (int j = 0; j < ch; ++j) S[i * ch + j] += a[i] * c[j];
            }
            L->cnt[(size_t)b * (size_t)lags + (size_t)lag] = kend > k0 ? (double)(kend - k0) : 0.0;
        }
    }
    return 0;
}

/* R[lag][ch][ch] from the blocks pick[0 .. blocks-1] (NULL: every block once) */
static void lagged_cov(const lagged_t *L, const int *pick, double *R)
{
    const int m = L->ch * L->ch;
    for (int lag = 0; lag < L->lags; ++lag) {
        double c = 0.0, *Rl = R + (size_t)lag * (size_t)m;
        for (int e = 0; e < m; ++e) Rl[e] = 0.0;
        for (int j = 0; j < L->blocks; ++j) {
            const int b = pick ? pick[j] : j;
            const double *S = L->sum + ((size_t)b * (size_t)L->lags + (size_t)lag) * (size_t)m;
            for (int e = 0; e < m; ++e) Rl[e] += S[e];
            c += L->cnt[(size_t)b * (size_t)L->lags + (size_t)lag];
        }
        for (int e = 0; e < m; ++e) Rl[e] = c > 0 ? Rl[e] / c : 0.0;
    }
}

// ---- the subspace step ----

/* The left singular vectors U (m x m, column-major) and values s, largest
 * first, of H (m x cols, column-major): the eigenvectors of H H^T (dsyrk,
 * dsyevd), in less time than dgesvd: a decay's Hankel (168 x 850) 9.3
 * against 18.5 ms; towid on a 40-minute log 3.0 s against 4.0 s, the
 * same CSV but for a last digit (docs/measurements.md). The squared
 * values cost precision only in the smallest, the noise's: the modes are
 * the leading ones (dgesdd, divide and conquer, took 29 % more
 * instructions than dgesvd on a one-hour log; dgesvdx, bisection for the
 * order_max vectors alone, saved 7 %). 0, or -1 (no memory, LAPACK) */
static int gram_svd(const double *H, int m, size_t cols, double *U, double *s)
{
    double *w = malloc((size_t)m * sizeof(double));
    if (!w) return -1;
    cblas_dsyrk(CblasColMajor, CblasLower, CblasNoTrans, m, (int)cols, 1.0, H, m, 0.0, U, m);
    const int rc = LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'V', 'L', m, U, m, w) == 0 ? 0 : -1;
    for (int i = 0; rc == 0 && i < m; ++i) s[i] = sqrt(fmax(w[m - 1 - i], 0.0)); /* ascending there */
    for (int i = 0; rc == 0 && i < m / 2; ++i)
        for (int r = 0; r < m; ++r) {
            double *a = U + (size_t)i * (size_t)m + (size_t)r, *b = U + (size_t)(m - 1 - i) * (size_t)m + (size_t)r;
            const double t = *a;
            *a = *b, *b = t;
        }
    free(w);
    return rc;
}

/* T (rows ch square, column-major): block (r, c) is R_{rows + r - c}; its
 * left singular vectors U (column-major, m x m) and values s (gram_svd) */
static int toeplitz_svd(const double *R, int ch, int rows, double *U, double *s)
{
    const int m = rows * ch;
    double *T = malloc((size_t)m * (size_t)m * sizeof(double));
    int rc = -1;
    if (T) {
        for (int br = 0; br < rows; ++br)
            for (int bc = 0; bc < rows; ++bc) {
                const double *Rl = R + (size_t)(rows + br - bc) * (size_t)(ch * ch);
                for (int i = 0; i < ch; ++i)
                    for (int j = 0; j < ch; ++j)
                        T[(size_t)(bc * ch + j) * (size_t)m + (size_t)(br * ch + i)] = Rl[i * ch + j];
            }
        rc = gram_svd(T, m, (size_t)m, U, s);
    }
    free(T);
    return rc;
}

/* the realisation of this order: O = U_n S_n^(1/2), A (order x order) from
 * O's shift by least squares, C (ch x order) O's first block row; both
 * column-major. 0, or -1 (no memory, LAPACK) */
static int realise(const double *U, const double *s, int ch, int rows, int order, double *A, double *C)
{
    const int m = rows * ch, mu = (rows - 1) * ch, n = order;
    double *Ou = malloc((size_t)mu * (size_t)n * sizeof(double)), *Od = malloc((size_t)mu * (size_t)n * sizeof(double));
    int rc = -1;
    if (!Ou || !Od) goto out;
    for (int c = 0; c < n; ++c) {
        const double g = sqrt(s[c]);
        for (int r = 0; r < mu; ++r) {
            Ou[(size_t)c * (size_t)mu + (size_t)r] = U[(size_t)c * (size_t)m + (size_t)r] * g;
            Od[(size_t)c * (size_t)mu + (size_t)r] = U[(size_t)c * (size_t)m + (size_t)(r + ch)] * g;
        }
        for (int i = 0; i < ch; ++i) C[(size_t)c * (size_t)ch + (size_t)i] = g * U[(size_t)c * (size_t)m + (size_t)i];
    }
    if (LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', mu, n, n, Ou, mu, Od, mu) != 0) goto out;
    for (int c = 0; c < n; ++c)
        for (int r = 0; r < n; ++r) A[(size_t)c * (size_t)n + (size_t)r] = Od[(size_t)c * (size_t)mu + (size_t)r];
    rc = 0;
out:
    free(Ou), free(Od);
    return rc;
}

/* the physical poles of the model of this order (realise): one pole per
 * complex pair inside the band and below zeta_max, its shape C v. Returns
 * how many, -1 on a LAPACK failure. */
static int poles_at(const double *U, const double *s, int ch, int rows, int order, double dt_s,
                    const tow_ssi_opt_t *o, pole_t *out)
{
    const int n = order;
    double *A = malloc((size_t)n * (size_t)n * sizeof(double)), *vr = malloc((size_t)n * (size_t)n * sizeof(double));
    double wr[TOW_SSI_MAX_ORDER], wi[TOW_SSI_MAX_ORDER], vl, C[TOW_SSI_MAX_CH * TOW_SSI_MAX_ORDER];
    int np = -1;
    if (!A || !vr || realise(U, s, ch, rows, n, A, C) != 0) goto out;
    if (LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', n, A, n, wr, wi, &vl, 1, vr, n) != 0) goto out;
    np = 0;
    for (int j = 0; j < n; ++j) {
        if (!(wi[j] > 0)) continue; /* real poles and the conjugate of each pair */
        const double complex lam = clog(wr[j] + I * wi[j]) / dt_s;
        const double w = cabs(lam), f = w / (2 * M_PI), z = -creal(lam) / w;
        if (!(f >= o->f_min_hz && f <= o->f_max_hz && z > 0 && z < o->zeta_max)) continue;
        pole_t *p = &out[np++];
        p->f_hz = f, p->zeta = z;
        for (int i = 0; i < ch; ++i) {
            double complex v = 0;
            for (int k = 0; k < n; ++k)
                v += C[(size_t)k * (size_t)ch + (size_t)i] *
                     (vr[(size_t)j * (size_t)n + (size_t)k] + I * vr[(size_t)(j + 1) * (size_t)n + (size_t)k]);
            p->shape[i] = v;
        }
    }
out:
    free(A), free(vr);
    return np;
}

static double mac(const pole_t *a, const pole_t *b, int ch)
{
    double complex ab = 0;
    double aa = 0, bb = 0;
    for (int i = 0; i < ch; ++i) {
        ab += a->shape[i] * conj(b->shape[i]);
        aa += creal(a->shape[i] * conj(a->shape[i]));
        bb += creal(b->shape[i] * conj(b->shape[i]));
    }
    return (aa > 0 && bb > 0) ? creal(ab * conj(ab)) / (aa * bb) : 0.0;
}

// ---- selection ----

typedef struct {
    double f_hz;
    int k;
} fk_t;
static int cmp_fk(const void *a, const void *b)
{
    const double x = ((const fk_t *)a)->f_hz, y = ((const fk_t *)b)->f_hz;
    return (x > y) - (x < y);
}

/* clusters of stable poles (single linkage in frequency, gap 2 stab_df),
 * kept when stable at min_stable of the orders; each mode's estimate is the
 * member nearest the cluster's median frequency and damping (its order is
 * the one the bootstrap repeats); rep[] gets that member's pole */
static int select_modes(const tow_ssi_opt_t *o, const tow_ssi_pole_t *dg, const pole_t *dp, int np,
                        int n_orders, tow_ssi_result_t *r, pole_t *rep)
{
    const size_t cap = (size_t)(np > 0 ? np : 1);
    int *idx = malloc(cap * sizeof(int)), ns = 0;
    fk_t *fk = malloc(cap * sizeof(fk_t));
    double *tf = malloc(cap * sizeof(double)), *tz = malloc(cap * sizeof(double));
    if (!idx || !fk || !tf || !tz) {
        free(idx), free(fk), free(tf), free(tz);
        return -1;
    }
    for (int k = 0; k < np; ++k)
        if (dg[k].stable) fk[ns].f_hz = dg[k].f_hz, fk[ns++].k = k;
    qsort(fk, (size_t)ns, sizeof(fk_t), cmp_fk);
    for (int k = 0; k < ns; ++k) idx[k] = fk[k].k;
    free(fk);
    r->n_modes = 0;
    for (int a = 0; a < ns && r->n_modes < TOW_SSI_MAX_MODES;) {
        int b = a + 1;
        while (b < ns && dg[idx[b]].f_hz <= dg[idx[b - 1]].f_hz * (1 + 2 * o->stab_df)) ++b;
        /* distinct orders in [a, b) */
        int orders = 0;
        for (int k = a; k < b; ++k) { /* sorted by f, not by order */
            int seen = 0;
            for (int q = a; q < k; ++q) seen |= dg[idx[q]].order == dg[idx[k]].order;
            orders += !seen;
        }
        if (orders >= (int)ceil(o->min_stable * n_orders)) {
            for (int k = a; k < b; ++k) tf[k - a] = dg[idx[k]].f_hz, tz[k - a] = dg[idx[k]].zeta;
            tow_sig_sort(tf, (size_t)(b - a));
            tow_sig_sort(tz, (size_t)(b - a));
            const double fm = tf[(b - a) / 2], zm = tz[(b - a) / 2];
            int best = idx[a];
            double bd = INFINITY;
            for (int k = a; k < b; ++k) {
                const tow_ssi_pole_t *p = &dg[idx[k]];
                const double d = fabs(log(p->f_hz / fm)) / o->stab_df + fabs(log(p->zeta / zm)) / o->stab_dzeta;
                if (d < bd) bd = d, best = idx[k];
            }
            tow_ssi_mode_t *md = &r->mode[r->n_modes];
            memset(md, 0, sizeof *md);
            md->f_hz = dg[best].f_hz, md->zeta = dg[best].zeta, md->order = dg[best].order;
            md->n_stable = orders;
            rep[r->n_modes++] = dp[best];
        }
        a = b;
    }
    free(idx), free(tf), free(tz);
    return 0;
}

// ---- the bootstrap ----

/* the pole of pp[0 .. np-1] nearest rep in frequency, within 30 % of it
 * and of MAC 0.8 with it; -1: none */
static int nearest_pole(const pole_t *pp, int np, const pole_t *rep, int ch)
{
    int best = -1;
    double bd = INFINITY;
    for (int k = 0; k < np; ++k) {
        const double d = fabs(log(pp[k].f_hz / rep->f_hz));
        if (d < log(1.3) && mac(&pp[k], rep, ch) >= 0.8 && d < bd) bd = d, best = k;
    }
    return best;
}

/* each mode sought in the replicate whose basis is U, s, at its own order
 * (nearest_pole), and what was found stored in bf, bz [md * nb + found[md]] */
static void seek_modes(const double *U, const double *s, int ch, int rows, double dt_s, const tow_ssi_opt_t *o,
                       const pole_t *rep, const tow_ssi_result_t *r, pole_t *pp, double *bf, double *bz, int *found)
{
    for (int md = 0; md < r->n_modes; ++md) {
        const int np = poles_at(U, s, ch, rows, r->mode[md].order, dt_s, o, pp);
        const int best = nearest_pole(pp, np, &rep[md], ch);
        if (best < 0) continue;
        bf[md * o->boot_n + found[md]] = pp[best].f_hz;
        bz[md * o->boot_n + found[md]] = pp[best].zeta;
        ++found[md];
    }
}

/* the 5 and 95 % points of each mode's found[md] replicates (bf, bz, sorted
 * here) into its interval; fewer than 2: NaN */
static void intervals(double *bf, double *bz, const int *found, int nb, tow_ssi_result_t *r)
{
    for (int md = 0; md < r->n_modes; ++md) {
        tow_ssi_mode_t *x = &r->mode[md];
        const int k = found[md];
        x->boot_found = k;
        if (k < 2) {
            x->f_lo_hz = x->f_hi_hz = x->zeta_lo = x->zeta_hi = NAN;
            continue;
        }
        tow_sig_sort(bf + (size_t)md * (size_t)nb, (size_t)k);
        tow_sig_sort(bz + (size_t)md * (size_t)nb, (size_t)k);
        const int lo = (int)floor(0.05 * (k - 1) + 0.5), hi = (int)floor(0.95 * (k - 1) + 0.5);
        x->f_lo_hz = bf[md * nb + lo], x->f_hi_hz = bf[md * nb + hi];
        x->zeta_lo = bz[md * nb + lo], x->zeta_hi = bz[md * nb + hi];
    }
}

/* replicates of the covariances from blocks drawn with replacement; each
 * mode sought in them (seek_modes); the 5 and 95 % points of what was found */
static int bootstrap(const lagged_t *L, double dt_s, const tow_ssi_opt_t *o, const pole_t *rep,
                     tow_ssi_result_t *r)
{
    const int ch = L->ch, rows = (L->lags) / 2, m = rows * ch, nb = o->boot_n;
    if (m < 1 || nb < 1) return -1; /* tow_ssi_identify's arguments exclude it */
    /* zeroed though lagged_cov fills it: the analyser cannot see that the Toeplitz reads lags < 2 rows */
    double *R = calloc((size_t)L->lags * (size_t)(ch * ch), sizeof(double));
    double *U = malloc((size_t)m * (size_t)m * sizeof(double)), *s = malloc((size_t)m * sizeof(double));
    double *bf = malloc((size_t)(nb * TOW_SSI_MAX_MODES) * sizeof(double)), *bz = malloc((size_t)(nb * TOW_SSI_MAX_MODES) * sizeof(double));
    int *pick = malloc((size_t)L->blocks * sizeof(int)), found[TOW_SSI_MAX_MODES] = {0}, rc = -1;
    pole_t *pp = malloc((size_t)TOW_SSI_MAX_ORDER * sizeof(pole_t));
    tow_rng_t rng;
    tow_rng_seed(&rng, o->seed);
    if (!R || !U || !s || !bf || !bz || !pick || !pp) goto out;
    for (int b = 0; b < nb; ++b) {
        for (int j = 0; j < L->blocks; ++j) pick[j] = (int)tow_rng_below(&rng, (uint32_t)L->blocks);
        lagged_cov(L, pick, R);
        if (toeplitz_svd(R, ch, rows, U, s) == 0) seek_modes(U, s, ch, rows, dt_s, o, rep, r, pp, bf, bz, found);
    }
    intervals(bf, bz, found, nb, r);
    rc = 0;
out:
    free(R), free(U), free(s), free(bf), free(bz), free(pick), free(pp);
    return rc;
}

// ---- the whole ----

/* the options' ranges and every sample finite; 0, or -1 with why */
static int check_args(const double *y, size_t n, int ch, double dt_s, const tow_ssi_opt_t *o, char *why, size_t whylen)
{
    const int rows = o->block_rows;
    if (ch < 1 || ch > TOW_SSI_MAX_CH || !(dt_s > 0) || rows < 2 || rows > 400 || rows * ch > 1600 ||
        o->order_max < 2 || o->order_max % 2 || o->order_max > TOW_SSI_MAX_ORDER || o->order_max > (rows - 1) * ch ||
        !(o->f_max_hz > o->f_min_hz) || o->boot_n < 0 || o->boot_blocks < 2) {
        snprintf(why, whylen, "identification options out of range");
        return -1;
    }
    for (size_t k = 0; k < n * (size_t)ch; ++k) {
        if (!isfinite(y[k])) {
            snprintf(why, whylen, "sample %zu is not finite", k / (size_t)ch);
            return -1;
        }
    }
    return 0;
}

/* the stabilisation diagram: the poles of every order 2 .. order_max into
 * r->poles (and their shapes into dp, at the same places), each marked
 * stable against the order below; 0, or the order whose eigenvalues failed */
static int diagram(const double *U, const double *s, int ch, int rows, double dt_s, const tow_ssi_opt_t *o,
                   pole_t *dp, tow_ssi_result_t *r)
{
    int prev0 = 0, prevn = 0;
    for (int ord = 2; ord <= o->order_max; ord += 2) {
        const int first = r->n_poles, np = poles_at(U, s, ch, rows, ord, dt_s, o, dp + first);
        if (np < 0) return ord;
        for (int k = first; k < first + np; ++k) {
            tow_ssi_pole_t *p = &r->poles[k];
            p->order = ord, p->f_hz = dp[k].f_hz, p->zeta = dp[k].zeta, p->stable = 0;
            for (int q = prev0; q < prev0 + prevn && ord > 2; ++q) {
                if (fabs(dp[q].f_hz - p->f_hz) <= o->stab_df * p->f_hz &&
                    fabs(dp[q].zeta - p->zeta) <= o->stab_dzeta * p->zeta && mac(&dp[q], &dp[k], ch) >= o->stab_mac)
                    p->stable = 1;
            }
        }
        prev0 = first, prevn = np;
        r->n_poles += np;
    }
    r->n_orders = o->order_max / 2;
    return 0;
}

int tow_era_within_span(double f_hz, double zeta, double record_s)
{
    return 2 * M_PI * zeta * f_hz * record_s <= TOW_ERA_SPAN;
}

/* each mode's cycles, its Au floor, its interval's c.o.v. and its status;
 * n_decay: the longest decay's samples (0: ambient) */
static void judge_modes(const tow_ssi_opt_t *o, size_t n, size_t n_decay, double dt_s, tow_ssi_result_t *r)
{
    for (int md = 0; md < r->n_modes; ++md) {
        tow_ssi_mode_t *x = &r->mode[md];
        x->cycles = (double)n * dt_s * x->f_hz;
        x->zeta_floor_cov = tow_ssi_au_cov(x->zeta, x->cycles);
        const int gone = x->decay && !tow_era_within_span(x->f_hz, x->zeta, (double)n_decay * dt_s);
        x->status = gone ? TOW_SSI_SHORT : TOW_SSI_OK;
        if (o->boot_n == 0) { /* no intervals asked for */
            x->f_lo_hz = x->f_hi_hz = x->zeta_lo = x->zeta_hi = x->zeta_cov = NAN;
            continue;
        }
        x->zeta_cov = (x->zeta_hi - x->zeta_lo) / (2 * 1.645 * x->zeta);
        if (x->boot_found < (9 * o->boot_n) / 10 || !isfinite(x->zeta_cov))
            x->status = TOW_SSI_SHORT;
        else if (x->status == TOW_SSI_OK && !x->decay && x->zeta_cov < x->zeta_floor_cov)
            x->status = TOW_SSI_NARROW; /* Au's law is ambient data's: a free decay is not held to it */
    }
}

int tow_ssi_identify(const double *y, size_t n, int ch, double dt_s, const tow_ssi_opt_t *o,
                     tow_ssi_result_t *r, char *why, size_t whylen)
{
    memset(r, 0, sizeof *r);
    const int rows = o->block_rows, lags = 2 * rows;
    if (rows >= 2 && rows <= 400 && o->boot_blocks >= 2 && (n < 4 * (size_t)lags || n < 2 * (size_t)o->boot_blocks)) {
        snprintf(why, whylen, "%zu samples are too few for %d lags", n, lags);
        return -1;
    }
    if (n == 0 || ch < 1 || check_args(y, n, ch, dt_s, o, why, whylen) != 0) {
        if (n == 0 || ch < 1) snprintf(why, whylen, n == 0 ? "no samples" : "identification options out of range");
        return -1;
    }
    double *z = calloc(n, (size_t)ch * sizeof(double)); /* calloc checks the product */
    if (!z) {
        snprintf(why, whylen, "out of memory");
        return -1;
    }
    for (int c = 0; c < ch; ++c) {
        double mean = 0;
        for (size_t k = 0; k < n; ++k) mean += y[k * (size_t)ch + (size_t)c];
        mean /= (double)n;
        for (size_t k = 0; k < n; ++k) z[k * (size_t)ch + (size_t)c] = y[k * (size_t)ch + (size_t)c] - mean;
    }
    lagged_t L = {0};
    const int m = rows * ch, n_orders = o->order_max / 2;
    double *R = malloc((size_t)lags * (size_t)(ch * ch) * sizeof(double));
    double *U = malloc((size_t)m * (size_t)m * sizeof(double)), *s = malloc((size_t)m * sizeof(double));
    const size_t cap = (size_t)n_orders * (TOW_SSI_MAX_ORDER / 2) + 1; /* at most order / 2 poles an order */
    pole_t *dp = calloc(cap, sizeof(pole_t));
    r->poles = calloc(cap, sizeof(tow_ssi_pole_t));
    pole_t rep[TOW_SSI_MAX_MODES];
    int rc = -1, bad;
    L.rows = rows;
    if (!R || !U || !s || !dp || !r->poles || lagged_make(z, n, ch, lags, o->boot_blocks, &L) != 0) {
        snprintf(why, whylen, "out of memory");
        goto out;
    }
    lagged_cov(&L, NULL, R);
    if (toeplitz_svd(R, ch, rows, U, s) != 0) {
        snprintf(why, whylen, "the SVD failed");
        goto out;
    }
    if ((bad = diagram(U, s, ch, rows, dt_s, o, dp, r)) != 0) {
        snprintf(why, whylen, "the eigenvalues failed at order %d", bad);
        goto out;
    }
    if (select_modes(o, r->poles, dp, r->n_poles, n_orders, r, rep) != 0 ||
        (o->boot_n > 0 && r->n_modes > 0 && bootstrap(&L, dt_s, o, rep, r) != 0)) {
        snprintf(why, whylen, "out of memory");
        goto out;
    }
    judge_modes(o, n, 0, dt_s, r);
    rc = 0;
out:
    free(z), free(R), free(U), free(s), free(dp), free(L.sum), free(L.cnt);
    if (rc != 0) tow_ssi_free(r);
    return rc;
}

// ---- free decays: ERA ----

/* the block Hankel matrix of the decays side by side (block (i, j) of
 * decay d is y_d at sample i + j: Juang and Pappa 1985) into H (m x cols,
 * column-major), its left singular vectors into U (m x m) and values into
 * s, largest first (gram_svd). 0, or -1 (no memory, LAPACK) */
static int hankel_svd(const double *const *y, const size_t *n, int n_dec, int ch, int rows, size_t cols, double *H,
                      double *U, double *s)
{
    const int m = rows * ch;
    if (m < 1) return -1; /* tow_era_identify's arguments exclude it */
    size_t col = 0;
    for (int d = 0; d < n_dec; ++d)
        for (size_t j = 0; j + (size_t)rows <= n[d]; ++j, ++col)
            for (int i = 0; i < rows; ++i)
                for (int c = 0; c < ch; ++c)
                    H[col * (size_t)m + (size_t)(i * ch + c)] = y[d][(j + (size_t)i) * (size_t)ch + (size_t)c];
    return gram_svd(H, m, cols, U, s);
}

/* each decay's free response of the realisation of this order (realise):
 * y_d(k) = C A^k x0_d, x0_d by least squares over the decay, into yh (the
 * decays one after another, as y). 0, or -1 (no memory, LAPACK, not
 * finite: a realisation that grows over the decay) */
static int era_fit(const double *const *y, const size_t *n, int n_dec, int ch, const double *U, const double *s,
                   int rows, int order, double *yh)
{
    const int q = order;
    double *A = malloc((size_t)q * (size_t)q * sizeof(double)), *M = malloc((size_t)ch * (size_t)q * sizeof(double));
    double C[TOW_SSI_MAX_CH * TOW_SSI_MAX_ORDER], x[TOW_SSI_MAX_ORDER], ax[TOW_SSI_MAX_ORDER];
    double *phi = NULL, *b = NULL;
    int rc = -1;
    if (!A || !M || realise(U, s, ch, rows, q, A, C) != 0) goto out;
    size_t at = 0; /* the decay's first sample in yh */
    for (int d = 0; d < n_dec; at += n[d++]) {
        const size_t nr = n[d] * (size_t)ch;
        double *yd = yh + at * (size_t)ch;
        free(phi), free(b);
        phi = malloc(nr * (size_t)q * sizeof(double)), b = malloc(nr * sizeof(double));
        if (!phi || !b) goto out;
        memcpy(M, C, (size_t)ch * (size_t)q * sizeof(double)); /* C A^k, column-major ch x q */
        for (size_t k = 0; k < n[d]; ++k) {
            for (int j = 0; j < q; ++j)
                for (int c = 0; c < ch; ++c) phi[(size_t)j * nr + k * (size_t)ch + (size_t)c] = M[j * ch + c];
            for (int j = 0; j < q; ++j) /* M A (M's copy is phi's row block k): column j of it */
                for (int c = 0; c < ch; ++c) {
                    double v = 0;
                    for (int i = 0; i < q; ++i) v += phi[(size_t)i * nr + k * (size_t)ch + (size_t)c] * A[j * q + i];
                    M[j * ch + c] = v;
                }
        }
        memcpy(b, y[d], nr * sizeof(double));
        if (LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (int)nr, q, 1, phi, (int)nr, b, (int)nr) != 0) goto out;
        memcpy(x, b, (size_t)q * sizeof(double));
        for (size_t k = 0; k < n[d]; ++k) { /* the response: C x_k, x_k+1 = A x_k */
            for (int c = 0; c < ch; ++c) {
                double v = 0;
                for (int j = 0; j < q; ++j) v += C[j * ch + c] * x[j];
                if (!isfinite(v)) goto out;
                yd[k * (size_t)ch + (size_t)c] = v;
            }
            for (int i = 0; i < q; ++i) {
                ax[i] = 0;
                for (int j = 0; j < q; ++j) ax[i] += A[j * q + i] * x[j];
            }
            memcpy(x, ax, (size_t)q * sizeof(double));
        }
    }
    rc = 0;
out:
    free(A), free(M), free(phi), free(b);
    return rc;
}

/* the residual block bootstrap of the decays: yh their free response
 * (era_fit), the residual cut into blocks of 1 / boot_blocks of the decay
 * drawn with replacement (Kuensch 1989's moving blocks) and added back,
 * ERA on the replicate and each mode sought in it (seek_modes); the 5 and
 * 95 % points of what was found. H, U, s: hankel_svd's scratch. 0,
 * or -1 (no memory) */
static int era_bootstrap(const double *const *y, const size_t *n, int n_dec, int ch, double dt_s,
                         const tow_ssi_opt_t *o, const pole_t *rep, const double *yh, tow_ssi_result_t *r,
                         size_t cols, double *H, double *U, double *s)
{
    const int rows = o->block_rows, nb = o->boot_n;
    size_t total = 0;
    int found[TOW_SSI_MAX_MODES] = {0}, rc = -1;
    for (int d = 0; d < n_dec; ++d) total += n[d];
    double *ys = malloc(total * (size_t)ch * sizeof(double));
    double *bf = malloc((size_t)(nb * TOW_SSI_MAX_MODES) * sizeof(double)), *bz = malloc((size_t)(nb * TOW_SSI_MAX_MODES) * sizeof(double));
    const double **yp = malloc((size_t)n_dec * sizeof *yp);
    pole_t *pp = malloc((size_t)TOW_SSI_MAX_ORDER * sizeof(pole_t));
    tow_rng_t rng;
    tow_rng_seed(&rng, o->seed);
    if (!ys || !bf || !bz || !yp || !pp) goto out;
    for (int b = 0; b < nb && yh; ++b) {
        size_t at = 0;
        for (int d = 0; d < n_dec; at += n[d++]) {
            const size_t len = n[d] / (size_t)o->boot_blocks > 0 ? n[d] / (size_t)o->boot_blocks : 1;
            for (size_t k = 0; k < n[d];) {
                const size_t from = tow_rng_below(&rng, (uint32_t)(n[d] - len + 1));
                for (size_t j = 0; j < len && k < n[d]; ++j, ++k)
                    for (int c = 0; c < ch; ++c) {
                        const size_t i = (at + k) * (size_t)ch + (size_t)c, e = (from + j) * (size_t)ch + (size_t)c;
                        ys[i] = yh[i] + (y[d][e] - yh[at * (size_t)ch + e]);
                    }
            }
            yp[d] = ys + at * (size_t)ch;
        }
        if (hankel_svd(yp, n, n_dec, ch, rows, cols, H, U, s) == 0)
            seek_modes(U, s, ch, rows, dt_s, o, rep, r, pp, bf, bz, found);
    }
    intervals(bf, bz, found, nb, r); /* no free response (yh NULL): none found, NaN */
    rc = 0;
out:
    free(ys), free(bf), free(bz), free(yp), free(pp);
    return rc;
}

int tow_era_identify(const double *const *y, const size_t *n, int n_dec, int ch, double dt_s, const tow_ssi_opt_t *o,
                     tow_ssi_result_t *r, char *why, size_t whylen)
{
    memset(r, 0, sizeof *r);
    const int rows = o->block_rows;
    size_t cols = 0;
    for (int d = 0; d < n_dec; ++d) {
        if (n[d] < 2 * (size_t)rows) {
            snprintf(why, whylen, "decay %d: %zu samples are too few for %d block rows", d + 1, n[d], rows);
            return -1;
        }
        cols += n[d] - (size_t)rows + 1;
    }
    if (n_dec < 1 || ch < 1 || check_args(y[0], n[0], ch, dt_s, o, why, whylen) != 0) {
        if (n_dec < 1 || ch < 1) snprintf(why, whylen, "identification options out of range");
        return -1;
    }
    for (int d = 1; d < n_dec; ++d)
        if (check_args(y[d], n[d], ch, dt_s, o, why, whylen) != 0) return -1;
    const int m = rows * ch, n_orders = o->order_max / 2;
    double *H = malloc((size_t)m * cols * sizeof(double)), *U = malloc((size_t)m * (size_t)m * sizeof(double));
    double *s = calloc((size_t)m, sizeof(double)), *yh = NULL; /* calloc: the analyzer cannot see order <= m */
    const size_t cap = (size_t)n_orders * (TOW_SSI_MAX_ORDER / 2) + 1;
    pole_t *dp = calloc(cap, sizeof(pole_t)), rep[TOW_SSI_MAX_MODES];
    r->poles = calloc(cap, sizeof(tow_ssi_pole_t));
    int rc = -1, bad;
    if (!H || !U || !s || !dp || !r->poles) {
        snprintf(why, whylen, "out of memory");
        goto out;
    }
    if (cols < (size_t)m || hankel_svd(y, n, n_dec, ch, rows, cols, H, U, s) != 0) {
        snprintf(why, whylen, cols < (size_t)m ? "the decays are too short for the block rows" : "the SVD failed");
        goto out;
    }
    if ((bad = diagram(U, s, ch, rows, dt_s, o, dp, r)) != 0) {
        snprintf(why, whylen, "the eigenvalues failed at order %d", bad);
        goto out;
    }
    if (select_modes(o, r->poles, dp, r->n_poles, n_orders, r, rep) != 0) {
        snprintf(why, whylen, "out of memory");
        goto out;
    }
    size_t total = 0, longest = 0;
    for (int d = 0; d < n_dec; ++d) total += n[d], longest = n[d] > longest ? n[d] : longest;
    /* the free response at the highest order a mode was chosen at, and
     * the bootstrap when a mode is within its span (else no intervals) */
    int order = 2, any = 0;
    for (int md = 0; md < r->n_modes; ++md) {
        tow_ssi_mode_t *x = &r->mode[md];
        x->decay = 1;
        x->f_lo_hz = x->f_hi_hz = x->zeta_lo = x->zeta_hi = NAN; /* until the bootstrap */
        order = x->order > order ? x->order : order;
        any |= tow_era_within_span(x->f_hz, x->zeta, (double)longest * dt_s);
    }
    if (any && (total == 0 || !(yh = malloc(total * (size_t)ch * sizeof(double))))) {
        snprintf(why, whylen, "out of memory");
        goto out;
    }
    const int fit = any ? era_fit(y, n, n_dec, ch, U, s, rows, order, yh) : -1;
    if (o->boot_n > 0 && any &&
        era_bootstrap(y, n, n_dec, ch, dt_s, o, rep, fit == 0 ? yh : NULL, r, cols, H, U, s) != 0) {
        snprintf(why, whylen, "out of memory");
        goto out;
    }
    judge_modes(o, total, longest, dt_s, r);
    rc = 0;
out:
    free(H), free(U), free(s), free(dp), free(yh);
    if (rc != 0) tow_ssi_free(r);
    return rc;
}
