/* tow_frf.c - forced-response identification (contract in tow_frf.h) */
#include "tow_frf.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tow_verdict.h"

// ---- contents ----
typedef struct {
    const tow_frf_t *F;
    int m;                  /* modes */
    /* each line's whitening: the inverse of the noise covariance's Cholesky factor (lower) */
    double wh[TOW_FRF_MAX_LINES][2 * TOW_FRF_MAX_CH][2 * TOW_FRF_MAX_CH];
} fitctx_t;
#define N_LIN(m) (2 * (m) + 2)
#define N_RES(F) (2 * (F)->n_lines * (F)->n_ch)
#define MAX_RES (2 * TOW_FRF_MAX_LINES * TOW_FRF_MAX_CH)
#define MAX_TH (2 * TOW_FRF_MAX_MODES)
static double autocorr(const double *u, size_t n, double mean, size_t lag, size_t step);
static void dft_at(const double *x, size_t stride, size_t np, double w, double *re, double *im);
static int excited_lines(const double *u, size_t np, int periods, int kmax, int *line);
static void line_response(const double *u, const double *y, size_t np, int ch, int k, tow_frf_t *F, int l,
                          double cr[TOW_FRF_MAX_CH][TOW_FRF_MAX_CH], double ci[TOW_FRF_MAX_CH][TOW_FRF_MAX_CH]);
static void natural(const double *th, int j, double *wn, double *zeta);
static void pole_of(const double *th, int j, double *sr, double *si);
static int residual(const fitctx_t *c, const double *th, double *r);
static void clamp(const fitctx_t *c, double *th);
static int normal_eq(const fitctx_t *c, const double *th, const double *r, double *jtj, double *jtr);
static double levmar(const fitctx_t *c, double *th, double *jtj);
static int fit_order(const fitctx_t *c, const double *prev, double *th_best, double *chi2, double *jtj);
static int all_resolved(const tow_frf_t *F, const double *th, int m);
static void report(const fitctx_t *c, const double *th, const double *jtj, double scale, tow_frf_fit_t *out);
static int whitening(const tow_frf_t *F, fitctx_t *c);

static void say(char *why, size_t len, const char *msg)
{
    if (why && len) snprintf(why, len, "%s", msg);
}

// ---- the period ----

/* u's normalised autocorrelation at lag, its mean removed, over every step-th sample */
static double autocorr(const double *u, size_t n, double mean, size_t lag, size_t step)
{
    double s = 0, a = 0, b = 0;
    for (size_t k = 0; k + lag < n; k += step) {
        const double x = u[k] - mean, y = u[k + lag] - mean;
        s += x * y, a += x * x, b += y * y;
    }
    return a > 0 && b > 0 ? s / sqrt(a * b) : 0.0;
}

double tow_frf_period(const double *u, size_t n, double dt_s, double min_s, double max_s)
{
    if (!(dt_s > 0) || !(min_s > 0) || !(max_s > min_s) || n < 4) return 0.0;
    const size_t lo = (size_t)ceil(min_s / dt_s), hi = (size_t)floor(fmin(max_s, 0.5 * (double)n * dt_s) / dt_s);
    const size_t step = 10, coarse = 10; /* the lags on a grid of coarse samples first */
    double mean = 0;
    for (size_t k = 0; k < n; ++k) mean += u[k];
    mean /= (double)n;
    if (lo < coarse || lo + coarse > hi) return 0.0;
    double prev = autocorr(u, n, mean, lo - coarse, step), cur = autocorr(u, n, mean, lo, step);
    for (size_t L = lo; L + coarse <= hi; L += coarse) {
        const double next = autocorr(u, n, mean, L + coarse, step);
        if (cur >= TOW_FRF_PERIODIC && cur >= prev && cur >= next) {
            size_t best = L; /* refined over the samples between the coarse neighbours */
            double rb = -1;
            for (size_t j = L - coarse + 1; j < L + coarse; ++j) {
                const double r = autocorr(u, n, mean, j, 1);
                if (r > rb) rb = r, best = j;
            }
            return (double)best * dt_s;
        }
        prev = cur, cur = next;
    }
    return 0.0;
}

// ---- the frequency response ----

/* x[j stride], j < np, at w rad a sample: re + i im = sum x e^(-i w j);
 * cos and sin (w j) by rotation, 1e-13 off after 10^4 samples */
