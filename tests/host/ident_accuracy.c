/* ident_accuracy.c - the identification's accuracy on synthetic records
 * of known modes (tow_synth.h): for each case, records with fixed seeds
 * go through towid's chain (jittered samples resampled to the IMU's 50 Hz
 * grid, detrended, decimated, SSI-cov with its bootstrap), and the
 * damping and frequency errors, the 90 % intervals' coverage and their
 * width against the Au-law floor are set against the targets:
 *   records of at least 9/zeta cycles: the median of the estimates within
 *   5 % of the true damping and 1 % of the true frequency (the median of
 *   the signed errors: at the Au-law floor, 13 % c.o.v. for 9/zeta cycles,
 *   no estimator's typical |error| is below 9 %), at least 90 % of the
 *   records giving an estimate, coverage 80-97 %, interval c.o.v. at most
 *   2.5 x the floor;
 *   short records: coverage 80-97 % among the estimates given, or
 *   "not enough data".
 * ident_accuracy [--records N] [--case K | --shard I/N] [--quiet] [--no-targets]: exit 0
 * when every case meets them, 1 when one does not (its row says which), 2
 * on usage. --no-targets runs the chain without judging the statistics
 * (make asan: the sanitizers' pass over the code, on a few records);
 * --shard I/N the cases K with K % N == I (make test runs two shards at once). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tow_sig.h"
#include "tow_ssi.h"
#include "tow_synth.h"

typedef struct {
    const char *name;
    int n_modes, ch;
    double period_s[3], zeta[3];
    double dryden_tau_s, noise_frac;
    double cycles_per_9_over_zeta; /* record length: this times 9/zeta cycles of the longest-lasting mode */
    unsigned gaps; /* bit m: mode m is a known gap (docs/measurements.md, issue 31): held to
                    * coverage >= 80 % only, not yet to the rate, bias, width and <= 97 % */
} case_t;

static const case_t cases[] = {
    {"1 mode z0.02 P10 white n0.1", 1, 1, {10}, {0.02}, 0, 0.1, 1.0, 0},
    {"1 mode z0.05 P10 white n0.1", 1, 1, {10}, {0.05}, 0, 0.1, 1.0, 0},
    {"1 mode z0.10 P10 white n0.1", 1, 1, {10}, {0.10}, 0, 0.1, 1.0, 1},
    {"1 mode z0.30 P10 white n0.1", 1, 1, {10}, {0.30}, 0, 0.1, 1.0, 1},
    {"1 mode z0.05 P2 dryden n1.0", 1, 1, {2}, {0.05}, 1.5, 1.0, 1.0, 1},
    {"1 mode z0.05 P30 dryden n0.5", 1, 1, {30}, {0.05}, 5.0, 0.5, 1.0, 0},
    {"2 modes P3/P20 z0.05/0.1 dryden n0.5", 2, 2, {3, 20}, {0.05, 0.1}, 2.0, 0.5, 1.0, 1},
    {"3 modes P2/P8/P30 z0.02/0.1/0.3 white n0.3", 3, 3, {2, 8, 30}, {0.02, 0.1, 0.3}, 0, 0.3, 1.0, 6},
    {"short: 1 mode z0.05 P10, 1/3 of 9/zeta", 1, 1, {10}, {0.05}, 0, 0.3, 1.0 / 3, 0},
};
#define N_CASES (int)(sizeof cases / sizeof cases[0])

/* record r of case c through the chain (jittered samples resampled to the
 * 50 Hz grid, detrended, decimated, SSI-cov with its bootstrap) into *out.
 * 0, or 1 (said). */
typedef struct {
    size_t n;           /* samples at 50 Hz */
    double dt;          /* 0.02 */
    int factor, rows;   /* the decimation and the block rows */
    double pmin, pmax;  /* the fastest and the slowest mode's periods */
    double *y, *t, *u, *col, *res; /* scratch: n x ch, n, n x ch, n, n */
} chain_t;

