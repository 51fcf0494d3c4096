/* test_watch.c - the damping watch (firmware/tow_watch.h): its contract
 * (arguments, tuning, every fault and its reason), its estimate on a
 * random record of one known mode (an AR(2) process whose poles are the
 * mode's exactly), its alarm, and its place in tow_app (frames 207-209,
 * flag 22, the IMU's frames making no evaluation). Accuracy over many
 * records: tests/host/watch_accuracy.c. */
#include "tcheck.h"

#include <string.h>

#include "ar2.h"
#include "example_config.h"
#include "tow_app.h"
#include "tow_watch.h"

#define FS_HZ 50.0f

/* a standard normal deviate (Box-Muller over the test's xorshift) */
static double normal(unsigned long long *s)
{
    const double u1 = ((double)tc_xorshift(s) + 1.0) / 4294967297.0;
    const double u2 = (double)tc_xorshift(s) / 4294967296.0;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

/* one mode of frequency f_hz and damping zeta sampled at 50 Hz (ar2.h)
 * plus white sensor noise of noise_frac of its RMS, around 9.81 (gravity) */
typedef struct {
    ar2_t x;
    double r, th, noise_sd;
    unsigned long long rng;
} mode_t;

static void mode_init(mode_t *m, double f_hz, double zeta, double noise_frac, unsigned long long seed)
{
    const double w = 2.0 * M_PI * f_hz, dt = 1.0 / FS_HZ;
    m->r = ar2_radius(w, zeta, dt), m->th = ar2_angle(w, zeta, dt);
    const double a1 = 2.0 * m->r * cos(m->th), a2 = -m->r * m->r;
    m->x.x1 = m->x.x2 = 0.0;
    m->rng = seed;
    /* the AR(2) variance for unit innovations: (1 - a2) / ((1 + a2)((1 - a2)^2 - a1^2)) */
    m->noise_sd = noise_frac * sqrt((1.0 - a2) / ((1.0 + a2) * ((1.0 - a2) * (1.0 - a2) - a1 * a1)));
    for (int k = 0; k < 200000; ++k) (void)ar2_next(&m->x, m->r, m->th, normal(&m->rng)); /* stationary first */
}

static float mode_next(mode_t *m)
{
    const double x = ar2_next(&m->x, m->r, m->th, normal(&m->rng));
    return (float)(9.81 + 0.01 * (x + m->noise_sd * normal(&m->rng)));
}

/* feeds seconds of the mode at 50 Hz from *t_ms on */
static void feed(tow_watch_t *w, mode_t *m, double seconds, uint32_t *t_ms)
{
    for (long k = 0; k < (long)(seconds * FS_HZ); ++k) {
        (void)tow_watch_sample(w, mode_next(m), *t_ms);
        *t_ms += 20u;
    }
}

static void test_contract(void **state)
{
    (void)state;
    tow_watch_t w;
    assert_int_equal(tow_watch_init(NULL, FS_HZ, 600, 0.02f, 60), TOW_ERR_ARG);
    assert_int_equal(tow_watch_init(&w, 0.0f, 600, 0.02f, 60), TOW_ERR_ARG);
    assert_int_equal(tow_watch_init(&w, FS_HZ, NAN, 0.02f, 60), TOW_ERR_ARG);
    assert_int_equal(tow_watch_init(&w, FS_HZ, 600, -0.1f, 60), TOW_ERR_ARG);
    assert_int_equal(tow_watch_init(&w, FS_HZ, 600, 0.02f, -1), TOW_ERR_ARG);
    assert_int_equal(w.reason, TOW_WATCH_OFF);
    assert_false(tow_watch_alarm(&w));
    assert_false(tow_watch_alarm(NULL));
    assert_int_equal(tow_watch_init(&w, FS_HZ, 600, 0.02f, 60), TOW_OK);
    /* untuned: samples counted, nothing else */
    for (uint32_t k = 0; k < 1000u; ++k) assert_false(tow_watch_sample(&w, 9.81f, 20u * k));
    assert_int_equal(w.samples, 1000);
    assert_int_equal(w.reason, TOW_WATCH_OFF);
    assert_true(isnan(w.zeta) && isnan(w.zeta_lo) && isnan(w.f_hz));
    /* tuning: bad frequencies refused, the tuning kept */
    assert_int_equal(tow_watch_tune(NULL, 0.15f), TOW_ERR_ARG);
    assert_int_equal(tow_watch_tune(&w, NAN), TOW_ERR_RANGE);
    assert_int_equal(tow_watch_tune(&w, -0.15f), TOW_ERR_RANGE);
    assert_int_equal(tow_watch_tune(&w, INFINITY), TOW_ERR_RANGE);
    assert_int_equal(tow_watch_tune(&w, FS_HZ / 16.0f * 1.01f), TOW_ERR_RANGE); /* no room to decimate */
    assert_int_equal(tow_watch_tune(&w, 1e-30f), TOW_ERR_RANGE);                /* a decimation of 6e30 */
    assert_false(w.tuned);
    assert_int_equal(tow_watch_tune(&w, 0.15f), TOW_OK);
    assert_true(w.tuned);
    assert_int_equal(w.reason, TOW_WATCH_FILLING);
    assert_int_equal(w.decim, 42); /* 50 / (8 x 0.15) = 41.7 */
    /* within 1.25 of the tuning: kept; beyond: retuned, counted */
    assert_int_equal(tow_watch_tune(&w, 0.18f), TOW_OK);
    assert_true(w.f_t_hz == 0.15f);
    assert_int_equal(tow_watch_tune(&w, 0.2f), TOW_OK);
    assert_true(w.f_t_hz == 0.2f);
    assert_int_equal(w.resets[TOW_WATCH_RETUNED], 1);
    /* a window too short for the frequency: 60 s at 0.01 Hz is 0.6 periods */
    assert_int_equal(tow_watch_init(&w, FS_HZ, 60, 0.02f, 0), TOW_OK);
    assert_int_equal(tow_watch_tune(&w, 0.01f), TOW_ERR_RANGE);
    assert_false(w.tuned);
    assert_string_equal(tow_watch_reason_name(TOW_WATCH_OK), "ok");
    assert_string_equal(tow_watch_reason_name(TOW_WATCH_SPIKE_SEEN), "spike");
    assert_string_equal(tow_watch_reason_name(TOW_WATCH_REASONS), "?");
}

/* a 0.15 Hz mode, the watch tuned 10 % off: the estimates after a window
 * and after one more block (the alarm's second estimate in a row) */
static void run_mode(tow_watch_t *w, double zeta, unsigned long long seed, uint32_t *t_ms)
{
    mode_t m;
    mode_init(&m, 0.15, zeta, 0.3, seed);
    assert_int_equal(tow_watch_init(w, FS_HZ, 600, 0.02f, 60), TOW_OK);
    assert_int_equal(tow_watch_tune(w, 0.165f), TOW_OK);
    feed(w, &m, 590.0, t_ms);
    assert_int_equal(w->reason, TOW_WATCH_FILLING); /* 8 blocks of 75 s and the filters' settling */
    feed(w, &m, 60.0, t_ms);
    assert_int_equal(w->estimates + (w->reason != TOW_WATCH_OK), 1); /* one set of fits done */
    /* the fits found the mode 10 % from f_t: the energy's band moved there */
    assert_int_equal(w->relocks, 1);
    CHECK_REL(w->env_f_hz, 0.15 * sqrt(1.0 - zeta * zeta), 0.01, "the energy's band at the measured frequency");
    assert_false(tow_watch_alarm(w));                                 /* one estimate: never an alarm */
    feed(w, &m, 76.0, t_ms);
}

static void test_estimate(void **state)
{
    (void)state;
    static tow_watch_t w;
    const double zetas[] = {0.01, 0.03, 0.08};
    for (int i = 0; i < 3; ++i) {
        uint32_t t = 1000u;
        run_mode(&w, zetas[i], 0x9e3779b97f4a7c15ull + (unsigned long long)i, &t);
        assert_int_equal(w.reason, TOW_WATCH_OK);
        print_message("zeta %.2f: estimate %.4f, lower bound %.4f, sd %.4f, %.4f Hz, amplitude %.3f\n", zetas[i],
                      (double)w.zeta, (double)w.zeta_lo, (double)w.zeta_sd, (double)w.f_hz, (double)w.win_amp);
        /* a single record of 90 periods: within 3 x the Au-law floor's c.o.v.
         * 1 / sqrt(2 pi zeta N) (0.45 at 0.08, 0.73 at 0.03; a factor 2 fails both) */
        CHECK_REL(w.zeta, zetas[i], 3.0 / sqrt(2.0 * M_PI * zetas[i] * 90.0), "zeta %.2f", zetas[i]);
        CHECK_REL(w.f_hz, 0.15 * sqrt(1.0 - zetas[i] * zetas[i]), 0.01, "frequency at zeta %.2f", zetas[i]);
        assert_true(w.zeta_lo < w.zeta && w.zeta_lo <= zetas[i]);
        assert_true(w.zeta_sd > 0.0f && w.zeta_sd < w.zeta); /* c.o.v. below 1: 2.4 x the floor at 0.01 */
        assert_int_equal(w.fits, 18);
        assert_int_equal(w.estimates, 2);
        /* the alarm: below 0.02 only */
        assert_int_equal(tow_watch_alarm(&w), zetas[i] < 0.02);
    }
    /* too few periods for min_cycles: no estimate, said */
    {
        uint32_t t = 0u;
        mode_t m;
        mode_init(&m, 0.15, 0.03, 0.3, 7u);
        assert_int_equal(tow_watch_init(&w, FS_HZ, 600, 0.02f, 100), TOW_OK);
        assert_int_equal(tow_watch_tune(&w, 0.15f), TOW_OK);
        feed(&w, &m, 650.0, &t);
        assert_int_equal(w.reason, TOW_WATCH_FEW_CYCLES);
        assert_true(isnan(w.zeta));
        assert_false(tow_watch_alarm(&w));
    }
    /* white noise alone: no mode near f_t, or a heavily damped one; never an alarm */
    {
        unsigned long long s = 99u;
        uint32_t t = 0u;
        assert_int_equal(tow_watch_init(&w, FS_HZ, 600, 0.02f, 60), TOW_OK);
        assert_int_equal(tow_watch_tune(&w, 0.15f), TOW_OK);
        for (long k = 0; k < 650L * 50L; ++k, t += 20u) (void)tow_watch_sample(&w, (float)(9.81 + 0.01 * normal(&s)), t);
        print_message("white noise: %s, amplitude %.4f\n", tow_watch_reason_name(w.reason), (double)w.win_amp);
        assert_true(w.reason != TOW_WATCH_OK || w.zeta > 0.2f);
        assert_false(tow_watch_alarm(&w));
    }
}

/* a 0.6 Hz mode whose frequency wanders as gusts move it (5 % RMS, an
 * Ornstein-Uhlenbeck process of 6 s memory: moderate turbulence on towsim's
 * flights, docs/watch.md): the AR(2) recursion with its angle moved
 * sample by sample, 1300 s (4 estimates after the first window) of each of
 * 20 records. The correlation's root reads the peak's width, two to five
 * times the damping here; the energy's decay does not widen. Held: the
 * roots' median above twice the truth; the energy's median within 40 %
 * of it (measured +24 % over 180 windows of such records: the least
 * squares over few lags; a single window's c.o.v. about 0.3); the latest
 * estimate the energy's in at least 12 records (measured 14), the alarm
 * holding in at least 5 (measured 7: at 0.015 a window's energy reads
 * above 0.02 about half the time; from the roots alone, none). */
static void wander_record(tow_watch_t *w, unsigned long long seed, double *root, double *energy, int *env, int *alarm)
{
    const double f = 0.6, zeta = 0.015, sd = 0.05, tau_s = 6.0, dt = 1.0 / FS_HZ;
    const double wn = 2.0 * M_PI * f, r = ar2_radius(wn, zeta, dt), a_ou = exp(-dt / tau_s);
    ar2_t a = {0.0, 0.0};
    double d = 0.0;
    uint32_t t = 0u;
    assert_int_equal(tow_watch_init(w, FS_HZ, 900, 0.02f, 60), TOW_OK);
    assert_int_equal(tow_watch_tune(w, (float)f), TOW_OK);
    for (long k = -100000; k < (long)(1300.0 * FS_HZ); ++k) {
        d = a_ou * d + sd * sqrt(1.0 - a_ou * a_ou) * normal(&seed);
        const double x = ar2_next(&a, r, wn * (1.0 + d) * dt, normal(&seed)); /* the angle without sqrt(1 - zeta^2) */
        if (k >= 0) {
            t += 20u;
            (void)tow_watch_sample(w, (float)(9.81 + 0.01 * x), t);
        }
    }
    assert_int_equal(w->relocks, 0); /* tuned at the mode: the band stays */
    *root = w->win_zeta;
    *energy = w->env_zeta;
    *env += w->zeta == w->env_zeta && w->zeta_lo < w->zeta;
    *alarm += tow_watch_alarm(w);
}

/* the median of n values (sorted in place) */
static double median_of(double *v, int n)
{
    for (int i = 1; i < n; ++i) {
        for (int j = i; j > 0 && v[j - 1] > v[j]; --j) {
            const double t = v[j];
            v[j] = v[j - 1], v[j - 1] = t;
        }
    }
    return 0.5 * (v[(n - 1) / 2] + v[n / 2]);
}

static void test_wander(void **state)
{
    (void)state;
    static tow_watch_t w;
    double root[20], energy[20];
    int env = 0, alarm = 0;
    for (int r = 0; r < 20; ++r) {
        wander_record(&w, 0x243f6a8885a308d3ull + 977ull * (unsigned long long)r, &root[r], &energy[r], &env, &alarm);
    }
    const double root_med = median_of(root, 20), energy_med = median_of(energy, 20);
    print_message("wander: the roots' median %.4f, the energy's %.4f (%.4f .. %.4f); the estimate the energy's in "
                  "%d of 20, %d alarms\n",
                  root_med, energy_med, energy[0], energy[19], env, alarm);
    assert_true(root_med > 2.0 * 0.015);
    assert_true(env >= 12 && alarm >= 5);
    CHECK_REL(energy_med, 0.015, 0.4, "the energy's damping under a wandering frequency");
}

/* each fault resets the window, is counted and leaves no estimate */
static void test_faults(void **state)
{
    (void)state;
    static tow_watch_t w;
    const tow_watch_reason_t want[] = {TOW_WATCH_BAD_SAMPLE, TOW_WATCH_GAP, TOW_WATCH_FROZEN,
                                       TOW_WATCH_SPIKE_SEEN, TOW_WATCH_GAP};
    for (int f = 0; f < 5; ++f) {
        uint32_t t = 0u;
        mode_t m;
        run_mode(&w, 0.01, 11u, &t);
        assert_int_equal(w.reason, TOW_WATCH_OK);
        assert_true(tow_watch_alarm(&w));
        switch (f) {
        case 0: (void)tow_watch_sample(&w, NAN, t); break;
        case 1: t += 101u; (void)tow_watch_sample(&w, 9.81f, t); break; /* 5 periods and a ms */
        case 2: { /* the sensor stops at its last reading */
            const float v = w.last_x;
            for (int k = 0; k < TOW_WATCH_FROZEN_N; ++k) (void)tow_watch_sample(&w, v, t += 20u);
            break;
        }
        case 3: (void)tow_watch_sample(&w, w.last_x + 13.0f * sqrtf(w.ms_x2), t += 20u); break;
        default: tow_watch_check_missing(&w, t + 1000u, 500u); break;
        }
        assert_int_equal(w.reason, TOW_WATCH_FILLING);
        assert_int_equal(w.resets[want[f]], 1);
        assert_true(isnan(w.zeta) && isnan(w.zeta_lo) && isnan(w.f_hz));
        assert_false(tow_watch_alarm(&w));
        /* and the window fills again from there */
        mode_init(&m, 0.15, 0.01, 0.3, 12u);
        t += 1000u;
        feed(&w, &m, 650.0, &t);
        assert_int_equal(w.reason, TOW_WATCH_OK);
    }
    /* samples at half the nominal rate (40 ms apart: no gap): each block's
     * span is twice what 50 Hz gives, and the window never fills */
    {
        uint32_t t = 0u;
        mode_t m;
        mode_init(&m, 0.15, 0.01, 0.3, 14u);
        assert_int_equal(tow_watch_init(&w, FS_HZ, 600, 0.02f, 60), TOW_OK);
        assert_int_equal(tow_watch_tune(&w, 0.15f), TOW_OK);
        for (long k = 0; k < 1300L * 25L; ++k, t += 40u) (void)tow_watch_sample(&w, mode_next(&m), t);
        assert_true(w.resets[TOW_WATCH_RATE] >= 5);
        assert_int_equal(w.estimates, 0);
        assert_true(isnan(w.zeta));
    }
    /* a gap of five periods is no fault; nor 49 equal samples */
    {
        uint32_t t = 0u;
        run_mode(&w, 0.01, 11u, &t); /* the record the faults start from */
        assert_int_equal(w.reason, TOW_WATCH_OK);
        const float v = w.last_x;
        t += 80u;
        (void)tow_watch_sample(&w, v, t);
        for (int k = 0; k < TOW_WATCH_FROZEN_N - 2; ++k) (void)tow_watch_sample(&w, v, t += 20u);
        assert_int_equal(w.reason, TOW_WATCH_OK);
        tow_watch_check_missing(&w, t + 500u, 500u);
        assert_int_equal(w.reason, TOW_WATCH_OK);
    }
}

/* the advisory's two required inputs at t: 50 m/s, 300 m */
static void air_and_cable(tow_app_t *app, uint8_t code, uint32_t t)
{
    tow_can_frame_t f;
    tow_encode_float(&f, TOW_ID_TAS, 10u, code, 50.0f);
    (void)tow_app_rx(app, &f, t);
    tow_encode_float(&f, TOW_ID_CABLE, 10u, code, 300.0f);
    (void)tow_app_rx(app, &f, t);
}

/* the watch in tow_app: frames 207-209 carry its estimate, flag 22 its
 * alarm, and the IMU's 50 Hz frames make no evaluation of their own */
static void test_app(void **state)
{
    (void)state;
    static tow_app_t app;
    tow_config_t cfg;
    tow_cfg_err_t err;
    tow_can_frame_t out[TOW_OUT_FRAMES], f;
    mode_t m;
    uint8_t code = 0u, imu_code = 0u;
    uint32_t t, sets = 0u;
    example_config(&cfg);
    assert_true(cfg.watch_enabled);
    assert_true(cfg.watch_window_s == 900.0f && cfg.watch_zeta_alarm == 0.02f && cfg.watch_min_cycles == 60.0f);
    assert_int_equal(tow_app_init(&app, &cfg, 0x50u, &err), TOW_OK);
    mode_init(&m, 0.15, 0.01, 0.3, 21u);
    for (t = 0u; t < 1100000u; t += 20u) {
        if (t % 200u == 0u) {
            air_and_cable(&app, code++, t);
        }
        tow_encode_float(&f, TOW_ID_BODY_AZ, 12u, imu_code++, mode_next(&m));
        assert_int_equal(tow_app_rx(&app, &f, t), TOW_RX_OK);
        if (tow_app_tick(&app, t, out) == TOW_OUT_FRAMES) {
            sets++;
            assert_int_equal(out[7].id, 207);
            assert_int_equal(out[9].id, 209);
            /* the frames are the watch's, NaN and all */
            const float z = tow_decode_float(&out[7]), lo = tow_decode_float(&out[8]), fh = tow_decode_float(&out[9]);
            assert_memory_equal(&z, &app.watch.zeta, sizeof z);
            assert_memory_equal(&lo, &app.watch.zeta_lo, sizeof lo);
            assert_memory_equal(&fh, &app.watch.f_hz, sizeof fh);
            assert_int_equal((tow_decode_ulong(&out[3]) >> (8 + 22)) & 1u, tow_watch_alarm(&app.watch));
        }
    }
    /* one evaluation a set: none for the IMU's 55,000 frames */
    assert_int_equal(sets, 11000);
    assert_int_equal(app.sets_on_change, 0);
    assert_true(app.watch.tuned);
    CHECK_REL(app.watch.f_t_hz, 1.0 / app.last.p_b_s, 1e-6, "tuned to the advisory's bowing period");
    print_message("model f_B %.4f Hz; watch %s zeta %.4f (lo %.4f) at %.4f Hz\n", 1.0 / app.last.p_b_s,
                  tow_watch_reason_name(app.watch.reason), (double)app.watch.zeta, (double)app.watch.zeta_lo,
                  (double)app.watch.f_hz);
    assert_int_equal(app.watch.reason, TOW_WATCH_OK);
    assert_true(tow_decode_ulong(&out[3]) >> (8 + 22) & 1u);
    /* a refused IMU reading (service code 5) is a fault to the watch */
    tow_encode_float(&f, TOW_ID_BODY_AZ, 12u, imu_code++, 9.81f);
    f.data[2] = 5u;
    (void)tow_app_rx(&app, &f, t);
    assert_int_equal(app.watch.resets[TOW_WATCH_BAD_SAMPLE], 1);
    assert_int_equal(tow_app_tick(&app, t + 100u, out), TOW_OUT_FRAMES);
    assert_true(isnan(tow_decode_float(&out[7])));
    assert_false(tow_decode_ulong(&out[3]) >> (8 + 22) & 1u);
    assert_int_equal(app.watch_src, TOW_IN_BODY_AZ);
    /* a new configuration with the same [watch] keys: the window carries on */
    {
        const uint32_t est = app.watch.estimates, samples = app.watch.samples;
        cfg.margin = 0.2f;
        assert_int_equal(tow_app_reconfigure(&app, &cfg, &err), TOW_OK);
        assert_true(app.watch.tuned && app.watch.estimates == est && app.watch.samples == samples);
    }
    /* [watch] enabled = false: never tuned, NaN frames */
    cfg.watch_enabled = false;
    assert_int_equal(tow_app_reconfigure(&app, &cfg, &err), TOW_OK);
    assert_int_equal(tow_app_tick(&app, t + 200u, out), TOW_OUT_FRAMES);
    assert_false(app.watch.tuned);
    assert_true(isnan(tow_decode_float(&out[7])) && isnan(tow_decode_float(&out[9])));
    /* the [watch] keys' ranges */
    example_config(&cfg);
    cfg.watch_window_s = 59.0f;
    assert_int_equal(tow_config_validate(&cfg), TOW_CFG_WATCH_WINDOW);
    example_config(&cfg);
    cfg.watch_zeta_alarm = 0.6f;
    assert_int_equal(tow_config_validate(&cfg), TOW_CFG_WATCH_ALARM);
    example_config(&cfg);
    cfg.watch_min_cycles = NAN;
    assert_int_equal(tow_config_validate(&cfg), TOW_CFG_NOT_FINITE);
}

/* without an IMU the watch takes the tension (5 Hz, its nominal cycle);
 * the first IMU reading takes it over, and the tension is then ignored */
static void test_tension(void **state)
{
    (void)state;
    static tow_app_t app;
    tow_config_t cfg;
    tow_cfg_err_t err;
    tow_can_frame_t out[TOW_OUT_FRAMES], f;
    mode_t m;
    uint8_t code = 0u;
    uint32_t t;
    example_config(&cfg);
    assert_int_equal(tow_app_init(&app, &cfg, 0x50u, &err), TOW_OK);
    assert_int_equal(app.watch_src, TOW_IN_COUNT);
    mode_init(&m, 0.15, 0.01, 0.3, 31u); /* a 50 Hz series, taken every tenth: a mode at 0.15 Hz all the same */
    for (t = 0u; t < 1100000u; t += 20u) {
        const float v = mode_next(&m);
        if (t % 200u == 0u) {
            air_and_cable(&app, code, t);
            tow_encode_float(&f, TOW_ID_TENSION, 11u, code, 600.0f + 5.0f * (v - 9.81f)); /* about +-100 N */
            (void)tow_app_rx(&app, &f, t);
            code++;
        }
        (void)tow_app_tick(&app, t, out);
    }
    assert_int_equal(app.watch_src, TOW_IN_TENSION);
    assert_true(app.watch.fs_hz == 5.0f);
    assert_int_equal(app.watch.samples, 5500);
    print_message("tension: %s zeta %.4f at %.4f Hz\n", tow_watch_reason_name(app.watch.reason),
                  (double)app.watch.zeta, (double)app.watch.f_hz);
    assert_int_equal(app.watch.reason, TOW_WATCH_OK);
    CHECK_REL(app.watch.f_hz, 0.15, 0.02, "the mode's frequency from the tension");
    /* an IMU reading: the watch moves to it, a new window */
    tow_encode_float(&f, TOW_ID_BODY_AZ, 12u, 0u, 9.81f);
    (void)tow_app_rx(&app, &f, t);
    assert_int_equal(app.watch_src, TOW_IN_BODY_AZ);
    assert_true(app.watch.fs_hz == 50.0f && app.watch.samples == 1 && isnan(app.watch.zeta));
    tow_encode_float(&f, TOW_ID_TENSION, 11u, code, 600.0f);
    (void)tow_app_rx(&app, &f, t);
    assert_int_equal(app.watch.samples, 1);
    /* the IMU goes quiet for stale_ms: the tension may take the watch again */
    assert_int_equal(tow_app_tick(&app, t + 100000u, out), TOW_OUT_FRAMES);
    assert_int_equal(app.watch_src, TOW_IN_COUNT);
    tow_encode_float(&f, TOW_ID_TENSION, 11u, (uint8_t)(code + 1u), 600.0f);
    (void)tow_app_rx(&app, &f, t + 100000u);
    assert_int_equal(app.watch_src, TOW_IN_TENSION);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_contract),
        cmocka_unit_test(test_estimate),
        cmocka_unit_test(test_wander),
        cmocka_unit_test(test_faults),
        cmocka_unit_test(test_app),
        cmocka_unit_test(test_tension),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
