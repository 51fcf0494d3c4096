/* tow_criteria.h - the stability criteria at one wire shape: criterion
 * (51) and its rough form (52), the coefficients of the longitudinal
 * sextic (39) and the lateral quartic (61), their Routh-Hurwitz measures,
 * the lateral band (62), and the periods (13), (29).
 *
 * The limit search (tow_search.h) reaches the criteria only through this
 * header: tow_crit_t names the criterion, tow_crit_fails judges a measure,
 * and the inline seam below (F of (51), the sextic's coefficients per
 * wire, the Routh measures) is written once here and inlined into the
 * search's four-lane loops.
 *
 * Conventions: polynomials are c[0] + c[1] x + ... + c[n] x^n.
 */
#ifndef TOW_CRITERIA_H
#define TOW_CRITERIA_H

#include "tow_chain.h"
#include "tow_port.h"
#include "tow_table.h"

/* The longitudinal criteria a lower limit is found for. */
typedef enum {
    TOW_CRIT_51 = 0,   /* (51) with the configured margin; measure: the margin fraction
                          1 - need RHS(51) / mu m_w, holds when >= 0 */
    TOW_CRIT_EXACT = 1 /* the sextic (39) by Routh-Hurwitz; measure: d5n of
                          tow_routh6_core, holds when > 0 */
} tow_crit_t;

/* whether criterion cr fails for measure v; NaN fails */
static inline bool tow_crit_fails(float v, tow_crit_t cr)
{
    return (cr == TOW_CRIT_EXACT) ? !(v > 0.0f) : !(v >= 0.0f);
}

/* ---- criterion (51) ----
 * RHS(51) = B {1 + p (z_w - k_D) / ((p + 2q) k_D)} = B F(w, t) with
 * t = p / (p + q) (tabulated) and w = (z_w - k_D) / k_D (the body's):
 * F = 1 + w t / (2 - t). Every use of (51) goes through these. */

/* w of the body; no checks (k_D > 0 is the caller's) */
static inline float tow_w51(const tow_body_nd_t *b)
{
    return (b->z_w - b->k_d) / b->k_d;
}
/* F(w, t); t < 2 is the caller's (t = p / (p + q) <= 1 on the table) */
static inline float tow_f51(float w, float t)
{
    return 1.0f + w * t / (2.0f - t);
}
/* dF/dt = 2 w / (2 - t)^2 (V_min's Newton step) */
static inline float tow_f51_dt(float w, float t)
{
    const float u = 2.0f - t;
    return 2.0f * w / (u * u);
}
/* An upper bound of F over a range of t whose largest value is at most
 * t_hi: F rises with t for w >= 0 (and t / (2 - t) <= 1 for t <= 1); for
 * w < 0, t >= -1 gives t / (2 - t) >= -1/3, so F <= 1 - w / 3. */
static inline float tow_f51_max(float w, float t_hi)
{
    return (w >= 0.0f) ? 1.0f + w * ((t_hi < 1.0f) ? t_hi / (2.0f - t_hi) : 1.0f) : 1.0f - w / 3.0f;
}
/* RHS of (51) from B and t = p / (p + q): B F(w, t) (tow_f51), w = tow_w51,
 * since p / (p + 2q) = t / (2 - t). NaN on bad input. */
float tow_rhs51_bt(float B, float t, const tow_body_nd_t *b);
/* RHS of (51) from a wire: B {1 + p (z_w - k_D) / ((p + 2q) k_D)}. */
float tow_rhs51(const tow_wire_t *w, const tow_body_nd_t *b);
/* (52): b2 z_w / k_D. */
float tow_rhs52(const tow_wire_t *w, const tow_body_nd_t *b);

/* ---- the exact tests: sextic (39), quartic (61), Routh ---- */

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

/* ---- the seam: (39) per wire and its Routh measures, inlined into the
 * search's lanes ---- */

/* det (39) = X Y Z - k lambda X - a2 b1 Z with X = l^2 + x_u l + a1,
 * Y = l^2 + z_w l + b2, Z = l^2 + m_q l + mu, k = mu (z_w - k_D), and
 * a1 b2 - a2 b1 = P. Collected by wire coefficient, the coefficients are
 *   c5 = x_u + z_w + m_q
 *   c4 = a1 + b2 + K4,                    K4 = x_u z_w + (x_u + z_w) m_q + mu
 *   c3 = a1 (z_w + m_q) + b2 (x_u + m_q) + K3,  K3 = x_u z_w m_q + (x_u + z_w) mu - k
 *   c2 = P + a1 (z_w m_q + mu) + b2 (x_u m_q + mu) + K2,  K2 = x_u z_w mu - k x_u
 *   c1 = P m_q + a1 (z_w mu - k) + b2 x_u mu
 *   c0 = P mu
 * so the body part is computed once per scan (tow_sextic_pre) and each column
 * costs 17 flops. */
