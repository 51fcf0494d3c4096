/* tow_watch.c - the in-flight damping watch (tow_watch.h: the method and
 * its references). */
#include "tow_watch.h"

#include "tow_math.h"

static void reset(tow_watch_t *w, tow_watch_reason_t why);
static void design(tow_watch_t *w);
static void butter2(tow_biquad_t s[2], float k);
static float tan_small(float x);
static void sincos_small(float x, float *c, float *s);
static void env_clear_block(tow_watch_t *w, int32_t i);
static void env_restart(tow_watch_t *w, float f_d_hz);
static void env_take(tow_watch_t *w, float y);
static int32_t env_last_lag(float zeta_ar);
static bool env_fit_window(tow_watch_t *w, int32_t without, float *zeta);
static float biquad(tow_biquad_t *q, float x);
static bool screen(tow_watch_t *w, float x, uint32_t t_ms);
static void lag_products(float *hist, int32_t len, int32_t *pos, int32_t *n, float y, float *acc);
static void take_decimated(tow_watch_t *w, float y);
static void block_done(tow_watch_t *w);
static bool fit_step(tow_watch_t *w);
static int32_t left_out(const tow_watch_t *w, int32_t without);
static bool fit_window(tow_watch_t *w, int32_t without, float *zeta, float *f_hz);
static bool solve_ar(tow_watch_t *w, float a[TOW_WATCH_ORDER]);
static void roots(tow_watch_t *w, const float a[TOW_WATCH_ORDER]);
static float amplitude(const tow_watch_t *w, int32_t i);
static float atan2_f(float y, float x);
static float jackknife_sd(const float v[TOW_WATCH_BLOCKS]);
static void publish(tow_watch_t *w);

// ---- set-up ----

tow_status_t tow_watch_init(tow_watch_t *w, float fs_hz, float window_s, float zeta_alarm,
                            float min_cycles)
{
    tow_status_t st = TOW_ERR_ARG;
    if (w != NULL) {
        *w = (tow_watch_t){0};
        w->reason = TOW_WATCH_OFF;
        w->zeta = w->zeta_lo = w->zeta_sd = w->f_hz = NAN;
        if (tow_finite(fs_hz) && fs_hz > 0.0f && tow_finite(window_s) && window_s > 0.0f &&
            tow_finite(zeta_alarm) && zeta_alarm >= 0.0f && tow_finite(min_cycles) && min_cycles >= 0.0f) {
            w->fs_hz = fs_hz;
            w->window_s = window_s;
            w->zeta_alarm = zeta_alarm;
            w->min_cycles = min_cycles;
            st = TOW_OK;
        }
    }
    return st;
}

tow_status_t tow_watch_tune(tow_watch_t *w, float f_model_hz)
{
    tow_status_t st = TOW_ERR_ARG;
    if (w == NULL) {
        /* st stays */
    } else if (!tow_finite(f_model_hz) || f_model_hz <= 0.0f || w->fs_hz <= 0.0f ||
               f_model_hz > w->fs_hz / (2.0f * (float)TOW_WATCH_SPP) ||
               w->fs_hz / ((float)TOW_WATCH_SPP * f_model_hz) > 1.0e6f) {
        st = TOW_ERR_RANGE; /* (the last: a decimation beyond any window, and beyond int32_t) */
    } else if (w->tuned && f_model_hz <= w->f_t_hz * TOW_WATCH_RETUNE &&
               f_model_hz >= w->f_t_hz / TOW_WATCH_RETUNE) {
        st = TOW_OK; /* near enough: the window carries on */
    } else {
        const bool was = w->tuned;
        const int32_t decim = (int32_t)(w->fs_hz / ((float)TOW_WATCH_SPP * f_model_hz) + 0.5f);
        const float dec_hz = w->fs_hz / (float)decim;
        const float block = w->window_s * dec_hz / (float)TOW_WATCH_BLOCKS;
        st = TOW_ERR_RANGE; /* a window too short (or absurdly long) for this frequency */
        if (block >= 8.0f && block <= 1.0e6f) {
            w->tuned = true;
            w->f_t_hz = f_model_hz;
            w->decim = decim;
            w->dt_dec_s = 1.0f / dec_hz;
            w->block_len = (int32_t)(block + 0.5f);
            design(w);
            reset(w, was ? TOW_WATCH_RETUNED : TOW_WATCH_FILLING);
            st = TOW_OK;
        }
    }
    return st;
}

/* tan x for 0 < x <= 0.4 by its series to x^11 (relative error below
 * 2e-6 there; the corner 2 f_t <= fs / 8 keeps x = pi fc / fs <= 0.4) */
