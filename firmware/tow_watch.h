/* tow_watch.h - the in-flight damping watch (docs/watch.md): the bowing
 * mode's frequency and damping ratio measured from one channel of the
 * body's motion (the IMU's normal acceleration, 1803), over a sliding
 * window, with the lower end of a 90 % interval.
 *
 * Method (output-only, as flutter test crews watch a mode's damping):
 *  1. each sample: a DC blocker (corner f_t / 8) and a fourth-order
 *     Butterworth low-pass (corner 2 f_t), f_t the frequency the watch is
 *     tuned to (the model's bowing frequency, tow_watch_tune);
 *  2. decimation to TOW_WATCH_SPP samples a period of f_t;
 *  3. the lagged products x[n] x[n-k], k = 0 .. TOW_WATCH_LAGS - 1, summed
 *     in TOW_WATCH_BLOCKS blocks of window_s / TOW_WATCH_BLOCKS: the
 *     window is the latest TOW_WATCH_BLOCKS complete blocks;
 *  4. for a random response the correlation R(k) of the window is a sum of
 *     decaying exponentials at the system's poles (the natural excitation
 *     technique: G. H. James, T. G. Carne, J. P. Lauffer, "The natural
 *     excitation technique (NExT) for modal parameter extraction from
 *     operating structures", Modal Analysis 10(4), 1995): an
 *     autoregression of order TOW_WATCH_ORDER fitted to R(4) .. R(L-1) by
 *     least squares (Householder QR); the lags below TOW_WATCH_SKIP are
 *     left out, so that white sensor noise (lag 0) and the filters' and the
 *     gusts' short memory do not enter (the least-squares complex
 *     exponential method:
 *     D. L. Brown, R. J. Allemang, R. Zimmerman, M. Mergeay, "Parameter
 *     estimation techniques for modal analysis", SAE 790221, 1979);
 *  5. its roots (Durand-Kerner, bounded iterations), each one's amplitude
 *     in the correlation (the Vandermonde system of R(SKIP) ..
 *     R(SKIP + ORDER - 1)); the bowing mode is the complex root of the
 *     largest amplitude within a factor 1.5 of f_t in frequency (not the
 *     nearest, nor the least damped: the fit's spare roots fall nearer a
 *     model's frequency that is off, and some are lightly damped);
 *  6. a mode, not noise: a root whose amplitude lies within the noise of
 *     the correlation itself (Bartlett's scale R(0) / sqrt(n) for n
 *     samples, times TOW_WATCH_MIN_AMP) gives no estimate, nor a
 *     jackknife spread larger than the estimate (and 0.02): a record of
 *     white noise has roots near any frequency, some lightly damped;
 *  7. the interval: the delete-one-block jackknife of zeta over the
 *     window's blocks (B. Efron, C. Stein, "The jackknife estimate of
 *     variance", Ann. Statist. 9(3), 1981), zeta_lo = zeta - t s with t
 *     Student's 95 % point for B - 1 degrees of freedom (the lower end of a
 *     two-sided 90 % interval, as towid's);
 *  8. the energy's decay, a second estimate of the damping: the decimated
 *     signal demodulated at f_d (a phasor), low-passed (fourth-order
 *     Butterworth, corner TOW_WATCH_ENV_CUT f_d), |z|^2 averaged over
 *     each TOW_WATCH_SPP samples (one period of f_t): the mode's energy E.
 *     For a mode forced by white noise the covariance of E decays as
 *     e^(-2 zeta w tau) whatever its frequency does meanwhile (the phase
 *     drops out of |z|^2): a frequency that the gusts move widens the
 *     correlation's peak (step 4 reads the width) but not the energy's
 *     decay. Its decay per period rho by least squares of c(k + 1) on c(k)
 *     from lag TOW_WATCH_ENV_K1 to where the mode's part has fallen by
 *     e^2 at step 4's damping (further, the gusts' slower modulation of E
 *     would be read as the mode's); the same jackknife. f_d is f_t until
 *     a window's fits measure the mode more than TOW_WATCH_RELOCK from it;
 *     then the band moves there and its window refills;
 *  9. the estimate: step 8's when step 4's lies above its upper bound
 *     (zeta_E + t s_E: the peak is wider than the energy's decay allows)
 *     and the window holds TOW_WATCH_ENV_MIN_CYCLES periods; otherwise
 *     step 4's, the less noisy (E's record holds about window_s 2 zeta w
 *     independent values: in fewer periods its low tail, which the choice
 *     picks out, reached zeta_alarm on linear records, docs/watch.md);
 *     step 4's alone while step 8's window is not full at the measured
 *     frequency.
 * The fits run after a block completes, one fit per sample taken (the
 * window's and the B jackknife fits over B + 1 samples), so no sample
 * costs more than one fit.
 *
 * Memory: one tow_watch_t, owned by the caller; no heap, no globals, no
 * libm. Time is an argument (ms, wrapping at 2^32), as for the advisor.
 */
