/* tow_watch.c - the in-flight damping watch (tow_watch.h: the method and
 * its references). */
#include "tow_watch.h"

#include "tow_math.h"

static void reset(tow_watch_t *w, tow_watch_reason_t why);
static void design(tow_watch_t *w);
static float tan_small(float x);
static float biquad(tow_biquad_t *q, float x);
static bool screen(tow_watch_t *w, float x, uint32_t t_ms);
static void take_decimated(tow_watch_t *w, float y);
static void block_done(tow_watch_t *w);
static bool fit_step(tow_watch_t *w);
static bool fit_window(tow_watch_t *w, int32_t without, float *zeta, float *f_hz);
static bool solve_ar(tow_watch_t *w, float a[TOW_WATCH_ORDER]);
static void roots(tow_watch_t *w, const float a[TOW_WATCH_ORDER]);
static float amplitude(const tow_watch_t *w, int32_t i);
static float atan2_f(float y, float x);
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

/* the DC blocker's pole and the Butterworth low-pass's two sections
 * (bilinear transform, prewarped; Q of the sections 1 / (2 cos(pi/8)) and
 * 1 / (2 cos(3 pi/8))) */
static void design(tow_watch_t *w)
{
    static const float q[2] = {0.541196100f, 1.306562965f};
    const float k = tan_small(TOW_PI_F * 2.0f * w->f_t_hz / w->fs_hz);
    int32_t i;
    w->dc_a = 1.0f - 2.0f * TOW_PI_F * (w->f_t_hz / 8.0f) / w->fs_hz;
    for (i = 0; i < 2; ++i) {
        const float n = 1.0f / (1.0f + k / q[i] + k * k);
        tow_biquad_t *s = &w->lp[i];
        s->b0 = k * k * n;
        s->b1 = 2.0f * s->b0;
        s->b2 = s->b0;
        s->a1 = 2.0f * (k * k - 1.0f) * n;
        s->a2 = (1.0f - k / q[i] + k * k) * n;
    }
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

/* one decimated sample: its lagged products into the filling block */
static void take_decimated(tow_watch_t *w, float y)
{
    if (w->warm > 0) {
        w->warm -= 1;
    } else {
        int32_t k;
        w->hist[w->hist_pos] = y;
        if (w->hist_n < TOW_WATCH_LAGS) {
            w->hist_n += 1;
        }
        for (k = 0; k < w->hist_n; ++k) {
            int32_t j = w->hist_pos - k;
            if (j < 0) {
                j += TOW_WATCH_LAGS;
            }
            w->acc[w->cur][k] += y * w->hist[j];
        }
        w->hist_pos = (w->hist_pos + 1) % TOW_WATCH_LAGS;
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

/* a block completed: it joins the window, the oldest leaves, the fits start */
static void block_done(tow_watch_t *w)
{
    int32_t k;
    w->cur = (w->cur + 1) % (TOW_WATCH_BLOCKS + 1);
    for (k = 0; k < TOW_WATCH_LAGS; ++k) {
        w->acc[w->cur][k] = 0.0f; /* the oldest block's slot becomes the filling one */
    }
    w->cur_n = 0;
    if (w->blocks_full < TOW_WATCH_BLOCKS) {
        w->blocks_full += 1;
    }
    if (w->blocks_full == TOW_WATCH_BLOCKS) {
        w->fit_next = -1;
        w->fit_lost = false;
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
        float z = NAN, f = NAN;
        if (w->fit_lost) {
            /* a fit of the set lost the mode: the rest are not needed */
        } else if (fit_window(w, w->fit_next, &z, &f)) {
            if (w->fit_next < 0) {
                w->win_zeta = z;
                w->win_f = f;
            } else {
                w->fit_zeta[w->fit_next] = z;
            }
        } else {
            w->fit_lost = true;
        }
        w->fit_next += 1;
        if (w->fit_next == TOW_WATCH_BLOCKS) {
            publish(w);
            done = true;
        }
    }
    return done;
}

/* the set's result: the estimate and its jackknife bound, or the reason */
static void publish(tow_watch_t *w)
{
    const float n = (float)TOW_WATCH_BLOCKS;
    float mean = 0.0f, ss = 0.0f;
    int32_t i;
    for (i = 0; i < TOW_WATCH_BLOCKS; ++i) {
        mean += w->fit_zeta[i];
    }
    mean /= n;
    for (i = 0; i < TOW_WATCH_BLOCKS; ++i) {
        const float e = w->fit_zeta[i] - mean;
        ss += e * e;
    }
    ss = sqrtf((n - 1.0f) / n * ss);
    w->zeta = w->zeta_lo = w->zeta_sd = w->f_hz = NAN;
    if (w->fit_lost) {
        w->reason = TOW_WATCH_MODE_LOST;
    } else if (w->win_weak) {
        w->reason = TOW_WATCH_WEAK;
    } else if (w->win_f * w->window_s < w->min_cycles) {
        w->reason = TOW_WATCH_FEW_CYCLES;
    } else if (!(ss <= fabsf(w->win_zeta) * TOW_WATCH_MAX_COV) && !(ss <= TOW_WATCH_SD_FLOOR)) {
        w->reason = TOW_WATCH_SPREAD;
    } else {
        w->zeta = w->win_zeta;
        w->f_hz = w->win_f;
        w->zeta_sd = ss;
        w->zeta_lo = w->win_zeta - TOW_WATCH_T95 * ss;
        w->reason = TOW_WATCH_OK;
        w->estimates += 1u;
    }
    /* the alarm's persistence: estimates in a row below zeta_alarm */
    w->below_n = (w->reason == TOW_WATCH_OK && w->zeta < w->zeta_alarm) ? w->below_n + 1 : 0;
}

/* The window's correlation (without block `without`, -1: all), its
 * autoregression, its roots, the bowing root: true with *zeta, *f_hz. */
static bool fit_window(tow_watch_t *w, int32_t without, float *zeta, float *f_hz)
{
    float a[TOW_WATCH_ORDER];
    float best = 0.0f;
    bool found = false;
    int32_t i, k;
    const int32_t skip = (without < 0) ? -1 : (w->cur + 1 + without) % (TOW_WATCH_BLOCKS + 1);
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