static float tan_small(float x)
{
    const float x2 = x * x;
    float p = 1382.0f / 155925.0f;
    p = p * x2 + 62.0f / 2835.0f;
    p = p * x2 + 17.0f / 315.0f;
    p = p * x2 + 2.0f / 15.0f;
    p = p * x2 + 1.0f / 3.0f;
    p = p * x2 + 1.0f;
    return p * x;
}

/* sin and cos of |x| <= pi / 2 by their series to x^14 and x^15
 * (truncation below 1e-9) */
static void sincos_small(float x, float *c, float *s)
{
    const float x2 = x * x;
    float pc = 1.0f / 87178291200.0f, ps = 1.0f / 1307674368000.0f;
    pc = -pc * x2 + 1.0f / 479001600.0f;
    pc = pc * x2 - 1.0f / 3628800.0f;
    pc = pc * x2 + 1.0f / 40320.0f;
    pc = pc * x2 - 1.0f / 720.0f;
    pc = pc * x2 + 1.0f / 24.0f;
    pc = pc * x2 - 0.5f;
    *c = pc * x2 + 1.0f;
    ps = -ps * x2 + 1.0f / 6227020800.0f;
    ps = ps * x2 - 1.0f / 39916800.0f;
    ps = ps * x2 + 1.0f / 362880.0f;
    ps = ps * x2 - 1.0f / 5040.0f;
    ps = ps * x2 + 1.0f / 120.0f;
    ps = ps * x2 - 1.0f / 6.0f;
    *s = (ps * x2 + 1.0f) * x;
}

/* a fourth-order Butterworth low-pass as two sections, k = tan(pi fc / fs)
 * (bilinear transform, prewarped; Q of the sections 1 / (2 cos(pi/8)) and
 * 1 / (2 cos(3 pi/8))); their states zero */
static void butter2(tow_biquad_t s[2], float k)
{
    static const float q[2] = {0.541196100f, 1.306562965f};
    int32_t i;
    for (i = 0; i < 2; ++i) {
        const float n = 1.0f / (1.0f + k / q[i] + k * k);
        s[i].b0 = k * k * n;
        s[i].b1 = 2.0f * s[i].b0;
        s[i].b2 = s[i].b0;
        s[i].a1 = 2.0f * (k * k - 1.0f) * n;
        s[i].a2 = (1.0f - k / q[i] + k * k) * n;
        s[i].s1 = s[i].s2 = 0.0f;
    }
}

/* the DC blocker's pole and the signal's low-pass (corner 2 f_t) */
static void design(tow_watch_t *w)
{
    w->dc_a = 1.0f - 2.0f * TOW_PI_F * (w->f_t_hz / 8.0f) / w->fs_hz;
    butter2(w->lp, tan_small(TOW_PI_F * 2.0f * w->f_t_hz / w->fs_hz));
}

/* the energy's block i emptied: its lagged products, sum and count */
static void env_clear_block(tow_watch_t *w, int32_t i)
{
    int32_t k;
    for (k = 0; k <= TOW_WATCH_ENV_LAGS; ++k) {
        w->env_acc[i][k] = 0.0f;
    }
    w->env_cnt[i] = 0;
}

/* the energy path starts again, demodulating at f_d_hz: its filters,
 * phasor, history and blocks */
static void env_restart(tow_watch_t *w, float f_d_hz)
{
    /* f_t dt_dec is within [0.1, 0.167] (decim >= 2 rounds fs / (8 f_t)),
     * f_d within 1.5 of f_t: the phasor's step below pi / 2, the
     * band's corner below 0.4 (tan_small's range) */
    const float step = 2.0f * TOW_PI_F * f_d_hz * w->dt_dec_s;
    int32_t i;
    w->env_f_hz = f_d_hz;
    sincos_small(step, &w->env_cr, &w->env_ci);
    w->env_ci = -w->env_ci;
    w->env_pr = 1.0f;
    w->env_pi = 0.0f;
    butter2(w->env_lp[0], tan_small(0.5f * step * TOW_WATCH_ENV_CUT));
    w->env_lp[1][0] = w->env_lp[0][0];
    w->env_lp[1][1] = w->env_lp[0][1];
    w->env_sum = 0.0f;
    w->env_phase = 0;
    w->env_warm = TOW_WATCH_ENV_WARM;
    w->env_pos = w->env_n = 0;
    for (i = 0; i <= TOW_WATCH_BLOCKS; ++i) {
        env_clear_block(w, i);
    }
    w->env_full = 0;
}