#ifndef TOW_WATCH_H
#define TOW_WATCH_H

#include "tow_port.h"

#define TOW_WATCH_BLOCKS 8     /* blocks of a window (the jackknife's B) */
#define TOW_WATCH_LAGS 33      /* lags 0 .. 32: four periods of f_t */
#define TOW_WATCH_ORDER 6      /* the autoregression's order */
#define TOW_WATCH_SKIP 4       /* its first lag: half a period of f_t */
#define TOW_WATCH_SPP 8        /* decimated samples a period of f_t */
#define TOW_WATCH_T95 1.895f   /* Student's t, 95 %, 7 degrees of freedom */
#define TOW_WATCH_PERSIST 2    /* the alarm: this many estimates in a row below zeta_alarm */
#define TOW_WATCH_RATE_TOL 0.2f /* a block's span within this of the nominal rate's */
#define TOW_WATCH_RETUNE 1.25f /* a prediction beyond this ratio of f_t retunes */
#define TOW_WATCH_NAME_RATIO 1.5f /* the bowing root lies within this ratio of f_t */
#define TOW_WATCH_ZETA_FLOOR (-0.5f)/* ... and is damped more than this (a root below: no mode) */
#define TOW_WATCH_FROZEN_N 50  /* this many equal samples in a row: the sensor is frozen */
#define TOW_WATCH_GAP_PERIODS 5u /* a gap of more than this many sample periods resets */
#define TOW_WATCH_ROOT_STEP 2e-6f /* the root finder stops when no root moves more */
#define TOW_WATCH_ROOT_SWEEPS 100 /* ... or after this many sweeps */
#define TOW_WATCH_SPIKE 12.0f  /* a sample this many running RMS off the mean: a spike */
#define TOW_WATCH_MIN_AMP 1.0f /* a mode's amplitude at lag SKIP: this many R(0) / sqrt(n) */
#define TOW_WATCH_MAX_COV 0.6f /* the jackknife's s at most this times |zeta| ... */
#define TOW_WATCH_SD_FLOOR 0.01f /* ... or at most this */
#define TOW_WATCH_ENV_CUT 0.15f /* the energy's band: its low-pass corner, times f_d */
#define TOW_WATCH_ENV_K1 2     /* the energy's correlation fitted from this lag (periods of f_t) ... */
#define TOW_WATCH_ENV_LAGS 13  /* ... to TOW_WATCH_ENV_LAGS - 1 */
#define TOW_WATCH_ENV_WARM 8   /* energy samples skipped while its filters settle */
#define TOW_WATCH_RELOCK 0.05f /* a measured frequency this far from f_d moves the energy's band */
#define TOW_WATCH_ENV_MIN_CYCLES 400.0f /* the energy's estimate only from a window of this many periods */

/* Why there is no estimate (tow_watch_t.reason; counted in resets[]):
 * X(NAME, name, meaning), the enum TOW_WATCH_<NAME> in this order. */
#define TOW_WATCH_REASON_LIST(X)                                                                   \
    X(OK, "ok", "an estimate")                                                                     \
    X(OFF, "off", "not enabled, or not tuned yet (no model frequency)")                            \
    X(FILLING, "filling", "the window is not full since the last reset")                           \
    X(FEW_CYCLES, "few_cycles", "the window holds fewer than min_cycles periods")                  \
    X(MODE_LOST, "mode_lost", "no root near f_t in the window's fit or a jackknife fit")            \
    X(WEAK, "weak", "the root's amplitude is within the correlation's noise")                      \
    X(SPREAD, "spread", "the jackknife's spread is above its limit")                               \
    X(GAP, "gap", "reset: no sample for more than TOW_WATCH_GAP_PERIODS periods, or stale_ms")     \
    X(BAD_SAMPLE, "bad_sample", "reset: a NaN, Inf or refused sample")                             \
    X(FROZEN, "frozen", "reset: TOW_WATCH_FROZEN_N equal samples in a row")                        \
    X(SPIKE_SEEN, "spike", "reset: a sample TOW_WATCH_SPIKE running RMS off")                      \
    X(RETUNED, "retuned", "reset: the model's frequency moved beyond TOW_WATCH_RETUNE")            \
    X(RATE, "rate", "reset: a block's samples came at a rate 20 % off fs_hz")
