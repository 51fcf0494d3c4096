/* tow_box.h - the stability criteria over the tolerance box
 * (docs/configuration.md, [tolerance]): each of C_D, C_Zw, C_ma, C_mq and B anywhere
 * within +-f of its value ([tolerance] in the configuration).
 *
 * C_D moves the wire's shape (phi, c, sigma through D) and k_D, so it is
 * taken at its two ends, each a shape with its own chain. At one shape k_D
 * is fixed and z_w (C_Zw), m_q (C_mq / B) and mu m_w (C_ma / B) range over
 * intervals (B's correlation between m_q and mu m_w is dropped: the
 * intervals hold the whole box, and more). At each shape two bodies are
 * judged, both with the smallest mu m_w and m_q (the least stiffness and
 * damping), one with the smallest z_w and one with the largest:
 *  - (51) is linear in w = (z_w - k_D) / k_D and needs most where mu m_w is
 *    smallest, so it holds over the box iff it holds for these two;
 *  - the sextic (39) at one wire (the present length's test, HOLD's, and
 *    V_min's) is judged over the whole rectangle of z_w and mu m_w at the
 *    smallest m_q: there its coefficients are affine in (z_w, mu m_w), so
 *    by the edge theorem the rectangle is stable iff its four edges are,
 *    and along each edge Delta5 is a polynomial (degree 4 along mu m_w, 5
 *    along z_w), positive on it by its Bernstein coefficients, halved up
 *    to four times where the whole edge's do not show it (a proof, for
 *    that rectangle);
 *  - the sextic's lower limit is taken at the two bodies alone (mu m_w at
 *    its smallest), and for the quartic (61) all eight corners: not
 *    theorems. An unstable region at a larger mu m_w or an inner C_D can
 *    lie beyond both bodies' limits; where it does, (51), which is exact
 *    over the box, has been the higher limit (docs/measurements.md,
 *    Tolerance box, has how often and by how much). A rigorous limit over
 *    mu m_w's interval (the segment test at every column) costs about 20
 *    nominal updates, beyond the box's budget of 5; the present length's
 *    test keeps HOLD away where an inner body is unstable. Why cheaper
 *    certificates (Kharitonov's on the coefficient box) do not hold:
 *    docs/design.md, Tolerance box. tests/unit/test_box.c checks the limits and
 *    the present-length test against the exact path's dense sampling of
 *    the box (the 3^5 grid and random interior points).
 * Memory: one tow_box_t, the caller's (the scans' inputs live here, not on
 * the stack, whose budget is 1 KiB). No heap.
 */
#ifndef TOW_BOX_H
#define TOW_BOX_H

#include "tow_chain.h"
#include "tow_config.h"
#include "tow_search.h"

/* shapes: C_D's two ends, and for the present length's test its nominal
 * value too (the sextic can be unstable at a length for a body of nominal
 * C_D where both ends are stable: tests/unit/test_box.c has one) */
#define TOW_BOX_SHAPES 3

typedef struct {
    int32_t n;                        /* shapes of the limits: 1 (no C_D tolerance) or 2 */
    int32_t n_test;                   /* shapes of the present-length tests: n, or 3 (the nominal C_D) */
    int32_t k_nom;                    /* the shape at the nominal C_D: 0, or 2 (its chain the nominal's) */
    tow_chain_t ch[TOW_BOX_SHAPES];   /* the chain at each shape's C_D */
    float cd[TOW_BOX_SHAPES];         /* that C_D */
    tow_body_nd_t lo[TOW_BOX_SHAPES]; /* the lowest body of the box at each shape */
    tow_body_nd_t hi[TOW_BOX_SHAPES]; /* the highest (k_D the same as lo's) */
    /* the two bodies judged at each shape (above): w_lo and w_hi */
    tow_body_nd_t worst[TOW_BOX_SHAPES][2];
    tow_sextic_pre_t pre[TOW_BOX_SHAPES][2]; /* their sextic parts (tow_sextic_pre) */
    /* scratch of tow_box_long_limits */
    tow_long_limits_t L;
    tow_config_t cfg; /* the configuration with a shape's C_D */
} tow_box_t;

