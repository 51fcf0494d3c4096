/* tow_stability.c - (51), (52), Routh-Hurwitz, limits, periods. */
#include "tow_stability.h"

#include "tow_math.h"

float tow_rhs51_bt(float B, float t, const tow_body_nd_t *b)
{
    float r = NAN;
    if (b != NULL && b->k_d > 0.0f && t < 2.0f) {
        r = B * (1.0f + (b->z_w - b->k_d) / b->k_d * t / (2.0f - t));
    }
    return r;
}

float tow_rhs51(const tow_wire_t *w, const tow_body_nd_t *b)
{
    float r = NAN;
    if (w != NULL && b != NULL && b->k_d > 0.0f) {
        r = w->B * (1.0f + w->p * (b->z_w - b->k_d) / ((w->p + 2.0f * w->q) * b->k_d));
    }
    return r;
}

float tow_rhs52(const tow_wire_t *w, const tow_body_nd_t *b)
{
    float r = NAN;
    if (w != NULL && b != NULL && b->k_d > 0.0f) r = w->b2 * b->z_w / b->k_d;
    return r;
}

/* det (39) = X Y Z - k lambda X - a2 b1 Z with X = l^2 + x_u l + a1,
 * Y = l^2 + z_w l + b2, Z = l^2 + m_q l + mu, k = mu (z_w - k_D), and
 * a1 b2 - a2 b1 = P. Collected by wire coefficient, the coefficients are
 *   c5 = x_u + z_w + m_q
 *   c4 = a1 + b2 + K4,                    K4 = x_u z_w + (x_u + z_w) m_q + mu
 *   c3 = a1 (z_w + m_q) + b2 (x_u + m_q) + K3,  K3 = x_u z_w m_q + (x_u + z_w) mu - k
 *   c2 = P + a1 (z_w m_q + mu) + b2 (x_u m_q + mu) + K2,  K2 = x_u z_w mu - k x_u
 *   c1 = P m_q + a1 (z_w mu - k) + b2 x_u mu
 *   c0 = P mu
 * so the body part is computed once per scan (sextic_pre) and each column
 * costs 17 flops. */
typedef struct {
    float c5, k4, a3, b3, k3, a2, b2, k2, mq, a1c, b1c, mu;
} sextic_pre_t;

static void sextic_pre(const tow_body_nd_t *b, sextic_pre_t *s)
{
    const float xu = 2.0f * b->k_d, zw = b->z_w, mq = b->m_q, mu = b->mu_mw;
    const float k = mu * (zw - b->k_d);
    s->c5 = xu + zw + mq;
    s->k4 = xu * zw + (xu + zw) * mq + mu;
    s->a3 = zw + mq;
    s->b3 = xu + mq;
    s->k3 = xu * zw * mq + (xu + zw) * mu - k;
    s->a2 = zw * mq + mu;
    s->b2 = xu * mq + mu;
    s->k2 = xu * zw * mu - k * xu;
    s->mq = mq;
    s->a1c = zw * mu - k;
    s->b1c = xu * mu;
    s->mu = mu;
}

static void sextic_coeffs(const sextic_pre_t *s, float a1, float b2, float P, float c[7])
{
    c[6] = 1.0f;
    c[5] = s->c5;
    c[4] = a1 + b2 + s->k4;
    c[3] = a1 * s->a3 + b2 * s->b3 + s->k3;
    c[2] = P + a1 * s->a2 + b2 * s->b2 + s->k2;
    c[1] = P * s->mq + a1 * s->a1c + b2 * s->b1c;
    c[0] = P * s->mu;
}

void tow_sextic39(float a1, float b2, float P, const tow_body_nd_t *b, float c[7])
{
    sextic_pre_t s;
    sextic_pre(b, &s);
    sextic_coeffs(&s, a1, b2, P, c);
}