/* the window starts again: filters, history, blocks, fits and outputs */
static void reset(tow_watch_t *w, tow_watch_reason_t why)
{
    int32_t i, k;
    w->have_last = false;
    w->same_n = 0;
    w->dc_y = 0.0f;
    w->ms_x2 = 0.0f;
    w->ms_n = 0;
    for (i = 0; i < 2; ++i) {
        w->lp[i].s1 = w->lp[i].s2 = 0.0f;
    }
    w->phase = 0;
    w->warm = 2 * TOW_WATCH_SPP; /* two periods of f_t: the filters settle */
    w->hist_pos = w->hist_n = 0;
    for (i = 0; i <= TOW_WATCH_BLOCKS; ++i) {
        for (k = 0; k < TOW_WATCH_LAGS; ++k) {
            w->acc[i][k] = 0.0f;
        }
    }
    w->cur = w->cur_n = w->blocks_full = 0;
    w->fit_next = TOW_WATCH_BLOCKS;
    /* a fault leaves the mode where it was: the energy's band stays where
     * the last fits put it; a new tuning starts it at f_t */
    env_restart(w, (why == TOW_WATCH_FILLING || why == TOW_WATCH_RETUNED) ? w->f_t_hz : w->env_f_hz);
    w->zeta = w->zeta_lo = w->zeta_sd = w->f_hz = NAN;
    w->below_n = 0;
    w->reason = TOW_WATCH_FILLING;
    if (why != TOW_WATCH_FILLING) {
        w->resets[why] += 1u;
    }
}

// ---- samples ----

static float biquad(tow_biquad_t *q, float x)
{
    const float y = q->b0 * x + q->s1;
    q->s1 = q->b1 * x - q->a1 * y + q->s2;
    q->s2 = q->b2 * x - q->a2 * y;
    return y;
}

bool tow_watch_sample(tow_watch_t *w, float x, uint32_t t_ms)
{
    bool changed = false;
    if (w != NULL) {
        w->samples += 1u;
        if (w->tuned && screen(w, x, t_ms)) {
            const float d = x - w->last_x + w->dc_a * w->dc_y;
            w->last_x = x;
            w->last_t_ms = t_ms;
            w->dc_y = d;
            if (w->ms_n < (int32_t)(10.0f * w->fs_hz)) {
                w->ms_n += 1;
            }
            w->ms_x2 += (d * d - w->ms_x2) / (float)w->ms_n;
            {
                const float y = biquad(&w->lp[1], biquad(&w->lp[0], d));
                w->phase += 1;
                if (w->phase >= w->decim) {
                    w->phase = 0;
                    take_decimated(w, y);
                }
            }
            changed = fit_step(w);
        }
    }
    return changed;
}

/* the faults a sample can show (tow_watch_sample's contract): false, the
 * window reset with the reason counted, when x is not to be used */
static bool screen(tow_watch_t *w, float x, uint32_t t_ms)
{
    tow_watch_reason_t fault = TOW_WATCH_OK;
    if (!tow_finite(x)) {
        fault = TOW_WATCH_BAD_SAMPLE;
    } else {
        if (w->have_last &&
            (float)(uint32_t)(t_ms - w->last_t_ms) > 1000.0f * (float)TOW_WATCH_GAP_PERIODS / w->fs_hz) {
            reset(w, TOW_WATCH_GAP); /* a gap: the window starts again at this sample */
        }
        if (!w->have_last) {
            w->have_last = true;
            w->last_x = x; /* the DC blocker starts at the first sample: no step */
        }
        w->same_n = (x == w->last_x) ? w->same_n + 1 : 0;
        if (w->same_n >= TOW_WATCH_FROZEN_N) {
            fault = TOW_WATCH_FROZEN;
        } else {
            /* the running mean square over about 10 s: a sample far
             * outside it is a spike, once 2 s have set it */
            const float d = x - w->last_x + w->dc_a * w->dc_y;
            if (w->ms_n >= (int32_t)(2.0f * w->fs_hz) &&
                d * d > TOW_WATCH_SPIKE * TOW_WATCH_SPIKE * w->ms_x2) {
                fault = TOW_WATCH_SPIKE_SEEN;
            }
        }
    }
    if (fault != TOW_WATCH_OK) {
        reset(w, fault);
    }
    return fault == TOW_WATCH_OK;
}

/* y into the ring hist[len] (its next slot *pos, *n values held, up to
 * len) and y times each held value k samples back into acc[k] */