/* tow_box_make
 * The box for the measurements and the configuration's tolerances.
 * nominal: the nominal body's chain at the measurements (tow_chain_eval
 * with cfg, TOW_OK), which is shape k_nom's; the other shapes' chains are
 * evaluated at its cable_m, tas_mps and rho_kgm3. TOW_OK; TOW_ERR_ARG for
 * NULL; a chain's error when one of C_D's ends is outside the model (then
 * the box is unusable). O(1): at most two chains. */
TOW_CHECKRETURN tow_status_t tow_box_make(const tow_config_t *cfg, const tow_chain_t *nominal,
                                          tow_box_t *box);

/* tow_box_long_limits: the lower limits in sigma over the box at shape k
 * (0 .. n-1), the worse of the two bodies' (NaN, INFINITY as for
 * tow_long_limits). Errors as tow_long_limits; TOW_ERR_ARG for a bad k.
 * Cost: two scans. */
TOW_CHECKRETURN tow_status_t tow_box_long_limits(tow_box_t *box, int32_t k, float margin,
                                                 tow_long_limits_t *out);

/* tow_box_lateral_band: the band of beta in which the lateral quartic
 * (61) is unstable for some body of the box at shape k: the union of the
 * bands at the eight corners of (z_w, m_q, mu m_w) (the band's ends move
 * monotonically between them on the bodies measured; tests/unit/test_box.c
 * checks against dense sampling). NaN, NaN when no corner has a band. */
TOW_CHECKRETURN tow_status_t tow_box_lateral_band(const tow_box_t *box, int32_t k, float *beta_lo,
                                                  float *beta_hi);

/* tow_box_long_stable: the sextic (39) at wire w (a lookup at shape k's
 * phi and sigma, 0 <= k < n_test) stable over shape k's whole rectangle
 * of z_w and mu m_w at its smallest m_q (above; cost: eighteen sextics'
 * Routh measures in lanes, about 1,500 instructions, and where an edge's
 * Bernstein coefficients need halving at most 31 pieces of it more);
 * tow_box_lat_stable: the quartic (61) at beta stable at the eight
 * corners. (51) is not part of either (it is a limit). False on bad
 * arguments. */
bool tow_box_long_stable(const tow_box_t *box, int32_t k, const tow_wire_t *w);
bool tow_box_lat_stable(const tow_box_t *box, int32_t k, float beta);

/* tow_box_bern_positive: whether the polynomial of degree 4 or 5 whose
 * samples at t = i / degree are v[0 .. degree] stays positive on [0, 1]:
 * its end samples positive and its inner Bernstein coefficients (the
 * inverse of the Bernstein basis at those points: exact fractions) above
 * thr, on the whole interval or, where they are not, on its halves by de
 * Casteljau's construction, at most four times (pieces of 1/16), each
 * value at a split above thr too. True proves it (thr >= 0 covers the
 * coefficients' rounding, which is the caller's: tow_box_long_stable
 * takes 1e-4 of the largest sample along mu m_w, 2.2e-4 along z_w);
 * false when a piece of 1/16 still does not clear thr, and for NULL, a
 * degree other than 4 or 5, a thr negative or not finite, or an end
 * sample not above 0 (NaN too). Cost: one matrix of the samples, and where it halves, at most
 * 31 pieces of d^2 / 2 additions each. */
bool tow_box_bern_positive(const float *v, int32_t degree, float thr);

/* The inner Bernstein coefficients j = 1 .. 4 of a polynomial from its
 * samples n = 0 .. 5, a column for each edge of the rectangle (the lanes
 * of tow_box_long_stable): the inverse of the Bernstein basis of degree 4
 * at t = i / 4 (columns 0, 1; n = 5 and j = 4 are 0) and of degree 5 at
 * t = i / 5 (columns 2, 3), exact fractions. Public so that
 * tests/unit/test_box.c checks it against the basis itself. */
extern const float tow_box_bern[4][6][4];

/* tow_box_worst_lo / _hi: the worse of two lower (upper) limits in the
 * NaN / INFINITY convention: INFINITY (none stable) wins, NaN (no limit)
 * loses; a lower limit's worst is the larger, an upper one's the smaller. */
float tow_box_worst_lo(float a, float b);
float tow_box_worst_hi(float a, float b);

#endif
