/* ref_exact.h - the double-precision exact path (host only, no tables).
 *
 * Computes every quantity of the firmware core directly from Glauert's
 * closed forms (R&M 1312), in long double for the wire and double elsewhere.
 * It is the reference the tests, towgen and the benchmark compare with.
 * Angles in radians unless the name says _deg.
 */
#ifndef REF_EXACT_H
#define REF_EXACT_H

#include <stdbool.h>

/* Wire coefficients of one steady shape (paper eqs (5), (8), (21)-(23),
 * (27), (47)); non-dimensional. */
typedef struct {
    double phi_rad;  /* inclination of the wire at the body */
    double beta;     /* b/c, depth over c */
    double alpha;    /* a/c, trail over c */
    double sigma;    /* s/c */
    double a1, b1, a2, b2;
    double S, P;     /* (23) */
    double A, B;     /* (27) */
    double p, q;     /* (47) */
} ref_wire_t;

/* Shape and coefficients for given phi (0 <= phi < pi/2) and beta > 0.
 * Small beta is handled by series (no cancellation in Delta (21)).
 * Returns 0, or -1 for arguments outside that domain. */
int ref_wire_from_beta(double phi_rad, double beta, ref_wire_t *w);

/* Same, from sigma = s/c > 0 (beta = asinh(sigma + tan phi) - asinh(tan phi)). */
int ref_wire_from_sigma(double phi_rad, double sigma, ref_wire_t *w);

/* beta for given sigma, and sigma for given beta (eq (8)); phi in radians. */
double ref_beta_of_sigma(double phi_rad, double sigma);
double ref_sigma_of_beta(double phi_rad, double beta);

/* Non-dimensional body coefficients (36); x_u = 2 k_D. */
typedef struct {
    double k_d, z_w, m_q, mu_mw;
} ref_body_t;

/* RHS of criterion (51): B {1 + p (z_w - k_D) / ((p + 2q) k_D)}. */
double ref_rhs51(const ref_wire_t *w, const ref_body_t *b);
/* rough form (52): b2 z_w / k_D */
double ref_rhs52(const ref_wire_t *w, const ref_body_t *b);

/* Polynomial coefficients, c[0] is the constant term, c[n] the leading. */
void ref_sextic39(const ref_wire_t *w, const ref_body_t *b, double c[7]);
void ref_sextic44(const ref_wire_t *w, const ref_body_t *b, double c[7]);
void ref_quartic61(double gamma, const ref_body_t *b, double c[5]);

/* Routh-Hurwitz: true when every root of c[0] + ... + c[n] x^n has a
 * negative real part (n <= 8). */
bool ref_hurwitz_stable(const double *c, int n);

/* Longitudinal (sextic (39)) and lateral (quartic (61)) stability at (phi, sigma). */
bool ref_long_stable(double phi_rad, double sigma, const ref_body_t *b);
bool ref_lat_stable(double phi_rad, double sigma, const ref_body_t *b);

/* Critical mu m_w values of the paper's Table 1 at one wire shape:
 * pendulum (48), bowing (49), pitching (50) (two roots, lo < hi; NaN if none). */
void ref_table1(const ref_wire_t *w, const ref_body_t *b, double *pend, double *bow,
               double *pitch_lo, double *pitch_hi);

/* Table 2: mu m_w roots of the lateral discriminant (62) at gamma = c/b. */
int ref_table2(double gamma, const ref_body_t *b, double *mu_lo, double *mu_hi);

/* (63): the two critical gammas. */
void ref_gamma63(const ref_body_t *b, double *g_lo, double *g_hi);

/* The unstable range of mu m_w for the sextic at one wire shape, by
 * scanning mu in [mu_lo, mu_hi] (log grid) and bisecting each crossing.
 * use44 selects (44) instead of (39). Returns the number of ranges found
 * (first one in *r_lo, *r_hi). */
int ref_unstable_mu_range(const ref_wire_t *w, const ref_body_t *b, bool use44,
                         double *r_lo, double *r_hi);

#endif
