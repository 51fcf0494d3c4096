/* watch_accuracy.c - the damping watch (firmware/tow_watch.h) on synthetic
 * records of known modes (host_sim/ident/tow_synth.h): the towed body's
 * three (a pendulum mode at 0.4 of the bowing frequency, zeta 0.043; the
 * bowing mode; a pitching mode at 5.6 times it, zeta 0.1), each forced by
 * its own white or Dryden noise and seen as an acceleration (its shape
 * the square of its frequency over the bowing mode's; the pitching
 * mode's a tenth of that), white or
 * Dryden forcing, sensor noise, CAN jitter; the watch tuned 10 % off the
 * true bowing frequency (a model that is not quite right). Each record
 * runs until the watch's first estimate of a full window and a further
 * quarter window; its latest estimate is judged:
 *   the median of the signed damping errors and of the frequency errors;
 *   the coverage of the two-sided 90 % interval zeta +- t s and of the
 *   lower bound zeta_lo alone (a 95 % one-sided bound);
 *   the jackknife's c.o.v. against Au's floor 1 / sqrt(2 pi zeta N_cycles).
 * The targets (docs/watch.md): an estimate in at least 90 % of the
 * records (the rest say why: a weak mode, a wide spread); the median
 * damping error within 20 % (the window holds at most 9/zeta cycles: the
 * Au floor's c.o.v. is 19-30 % there, so the median carries the
 * correlation's finite-record bias) and the median frequency error within
 * 1 %; the lower bound at or below the true damping in at least 90 % of
 * the records; the interval's coverage 80-99 %.
 * watch_accuracy [--records N] [--case K | --shard I/N] [--quiet] [--no-targets]: exit 0
 * when every case meets them, 1 when one does not (its row says which), 2
 * on usage; --shard I/N the cases K with K % N == I (make test runs two
 * shards at once); --no-targets runs without judging (make asan). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ar2.h"
#include "tow_synth.h"
#include "tow_watch.h"

typedef struct {
    const char *name;
    double period_s, zeta;
    double dryden_tau_s, noise_frac;
    double window_s;
    bool judged; /* false: measured and printed, not held to the targets (a stated gap) */
} case_t;

static const case_t cases[] = {
    {"bowing z0.02 P6.7 white n0.3 w600", 6.7, 0.02, 0, 0.3, 600, true},
    {"bowing z0.02 P6.7 dryden n0.3 w600", 6.7, 0.02, 2.0, 0.3, 600, true},
    {"bowing z0.02 P6.7 white n1.0 w600", 6.7, 0.02, 0, 1.0, 600, true},
    {"bowing z0.05 P6.7 white n0.3 w600", 6.7, 0.05, 0, 0.3, 600, true},
    {"bowing z0.05 P2 dryden n0.3 w300", 2.0, 0.05, 1.0, 0.3, 300, true},
    {"bowing z0.05 P20 white n0.3 w1800", 20.0, 0.05, 0, 0.3, 1800, true},
    {"bowing z0.05 P6.7 white n0.3 w400", 6.7, 0.05, 0, 0.3, 400, false},
    {"bowing z0.10 P6.7 white n0.3 w600", 6.7, 0.10, 0, 0.3, 600, true},
    {"bowing z0.30 P6.7 white n0.3 w600", 6.7, 0.30, 0, 0.3, 600, false},
};
#define N_CASES (int)(sizeof cases / sizeof cases[0])

typedef struct {
    bool given;
    tow_watch_reason_t reason;
    double zeta, lo, sd, f;
} est_t;

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return n == 0 ? NAN : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

/* record r of case c through the watch: its latest estimate */
static int run_record(const case_t *c, int r, est_t *e)
{
    const double fs = 50.0, fb = 1.0 / c->period_s;
    const size_t n = (size_t)((c->window_s * 1.4 + 60.0) * fs);
    tow_synth_t s = {0};
    tow_watch_t *w = malloc(sizeof *w);
    double *y = malloc(n * sizeof *y), *t = malloc(n * sizeof *t);
    int rc = 0;
    memset(e, 0, sizeof *e);
    s.n_modes = 3, s.ch = 1, s.dt_s = 1.0 / fs;
    s.f_hz[0] = 0.4 * fb, s.zeta[0] = 0.043, s.shape[0][0] = 0.4 * 0.4;
    s.f_hz[1] = fb, s.zeta[1] = c->zeta, s.shape[1][0] = 1.0;
    s.f_hz[2] = 5.6 * fb, s.zeta[2] = 0.1, s.shape[2][0] = 0.1 * 5.6 * 5.6;
    if (s.f_hz[2] > fs / 4.5) {
        s.n_modes = 2;
    }
    s.dryden_tau_s = c->dryden_tau_s, s.noise_frac = c->noise_frac;
    s.jitter_s = 0.004, s.seed = 5000u + (uint64_t)r;
    if (w == NULL || y == NULL || t == NULL || tow_synth_make(&s, n, y, t) != 0 ||
        tow_watch_init(w, (float)fs, (float)c->window_s, 0.02f, 0.0f) != TOW_OK ||
        tow_watch_tune(w, (float)(1.1 * fb)) != TOW_OK) {
        fprintf(stderr, "watch_accuracy: cannot set up record %d of %s\n", r, c->name);
        rc = 1;
    } else {
        for (size_t k = 0; k < n; ++k) {
            /* gravity on the channel, as the IMU reports it */
            const uint32_t t_ms = (uint32_t)lround(t[k] * 1000.0);
            (void)tow_watch_sample(w, (float)(9.80665 + y[k]), t_ms);
        }
        e->reason = w->reason;
        if (w->reason == TOW_WATCH_OK) {
            e->given = true;
            e->zeta = w->zeta, e->lo = w->zeta_lo, e->sd = w->zeta_sd, e->f = w->f_hz;
        }
    }
    free(w), free(y), free(t);
    return rc;
}

