/* tow_ssi.h - output-only modal identification of a multichannel record:
 * covariance-driven stochastic subspace identification (SSI-cov), its
 * stabilisation diagram, automatic selection of the stable poles, and a
 * moving-block bootstrap for each mode's 90 % intervals (and the same
 * from free decays by ERA, its bootstrap on the residual), with the floor
 * that the record's length allows beside them (Au's uncertainty law).
 *
 * References (the equations, not code, are taken from them):
 * - B. Peeters, G. De Roeck, "Reference-based stochastic subspace
 *   identification for output-only modal analysis", Mechanical Systems and
 *   Signal Processing 13(6), 1999: the output covariances R_k, their block
 *   Toeplitz matrix T = O Gamma, O from its SVD, A from O's shift
 *   invariance, the poles from A's eigenvalues;
 * - S.-K. Au, "Uncertainty law in ambient modal identification", Mechanical
 *   Systems and Signal Processing 48, 2014: c.o.v. of zeta about
 *   1 / sqrt(2 pi zeta N_c) for N_c cycles at high signal-to-noise ratio;
 * - H. R. Kuensch, "The jackknife and the bootstrap for general stationary
 *   observations", Annals of Statistics 17(3), 1989: the moving-block
 *   bootstrap (blocks of lagged products resampled with replacement).
 *
 * The stability criteria's defaults (2 % in frequency, 15 % in damping) are
 * wider than the customary 1 % and 5 %: on records of 9/zeta cycles a
 * mode's damping moves from order to order by a good part of its Au-law
 * c.o.v. (13 %), and the customary ones lost it in up to half the records
 * (tests/host/ident_accuracy.c, docs/measurements.md).
 *
 * Host code: double, allocates, not for the core. LAPACKE does the SVD
 * (the Toeplitz's and the Hankel's left singular vectors as the
 * eigenvectors of T T^T: less time than dgesvd, the modes' leading
 * vectors as accurate), the least squares and the eigenvalues. Cost:
 * O(n_samples * lags * ch^2) for the covariances, then per bootstrap
 * replicate one symmetric eigenproblem of size rows ch and one
 * eigenproblem of the chosen order.
 */
#ifndef TOW_SSI_H
#define TOW_SSI_H

#include <stddef.h>
#include <stdint.h>

#define TOW_SSI_MAX_CH 8     /* channels */
#define TOW_SSI_MAX_ORDER 80 /* model order (states) */
#define TOW_SSI_MAX_MODES 8  /* modes reported */
/* a free decay measures a mode over its own decay: where the record runs
 * on for more than this many of the mode's time constants 1 / (zeta w),
 * its free motion is below e^-6 (0.25 %) of its start and the rest is the
 * ambient motion, which ERA reads as a decay of its own, too lightly
 * damped (measured: a pitching mode of 0.097 read 0.045-0.058 in decays
 * of 60-90 s, 18-27 of its time constants; docs/measurements.md) */
#define TOW_ERA_SPAN 6.0

typedef struct {
    int block_rows;       /* i: the Toeplitz has i x i blocks (lags 1 .. 2i-1); 2 .. 400 */
    int order_max;        /* even, 2 .. min(TOW_SSI_MAX_ORDER, i * channels) */
    double f_min_hz;      /* poles outside [f_min_hz, f_max_hz] are not modes */
    double f_max_hz;
    double zeta_max;      /* poles damped more than this are not modes (0.6) */
    double stab_df;       /* stable: frequency within this fraction of the lower order's (0.02) */
    double stab_dzeta;    /* and damping within this fraction (0.15) */
    double stab_mac;      /* and shape MAC at least this (0.95; one channel: always 1) */
    double min_stable;    /* a mode: stable at this fraction of the orders at least (0.3) */
    int boot_n;           /* bootstrap replicates (200); 0: no intervals */
    int boot_blocks;      /* blocks the record is cut into for the bootstrap (20) */
    uint64_t seed;        /* the bootstrap's random stream (fixed: same record, same interval) */
} tow_ssi_opt_t;

/* the defaults above, for a band and block_rows */
void tow_ssi_defaults(tow_ssi_opt_t *o, double f_min_hz, double f_max_hz, int block_rows);

/* one pole of the stabilisation diagram */
typedef struct {
    int order;
    double f_hz, zeta;
    int stable; /* 1: within stab_df, stab_dzeta and stab_mac of a pole at order - 2 */
} tow_ssi_pole_t;