static void lag_products(float *hist, int32_t len, int32_t *pos, int32_t *n, float y, float *acc)
{
    int32_t k;
    hist[*pos] = y;
    if (*n < len) {
        *n += 1;
    }
    for (k = 0; k < *n; ++k) {
        int32_t j = *pos - k;
        if (j < 0) {
            j += len;
        }
        acc[k] += y * hist[j];
    }
    *pos = (*pos + 1) % len;
}

/* one decimated sample: its lagged products into the filling block */
static void take_decimated(tow_watch_t *w, float y)
{
    if (w->warm > 0) {
        w->warm -= 1;
    } else {
        lag_products(w->hist, TOW_WATCH_LAGS, &w->hist_pos, &w->hist_n, y, w->acc[w->cur]);
        env_take(w, y);
        if (w->cur_n == 0) {
            w->cur_t0_ms = w->last_t_ms;
        }
        w->cur_n += 1;
        if (w->cur_n >= w->block_len) {
            /* the block's span against the nominal rate's: samples at
             * another rate would put every frequency in the wrong place */
            const float want_ms = (float)((w->block_len - 1) * w->decim) * 1000.0f / w->fs_hz;
            const float span_ms = (float)(uint32_t)(w->last_t_ms - w->cur_t0_ms);
            if (span_ms > want_ms * (1.0f + TOW_WATCH_RATE_TOL) || span_ms < want_ms * (1.0f - TOW_WATCH_RATE_TOL)) {
                reset(w, TOW_WATCH_RATE);
            } else {
                block_done(w);
            }
        }
    }
}

/* one decimated sample y into the energy path: demodulated, low-passed,
 * |z|^2 summed; every TOW_WATCH_SPP samples an energy sample and its
 * lagged products into the filling block */
static void env_take(tow_watch_t *w, float y)
{
    const float re = biquad(&w->env_lp[0][1], biquad(&w->env_lp[0][0], y * w->env_pr));
    const float im = biquad(&w->env_lp[1][1], biquad(&w->env_lp[1][0], y * w->env_pi));
    const float pr = w->env_pr * w->env_cr - w->env_pi * w->env_ci;
    const float pi = w->env_pr * w->env_ci + w->env_pi * w->env_cr;
    const float g = 1.5f - 0.5f * (pr * pr + pi * pi); /* |p| held at 1 */
    w->env_pr = pr * g;
    w->env_pi = pi * g;
    w->env_sum += re * re + im * im;
    w->env_phase += 1;
    if (w->env_phase >= TOW_WATCH_SPP) {
        const float e = w->env_sum / (float)TOW_WATCH_SPP;
        w->env_phase = 0;
        w->env_sum = 0.0f;
        if (w->env_warm > 0) {
            w->env_warm -= 1;
        } else {
            lag_products(w->env_hist, TOW_WATCH_ENV_LAGS, &w->env_pos, &w->env_n, e, w->env_acc[w->cur]);
            w->env_acc[w->cur][TOW_WATCH_ENV_LAGS] += e;
            w->env_cnt[w->cur] += 1;
        }
    }
}

/* a block completed: it joins the window, the oldest leaves, the fits start */
static void block_done(tow_watch_t *w)
{
    int32_t k;
    w->cur = (w->cur + 1) % (TOW_WATCH_BLOCKS + 1);
    for (k = 0; k < TOW_WATCH_LAGS; ++k) {
        w->acc[w->cur][k] = 0.0f; /* the oldest block's slot becomes the filling one */
    }
    env_clear_block(w, w->cur);
    if (w->env_full < TOW_WATCH_BLOCKS) {
        w->env_full += 1;
    }
    w->cur_n = 0;
    if (w->blocks_full < TOW_WATCH_BLOCKS) {
        w->blocks_full += 1;
    }
    if (w->blocks_full == TOW_WATCH_BLOCKS) {
        w->fit_next = -1;
        w->fit_lost = false;
        w->env_bad = false;
    }
}

void tow_watch_check_missing(tow_watch_t *w, uint32_t now_ms, uint32_t stale_ms)
{
    if (w != NULL && w->tuned && w->have_last && (uint32_t)(now_ms - w->last_t_ms) > stale_ms) {
        reset(w, TOW_WATCH_GAP);
    }
}

// ---- the fits ----