static bool judge = true; /* --no-targets: run, print, do not judge (make asan) */

static int run_case(int ci, int records, bool quiet)
{
    const case_t *c = &cases[ci];
    const double fb = 1.0 / c->period_s;
    double *dz = malloc((size_t)records * sizeof *dz), *df = malloc((size_t)records * sizeof *df);
    double *cv = malloc((size_t)records * sizeof *cv);
    int given = 0, lo_ok = 0, in_ok = 0, fail = 0, why_not[TOW_WATCH_REASONS] = {0};
    const double au = 1.0 / sqrt(2.0 * M_PI * c->zeta * fb * c->window_s);
    for (int r = 0; r < records; ++r) {
        est_t e;
        if (run_record(c, r, &e) != 0) {
            free(dz), free(df), free(cv);
            return 2;
        }
        if (!e.given) {
            why_not[e.reason]++;
            continue;
        }
        dz[given] = e.zeta / c->zeta - 1.0;
        df[given] = e.f / fb - 1.0;
        cv[given] = e.sd / c->zeta;
        lo_ok += e.lo <= c->zeta;
        in_ok += fabs(e.zeta - c->zeta) <= 1.895 * e.sd;
        ++given;
    }
    {
        const double mz = median(dz, given), mf = median(df, given), mc = median(cv, given);
        const double cov_lo = (double)lo_ok / (given ? given : 1), cov = (double)in_ok / (given ? given : 1);
        char why[400] = "";
        if (given < records) {
            strcat(why, given * 10 < records * 9 ? " fewer than 90 % gave an estimate (" : " (no estimate:");
            for (int k = 0; k < TOW_WATCH_REASONS; ++k)
                if (why_not[k]) sprintf(why + strlen(why), " %s %d", tow_watch_reason_name((tow_watch_reason_t)k), why_not[k]);
            strcat(why, ");");
        }
        const bool few = given * 10 < records * 9;
        if (!(fabs(mz) <= 0.20)) strcat(why, " damping median off by more than 20 %;");
        if (!(fabs(mf) <= 0.01)) strcat(why, " frequency median off by more than 1 %;");
        if (!(cov_lo >= 0.90)) strcat(why, " lower bound above the truth in more than 10 %;");
        if (!(cov >= 0.80 && cov <= 0.99)) strcat(why, " interval coverage outside 80-99 %;");
        fail = judge && c->judged && (few || strchr(why, '%') != NULL);
        if (!quiet || fail) {
            printf("%-38s given %3d/%3d  dzeta %+6.1f %%  df %+5.2f %%  lo<=true %5.1f %%  "
                   "cover %5.1f %%  c.o.v. %.2f (Au %.2f)  %s%s\n",
                   c->name, given, records, 100 * mz, 100 * mf, 100 * cov_lo, 100 * cov, mc, au,
                   !judge ? "--no-targets:" : c->judged ? (fail ? "FAIL:" : "ok") : "measured, not judged:", why);
        }
    }
    free(dz), free(df), free(cv);
    return fail;
}

/* ---- the alarm: detection on a falling damping, none at a steady 0.05 ----
 * One mode of 0.15 Hz (the watch tuned 10 % off) as an AR(2) whose poles
 * follow zeta(t) sample by sample, driven by white noise, with white
 * sensor noise of 30 % of its RMS at zeta 0.05, at 50 Hz, into the watch
 * with the default [watch] (900 s, zeta_alarm 0.02, min_cycles 60). */
typedef double (*zeta_of_t)(double t_s);

static double ramp(double t)      /* 0.1 for 1000 s, to 0 over 600 s, then 0 */
{
    return t < 1000.0 ? 0.1 : t < 1600.0 ? 0.1 * (1.0 - (t - 1000.0) / 600.0) : 0.0;
}
static double steady(double t) { (void)t; return 0.05; }

