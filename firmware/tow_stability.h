/* tow_stability.h - criterion (51), the rough form (52), the exact
 * Routh-Hurwitz tests of the longitudinal sextic (39) and the lateral
 * quartic (61), the lower limits in sigma, and the periods (13), (29).
 *
 * Conventions: polynomials are c[0] + c[1] x + ... + c[n] x^n. A limit in
 * sigma is NaN when the criterion holds over the whole envelope (no limit
 * inside the table) and +INFINITY when it fails at the envelope's top (no
 * stable length in the table).
 */
#ifndef TOW_STABILITY_H
#define TOW_STABILITY_H

#include "tow_chain.h"
#include "tow_port.h"
#include "tow_table.h"

/* Refinement inside the crossing cell, bounded step counts (at most
 * TOW_SECT_EXACT + 1 and TOW_SECT_51 + 1). A cell is DU wide in ln(sigma).
 * The first step samples four points of the cell (around the cubic's
 * least point when the measures dip), which leaves a bracket; each further
 * step samples four points at once (one packed evaluation on the host)
 * and keeps a fifth: one step fewer when the first bracket is at most a
 * quarter cell, two fewer at most a twentieth, one more when wider.
 * (51): then the chord's root in the last bracket (within DU / 100: the
 * margin is linear there to float precision; tests check 1e-3 against
 * the exact path). Exact: the bracket's stable end, within DU / 500 =
 * 3.8e-4 relative in sigma, then the guard. */
#define TOW_SECT_51 2
#define TOW_SECT_EXACT 3
/* A band of instability can lie wholly between two columns (measured: an
 * 11 % wide band at mu m_w 40, phi 23.5 deg, between columns 21 % apart).
 * The scan interpolates continuous measures through four columns and tests
 * a cell's inside when their cubic dips below this value: the (51) margin
 * fraction, and the normalised Hurwitz determinants D3, D5 of the sextic
 * (cubic interpolation error measured below 1.2e-4 for both). */
#define TOW_DIP 1.0e-3f
/* The scan first certifies what it can from the envelope's top (300)
 * down: sigma from column 25 (30) up at once, then columns 21-25 and
 * 18-21 (cert_cols in tow_stability.c), each range by Kharitonov's theorem
 * on the box of the sextic's coefficients and a bound for (51), until one
 * fails; it then scans only the cells below the lowest certified column.
 * Measured on the benchmark's sortie mix: the top range holds at 97.5 % of
 * the updates, the two below it at all of those; a single box from column
 * 21 or lower to the top never holds, four cells from 17 to 21 at 31 %;
 * a chain on down to column 10 in steps of two cells holds mostly to 14
 * but costs more than the blocks it saves (10,369 instead of 10,024
 * instructions an update, measured before the last changes). */
/* The exact lower limit is the stable end of its bracket times (1 + guard):
 * the guard covers the table's interpolation error (coefficients within
 * 5e-5, measured) so the limit never falls below the true one. */
#define TOW_EXACT_GUARD 1.0e-3f

/* w = (z_w - k_D) / k_D of RHS(51) in t (below); no checks (k_D > 0 is
 * the caller's): the scan, the RHS and V_min's slope share it */
static inline float tow_w51(const tow_body_nd_t *b)
{
    return (b->z_w - b->k_d) / b->k_d;
}
/* RHS of (51) from B and t = p / (p + q): B (1 + w t / (2 - t)),
 * w = tow_w51, since p / (p + 2q) = t / (2 - t). NaN on bad input. */
float tow_rhs51_bt(float B, float t, const tow_body_nd_t *b);
/* RHS of (51) from a wire: B {1 + p (z_w - k_D) / ((p + 2q) k_D)}. */
float tow_rhs51(const tow_wire_t *w, const tow_body_nd_t *b);
/* (52): b2 z_w / k_D. */
float tow_rhs52(const tow_wire_t *w, const tow_body_nd_t *b);

/* Coefficients of the full sextic (39) (no term dropped, unlike (44)):
 * needs only a1, b2 and P of the wire. */
void tow_sextic39(float a1, float b2, float P, const tow_body_nd_t *b, float c[7]);
/* Coefficients of the lateral quartic (61), gamma = c / b = 1 / beta. */
void tow_quartic61(float gamma, const tow_body_nd_t *b, float c[5]);

/* tow_routh_stable: true iff every root has a negative real part, by the
 * Routh array (not Hurwitz determinants: those overflow float for short
 * wires). n must be 4 or 6 (false otherwise); any non-positive or
 * non-finite entry -> false. Unrolled, O(1). */
bool tow_routh_stable(const float *c, int32_t n);

/* Exact tests at one wire shape. */
bool tow_long_stable(const tow_wire_t *w, const tow_body_nd_t *b);
bool tow_lat_stable(float beta, const tow_body_nd_t *b);

/* Longitudinal lower limits at one phi (sigma; see the NaN / INF rule). */
typedef struct {
    float sigma51;    /* least sigma above which (51) with margin holds */
    float sigma_exact; /* last crossing into stability of the sextic (39), guarded */
} tow_long_limits_t;

/* tow_long_limits
 * Scans the table's sigma columns from the top down (the last crossing, so
 * the short-wire island of the sextic is never taken for a payout), after
 * certifying the top of the table where it can (the chain of ranges above),
 * looking also inside each cell for a band narrower than the column
 * spacing (see TOW_DIP), then refines inside the crossing cell. margin >= 0
 * applies to (51) only. A band narrower than the dip test resolves (well under 1 %
 * of sigma, where the measures barely cross zero) can still be missed: the
 * advisor therefore also requires the present length itself to pass the
 * exact test before it says HOLD.
 * Returns TOW_OK; TOW_ERR_ARG (NULL / non-finite; mu m_w <= 0 or k_D <= 0,
 * which no valid configuration gives); TOW_ERR_PHI outside the envelope
 * (out all NaN). Bounded: at most three certificates (four columns, one
 * four-lane Routh test each), at most TOW_TBL_NU / TOW_BLK block evaluations of four
 * columns, and per criterion one crossing: a four-point sample and at most
 * TOW_SECT_EXACT + 1 (TOW_SECT_51 + 1) four-point steps; every loop has a
 * fixed bound. */
tow_status_t tow_long_limits(float phi_rad, const tow_body_nd_t *b, float margin,
                             tow_long_limits_t *out);

/* tow_lateral_band
 * The band of beta = b/c in which the lateral quartic (61) is unstable for
 * this body: the lateral discriminant (62) is a quadratic in gamma = 1/beta
 * (leading coefficient m_q z_w > 0) with roots g1 < g2; unstable between.
 * *beta_lo = 1/g2, *beta_hi = 1/g1 (INFINITY when g1 <= 0); both NaN when
 * there is no band (discriminant <= 0 or g2 <= 0). Returns TOW_ERR_ARG on
 * NULL / non-finite input. O(1). */
tow_status_t tow_lateral_band(const tow_body_nd_t *b, float *beta_lo, float *beta_hi);

/* Periods in seconds (13), (29) times sqrt(c/g): P_L = 2 pi sqrt(beta),
 * P_A = 2 pi sqrt(cos phi / A), P_B = 2 pi sqrt(cos phi / B). NaN on bad input. */
typedef struct {
    float p_l_s, p_a_s, p_b_s;
} tow_periods_t;
void tow_periods(const tow_wire_t *w, float cos_phi, float c_m, tow_periods_t *out);

#endif