/* one fit of the pending set; true when the set finished */
static bool fit_step(tow_watch_t *w)
{
    bool done = false;
    if (w->fit_next < TOW_WATCH_BLOCKS) {
        float z = NAN, f = NAN, ez = NAN;
        if (w->fit_lost) {
            /* a fit of the set lost the mode: the rest are not needed */
        } else if (fit_window(w, w->fit_next, &z, &f)) {
            if (w->fit_next < 0) {
                w->win_zeta = z;
                w->win_f = f;
                w->env_k2 = env_last_lag(z);
            } else {
                w->fit_zeta[w->fit_next] = z;
            }
        } else {
            w->fit_lost = true;
        }
        if (w->fit_lost || !env_fit_window(w, w->fit_next, &ez)) {
            w->env_bad = true;
        } else if (w->fit_next < 0) {
            w->env_zeta = ez;
        } else {
            w->env_fit[w->fit_next] = ez;
        }
        w->fit_next += 1;
        if (w->fit_next == TOW_WATCH_BLOCKS) {
            publish(w);
            done = true;
        }
    }
    return done;
}

/* the delete-one-block jackknife's standard deviation of v[] */
static float jackknife_sd(const float v[TOW_WATCH_BLOCKS])
{
    const float n = (float)TOW_WATCH_BLOCKS;
    float mean = 0.0f, ss = 0.0f;
    int32_t i;
    for (i = 0; i < TOW_WATCH_BLOCKS; ++i) {
        mean += v[i];
    }
    mean /= n;
    for (i = 0; i < TOW_WATCH_BLOCKS; ++i) {
        const float e = v[i] - mean;
        ss += e * e;
    }
    return sqrtf((n - 1.0f) / n * ss);
}

/* the set's result: the estimate and its jackknife bound, or the reason.
 * Two estimates of the damping: the correlation's root (zeta_AR, the
 * peak's width) and the energy's decay (zeta_E). A frequency that
 * wanders (gusts) widens the peak and leaves the energy's decay as it
 * is, so zeta_AR >= zeta_E in expectation; zeta_E is the noisier (its
 * record holds fewer independent values). The estimate is zeta_E when
 * zeta_AR - zeta_E exceeds t times its jackknife spread (the peak is
 * widened beyond chance), otherwise zeta_AR; zeta_AR alone while the
 * energy's band is not set at the measured frequency or its window is
 * not full. Then the band follows the measured frequency. */
static void publish(tow_watch_t *w)
{
    const bool seen = !w->fit_lost && !w->win_weak;
    const bool relock = seen && !(fabsf(w->win_f - w->env_f_hz) <= TOW_WATCH_RELOCK * w->env_f_hz);
    const bool env_ok = !relock && w->env_full >= TOW_WATCH_BLOCKS && !w->env_bad;
    const float ss_env = jackknife_sd(w->env_fit);
    /* the root above the energy's upper bound: the peak is wider than
     * the energy's decay allows */
    const bool use_env = env_ok && w->win_f * w->window_s >= TOW_WATCH_ENV_MIN_CYCLES &&
                         w->win_zeta - w->env_zeta > TOW_WATCH_T95 * ss_env;
    const float zeta = use_env ? w->env_zeta : w->win_zeta;
    const float ss = use_env ? ss_env : jackknife_sd(w->fit_zeta);
    w->zeta = w->zeta_lo = w->zeta_sd = w->f_hz = NAN;
    if (w->fit_lost) {
        w->reason = TOW_WATCH_MODE_LOST;
    } else if (w->win_weak) {
        w->reason = TOW_WATCH_WEAK;
    } else if (w->win_f * w->window_s < w->min_cycles) {
        w->reason = TOW_WATCH_FEW_CYCLES;
    } else if (!(ss <= fabsf(zeta) * TOW_WATCH_MAX_COV) && !(ss <= TOW_WATCH_SD_FLOOR)) {
        w->reason = TOW_WATCH_SPREAD;
    } else {
        w->zeta = zeta;
        w->f_hz = w->win_f;
        w->zeta_sd = ss;
        w->zeta_lo = zeta - TOW_WATCH_T95 * ss;
        w->reason = TOW_WATCH_OK;
        w->estimates += 1u;
        w->env_estimates += use_env ? 1u : 0u;
    }
    if (relock) {
        env_restart(w, w->win_f);
        w->relocks += 1u;
    }
    /* the alarm's persistence: estimates in a row below zeta_alarm */
    w->below_n = (w->reason == TOW_WATCH_OK && w->zeta < w->zeta_alarm) ? w->below_n + 1 : 0;
}

/* the slot of the window's block `without` (0: the oldest), -1 for none:
 * a fit of the window without it sums every slot but this and the
 * filling one (w->cur) */
static int32_t left_out(const tow_watch_t *w, int32_t without)
{
    return (without < 0) ? -1 : (w->cur + 1 + without) % (TOW_WATCH_BLOCKS + 1);
}