typedef enum {
    TOW_SSI_OK = 0,
    TOW_SSI_NARROW,  /* the interval is narrower than the Au-law floor: flagged, kept */
    TOW_SSI_SHORT    /* not enough data: the bootstrap lost the mode, the record is too short, or
                      * (a decay) too long for the mode's decay (TOW_ERA_SPAN) */
} tow_ssi_status_t;

typedef struct {
    double f_hz, f_lo_hz, f_hi_hz;     /* estimate and 90 % interval (NaN: boot_n 0, or lost) */
    double zeta, zeta_lo, zeta_hi;
    double zeta_floor_cov; /* Au's law at the estimate: 1 / sqrt(2 pi zeta N_c) */
    double zeta_cov;       /* the interval's c.o.v.: (hi - lo) / (2 * 1.645 * zeta) */
    double cycles;         /* N_c: the record's duration in cycles of this mode */
    int order;             /* the model order the estimate and the replicates use */
    int n_stable;          /* orders at which it is stable */
    int boot_found;        /* replicates in which it was found */
    int decay;             /* 1: from free decays (tow_era_identify) */
    tow_ssi_status_t status;
} tow_ssi_mode_t;

typedef struct {
    tow_ssi_mode_t mode[TOW_SSI_MAX_MODES]; /* by frequency, lowest first */
    int n_modes;
    tow_ssi_pole_t *poles; /* the stabilisation diagram (caller frees with tow_ssi_free) */
    int n_poles;
    int n_orders;          /* orders in the diagram: 2, 4, ... order_max */
} tow_ssi_result_t;

/* tow_ssi_identify: y holds n samples of ch channels, sample k channel c
 * at y[k * ch + c], every dt_s seconds; detrended already (the mean is
 * removed here). Returns 0 with the modes found (possibly none), or -1
 * with why for bad arguments (ch outside 1..TOW_SSI_MAX_CH, n too short
 * for the lags, a non-finite sample, options out of range) or a LAPACK
 * failure. r->poles is allocated; tow_ssi_free releases it. */
int tow_ssi_identify(const double *y, size_t n, int ch, double dt_s, const tow_ssi_opt_t *o,
                     tow_ssi_result_t *r, char *why, size_t whylen);
void tow_ssi_free(tow_ssi_result_t *r);

/* tow_era_identify: the same diagram and selection from free decays
 * (after a payout pulse) by the eigensystem realisation algorithm (J.-N.
 * Juang and R. S. Pappa, "An eigensystem realization algorithm for modal
 * parameter identification and model reduction", J. Guidance, Control and
 * Dynamics 8(5), 1985): the block Hankel matrix of the n_dec decays side by
 * side (block rows o->block_rows), its SVD, and A from the observability
 * matrix's shift, as SSI-cov. y[d] holds n[d] samples of ch channels from
 * the decay's start, the steady value removed. The intervals: a residual
 * bootstrap (a few decays are too few to resample themselves): each
 * decay's free response at the highest order a mode was chosen at (its
 * initial state by least squares), the residual's blocks of n[d] /
 * boot_blocks samples drawn with replacement and added back, o->boot_n
 * replicates, each mode sought in them as in tow_ssi_identify; the status
 * as there (found in under 90 %, or a fit that grows: "not enough data"),
 * and "not enough data" too for a mode the decays run on past TOW_ERA_SPAN
 * of its time constants (with boot_n 0 as well; when every mode is, no
 * bootstrap and no intervals); never "narrower than the floor": Au's law
 * is ambient data's.
 * Cost: one Hankel SVD a replicate. Returns as tow_ssi_identify; -1 also
 * when a decay is shorter than twice the block rows or all together give
 * fewer Hankel columns than rows. */
int tow_era_identify(const double *const *y, const size_t *n, int n_dec, int ch, double dt_s, const tow_ssi_opt_t *o,
                     tow_ssi_result_t *r, char *why, size_t whylen);

/* a decay of record_s seconds measures a mode of f_hz and zeta: it ends
 * within TOW_ERA_SPAN of the mode's time constants 1 / (zeta w). 1 or 0 */
int tow_era_within_span(double f_hz, double zeta, double record_s);

/* Au's uncertainty law: the c.o.v. of zeta a record of cycles N_c allows */
double tow_ssi_au_cov(double zeta, double cycles);

#endif