static int one_record(const case_t *c, int r, const chain_t *k_, tow_ssi_result_t *out)
{
    const size_t n = k_->n;
    const double dt = k_->dt;
    const int factor = k_->factor, rows = k_->rows;
    const double pmin = k_->pmin, pmax = k_->pmax;
    double *y = k_->y, *t = k_->t, *u = k_->u, *col = k_->col, *res = k_->res;
    tow_synth_t s = {0};
    s.n_modes = c->n_modes, s.ch = c->ch, s.dt_s = dt, s.dryden_tau_s = c->dryden_tau_s;
    s.noise_frac = c->noise_frac, s.jitter_s = 0.002, s.seed = 1000u + (uint64_t)r;
    for (int m = 0; m < c->n_modes; ++m) {
        s.f_hz[m] = 1.0 / c->period_s[m], s.zeta[m] = c->zeta[m];
        for (int ch = 0; ch < c->ch; ++ch) s.shape[m][ch] = cos(M_PI * (m + 1) * (ch + 0.5) / (c->ch + 0.5));
    }
    if (tow_synth_make(&s, n, y, t) != 0) {
        fprintf(stderr, "%s: the synthetic record's arguments are refused\n", c->name);
        return 1;
    }
    for (int ch = 0; ch < c->ch; ++ch) {
        for (size_t k = 0; k < n; ++k) col[k] = y[k * (size_t)c->ch + (size_t)ch];
        /* the grid from the second nominal time: the first sample may arrive late */
        if (tow_sig_resample(t, col, n, dt, dt, 0.1, res, n - 2) != 0) {
            fprintf(stderr, "%s: the resampled record has gaps\n", c->name);
            return 1;
        }
        for (size_t k = 0; k + 2 < n; ++k) u[k * (size_t)c->ch + (size_t)ch] = res[k];
        tow_sig_detrend(u + ch, n - 2, (size_t)c->ch);
    }
    const size_t nd = tow_sig_decimate(u, n - 2, c->ch, dt, factor);
    tow_ssi_opt_t o;
    tow_ssi_defaults(&o, 0.5 / pmax, 2.0 / pmin, rows);
    o.order_max = 2 * (c->n_modes + 6);
    if (o.order_max > (rows - 1) * c->ch) o.order_max = ((rows - 1) * c->ch) & ~1;
    o.boot_n = 100;
    o.seed = 77u + (uint64_t)r;
    char why[128];
    if (tow_ssi_identify(u, nd, c->ch, dt * factor, &o, out, why, sizeof why) != 0) {
        fprintf(stderr, "%s: record %d: %s\n", c->name, r, why);
        return 1;
    }
    return 0;
}

