/* tow_synth.h - synthetic records of known modes, for measuring the
 * identification: a linear modal system (1-3 modes, each its own frequency,
 * damping ratio and shape over the channels), each mode forced by its own
 * white noise or by white noise through the Dryden gust filter
 * (MIL-HDBK-1797's form: sqrt(tau/pi) (1 + sqrt(3) tau s) / (1 + tau s)^2,
 * tau = L / V), discretised exactly (C. F. Van Loan, "Computing integrals
 * involving the matrix exponential", IEEE Trans. Automatic Control 23(3),
 * 1978), sampled at times jittered as CAN frames arrive, with white sensor
 * noise of a stated fraction of each channel's response RMS.
 * Host code: double; allocates its scratch. */
#ifndef TOW_SYNTH_H
#define TOW_SYNTH_H

#include <stddef.h>
#include <stdint.h>

#define TOW_SYNTH_MAX_MODES 3
#define TOW_SYNTH_MAX_CH 4

typedef struct {
    int n_modes, ch;
    double f_hz[TOW_SYNTH_MAX_MODES], zeta[TOW_SYNTH_MAX_MODES];
    double shape[TOW_SYNTH_MAX_MODES][TOW_SYNTH_MAX_CH];
    double dt_s;        /* nominal sample period */
    double dryden_tau_s;/* 0: white forcing; else the Dryden filter's L / V */
    double noise_frac;  /* sensor noise RMS / response RMS, per channel */
    double jitter_s;    /* each sample's time: k dt_s + uniform(-jitter_s, +jitter_s) */
    uint64_t seed;
} tow_synth_t;

/* tow_synth_make: n samples of s->ch channels into y (row-major), their
 * times into t_s (NULL: not wanted). Returns 0, or -1 for arguments out of
 * range (modes 1..3, channels 1..4, f > 0, 0 < zeta < 1, dt_s > 0, the
 * jitter below dt_s / 2, f below a quarter of the sampling rate) or no
 * memory. */
int tow_synth_make(const tow_synth_t *s, size_t n, double *y, double *t_s);

#endif