typedef enum {
#define TOW_X_REASON(name, text, meaning) TOW_WATCH_##name,
    TOW_WATCH_REASON_LIST(TOW_X_REASON)
#undef TOW_X_REASON
    TOW_WATCH_REASONS
} tow_watch_reason_t;

/* One direct-form II transposed biquad. */
typedef struct {
    float b0, b1, b2, a1, a2; /* y = b0 x + s1; s1 = b1 x - a1 y + s2; s2 = b2 x - a2 y */
    float s1, s2;
} tow_biquad_t;

typedef struct {
    /* settings (tow_watch_init) */
    float fs_hz;          /* the channel's nominal sampling rate */
    float window_s, zeta_alarm, min_cycles;
    /* tuning (tow_watch_tune) */
    bool tuned;
    float f_t_hz;         /* the frequency tuned to */
    int32_t decim;        /* input samples a decimated sample */
    int32_t block_len;    /* decimated samples a block */
    float dt_dec_s;       /* decimated sample period */
    /* the signal path */
    bool have_last;
    uint32_t last_t_ms;
    float last_x;         /* the previous raw sample (DC blocker, frozen test) */
    int32_t same_n;       /* equal raw samples in a row */
    float dc_a, dc_y;     /* DC blocker: y = x - x_prev + a y_prev */
    float ms_x2;          /* running mean square of the DC-blocked signal (spikes) */
    int32_t ms_n;         /* samples in it, up to its time constant */
    tow_biquad_t lp[2];
    int32_t phase;        /* input samples since the last decimated one */
    int32_t warm;         /* decimated samples still to skip after a reset (filters settle) */
    float hist[TOW_WATCH_LAGS]; /* the latest decimated samples, ring */
    int32_t hist_pos, hist_n;
    /* the window: block sums of lagged products; acc[cur] is filling */
    float acc[TOW_WATCH_BLOCKS + 1][TOW_WATCH_LAGS];
    int32_t cur, cur_n;   /* the filling block and its decimated samples */
    uint32_t cur_t0_ms;   /* the time of its first */
    int32_t blocks_full;  /* complete blocks since the reset, up to TOW_WATCH_BLOCKS */
    /* the fits of the latest complete window, one a sample */
    int32_t fit_next;     /* -1: the window's fit; 0 .. B-1: without block i; B: done */
    float fit_zeta[TOW_WATCH_BLOCKS]; /* the jackknife's: zeta without block i */
    float win_zeta, win_f;
    bool fit_lost;
    /* the energy path (step 8): the decimated signal demodulated at f_d
     * by a phasor, low-passed (two sections each for re and im), its
     * |z|^2 averaged over TOW_WATCH_SPP samples into one energy sample */
    float env_f_hz;       /* f_d, the frequency demodulated at */
    float env_cr, env_ci; /* e^(-i 2 pi f_d dt_dec) */
    float env_pr, env_pi; /* the phasor now */
    tow_biquad_t env_lp[2][2]; /* [re, im][section] */
    float env_sum;        /* |z|^2 summed over the samples of this energy sample */
    int32_t env_phase, env_warm;
    float env_hist[TOW_WATCH_ENV_LAGS]; /* the latest energy samples, ring */
    int32_t env_pos, env_n;
    float env_acc[TOW_WATCH_BLOCKS + 1][TOW_WATCH_ENV_LAGS + 1]; /* lagged products, [LAGS]: sum */
    int32_t env_cnt[TOW_WATCH_BLOCKS + 1]; /* energy samples a block */
    int32_t env_full;     /* complete blocks since the energy's window restarted */
    int32_t env_k2;       /* the set's last lag of the energy's fit */
    float env_zeta, env_fit[TOW_WATCH_BLOCKS]; /* the window's energy damping, the jackknife's */
    bool env_bad;         /* a fit of the set found no decay */
    /* scratch of one fit (here, not on the stack: the stack budget is 1 KiB) */
    float r[TOW_WATCH_LAGS];
    float qr[TOW_WATCH_LAGS - TOW_WATCH_SKIP - TOW_WATCH_ORDER][TOW_WATCH_ORDER + 1];
    float root_re[TOW_WATCH_ORDER], root_im[TOW_WATCH_ORDER];
    /* outputs: NaN unless reason is TOW_WATCH_OK */
    float zeta, zeta_lo, f_hz;
    float zeta_sd;        /* the jackknife's standard deviation of zeta */
    float win_amp;        /* the window's bowing root's amplitude at lag SKIP over R(0) */
    bool win_weak;        /* ... below TOW_WATCH_MIN_AMP / sqrt(the window's samples) */
    tow_watch_reason_t reason;
    int32_t below_n;      /* estimates in a row below zeta_alarm (the alarm's persistence) */
    /* counters */
    uint32_t samples, fits, estimates;
    uint32_t env_estimates; /* estimates that are the energy's decay (the correlation's read wider) */
    uint32_t relocks;     /* moves of the energy's band to the measured frequency */
    uint32_t resets[TOW_WATCH_REASONS]; /* by reason */
} tow_watch_t;