static void dft_at(const double *x, size_t stride, size_t np, double w, double *re, double *im)
{
    const double cw = cos(w), sw = sin(w);
    double r = 0, i = 0, cs = 1, sn = 0;
    for (size_t j = 0; j < np; ++j) {
        const double v = x[j * stride], c2 = cs * cw - sn * sw;
        r += v * cs, i -= v * sn;
        sn = sn * cw + cs * sw, cs = c2;
    }
    *re = r, *im = i;
}

/* the harmonics up to kmax where u's mean amplitude over the periods 1 ..
 * periods (np samples each) is at least a tenth of its largest, into
 * line[] (at most TOW_FRF_MAX_LINES, the lowest); how many */
static int excited_lines(const double *u, size_t np, int periods, int kmax, int *line)
{
    double amp[4 * TOW_FRF_MAX_LINES + 1] = {0}, top = 0;
    for (int k = 1; k <= kmax; ++k) {
        for (int p = 1; p <= periods; ++p) {
            double re, im;
            dft_at(u + (size_t)p * np, 1, np, 2 * M_PI * k / (double)np, &re, &im);
            amp[k] += hypot(re, im) / periods;
        }
        top = fmax(top, amp[k]);
    }
    int nl = 0;
    for (int k = 1; k <= kmax && nl < TOW_FRF_MAX_LINES; ++k)
        if (top > 0 && amp[k] >= 0.1 * top) line[nl++] = k;
    return nl;
}

/* one harmonic k: each period's Y_p / U_p into hr, hi ([channel][period]),
 * their mean into F's line l, and their scatter's complex covariance of
 * the mean (cr + i ci = E[(H_p - H)(H_p - H)^*] / periods) */
static void line_response(const double *u, const double *y, size_t np, int ch, int k, tow_frf_t *F, int l,
                          double cr[TOW_FRF_MAX_CH][TOW_FRF_MAX_CH], double ci[TOW_FRF_MAX_CH][TOW_FRF_MAX_CH])
{
    const int P = F->periods;
    const double w = 2 * M_PI * k / (double)np;
    double hr[TOW_FRF_MAX_CH][TOW_FRF_MAX_PERIODS], hi[TOW_FRF_MAX_CH][TOW_FRF_MAX_PERIODS];
    for (int p = 1; p <= P; ++p) {
        double ur, ui;
        dft_at(u + (size_t)p * np, 1, np, w, &ur, &ui);
        const double d = ur * ur + ui * ui;
        for (int c = 0; c < ch; ++c) {
            double yr, yi;
            dft_at(y + (size_t)p * np * (size_t)ch + (size_t)c, (size_t)ch, np, w, &yr, &yi);
            hr[c][p - 1] = (yr * ur + yi * ui) / d, hi[c][p - 1] = (yi * ur - yr * ui) / d;
        }
    }
    for (int c = 0; c < ch; ++c) {
        double mr = 0, mi = 0;
        for (int p = 0; p < P; ++p) mr += hr[c][p] / P, mi += hi[c][p] / P;
        F->h_re[c][l] = mr, F->h_im[c][l] = mi;
    }
    for (int a = 0; a < ch; ++a)
        for (int b = 0; b < ch; ++b) {
            double sr = 0, si = 0;
            for (int p = 0; p < P; ++p) {
                const double xr = hr[a][p] - F->h_re[a][l], xi = hi[a][p] - F->h_im[a][l];
                const double vr = hr[b][p] - F->h_re[b][l], vi = hi[b][p] - F->h_im[b][l];
                sr += xr * vr + xi * vi, si += xi * vr - xr * vi;
            }
            cr[a][b] = sr / (P - 1) / P, ci[a][b] = si / (P - 1) / P;
        }
}