typedef struct {
    float c5, k4, a3, b3, k3, a2, b2, k2, mq, a1c, b1c, mu;
} tow_sextic_pre_t;
/* tow_sextic_pre: the body's part of (39)'s coefficients, once per body */
void tow_sextic_pre(const tow_body_nd_t *b, tow_sextic_pre_t *s);
/* c0 .. c4 at one wire, into every stride-th float of c: strided so that
 * the scan's lanes (stride TOW_BLK) and one polynomial (stride 1) share
 * the formulas */
static inline void tow_sextic_c04(const tow_sextic_pre_t *s, float a1, float b2, float P, float *c,
                                  ptrdiff_t stride)
{
    c[4 * stride] = a1 + b2 + s->k4;
    c[3 * stride] = a1 * s->a3 + b2 * s->b3 + s->k3;
    c[2 * stride] = P + a1 * s->a2 + b2 * s->b2 + s->k2;
    c[stride] = P * s->mq + a1 * s->a1c + b2 * s->b1c;
    c[0] = P * s->mu;
}

/* Stability of a sextic (c6 = 1 > 0) with two continuous measures.
 * Routh rows, unrolled:
 *   r20 = c4 - c3 / c5        r21 = c2 - c1 / c5
 *   r30 = c3 - c5 r21 / r20   r31 = c1 - c5 c0 / r20
 *   r40 = r21 - r20 r31 / r30
 * Hurwitz determinants in forms without a division by a vanishing entry:
 *   D3 = c3 D2 - c5 (c5 c2 - c1),  D2 = c5 c4 - c3      (= c5 r20 r30)
 *   D5 = D3 (r40 r31 - r30 c0)                           (= D3 r40 r50)
 * Lienard-Chipart: with every c > 0, stable iff D3 > 0 and D5 > 0, the
 * same verdict as the Routh array's first column. d3n = D3 / (c5 c4 c3)
 * and d5n = D5 / (c5 c4 c3 c2 c1) are smooth in sigma (polynomials of the
 * coefficients over positive scales), unlike r50 alone, which has a pole
 * where r40 vanishes: the scan interpolates them to see a band of
 * instability that lies wholly between two table columns. d3n is -1 when
 * some coefficient is not positive; d5n is -1 also when D2 or D3 is not
 * positive or D5 is not finite, so stable iff d5n > 0.
 * Without branches (every division is done, a bad one only feeds a lane that
 * the masks then discard), so the lane loop vectorises; one sextic runs
 * the same code once. */
static inline void tow_routh6_core(float c0, float c1, float c2, float c3, float c4, float c5,
                                   float *d3n_out, float *d5n_out)
{
    const bool cpos =
        (c0 > 0.0f) & (c1 > 0.0f) & (c2 > 0.0f) & (c3 > 0.0f) & (c4 > 0.0f) & (c5 > 0.0f);
    const float d2 = c5 * c4 - c3;
    const float d3 = c3 * d2 - c5 * (c5 * c2 - c1);
    const float r20 = d2 / c5;
    const float r21 = c2 - c1 / c5;
    const float r30 = d3 / d2;
    const float r31 = c1 - c5 * c0 / r20;
    const float r40 = r21 - r20 * r31 / r30;
    const float d5 = d3 * (r40 * r31 - r30 * c0);
    const float s3 = c5 * c4 * c3;
    const float d5n = d5 / (s3 * c2 * c1);
    const bool ok5 = cpos & (d2 > 0.0f) & (d3 > 0.0f) & tow_finite(d5n);
    *d3n_out = cpos ? d3 / s3 : -1.0f;
    *d5n_out = ok5 ? d5n : -1.0f;
}

/* ---- the lateral quartic (61), its band (62) and the periods ---- */

/* The quartic (61)'s coefficients at gamma = 1/beta for one body, into
 * c[0..4] (c4 = 1); written once here for tow_quartic61 and the tolerance
 * box's eight corners (tow_box.c, in lanes). */