/* The window's correlation (without block `without`, -1: all), its
 * autoregression, its roots, the bowing root: true with *zeta, *f_hz. */
static bool fit_window(tow_watch_t *w, int32_t without, float *zeta, float *f_hz)
{
    float a[TOW_WATCH_ORDER];
    float best = 0.0f;
    bool found = false;
    int32_t i, k;
    const int32_t skip = left_out(w, without);
    w->fits += 1u;
    for (k = 0; k < TOW_WATCH_LAGS; ++k) {
        w->r[k] = 0.0f;
    }
    for (i = 0; i <= TOW_WATCH_BLOCKS; ++i) {
        if (i != w->cur && i != skip) {
            for (k = 0; k < TOW_WATCH_LAGS; ++k) {
                w->r[k] += w->acc[i][k];
            }
        }
    }
    if (w->r[0] > 0.0f && solve_ar(w, a)) {
        roots(w, a);
    } else {
        for (i = 0; i < TOW_WATCH_ORDER; ++i) {
            w->root_re[i] = w->root_im[i] = 0.0f; /* no fit: no root below looks at them */
        }
    }
    for (i = 0; i < TOW_WATCH_ORDER; ++i) {
        const float re = w->root_re[i], im = w->root_im[i];
        const float m2 = re * re + im * im;
        if (im > 1e-6f && m2 > 0.0f && tow_finite(m2)) {
            const float sr = 0.5f * tow_ln(m2);   /* ln |z| */
            const float si = atan2_f(im, re);     /* arg z, (0, pi) */
            const float f = si / (2.0f * TOW_PI_F * w->dt_dec_s);
            const float ratio = f / w->f_t_hz;
            const float z = -sr / sqrtf(sr * sr + si * si);
            if (ratio <= TOW_WATCH_NAME_RATIO && ratio * TOW_WATCH_NAME_RATIO >= 1.0f &&
                z > TOW_WATCH_ZETA_FLOOR) {
                const float amp = amplitude(w, i);
                if (!found || amp > best) {
                    found = true;
                    best = amp;
                    *zeta = z;
                    *f_hz = f;
                }
            }
        }
    }
    /* a mode, not the correlation's own noise: its amplitude at lag SKIP
     * against Bartlett's scale for a record of n samples, R(0) / sqrt(n) */
    if (found && without < 0) {
        const float n = (float)(w->block_len * TOW_WATCH_BLOCKS);
        w->win_amp = best / w->r[0];
        w->win_weak = w->win_amp * sqrtf(n) < TOW_WATCH_MIN_AMP;
    }
    return found;
}

/* The energy's correlation is fitted over lags ENV_K1 .. the lag returned:
 * where the mode's own part has fallen by e^2 at most, had it the
 * correlation root's damping zeta_ar (which the gusts widen, never
 * narrow: the mode's energy lasts at least that long). Beyond, the
 * gusts' slower modulation of the energy would be read as the mode's.
 * At least ENV_K1 + 2, at most ENV_LAGS - 1. */
static int32_t env_last_lag(float zeta_ar)
{
    int32_t k2 = TOW_WATCH_ENV_LAGS - 1;
    if (zeta_ar > 0.0f) {
        /* e^(-2 zeta 2 pi m) = e^-2: m = 1 / (2 pi zeta) periods */
        const float m = 1.0f / (2.0f * TOW_PI_F * zeta_ar);
        if (m < (float)(TOW_WATCH_ENV_LAGS - 1 - TOW_WATCH_ENV_K1)) {
            k2 = TOW_WATCH_ENV_K1 + (int32_t)(m + 0.5f);
        }
    }
    return (k2 < TOW_WATCH_ENV_K1 + 2) ? TOW_WATCH_ENV_K1 + 2 : k2;
}

/* The energy's correlation over the window (without block `without`, -1:
 * all): c(k) = S(k) / n - m^2, its decay per period rho by least squares
 * of c(k + 1) on c(k), k = ENV_K1 .. env_k2 - 1, and the damping it
 * gives, rho = e^(-2 zeta 2 pi f_d T) for T = SPP dt_dec. false when the
 * energy's window is not full or rho is not positive. */