int tow_frf_estimate(const double *u, const double *y, size_t n, int ch, double dt_s, double period_s,
                     double f_max_hz, tow_frf_t *F, char *why, size_t whylen)
{
    memset(F, 0, sizeof *F);
    if (ch < 1 || ch > TOW_FRF_MAX_CH || !(dt_s > 0) || !(period_s > 0)) {
        say(why, whylen, "bad arguments");
        return -1;
    }
    const size_t np = (size_t)llround(period_s / dt_s);
    const int periods = np ? (int)(n / np) - 1 : 0;
    if (periods < TOW_FRF_MIN_PERIODS) {
        say(why, whylen, "fewer whole periods of the excitation than 4 after the first");
        return -1;
    }
    for (size_t k = 0; k < n; ++k) {
        int bad = !isfinite(u[k]);
        for (int c = 0; c < ch; ++c) bad |= !isfinite(y[k * (size_t)ch + (size_t)c]);
        if (bad) {
            say(why, whylen, "a non-finite sample");
            return -1;
        }
    }
    const double T = (double)np * dt_s;
    const int kmax = (int)fmin(floor(f_max_hz * T), 4 * TOW_FRF_MAX_LINES);
    int line[TOW_FRF_MAX_LINES];
    F->periods = periods < TOW_FRF_MAX_PERIODS ? periods : TOW_FRF_MAX_PERIODS;
    const int nl = excited_lines(u, np, F->periods, kmax, line);
    if (nl < 3) {
        say(why, whylen, "fewer than 3 excited harmonics");
        return -1;
    }
    F->n_ch = ch, F->n_lines = nl, F->period_s = T;
    static double cr[TOW_FRF_MAX_LINES][TOW_FRF_MAX_CH][TOW_FRF_MAX_CH], ci[TOW_FRF_MAX_LINES][TOW_FRF_MAX_CH][TOW_FRF_MAX_CH];
    for (int l = 0; l < nl; ++l) {
        F->f_hz[l] = line[l] / T;
        line_response(u, y, np, ch, line[l], F, l, cr[l], ci[l]);
    }
    /* pooled over the neighbouring lines (up to two each side): more degrees
     * of freedom than one line's periods give; then as the real vector's */
    for (int l = 0; l < nl; ++l) {
        int k = 0;
        double sr[TOW_FRF_MAX_CH][TOW_FRF_MAX_CH] = {{0}}, si[TOW_FRF_MAX_CH][TOW_FRF_MAX_CH] = {{0}};
        for (int j = l - 2; j <= l + 2; ++j)
            if (j >= 0 && j < nl) {
                ++k;
                for (int a = 0; a < ch; ++a)
                    for (int b = 0; b < ch; ++b) sr[a][b] += cr[j][a][b], si[a][b] += ci[j][a][b];
            }
        for (int a = 0; a < ch; ++a)
            for (int b = 0; b < ch; ++b) {
                const double r = 0.5 * sr[a][b] / k, i = 0.5 * si[a][b] / k;
                F->cov[l][a][b] = r, F->cov[l][a + ch][b + ch] = r;
                F->cov[l][a + ch][b] = i, F->cov[l][a][b + ch] = -i;
            }
    }
    return 0;
}

// ---- the fit ----

/* mode j's natural frequency (rad/s) and damping from th's log(w_n), logit(zeta) */
static void natural(const double *th, int j, double *wn, double *zeta)
{
    const size_t k = 2 * (size_t)j;
    *wn = exp(th[k]), *zeta = 1.0 / (1.0 + exp(-th[k + 1]));
}

static void pole_of(const double *th, int j, double *sr, double *si)
{
    double wn, z;
    natural(th, j, &wn, &z);
    *sr = -z * wn, *si = wn * sqrt(1 - z * z);
}

/* the whitened residuals at th, the linear parameters (each channel's
 * residues and direct terms) by one least squares over all channels; 0, or -1 */