/* tow_watch_init
 * fs_hz the channel's nominal rate (50 for the IMU), window_s the window
 * (each of its 8 blocks at least 8 decimated samples: checked at tune,
 * which refuses a frequency the window is too short for), zeta_alarm the alarm's damping ratio,
 * min_cycles the periods of f_t the window must hold. Returns TOW_OK, or
 * TOW_ERR_ARG for NULL or a value not finite and positive (zeta_alarm and
 * min_cycles may be 0); then *w is off. The watch starts untuned: reason
 * TOW_WATCH_OFF. O(1). */
TOW_CHECKRETURN tow_status_t tow_watch_init(tow_watch_t *w, float fs_hz, float window_s, float zeta_alarm,
                                            float min_cycles);

/* tow_watch_tune
 * The model's bowing frequency now (the advisor's 1 / p_b_s). The first
 * finite positive one tunes the watch; later ones retune it (a reset,
 * counted as TOW_WATCH_RETUNED) only when they leave [f_t / 1.25, 1.25 f_t].
 * NaN, Inf, <= 0, a frequency above fs_hz / (2 TOW_WATCH_SPP) (no room
 * for the decimation) or one that needs a decimation above 1e6 or a window
 * shorter than 8 blocks of 8 decimated samples leave the tuning as it is
 * and return TOW_ERR_RANGE;
 * TOW_ERR_ARG for NULL. O(1) (a retune designs the filters: a few dozen
 * operations). */
tow_status_t tow_watch_tune(tow_watch_t *w, float f_model_hz);

/* tow_watch_sample
 * One accepted sample x (SI units of the channel) taken at t_ms. NaN or
 * Inf (a refused reading: pass NAN), a gap of more than
 * TOW_WATCH_GAP_PERIODS periods since the previous sample, a run of
 * TOW_WATCH_FROZEN_N equal samples, a sample TOW_WATCH_SPIKE running RMS
 * from the mean, or a block whose samples span a time 20 % off what
 * fs_hz gives (the channel is not at its nominal rate) resets the window
 * (the estimate goes NaN, the reason is counted): no estimate is ever made from data with a fault in its
 * window. Untuned: the sample is counted and otherwise ignored. Returns
 * true when the estimate changed (a fit set finished). Cost: the filters
 * and one decimated sample's lagged products (TOW_WATCH_LAGS
 * multiply-adds) and energy path (four biquads, a phasor step; every
 * TOW_WATCH_SPP decimated samples TOW_WATCH_ENV_LAGS multiply-adds) at
 * most, plus at most one least-squares fit, its roots and one energy fit
 * (a few thousand operations) in the samples after a block completes. */
bool tow_watch_sample(tow_watch_t *w, float x, uint32_t t_ms);

/* tow_watch_check_missing
 * Called with the time now (the advisory's tick): with no sample for more
 * than stale_ms since the last one, the window resets (TOW_WATCH_GAP).
 * O(1). */
void tow_watch_check_missing(tow_watch_t *w, uint32_t now_ms, uint32_t stale_ms);

/* Whether the alarm holds: an estimate (reason TOW_WATCH_OK) below
 * zeta_alarm, and the one before it too (TOW_WATCH_PERSIST in a row,
 * window_s / 8 apart: a single low window is within the estimator's
 * spread often enough to alarm falsely, docs/measurements.md). */
bool tow_watch_alarm(const tow_watch_t *w);

/* Name of a reason ("ok", "off", "filling", ...); "?" for unknown values.
 * Inline: only the host's tools call it, and the images carry no strings. */
static inline const char *tow_watch_reason_name(tow_watch_reason_t r)
{
    static const char *const names[TOW_WATCH_REASONS] = {
#define TOW_X_REASON(name, text, meaning) text,
        TOW_WATCH_REASON_LIST(TOW_X_REASON)
#undef TOW_X_REASON
    };
    return ((uint32_t)r < (uint32_t)TOW_WATCH_REASONS) ? names[r] : "?";
}

#endif