static bool env_fit_window(tow_watch_t *w, int32_t without, float *zeta)
{
    float c[TOW_WATCH_ENV_LAGS + 1];
    float n = 0.0f;
    bool ok = false;
    int32_t i, k;
    const int32_t skip = left_out(w, without);
    for (k = 0; k <= TOW_WATCH_ENV_LAGS; ++k) {
        c[k] = 0.0f;
    }
    for (i = 0; i <= TOW_WATCH_BLOCKS; ++i) {
        if (i != w->cur && i != skip) {
            for (k = 0; k <= TOW_WATCH_ENV_LAGS; ++k) {
                c[k] += w->env_acc[i][k];
            }
            n += (float)w->env_cnt[i];
        }
    }
    if (w->env_full >= TOW_WATCH_BLOCKS && n > (float)TOW_WATCH_ENV_LAGS) {
        const float m = c[TOW_WATCH_ENV_LAGS] / n;
        float num = 0.0f, den = 0.0f, rho;
        for (k = TOW_WATCH_ENV_K1; k <= w->env_k2; ++k) {
            c[k] = c[k] / n - m * m;
        }
        for (k = TOW_WATCH_ENV_K1; k < w->env_k2; ++k) {
            num += c[k] * c[k + 1];
            den += c[k] * c[k];
        }
        rho = num / den;
        if (rho > 0.0f && tow_finite(rho)) {
            *zeta = -tow_ln(rho) / (4.0f * TOW_PI_F * w->env_f_hz * (float)TOW_WATCH_SPP * w->dt_dec_s);
            ok = tow_finite(*zeta);
        }
    }
    return ok;
}

/* R(k) = sum_j a_j R(k - j), k = SKIP + ORDER .. LAGS - 1 (the lags below
 * SKIP never used), by Householder QR of the rows [R(k-1) .. R(k-ORDER) |
 * R(k)]. false when the system is rank-deficient. */
static bool solve_ar(tow_watch_t *w, float a[TOW_WATCH_ORDER])
{
    enum { P = TOW_WATCH_ORDER, M = TOW_WATCH_LAGS - TOW_WATCH_SKIP - TOW_WATCH_ORDER };
    int32_t i, j, k;
    const float scale = 1.0f / w->r[0];
    for (i = 0; i < M; ++i) {
        const int32_t lag = i + TOW_WATCH_SKIP + P;
        for (j = 0; j < P; ++j) {
            w->qr[i][j] = w->r[lag - 1 - j] * scale;
        }
        w->qr[i][P] = w->r[lag] * scale;
    }
    bool ok = true;
    for (j = 0; j < P && ok; ++j) {
        float norm2 = 0.0f, alpha, v0, vnorm2;
        for (i = j; i < M; ++i) {
            norm2 += w->qr[i][j] * w->qr[i][j];
        }
        ok = norm2 > 1e-20f; /* else rank-deficient: the column below is zero */
        alpha = (w->qr[j][j] > 0.0f) ? -sqrtf(norm2) : sqrtf(norm2);
        v0 = w->qr[j][j] - alpha;
        vnorm2 = ok ? norm2 - w->qr[j][j] * w->qr[j][j] + v0 * v0 : 1.0f;
        w->qr[j][j] = v0;
        for (k = j + 1; k <= P && ok; ++k) {
            float dot = 0.0f;
            for (i = j; i < M; ++i) {
                dot += w->qr[i][j] * w->qr[i][k];
            }
            dot = 2.0f * dot / vnorm2;
            for (i = j; i < M; ++i) {
                w->qr[i][k] -= dot * w->qr[i][j];
            }
        }
        w->qr[j][j] = alpha; /* R's diagonal; below it the reflector is no longer needed */
    }
    for (j = P - 1; j >= 0 && ok; --j) {
        float s = w->qr[j][P];
        for (k = j + 1; k < P; ++k) {
            s -= w->qr[j][k] * a[k];
        }
        a[j] = s / w->qr[j][j];
        ok = tow_finite(a[j]);
    }
    return ok;
}

/* The roots of z^P - a_1 z^(P-1) - ... - a_P by Durand-Kerner
 * (Weierstrass) iteration from points on a circle of radius 0.9, until no
 * root moves more than TOW_WATCH_ROOT_STEP in a sweep (30 units in the
 * last place near |z| = 1: below 1e-3 of the smallest ln|z| the damping
 * is read from), at most TOW_WATCH_ROOT_SWEEPS sweeps. */