static int residual(const fitctx_t *c, const double *th, double *r)
{
    const tow_frf_t *F = c->F;
    const int L = F->n_lines, nc = F->n_ch, nlin = N_LIN(c->m), cols = nc * nlin, rows = 2 * nc * L;
    static double A[MAX_RES * TOW_FRF_MAX_CH * N_LIN(TOW_FRF_MAX_MODES)], Ac[sizeof A / sizeof A[0]];
    double b[MAX_RES] = {0}, bc[MAX_RES], pr[TOW_FRF_MAX_MODES], pi[TOW_FRF_MAX_MODES];
    for (int j = 0; j < c->m; ++j) pole_of(th, j, &pr[j], &pi[j]);
    memset(A, 0, sizeof(double) * (size_t)(rows * cols));
    for (int l = 0; l < L; ++l) {
        const double w = 2 * M_PI * F->f_hz[l];
        double bre[N_LIN(TOW_FRF_MAX_MODES)], bim[N_LIN(TOW_FRF_MAX_MODES)]; /* the basis at s = i w */
        for (int j = 0; j < c->m; ++j) {
            /* 1/(s-p) and 1/(s-conj p) */
            const double d1 = pr[j] * pr[j] + (w - pi[j]) * (w - pi[j]), d2 = pr[j] * pr[j] + (w + pi[j]) * (w + pi[j]);
            const double a_r = -pr[j] / d1, a_i = -(w - pi[j]) / d1, b_r = -pr[j] / d2, b_i = -(w + pi[j]) / d2;
            const size_t k = 2 * (size_t)j;
            bre[k] = a_r + b_r, bim[k] = a_i + b_i;
            bre[k + 1] = -(a_i - b_i), bim[k + 1] = a_r - b_r;
        }
        const size_t d = 2 * (size_t)c->m;
        bre[d] = 1, bim[d] = 0, bre[d + 1] = 0, bim[d + 1] = w;
        /* the line's 2 nc rows (Re of each channel, then Im), whitened */
        double raw[2 * TOW_FRF_MAX_CH][TOW_FRF_MAX_CH * N_LIN(TOW_FRF_MAX_MODES)] = {{0}}, y[2 * TOW_FRF_MAX_CH] = {0};
        for (int ch = 0; ch < nc; ++ch) {
            for (int k = 0; k < nlin; ++k) raw[ch][ch * nlin + k] = bre[k], raw[ch + nc][ch * nlin + k] = bim[k];
            y[ch] = F->h_re[ch][l], y[ch + nc] = F->h_im[ch][l];
        }
        for (int i = 0; i < 2 * nc; ++i) {
            double *row = &A[(size_t)(l * 2 * nc + i) * (size_t)cols];
            double s = 0;
            for (int q = 0; q <= i; ++q) {
                const double wq = c->wh[l][i][q];
                s += wq * y[q];
                for (int k = 0; k < cols; ++k) row[k] += wq * raw[q][k];
            }
            b[l * 2 * nc + i] = s;
        }
    }
    memcpy(Ac, A, sizeof(double) * (size_t)(rows * cols)), memcpy(bc, b, sizeof(double) * (size_t)rows);
    if (LAPACKE_dgels(LAPACK_ROW_MAJOR, 'N', rows, cols, 1, Ac, cols, bc, 1) != 0) return -1;
    for (int k = 0; k < rows; ++k) {
        double s = 0;
        for (int j = 0; j < cols; ++j) s += A[(size_t)k * cols + j] * bc[j];
        r[k] = b[k] - s;
    }
    return 0;
}

static double sumsq(const double *r, int n)
{
    double s = 0;
    for (int k = 0; k < n; ++k) s += r[k] * r[k];
    return s;
}

/* the bounds th is kept in: w_n over the band widened by 2 each way, zeta 0.002 .. 0.98 */
static void clamp(const fitctx_t *c, double *th)
{
    const double lo = log(2 * M_PI * c->F->f_hz[0] / 2), hi = log(2 * M_PI * c->F->f_hz[c->F->n_lines - 1] * 2);
    for (size_t k = 0; k < 2 * (size_t)c->m; k += 2) {
        th[k] = fmin(hi, fmax(lo, th[k]));
        th[k + 1] = fmin(3.9, fmax(-6.2, th[k + 1]));
    }
}

/* J^T J (n x n) and J^T r at th, J by forward differences; -1 on a failed residual */
static int normal_eq(const fitctx_t *c, const double *th, const double *r, double *jtj, double *jtr)
{
    const int n = 2 * c->m, nr = N_RES(c->F);
    static double J[MAX_TH][MAX_RES];
    for (int i = 0; i < n; ++i) {
        double t2[MAX_TH], r2[MAX_RES] = {0};
        memcpy(t2, th, sizeof(double) * (size_t)n);
        t2[i] += 1e-6;
        if (residual(c, t2, r2) != 0) return -1;
        for (int k = 0; k < nr; ++k) J[i][k] = (r2[k] - r[k]) / 1e-6;
    }
    for (int i = 0; i < n; ++i) {
        jtr[i] = 0;
        for (int k = 0; k < nr; ++k) jtr[i] += J[i][k] * r[k];
        for (int j = 0; j < n; ++j) {
            double s = 0;
            for (int k = 0; k < nr; ++k) s += J[i][k] * J[j][k];
            jtj[i * n + j] = s;
        }
    }
    return 0;
}

/* Levenberg-Marquardt from th (updated); the chi-square reached (INFINITY:
 * failed) and J^T J there */
