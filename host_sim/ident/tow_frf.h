/* tow_frf.h - forced-response identification: the modes of a record whose
 * input is a periodic excitation (towsim's multisine payout, a flight
 * test's continuous excitation), from its frequency response function.
 *
 * Why beside SSI-cov: a heavily damped mode (full drag's bowing, 0.2-0.5)
 * is lost in output-only data (its correlation is over in a few seconds,
 * among the gusts' own poles and the wire's relaxation) and its free decay
 * is over within its pulse; driven through a whole record by a known input
 * it stands out of the turbulence by averaging (docs/identification.md).
 *
 * The method (the equations, not code, are taken from them):
 * - R. Pintelon, J. Schoukens, "System Identification: A Frequency Domain
 *   Approach", 2nd ed., Wiley-IEEE 2012, ch. 2 and 9: a periodic input's
 *   whole periods, the frequency response at its excited harmonics as the
 *   mean of the periods' ratios Y_p / U_p, and its noise variance from the
 *   periods' scatter (nonparametric: no model of the turbulence), the
 *   weighted least squares in the frequency domain with those variances;
 * - G. H. Golub, V. Pereyra, "The differentiation of pseudo-inverses and
 *   nonlinear least squares problems whose variables separate", SIAM J.
 *   Numer. Anal. 10(2), 1973 (variable projection): the residues and the
 *   direct terms by linear least squares for given poles, the poles by
 *   Levenberg-Marquardt on what is left.
 * The model: every channel c a sum over the modes, common to all channels,
 * of a complex pair of residues, plus d_c + e_c s (the quasi-static part
 * and a rate's direct push); the poles parametrised as log(w_n) and
 * logit(zeta), so an interval stays within (0, 1). 90 % intervals from the
 * Gauss-Newton covariance, its scale the fit's chi-square per degree of
 * freedom where that is above 1.
 *
 * Host code: double, LAPACKE for the least squares; the results in the
 * caller's structs, the scratch static (not reentrant: one thread).
 */
#ifndef TOW_FRF_H
#define TOW_FRF_H

#include <stddef.h>

#include "tow_ssi.h"

#define TOW_FRF_MAX_CH 4
#define TOW_FRF_MAX_LINES 48  /* excited harmonics kept (the lowest) */
#define TOW_FRF_MAX_MODES 3
#define TOW_FRF_MIN_PERIODS 4 /* whole periods after the first (the transient) */
#define TOW_FRF_MAX_PERIODS 64 /* those used (the first ones) */
#define TOW_FRF_PERIODIC 0.9  /* the input's autocorrelation at its period at least this */

/* tow_frf_period: the period of u (n samples every dt_s, its mean
 * removed here): the shortest lag in [min_s, max_s] that is a local
 * maximum of u's normalised autocorrelation and at least TOW_FRF_PERIODIC,
 * refined to the grid's sample; 0 when there is none (not periodic, or
 * not long enough for two periods). O(n (max_s - min_s) / dt_s / 100):
 * sought on every tenth sample. */
double tow_frf_period(const double *u, size_t n, double dt_s, double min_s, double max_s);

typedef struct {
    int n_ch, n_lines, periods;
    double period_s;
    double f_hz[TOW_FRF_MAX_LINES];                   /* the excited harmonics */
    double h_re[TOW_FRF_MAX_CH][TOW_FRF_MAX_LINES];   /* the mean of Y_p / U_p */
    double h_im[TOW_FRF_MAX_CH][TOW_FRF_MAX_LINES];
    /* the mean's noise covariance at each line, of the real vector (Re H_0 ..
     * Re H_{ch-1}, Im H_0 .. Im H_{ch-1}): the periods' scatter / periods,
     * pooled over 5 lines, circular (the channels' noise is one motion's,
     * so correlated: the fit whitens by it) */
    double cov[TOW_FRF_MAX_LINES][2 * TOW_FRF_MAX_CH][2 * TOW_FRF_MAX_CH];
} tow_frf_t;

/* tow_frf_estimate: the frequency response of y (n samples of ch
 * channels, sample k channel c at y[k * ch + c]) to u (n samples), every
 * dt_s, over the whole periods of period_s after the first; the excited
 * harmonics those up to f_max_hz where u's mean amplitude is at least a
 * tenth of its largest; at most TOW_FRF_MAX_PERIODS periods (the first
 * after the transient). 0, or -1 with why: ch outside 1..TOW_FRF_MAX_CH,
 * fewer than TOW_FRF_MIN_PERIODS periods, fewer than 3 excited lines, a
 * non-finite sample. O(n ch lines). */
int tow_frf_estimate(const double *u, const double *y, size_t n, int ch, double dt_s, double period_s,
                     double f_max_hz, tow_frf_t *F, char *why, size_t whylen);

typedef struct {
    int n_modes;                       /* the order chosen (0 .. TOW_FRF_MAX_MODES) */
    tow_ssi_mode_t mode[TOW_FRF_MAX_MODES]; /* by frequency; cycles: the periods' in all, no floor */
    double chi2[TOW_FRF_MAX_MODES + 1]; /* the best fit at each order (index: modes) */
    int dof[TOW_FRF_MAX_MODES + 1];
} tow_frf_fit_t;

/* tow_frf_resolved: whether a mode of f_hz and zeta is as wide as the
 * lines of a period_s excitation (its half-power width 2 zeta f at least
 * their spacing 1 / period_s): what the forced response resolves. O(1). */
int tow_frf_resolved(double period_s, double f_hz, double zeta);

/* tow_frf_fit: the modes of F. Each order from 1 mode up is fitted from
 * deterministic starts: the order below's best fit with one mode more at
 * each of 6 frequencies over the excited band and zeta 0.05 and 0.3; a
 * mode more is taken while it lowers the chi-square by more than the 99 %
 * point for the parameters it adds and every mode of the fit is resolved
 * (its half-power width 2 zeta f at least one line's spacing: a pole
 * between the lines fits their noise). A mode is reported where it is
 * resolved and inside the excited band; its status TOW_SSI_OK, or
 * TOW_SSI_SHORT where its interval is not finite or its lower bound is
 * not resolved (its width then not measured). 0, or -1 with why (no fit
 * converged). O(starts x iterations x ch x lines x modes^2). */
int tow_frf_fit(const tow_frf_t *F, tow_frf_fit_t *out, char *why, size_t whylen);

#endif