void tow_quartic61(float gamma, const tow_body_nd_t *b, float c[5])
{
    c[4] = 1.0f;
    c[3] = b->z_w + b->m_q;
    c[2] = gamma + b->mu_mw + b->z_w * b->m_q;
    c[1] = gamma * b->m_q + b->mu_mw * b->k_d;
    c[0] = gamma * b->mu_mw;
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
 * instability that lies wholly between two table columns. -1 when
 * undefined (some coefficient or r20, r30 not positive: unstable). */
typedef struct {
    bool stable;
    float d3n, d5n;
} sextic_meas_t;

static void routh6_meas(const float *c, sextic_meas_t *m)
{
    m->stable = false;
    m->d3n = m->d5n = -1.0f;
    if (c[0] > 0.0f && c[1] > 0.0f && c[2] > 0.0f && c[3] > 0.0f && c[4] > 0.0f && c[5] > 0.0f &&
        c[6] > 0.0f) {
        const float d2 = c[5] * c[4] - c[6] * c[3];
        const float d3 = c[3] * d2 - c[5] * (c[5] * c[2] - c[6] * c[1]);
        m->d3n = d3 / (c[5] * c[4] * c[3]);
        if (d2 > 0.0f && d3 > 0.0f) {
            const float r20 = d2 / c[5];
            const float r21 = c[2] - c[6] * c[1] / c[5];
            const float r30 = d3 / d2;
            const float r31 = c[1] - c[5] * c[0] / r20;
            const float r40 = r21 - r20 * r31 / r30;
            const float d5 = d3 * (r40 * r31 - r30 * c[0]);
            m->d5n = d5 / (c[5] * c[4] * c[3] * c[2] * c[1]);
            m->stable = (d5 > 0.0f) && tow_finite(m->d5n);
        }
    }
}

static bool routh6(const float *c)
{
    sextic_meas_t m;
    routh6_meas(c, &m);
    return m.stable;
}

/* quartic: r20 = c2 - c4 c1 / c3, r30 = c1 - c3 c0 / r20 */
static bool routh4(const float *c)
{
    bool ok = false;
    if (c[0] > 0.0f && c[1] > 0.0f && c[2] > 0.0f && c[3] > 0.0f && c[4] > 0.0f) {
        const float r20 = c[2] - c[4] * c[1] / c[3];
        if (r20 > 0.0f) {
            const float r30 = c[1] - c[3] * c[0] / r20;
            ok = (r30 > 0.0f) && tow_finite(r30);
        }
    }
    return ok;
}

bool tow_routh_stable(const float *c, int32_t n)
{
    bool ok = false;
    if (c != NULL && n == 6) {
        ok = routh6(c);
    } else if (c != NULL && n == 4) {
        ok = routh4(c);
    }
    return ok;
}

bool tow_long_stable(const tow_wire_t *w, const tow_body_nd_t *b)
{
    bool st = false;
    if (w != NULL && b != NULL) {
        float c[7];
        tow_sextic39(w->a1, w->b2, w->P, b, c);
        st = tow_routh_stable(c, 6);
    }
    return st;
}

bool tow_lat_stable(float beta, const tow_body_nd_t *b)
{
    bool st = false;
    if (b != NULL && beta > 0.0f && tow_finite(beta)) {
        float c[5];
        tow_quartic61(1.0f / beta, b, c);
        st = tow_routh_stable(c, 4);
    }
    return st;
}

/* (51) margin as a fraction: 1 - need RHS(51) / mu m_w, > 0 where (51) holds
 * with the margin; smooth in sigma. */
static float f51(float B, float t, const tow_body_nd_t *b, float need)
{
    return 1.0f - need * tow_rhs51_bt(B, t, b) / b->mu_mw;
}

/* Everything the scan keeps of one sigma column or interpolated point. */
typedef struct {
    float f51;        /* (51) margin fraction */
    sextic_meas_t ex; /* sextic verdict and measures */
} point_t;

static void eval_point(const float g[TOW_TBL_NQ], const sextic_pre_t *sp, const tow_body_nd_t *b,
                       float need, point_t *pt)
{
    float c[7];
    pt->f51 = f51(tow_exp(g[TOW_Q_B]), g[TOW_Q_T], b, need);
    sextic_coeffs(sp, tow_exp(g[TOW_Q_A1]), tow_exp(g[TOW_Q_B2]), tow_exp(g[TOW_Q_P]), c);
    routh6_meas(c, &pt->ex);
}

/* interpolated ln-functions at position x of a 4-column stencil */
static void cell_g(float g4[4][TOW_TBL_NQ], float x, float g[TOW_TBL_NQ])
{
    float wu[4];
    int32_t q;
    tow_lagrange4(x, wu);
    for (q = 0; q < TOW_TBL_NQ; ++q) {
        g[q] = wu[0] * g4[0][q] + wu[1] * g4[1][q] + wu[2] * g4[2][q] + wu[3] * g4[3][q];
    }
}

/* Lagrange weights at x = 1 + k/8, k = 0..8 (tow_lagrange4 at those x) */
static const float w_eighths[9][4] = {
    {0.0f, 1.0f, 0.0f, 0.0f},
    {-0.0341796875f, 0.922851562f, 0.131835938f, -0.0205078125f},
    {-0.0546875f, 0.8203125f, 0.2734375f, -0.0390625f},
    {-0.0634765625f, 0.698242188f, 0.418945312f, -0.0537109375f},
    {-0.0625f, 0.5625f, 0.5625f, -0.0625f},
    {-0.0537109375f, 0.418945312f, 0.698242188f, -0.0634765625f},
    {-0.0390625f, 0.2734375f, 0.8203125f, -0.0546875f},
    {-0.0205078125f, 0.131835938f, 0.922851562f, -0.0341796875f},
    {0.0f, 0.0f, 1.0f, 0.0f},
};

/* A lower bound of the cubic through v[0..3] over the centre cell [1, 2]:
 * with t = x - 1, p = (1 - t) v1 + t v2 - t (1 - t) / 6 [(2 - t) d0 + (1 + t) d1]
 * (d0, d1 the second differences), and t (1 - t) / 6 * 3 max|d| <= max|d| / 8. */
static float cubic_lower_bound(const float v[4])
{
    const float d0 = fabsf(v[0] - 2.0f * v[1] + v[2]), d1 = fabsf(v[1] - 2.0f * v[2] + v[3]);
    const float lo = (v[1] < v[2]) ? v[1] : v[2]; /* comparisons, not fminf: no libm call */
    return lo - 0.125f * ((d0 > d1) ? d0 : d1);
}

/* Position in [1, 2] of the least value of the cubic through v[0..3] over
 * the centre cell: sampled at eighths, then a parabola through the least
 * sample and its neighbours. *vmin gets the least sample. */
static float cubic_argmin(const float v[4], float *vmin)
{
    float best = INFINITY, fx[9], x;
    int32_t k, kb = 0;
    for (k = 0; k <= 8; ++k) {
        const float *w = w_eighths[k];
        fx[k] = w[0] * v[0] + w[1] * v[1] + w[2] * v[2] + w[3] * v[3];
        if (fx[k] < best) {
            best = fx[k];
            kb = k;
        }
    }
    x = 1.0f + 0.125f * (float)kb;
    if (kb > 0 && kb < 8) {
        const float den = fx[kb - 1] - 2.0f * fx[kb] + fx[kb + 1];
        if (den > 0.0f) x += 0.0625f * (fx[kb - 1] - fx[kb + 1]) / den;
    }
    *vmin = best;
    return x;
}

/* (51) crosses in [lo, 2] of the stencil (fails at lo, holds at 2): the
 * margin is smooth there, so a fixed number of Illinois (modified regula
 * falsi) steps reach float precision; returns the holding end. */
static float refine51(float g4[4][TOW_TBL_NQ], float lo, const tow_body_nd_t *b, float need)
{
    float hi = 2.0f, g[TOW_TBL_NQ], flo, fhi;
    int32_t k, side = 0;
    cell_g(g4, lo, g);
    flo = f51(tow_exp(g[TOW_Q_B]), g[TOW_Q_T], b, need);
    cell_g(g4, hi, g);
    fhi = f51(tow_exp(g[TOW_Q_B]), g[TOW_Q_T], b, need);
    for (k = 0; k < TOW_ILLINOIS_51 && flo < 0.0f && fhi >= 0.0f; ++k) {
        float x = (lo * fhi - hi * flo) / (fhi - flo), fx;
        if (!(x > lo && x < hi)) x = 0.5f * (lo + hi);
        cell_g(g4, x, g);
        fx = f51(tow_exp(g[TOW_Q_B]), g[TOW_Q_T], b, need);
        if (fx >= 0.0f) {
            hi = x;
            fhi = fx;
            if (side > 0) flo *= 0.5f; /* same end twice: halve the other (Illinois) */
            side = 1;
        } else {
            lo = x;
            flo = fx;
            if (side < 0) fhi *= 0.5f;
            side = -1;
        }
    }
    return hi;
}

/* The sextic's verdict is yes/no: bisect [lo, 2] (unstable at lo, stable at
 * 2) and return the stable end. */
static float refine_exact(float g4[4][TOW_TBL_NQ], float lo, const sextic_pre_t *sp,
                          const tow_body_nd_t *b)
{
    float hi = 2.0f;
    int32_t k;
    for (k = 0; k < TOW_BISECT_EXACT; ++k) {
        const float mid = 0.5f * (lo + hi);
        float g[TOW_TBL_NQ];
        point_t pt;
        cell_g(g4, mid, g);
        eval_point(g, sp, b, 1.0f, &pt);
        if (pt.ex.stable) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return hi;
}

/* sigma at stencil position x of the cell whose lower column is col */
static float sigma_at(int32_t col, float x)
{
    return tow_exp(TOW_TBL_U0 + ((float)(col - 1) + x) * TOW_TBL_DU);
}

/* ring of the last four columns, indexed by column number */
#define RING(col) ((uint32_t)(col) & 3u)

/* the stencil col .. col + 3 out of the ring, in order */
static void stencil_from_ring(float gr[4][TOW_TBL_NQ], int32_t col, float g4[4][TOW_TBL_NQ])
{
    int32_t k, q;
    for (k = 0; k < 4; ++k)
        for (q = 0; q < TOW_TBL_NQ; ++q) g4[k][q] = gr[RING(col + k)][q];
}

tow_status_t tow_long_limits(float phi_rad, const tow_body_nd_t *b, float margin,
                             tow_long_limits_t *out)
{
    tow_status_t st = TOW_OK;
    tow_phi_w_t pw;
    if (out == NULL || b == NULL || !tow_finite(margin) || !tow_finite(b->k_d) ||
        !tow_finite(b->z_w) || !tow_finite(b->m_q) || !tow_finite(b->mu_mw) ||
        !(b->mu_mw > 0.0f)) {
        st = TOW_ERR_ARG;
    } else {
        st = tow_table_phi_weights(phi_rad, &pw);
    }
    if (out != NULL) out->sigma51 = out->sigma_exact = NAN;
    if (st == TOW_OK) {
        const float need = 1.0f + margin;
        float gr[4][TOW_TBL_NQ]; /* ln-columns, ring */
        point_t pr[4];           /* their verdicts, ring */
        bool done51 = false, doneex = false;
        int32_t col;
        sextic_pre_t sp;
        sextic_pre(b, &sp);
        /* Top down, one column of padding above the envelope. At column col
         * the stencil col .. col + 3 is complete, so in order from the top:
         * first the inside of cell [col + 1, col + 2], then column col + 1
         * itself. The first failure met is the last crossing. */
        for (col = TOW_TBL_COL_HI + 1; col >= TOW_TBL_COL_LO - 1 && !(done51 && doneex); --col) {
            const int32_t j = col + 1; /* column decided in this step */
            (void)tow_table_column(&pw, col, gr[RING(col)]);
            eval_point(gr[RING(col)], &sp, b, need, &pr[RING(col)]);
            if (j + 1 <= TOW_TBL_COL_HI && j >= TOW_TBL_COL_LO) {
                /* inside of cell [j, j + 1]: both ends pass; does a dip fall between? */
                float g4[4][TOW_TBL_NQ], v[4], vmin, x, g[TOW_TBL_NQ];
                int32_t k;
                point_t pt;
                if (!done51) {
                    for (k = 0; k < 4; ++k) v[k] = pr[RING(col + k)].f51;
                    vmin = INFINITY;
                    x = 1.5f;
                    if (cubic_lower_bound(v) < TOW_DIP_51) x = cubic_argmin(v, &vmin);
                    if (vmin < TOW_DIP_51) {
                        stencil_from_ring(gr, col, g4); /* only a cell that dips needs it */
                        cell_g(g4, x, g);
                        eval_point(g, &sp, b, need, &pt);
                        if (pt.f51 < 0.0f) {
                            out->sigma51 = sigma_at(j, refine51(g4, x, b, need));
                            done51 = true;
                        }
                    }
                }
                if (!doneex) {
                    float v5[4], vmin5, x5;
                    for (k = 0; k < 4; ++k) {
                        v[k] = pr[RING(col + k)].ex.d3n;
                        v5[k] = pr[RING(col + k)].ex.d5n;
                    }
                    vmin = vmin5 = INFINITY;
                    x = x5 = 1.5f;
                    if (cubic_lower_bound(v) < TOW_DIP_EXACT) x = cubic_argmin(v, &vmin);
                    if (cubic_lower_bound(v5) < TOW_DIP_EXACT) x5 = cubic_argmin(v5, &vmin5);
                    if (vmin5 < vmin) x = x5;
                    if (vmin5 < TOW_DIP_EXACT || vmin < TOW_DIP_EXACT) {
                        stencil_from_ring(gr, col, g4);
                        cell_g(g4, x, g);
                        eval_point(g, &sp, b, 1.0f, &pt);
                        if (!pt.ex.stable) {
                            out->sigma_exact =
                                sigma_at(j, refine_exact(g4, x, &sp, b)) * (1.0f + TOW_EXACT_GUARD);
                            doneex = true;
                        }
                    }
                }
            }
            if (j >= TOW_TBL_COL_LO && j <= TOW_TBL_COL_HI && (!done51 || !doneex)) {
                const point_t *pj = &pr[RING(j)];
                const bool fail51 = !done51 && pj->f51 < 0.0f;
                const bool failex = !doneex && !pj->ex.stable;
                if ((fail51 || failex) && j == TOW_TBL_COL_HI) {
                    /* failing at the envelope's top: no stable length in the table */
                    if (fail51) out->sigma51 = INFINITY;
                    if (failex) out->sigma_exact = INFINITY;
                } else if (fail51 || failex) {
                    /* crossing inside [j, j + 1]: stencil j - 1 .. j + 2, fetch j - 1 */
                    float g4[4][TOW_TBL_NQ];
                    int32_t k, q;
                    (void)tow_table_column(&pw, j - 1, g4[0]);
                    for (k = 1; k < 4; ++k)
                        for (q = 0; q < TOW_TBL_NQ; ++q) g4[k][q] = gr[RING(j - 1 + k)][q];
                    if (fail51) out->sigma51 = sigma_at(j, refine51(g4, 1.0f, b, need));
                    if (failex) {
                        out->sigma_exact =
                            sigma_at(j, refine_exact(g4, 1.0f, &sp, b)) * (1.0f + TOW_EXACT_GUARD);
                    }
                }
                done51 = done51 || fail51;
                doneex = doneex || failex;
            }
        }
    }
    return st;
}

tow_status_t tow_lateral_band(const tow_body_nd_t *b, float *beta_lo, float *beta_hi)
{
    tow_status_t st = TOW_OK;
    if (b == NULL || beta_lo == NULL || beta_hi == NULL || !tow_finite(b->k_d) ||
        !tow_finite(b->z_w) || !tow_finite(b->m_q) || !tow_finite(b->mu_mw)) {
        st = TOW_ERR_ARG;
    } else {
        /* (62) as A g^2 + Bc g + C with a = z_w + m_q, mu = mu m_w */
        const float a = b->z_w + b->m_q, mu = b->mu_mw, kd = b->k_d, zw = b->z_w, mq = b->m_q;
        const float qa = mq * zw;
        const float qb = a * ((mu + zw * mq) * mq + mu * kd) - 2.0f * mq * mu * kd - mu * a * a;
        const float qc = a * (mu + zw * mq) * mu * kd - mu * mu * kd * kd;
        const float disc = qb * qb - 4.0f * qa * qc;
        *beta_lo = *beta_hi = NAN;
        if (qa > 0.0f && disc > 0.0f) {
            /* stable root formula: no cancellation between -qb and sqrt(disc) */
            const float sq = sqrtf(disc);
            const float qq = -0.5f * (qb + ((qb < 0.0f) ? -sq : sq));
            const float r1 = qq / qa, r2 = qc / qq;
            const float g1 = (r1 < r2) ? r1 : r2, g2 = (r1 < r2) ? r2 : r1;
            if (g2 > 0.0f) {
                *beta_lo = 1.0f / g2;
                *beta_hi = (g1 > 0.0f) ? 1.0f / g1 : INFINITY;
            }
        }
    }
    return st;
}

void tow_periods(const tow_wire_t *w, float cos_phi, float c_m, tow_periods_t *out)
{
    if (out != NULL) {
        out->p_l_s = out->p_a_s = out->p_b_s = NAN;
        if (w != NULL && cos_phi > 0.0f && c_m > 0.0f && w->A > 0.0f && w->B > 0.0f &&
            w->beta > 0.0f) {
            const float k = 2.0f * TOW_PI_F * sqrtf(c_m / TOW_G_MPS2);
            out->p_l_s = k * sqrtf(w->beta);
            out->p_a_s = k * sqrtf(cos_phi / w->A);
            out->p_b_s = k * sqrtf(cos_phi / w->B);
        }
    }
}