static double levmar(const fitctx_t *c, double *th, double *jtj)
{
    const int n = 2 * c->m, nr = N_RES(c->F);
    double r[MAX_RES] = {0}, jtr[MAX_TH], lambda = 1e-3;
    clamp(c, th);
    if (residual(c, th, r) != 0) return INFINITY;
    double chi2 = sumsq(r, nr);
    for (int it = 0; it < 100; ++it) {
        if (normal_eq(c, th, r, jtj, jtr) != 0) return INFINITY;
        int accepted = 0;
        for (int tries = 0; tries < 10 && !accepted; ++tries) {
            double M[MAX_TH * MAX_TH], d[MAX_TH], t2[MAX_TH], r2[MAX_RES] = {0};
            memcpy(M, jtj, sizeof(double) * (size_t)(n * n));
            for (int i = 0; i < n; ++i) M[i * n + i] += lambda * (jtj[i * n + i] + 1e-12), d[i] = -jtr[i];
            if (LAPACKE_dposv(LAPACK_ROW_MAJOR, 'U', n, 1, M, n, d, 1) != 0) {
                lambda *= 10;
                continue;
            }
            for (int i = 0; i < n; ++i) t2[i] = th[i] + d[i];
            clamp(c, t2);
            const double c2 = residual(c, t2, r2) == 0 ? sumsq(r2, nr) : INFINITY;
            if (c2 < chi2) {
                const double gain = chi2 - c2;
                memcpy(th, t2, sizeof(double) * (size_t)n), memcpy(r, r2, sizeof(double) * (size_t)nr);
                chi2 = c2, lambda = fmax(lambda / 3, 1e-9), accepted = 1;
                if (gain < 1e-6 * chi2) it = 100;
            } else {
                lambda *= 4;
            }
        }
        if (!accepted) break;
    }
    return normal_eq(c, th, r, jtj, jtr) == 0 ? chi2 : INFINITY;
}

/* the best fit at c->m modes into th_best, from the starts: the order
 * below's best (prev, c->m - 1 modes; none for one mode) with one mode
 * more at each of 6 frequencies over the excited band and each of zeta
 * 0.05 and 0.3; 0, or -1 when none converged */
static int fit_order(const fitctx_t *c, const double *prev, double *th_best, double *chi2, double *jtj)
{
    enum { G = 6 };
    const tow_frf_t *F = c->F;
    const double f0 = F->f_hz[0], f1 = F->f_hz[F->n_lines - 1], zs[2] = {0.05, 0.3};
    const int n = 2 * c->m;
    *chi2 = INFINITY;
    for (int g = 0; g < G; ++g)
        for (int zi = 0; zi < 2; ++zi) {
            double th[MAX_TH], jj[MAX_TH * MAX_TH];
            if (c->m > 1) memcpy(th, prev, sizeof(double) * (size_t)(n - 2));
            th[n - 2] = log(2 * M_PI * f0 * pow(f1 / f0, (g + 0.5) / G)), th[n - 1] = log(zs[zi] / (1 - zs[zi]));
            const double x = levmar(c, th, jj);
            if (x < *chi2) {
                *chi2 = x;
                memcpy(th_best, th, sizeof(double) * (size_t)n), memcpy(jtj, jj, sizeof(double) * (size_t)(n * n));
            }
        }
    return isfinite(*chi2) ? 0 : -1;
}

int tow_frf_resolved(double period_s, double f_hz, double zeta) { return 2 * zeta * f_hz >= 1.0 / period_s; }

/* 1 when each of the m poles in th is resolved */
static int all_resolved(const tow_frf_t *F, const double *th, int m)
{
    for (int j = 0; j < m; ++j) {
        double wn, z;
        natural(th, j, &wn, &z);
        if (!tow_frf_resolved(F->period_s, wn / (2 * M_PI), z)) return 0;
    }
    return 1;
}

