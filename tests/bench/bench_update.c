/* bench_update - one full advisory update, table path (firmware core) vs
 * the exact double path (host_sim/ref/ref_advise.c, no tables).
 *
 *   bench_update table|exact N [case]   N updates over a fixed input set
 *   bench_update time                   median ns per update, both paths
 *   bench_update watch|watchnofit|signal N   N samples of the damping watch
 *                                       (with fits, without, the signal alone)
 *
 * Input set: the example body, airspeed 30..80 m/s, cable 20..200 m moving
 * slowly, as a sortie would. case "full" instead takes a body so stable
 * that no column of the table is unstable (the scan runs to the bottom of
 * the table: the most work the table path does).
 */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "example_config.h"
#include "tow_advisor.h"
#include "tow_watch.h"
#include "ref_advise.h"

static tow_config_t cfg;
static volatile float sink;

/* triangle waves: airspeed 30..80..30 m/s in 0.5 m/s steps, cable
 * 20..200..20 m in 0.5 m steps (5 m/s at 10 Hz: no length jump) */
static float tri(int i, int half, float lo, float step)
{
    int k = i % (2 * half);
    return lo + step * (float)(k < half ? k : 2 * half - k);
}

static void inputs(int i, float *v, float *s)
{
    *v = tri(i, 100, 30.0f, 0.5f);
    *s = tri(i, 360, 20.0f, 0.5f);
}

/* the table path's inputs made before it runs (one period of both waves),
 * so that its count is the core's: set_input twice and the update */
#define WAVE_N 3600
static float wave_v[WAVE_N], wave_s[WAVE_N];

static void make_waves(void)
{
    for (int i = 0; i < WAVE_N; ++i) inputs(i, &wave_v[i], &wave_s[i]);
}

static void run_table(int n)
{
    tow_adv_t a;
    tow_advisory_t o;
    if (tow_adv_init(&a, &cfg, NULL) != TOW_OK) {
        fprintf(stderr, "bench_update: configuration refused\n");
        exit(1);
    }
    uint32_t t = 1000u;
    for (int i = 0, k = 0; i < n; ++i, t += 100u) {
        tow_adv_set_input(&a, TOW_IN_TAS, wave_v[k], t);
        tow_adv_set_input(&a, TOW_IN_CABLE, wave_s[k], t);
        if (++k == WAVE_N) k = 0;
        tow_adv_update(&a, t, &o);
        if (o.command == TOW_CMD_INVALID) {
            fprintf(stderr, "bench input %d gave INVALID (flags 0x%x)\n", i, (unsigned)o.flags);
            exit(1);
        }
        sink += o.s_min_m;
    }
}

static void run_exact(int n)
{
    for (int i = 0; i < n; ++i) {
        float v, s;
        ref_advice_t x;
        inputs(i, &v, &s);
        ref_advise(&cfg, s, v, 1.225, &x);
        sink += (float)x.s_min_m;
    }
}

/* the damping watch: n samples at 50 Hz of a 0.15 Hz mode (damping 0.03,
 * an AR(2) in float from a xorshift) into a watch tuned to it with a
 * window_s window (feed false: the signal alone, whose cost the bench
 * subtracts). Prints the fits done. */
static void run_watch(int n, float window_s, bool feed)
{
    static tow_watch_t w;
    uint32_t s = 0x2545F491u;
    float x1 = 0.0f, x2 = 0.0f;
    const float a1 = 1.99851457f, a2 = -0.998869666f; /* poles exp(s / 50 Hz) of 0.15 Hz, zeta 0.03 */
    if (tow_watch_init(&w, 50.0f, window_s, 0.02f, 0.0f) != TOW_OK || tow_watch_tune(&w, 0.15f) != TOW_OK) {
        fprintf(stderr, "bench_update: the watch refused its set-up\n");
        exit(1);
    }
    for (int i = 0; i < n; ++i) {
        float e = -2.0f, x;
        for (int j = 0; j < 4; ++j) {
            s ^= s << 13, s ^= s >> 17, s ^= s << 5;
            e += (float)(s >> 8) * (1.0f / 16777216.0f);
        }
        x = a1 * x1 + a2 * x2 + e;
        x2 = x1, x1 = x;
        if (feed) {
            (void)tow_watch_sample(&w, 9.80665f + 0.001f * x, 20u * (uint32_t)i);
        } else {
            sink += x;
        }
    }
    printf("fits %u estimates %u, now %s (zeta %.4f)\n", (unsigned)w.fits, (unsigned)w.estimates, tow_watch_reason_name(w.reason), (double)w.zeta);
}

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median_ns(void (*f)(int), int reps, int per)
{
    double *t = malloc(sizeof(double) * (size_t)reps);
    for (int r = 0; r < reps; ++r) {
        double t0 = now_ns();
        f(per);
        t[r] = (now_ns() - t0) / per;
    }
    qsort(t, (size_t)reps, sizeof t[0], cmp);
    double m = t[reps / 2];
    free(t);
    return m;
}

int main(int argc, char **argv)
{
    example_config(&cfg);
    make_waves();
    cfg.margin = 0.1f;
    cfg.drum_length_m = 2000.0f;
    if (argc > 3 && strcmp(argv[3], "full") == 0) {
        cfg.cma = -5.0f; /* mu m_w ~ 900: every column stable, the scan runs to the bottom */
        cfg.czw = 1.0f;
    }
    if (argc > 3 && strcmp(argv[3], "box") == 0) { /* the sortie mix with +-15 % on every coefficient */
        cfg.tol_cd = cfg.tol_czw = cfg.tol_cma = cfg.tol_cmq = cfg.tol_inertia = 0.15f;
    }
    if (argc >= 3 && strcmp(argv[1], "table") == 0) {
        run_table(atoi(argv[2]));
    } else if (argc >= 3 && strcmp(argv[1], "watch") == 0) { /* window 600 s: fits every 75 s */
        run_watch(atoi(argv[2]), 600.0f, true);
    } else if (argc >= 3 && strcmp(argv[1], "watchnofit") == 0) { /* blocks of 900 s: no fit in 45,000 samples */
        run_watch(atoi(argv[2]), 7200.0f, true);
    } else if (argc >= 3 && strcmp(argv[1], "signal") == 0) {
        run_watch(atoi(argv[2]), 600.0f, false);
    } else if (argc >= 3 && strcmp(argv[1], "exact") == 0) {
        run_exact(atoi(argv[2]));
    } else if (argc >= 2 && strcmp(argv[1], "time") == 0) {
        double tt = median_ns(run_table, 41, 200), te = median_ns(run_exact, 9, 4);
        printf("median ns per update: table %.0f, exact %.0f, ratio %.0f\n", tt, te, te / tt);
    } else {
        fprintf(stderr, "usage: bench_update table|exact N [full|box] | watch|watchnofit|signal N | time\n");
        return 2;
    }
    return 0;
}