static unsigned long long xs;
static double gauss(void)
{
    double u1, u2;
    xs ^= xs << 13, xs ^= xs >> 7, xs ^= xs << 17;
    u1 = ((double)(xs >> 11) + 1.0) / 9007199254740993.0;
    xs ^= xs << 13, xs ^= xs >> 7, xs ^= xs << 17;
    u2 = (double)(xs >> 11) / 9007199254740992.0;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

/* seconds of flight; returns the first alarm's time (-1: none) and counts
 * the alarms (sets published with flag 22) in *alarms */
static double fly(zeta_of_t zeta_at, double seconds, unsigned long long seed, int *alarms)
{
    static tow_watch_t w;
    const double f = 0.15, dt = 0.02, om = 2.0 * M_PI * f;
    /* the sensor noise: 30 % of the mode's RMS at zeta 0.05 (unit innovations) */
    const double noise = 0.3 / sqrt(4.0 * 0.05 * om * dt * om * dt * om * dt) * om * dt;
    ar2_t a = {0.0, 0.0};
    double first = -1.0;
    xs = seed;
    *alarms = 0;
    if (tow_watch_init(&w, 50.0f, 900.0f, 0.02f, 60.0f) != TOW_OK || tow_watch_tune(&w, (float)(1.1 * f)) != TOW_OK)
        return -2.0;
    for (long k = 0; k < (long)(seconds / dt); ++k) {
        const double t = (double)k * dt, z = fmax(zeta_at(t), 0.0005);
        const double x = ar2_next(&a, ar2_radius(om, z, dt), ar2_angle(om, z, dt), gauss());
        if (tow_watch_sample(&w, (float)(9.80665 + 1e-3 * (x + noise * gauss())), (uint32_t)llround(t * 1000.0)) &&
            tow_watch_alarm(&w)) {
            ++*alarms;
            if (first < 0.0) first = t;
        }
    }
    return first;
}

/* the targets: every ramp flagged within DETECT_CYCLES periods of the true
 * damping crossing 0.02 (at 1480 s), never before 0.05 (at 1300 s); no
 * alarm in 10 hours at 0.05 in any of the records */
#define DETECT_CYCLES 150.0
static int run_alarm(int records, bool quiet)
{
    double worst = 0.0, sum = 0.0;
    int missed = 0, early = 0, falses = 0, bad = 0;
    for (int r = 0; r < records; ++r) {
        int n;
        const double t = fly(ramp, 3100.0, 0x9E3779B97F4A7C15ull + 7919ull * (unsigned long long)r, &n);
        if (t < 0.0) {
            ++missed;
        } else if (t < 1300.0) {
            ++early;
        } else {
            const double cyc = (t - 1480.0) * 0.15;
            worst = fmax(worst, cyc), sum += cyc;
        }
    }
    for (int r = 0; r < records; ++r) {
        int n;
        (void)fly(steady, 36000.0, 0xD1B54A32D192ED03ull + 104729ull * (unsigned long long)r, &n);
        falses += n;
    }
    bad = judge && (missed || early || worst > DETECT_CYCLES || falses);
    if (!quiet || bad)
        printf("alarm: a damping ramped from 0.1 to 0 over 600 s, %d records: flag 22 %.0f cycles after the true "
               "damping crossed 0.02 at the most (mean %.0f; target %.0f), %d missed, %d before 0.05; "
               "%d hours at 0.05: %d false alarms  %s\n",
               records, worst, records > missed + early ? sum / (records - missed - early) : NAN, DETECT_CYCLES, missed,
               early, 10 * records, falses, !judge ? "--no-targets" : bad ? "FAIL" : "ok");
    return bad;
}

int main(int argc, char **argv)
{
    int records = 100, only = -1, bad = 0, shard = 0, shards = 1;
    bool quiet = false;
    for (int i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--records") == 0 && i + 1 < argc) {
            records = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--case") == 0 && i + 1 < argc) {
            only = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--shard") == 0 && i + 1 < argc &&
                   sscanf(argv[i + 1], "%d/%d", &shard, &shards) == 2 && shards >= 1 && shard >= 0 && shard < shards) {
            ++i;
        } else if (strcmp(argv[i], "--no-targets") == 0) {
            judge = false;
        } else if (strcmp(argv[i], "--quiet") == 0) {
            quiet = true;
        } else {
            fprintf(stderr, "usage: watch_accuracy [--records N] [--case K | --shard I/N] [--quiet] [--no-targets]\n");
            return 2;
        }
    }
    if (records < 1 || only >= N_CASES) {
        fprintf(stderr, "watch_accuracy: --records must be >= 1 and --case below %d\n", N_CASES);
        return 2;
    }
    for (int ci = 0; ci < N_CASES; ++ci) {
        if ((only < 0 && ci % shards == shard) || ci == only) {
            const int r = run_case(ci, records, quiet);
            if (r == 2) return 2;
            bad += r;
        }
    }
    /* the alarm's case after the others (the last shard) */
    if (only < 0 && shard == shards - 1) bad += run_alarm(records < 10 ? records : 10, quiet);
    return bad ? 1 : 0;
}