static void roots(tow_watch_t *w, const float a[TOW_WATCH_ORDER])
{
    enum { P = TOW_WATCH_ORDER };
    float *re = w->root_re, *im = w->root_im;
    int32_t it, i, j;
    /* start: 0.9 e^(i (2 pi k / P + 0.4)) */
    float cr = 0.9f * 0.921060994f, ci = 0.9f * 0.389418342f; /* 0.9 e^(0.4 i) */
    const float rot_c = 0.5f, rot_s = 0.866025404f;           /* e^(2 pi i / 6) */
    for (i = 0; i < P; ++i) {
        const float nr = cr * rot_c - ci * rot_s;
        re[i] = cr;
        im[i] = ci;
        ci = cr * rot_s + ci * rot_c;
        cr = nr;
    }
    for (it = 0; it < TOW_WATCH_ROOT_SWEEPS; ++it) {
        float moved = 0.0f;
        for (i = 0; i < P; ++i) {
            /* p(z) by Horner, then the product of (z - z_j) */
            float pr = 1.0f, pi = 0.0f, qr = 1.0f, qi = 0.0f, d2, nr, ni;
            for (j = 0; j < P; ++j) {
                const float tr = pr * re[i] - pi * im[i] - a[j];
                pi = pr * im[i] + pi * re[i];
                pr = tr;
            }
            for (j = 0; j < P; ++j) {
                if (j != i) {
                    const float dr = re[i] - re[j], di = im[i] - im[j];
                    const float tr = qr * dr - qi * di;
                    qi = qr * di + qi * dr;
                    qr = tr;
                }
            }
            d2 = qr * qr + qi * qi;
            if (!(d2 > 0.0f)) {
                continue; /* two estimates met: left for the next sweep to part */
            }
            nr = (pr * qr + pi * qi) / d2;
            ni = (pi * qr - pr * qi) / d2;
            re[i] -= nr;
            im[i] -= ni;
            if (fabsf(nr) + fabsf(ni) > moved) {
                moved = fabsf(nr) + fabsf(ni);
            }
        }
        if (!(moved > TOW_WATCH_ROOT_STEP)) {
            break;
        }
    }
}
/* roots() starts from the sixth roots of unity */
typedef char tow_watch_order_is_6[(TOW_WATCH_ORDER == 6) ? 1 : -1];

/* |c_i|, root i's amplitude in the correlation from lag SKIP on:
 * R(SKIP + m) = sum_j c_j z_j^m for m = 0 .. P-1 is a Vandermonde system,
 * whose inverse's row i holds the coefficients of the Lagrange polynomial
 * L_i(x) = prod_(j != i) (x - z_j) / (z_i - z_j). O(P^2). */
static float amplitude(const tow_watch_t *w, int32_t i)
{
    enum { P = TOW_WATCH_ORDER };
    float qre[P], qim[P]; /* prod_(j != i) (x - z_j), coefficient of x^m at [m] */
    float dre = 1.0f, dim = 0.0f, cre = 0.0f, cim = 0.0f, d2;
    int32_t j, m, deg = 0;
    qre[0] = 1.0f;
    qim[0] = 0.0f;
    for (j = 0; j < P; ++j) {
        if (j != i) {
            const float zr = w->root_re[j], zi = w->root_im[j];
            const float er = w->root_re[i] - zr, ei = w->root_im[i] - zi;
            const float t = dre * er - dim * ei;
            dim = dre * ei + dim * er;
            dre = t;
            /* q <- q (x - z_j) */
            qre[deg + 1] = qre[deg];
            qim[deg + 1] = qim[deg];
            for (m = deg; m > 0; --m) {
                const float nr = qre[m - 1] - (qre[m] * zr - qim[m] * zi);
                const float ni = qim[m - 1] - (qre[m] * zi + qim[m] * zr);
                qre[m] = nr;
                qim[m] = ni;
            }
            {
                const float nr = -(qre[0] * zr - qim[0] * zi);
                qim[0] = -(qre[0] * zi + qim[0] * zr);
                qre[0] = nr;
            }
            deg += 1;
        }
    }
    for (m = 0; m < P; ++m) {
        cre += qre[m] * w->r[TOW_WATCH_SKIP + m];
        cim += qim[m] * w->r[TOW_WATCH_SKIP + m];
    }
    d2 = dre * dre + dim * dim;
    return (d2 > 0.0f) ? sqrtf((cre * cre + cim * cim) / d2) : 0.0f;
}

/* atan2 for y > 0 (the upper half-plane), from tow_atan */
static float atan2_f(float y, float x)
{
    if (fabsf(x) >= y) {
        const float t = tow_atan(y / x);
        return (x > 0.0f) ? t : t + TOW_PI_F;
    }
    return 0.5f * TOW_PI_F - tow_atan(x / y);
}

// ---- outputs ----

bool tow_watch_alarm(const tow_watch_t *w)
{
    return w != NULL && w->reason == TOW_WATCH_OK && w->zeta < w->zeta_alarm && w->below_n >= TOW_WATCH_PERSIST;
}