/* the modes of th with their intervals (J^T J's inverse times scale) into out */
static void report(const fitctx_t *c, const double *th, const double *jtj, double scale, tow_frf_fit_t *out)
{
    const int n = 2 * c->m;
    const tow_frf_t *F = c->F;
    double cov[MAX_TH * MAX_TH];
    memcpy(cov, jtj, sizeof(double) * (size_t)(n * n));
    const int inv = LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'U', n, cov, n) == 0 &&
                    LAPACKE_dpotri(LAPACK_ROW_MAJOR, 'U', n, cov, n) == 0;
    out->n_modes = 0;
    for (int j = 0; j < c->m; ++j) {
        const size_t jj = 2 * (size_t)j;
        double wn, z;
        natural(th, j, &wn, &z);
        const double x = th[jj + 1], f = wn / (2 * M_PI);
        if (!tow_frf_resolved(F->period_s, f, z) || f < F->f_hz[0] || f > F->f_hz[F->n_lines - 1]) continue;
        tow_ssi_mode_t *m = &out->mode[out->n_modes++];
        memset(m, 0, sizeof *m);
        m->f_hz = f, m->zeta = z;
        m->cycles = f * F->period_s * F->periods;
        m->zeta_floor_cov = NAN;
        m->order = 2 * c->m;
        const double sw = inv ? sqrt(cov[jj * (size_t)n + jj] * scale) : NAN;
        const double sx = inv ? sqrt(cov[(jj + 1) * (size_t)n + jj + 1] * scale) : NAN;
        m->f_lo_hz = f * exp(-1.645 * sw), m->f_hi_hz = f * exp(1.645 * sw);
        m->zeta_lo = 1.0 / (1.0 + exp(-(x - 1.645 * sx))), m->zeta_hi = 1.0 / (1.0 + exp(-(x + 1.645 * sx)));
        m->zeta_cov = (m->zeta_hi - m->zeta_lo) / (2 * 1.645 * z);
        /* an interval reaching below the lines' resolution: its width is not measured */
        m->status = isfinite(m->zeta_lo) && isfinite(m->zeta_hi) && tow_frf_resolved(F->period_s, f, m->zeta_lo) ? TOW_SSI_OK : TOW_SSI_SHORT;
    }
    /* by frequency (a few) */
    for (int i = 1; i < out->n_modes; ++i)
        for (int k = i; k > 0 && out->mode[k].f_hz < out->mode[k - 1].f_hz; --k) {
            const tow_ssi_mode_t t = out->mode[k];
            out->mode[k] = out->mode[k - 1], out->mode[k - 1] = t;
        }
}

/* c->wh from F's covariances: each line's lower Cholesky factor inverted; 0, or -1 */
static int whitening(const tow_frf_t *F, fitctx_t *c)
{
    const int n = 2 * F->n_ch;
    for (int l = 0; l < F->n_lines; ++l) {
        double M[4 * TOW_FRF_MAX_CH * TOW_FRF_MAX_CH];
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) M[i * n + j] = F->cov[l][i][j];
        if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', n, M, n) != 0 || LAPACKE_dtrtri(LAPACK_ROW_MAJOR, 'L', 'N', n, M, n) != 0)
            return -1;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) c->wh[l][i][j] = j <= i ? M[i * n + j] : 0.0;
    }
    return 0;
}

int tow_frf_fit(const tow_frf_t *F, tow_frf_fit_t *out, char *why, size_t whylen)
{
    memset(out, 0, sizeof *out);
    if (F->n_ch < 1 || F->n_ch > TOW_FRF_MAX_CH || F->n_lines < 3 || F->n_lines > TOW_FRF_MAX_LINES) {
        say(why, whylen, "bad frequency response");
        return -1;
    }
    static fitctx_t c;
    c.F = F;
    if (whitening(F, &c) != 0) {
        say(why, whylen, "the noise covariance is not positive definite (a channel without noise?)");
        return -1;
    }
    double th[TOW_FRF_MAX_MODES + 1][MAX_TH] = {{0}}, jtj[TOW_FRF_MAX_MODES + 1][MAX_TH * MAX_TH] = {{0}};
    int chosen = 0;
    for (int m = 1; m <= TOW_FRF_MAX_MODES; ++m) {
        c.m = m;
        out->dof[m] = N_RES(F) - F->n_ch * N_LIN(m) - 2 * m;
        if (out->dof[m] < 1 || fit_order(&c, th[m - 1], th[m], &out->chi2[m], jtj[m]) != 0) break;
        const int added = 2 + 2 * F->n_ch;
        if (m > 1 && !all_resolved(F, th[m], m)) break; /* a pole between the lines fits their noise */
        if (m == 1 || out->chi2[chosen] - out->chi2[m] > tow_vd_chi2_99(added)) chosen = m;
        else break;
    }
    if (!chosen) {
        say(why, whylen, "no fit converged");
        return -1;
    }
    c.m = chosen;
    report(&c, th[chosen], jtj[chosen], fmax(1.0, out->chi2[chosen] / out->dof[chosen]), out);
    return 0;
}