static inline void tow_quartic61_c(float g, float zw, float mq, float mu, float kd, float c[5])
{
    c[4] = 1.0f;
    c[3] = zw + mq;
    c[2] = g + mu + zw * mq;
    c[1] = g * mq + mu * kd;
    c[0] = g * mu;
}

/* Routh's test of a quartic c[0..4]: every coefficient positive, then
 * r20 = c2 - c4 c1 / c3 and r30 = c1 - c3 c0 / r20 positive and both
 * finite. An infinite coefficient always makes one of them infinite or
 * non-positive (c2 = +inf alone would leave r30 = c1: r20's finiteness
 * refuses it), so every non-finite entry is refused. Without branches:
 * every division is done and the masks decide, which is the same verdict
 * as testing in order (a division by a non-positive entry only feeds a
 * test that is already false). */
static inline bool tow_routh4_holds(const float c[5])
{
    const bool cpos = (c[0] > 0.0f) & (c[1] > 0.0f) & (c[2] > 0.0f) & (c[3] > 0.0f) & (c[4] > 0.0f);
    const float r20 = c[2] - c[4] * c[1] / c[3];
    const float r30 = c[1] - c[3] * c[0] / r20;
    return cpos & (r20 > 0.0f) & tow_finite(r20) & (r30 > 0.0f) & tow_finite(r30);
}

/* The lateral band (62) for one body: the discriminant as the quadratic
 * qa g^2 + qb g + qc in gamma = 1/beta (a = z_w + m_q), its roots g1 <= g2
 * by the stable formula (no cancellation between -qb and sqrt(disc)), and
 * the band beta_lo = 1/g2, beta_hi = 1/g1 (INFINITY when g1 <= 0), which
 * exists (band) iff qa > 0, disc > 0 and g2 > 0. Written once for
 * tow_lateral_band and the box's corners. Without branches: beta_lo and
 * beta_hi mean something only where band is true (the square root is
 * taken of max(disc, 0)). */
typedef struct {
    bool band;
    float beta_lo, beta_hi;
} tow_lat62_t;
static inline tow_lat62_t tow_lat62(float zw, float mq, float mu, float kd)
{
    tow_lat62_t r;
    const float a = zw + mq;
    const float qa = mq * zw;
    const float qb = a * ((mu + zw * mq) * mq + mu * kd) - 2.0f * mq * mu * kd - mu * a * a;
    const float qc = a * (mu + zw * mq) * mu * kd - mu * mu * kd * kd;
    const float disc = qb * qb - 4.0f * qa * qc;
    const float sq = sqrtf((disc > 0.0f) ? disc : 0.0f);
    const float qq = -0.5f * (qb + ((qb < 0.0f) ? -sq : sq));
    const float r1 = qq / qa;
    const float r2 = qc / qq;
    const float g1 = (r1 < r2) ? r1 : r2;
    const float g2 = (r1 < r2) ? r2 : r1;
    r.band = (qa > 0.0f) & (disc > 0.0f) & (g2 > 0.0f);
    r.beta_lo = 1.0f / g2;
    r.beta_hi = (g1 > 0.0f) ? 1.0f / g1 : INFINITY;
    return r;
}

/* tow_lateral_band
 * The band of beta = b/c in which the lateral quartic (61) is unstable for
 * this body: the lateral discriminant (62) is a quadratic in gamma = 1/beta
 * (leading coefficient m_q z_w > 0) with roots g1 < g2; unstable between.
 * *beta_lo = 1/g2, *beta_hi = 1/g1 (INFINITY when g1 <= 0); both NaN when
 * there is no band (discriminant <= 0 or g2 <= 0). Returns TOW_ERR_ARG on
 * NULL / non-finite input. O(1). */
TOW_CHECKRETURN tow_status_t tow_lateral_band(const tow_body_nd_t *b, float *beta_lo, float *beta_hi);

/* Periods in seconds (13), (29) times sqrt(c/g): P_L = 2 pi sqrt(beta),
 * P_A = 2 pi sqrt(cos phi / A), P_B = 2 pi sqrt(cos phi / B). NaN on bad input. */
typedef struct {
    float p_l_s, p_a_s, p_b_s;
} tow_periods_t;
void tow_periods(const tow_wire_t *w, float cos_phi, float c_m, tow_periods_t *out);

#endif