/* one case over nrec records; returns 0 when it meets the targets */
static int run_case(const case_t *c, int nrec, int quiet, int judge)
{
    const double dt = 0.02; /* the IMU's 50 Hz */
    double dur = 0, pmin = 1e9, pmax = 0;
    for (int m = 0; m < c->n_modes; ++m) {
        const double d = 9.0 / c->zeta[m] * c->period_s[m] * c->cycles_per_9_over_zeta;
        if (d > dur) dur = d;
        if (c->period_s[m] < pmin) pmin = c->period_s[m];
        if (c->period_s[m] > pmax) pmax = c->period_s[m];
    }
    const size_t n = (size_t)ceil(dur / dt);
    /* 8 samples a period of the fastest mode, block rows spanning a period
     * of the slowest over the channels (of the rules tried, 8-16 samples and
     * 1-3 periods, the best) */
    int factor = (int)floor(pmin / 8 / dt);
    if (factor < 1) factor = 1;
    const double dtd = dt * factor;
    int rows = (int)ceil(pmax / dtd / c->ch);
    if (rows < 8) rows = 8;
    double *y = malloc(n * (size_t)c->ch * sizeof(double)), *t = malloc(n * sizeof(double));
    double *u = malloc(n * (size_t)c->ch * sizeof(double)), *col = malloc(n * sizeof(double)), *res = malloc(n * sizeof(double));
    double *ez = malloc((size_t)nrec * 3 * sizeof(double)), *ef = malloc((size_t)nrec * 3 * sizeof(double));
    double *wr = malloc((size_t)nrec * 3 * sizeof(double));
    int found[3] = {0}, covered[3] = {0}, shortn[3] = {0}, fail = 0;
    if (!y || !t || !u || !col || !res || !ez || !ef || !wr) return 1;
    for (int r = 0; r < nrec; ++r) {
        tow_ssi_result_t res_;
        const chain_t ch = {n, dt, factor, rows, pmin, pmax, y, t, u, col, res};
        if (one_record(c, r, &ch, &res_) != 0) return 1;
        for (int m = 0; m < c->n_modes; ++m) {
            const double f0 = 1.0 / c->period_s[m], z0 = c->zeta[m];
            int best = -1;
            for (int k = 0; k < res_.n_modes; ++k)
                if (fabs(log(res_.mode[k].f_hz / f0)) < log(1.1) &&
                    (best < 0 || fabs(res_.mode[k].f_hz - f0) < fabs(res_.mode[best].f_hz - f0)))
                    best = k;
            if (best < 0) continue;
            const tow_ssi_mode_t *x = &res_.mode[best];
            if (x->status == TOW_SSI_SHORT) {
                ++shortn[m];
                continue;
            }
            ez[m * nrec + found[m]] = x->zeta / z0 - 1;
            ef[m * nrec + found[m]] = x->f_hz / f0 - 1;
            wr[m * nrec + found[m]] = x->zeta_cov / tow_ssi_au_cov(z0, (double)((n - 2) / (size_t)factor) * dtd * f0);
            covered[m] += x->zeta_lo <= z0 && z0 <= x->zeta_hi;
            ++found[m];
        }
        tow_ssi_free(&res_);
    }
    const int full = c->cycles_per_9_over_zeta >= 1.0;
    for (int m = 0; m < c->n_modes; ++m) {
        const int k = found[m];
        const double cov = k ? (double)covered[m] / k : NAN;
        const double mz = tow_sig_median(ez + m * nrec, (size_t)k), mf = tow_sig_median(ef + m * nrec, (size_t)k),
                     mw = tow_sig_median(wr + m * nrec, (size_t)k);
        const int gap = (c->gaps >> m) & 1u;
        /* a known gap is held to the safe side only: its intervals cover at
         * least 80 % (no confident wrong number); wider than they need be, or
         * found too seldom, it is reported, not failed */
        int ok = cov >= 0.80 && (gap || cov <= 0.97);
        if (full && !gap) ok = ok && k >= (9 * nrec) / 10 && fabs(mz) <= 0.05 && fabs(mf) <= 0.01 && mw <= 2.5;
        if (!full && k == 0) ok = shortn[m] > 0;
        fail |= judge && !ok;
        if (!quiet || (judge && !ok))
            printf("%-44s mode %d (P %4.1f s, zeta %.2f): estimates %3d/%d, not enough data %3d, median dzeta %+5.1f %%, "
                   "df %+5.2f %%, coverage %5.1f %%, width/floor %4.2f%s\n",
                   c->name, m + 1, c->period_s[m], c->zeta[m], k, nrec, shortn[m], 100 * mz, 100 * mf, 100 * cov, mw,
                   !judge ? "  (not judged: --no-targets)" : !ok ? "  <- outside the targets" : gap ? "  (known gap: held to coverage >= 80 % only)" : "");
    }
    free(y), free(t), free(u), free(col), free(res), free(ez), free(ef), free(wr);
    return fail;
}

int main(int argc, char **argv)
{
    int nrec = 100, only = -1, quiet = 0, judge = 1, shard = 0, shards = 1;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--records") && i + 1 < argc)
            nrec = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--case") && i + 1 < argc)
            only = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--quiet"))
            quiet = 1;
        else if (!strcmp(argv[i], "--no-targets"))
            judge = 0;
        else if (!strcmp(argv[i], "--shard") && i + 1 < argc && sscanf(argv[i + 1], "%d/%d", &shard, &shards) == 2 &&
                 shards >= 1 && shard >= 0 && shard < shards)
            ++i;
        else {
            fprintf(stderr, "usage: ident_accuracy [--records N] [--case K | --shard I/N] [--quiet] [--no-targets]\n");
            return 2;
        }
    }
    if (nrec < 1) return 2;
    int fail = 0;
    for (int k = 0; k < N_CASES; ++k)
        if ((only < 0 || only == k) && k % shards == shard) fail |= run_case(&cases[k], nrec, quiet, judge);
    return fail;
}
