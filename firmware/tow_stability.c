/* tow_stability.c - (51), (52), Routh-Hurwitz, limits, periods. */
#include "tow_stability.h"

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

/* Routh array of a sextic, unrolled (rows 2..5; row 6 is c0):
 *   r20 = c4 - c6 c3 / c5      r21 = c2 - c6 c1 / c5    r22 = c0
 *   r30 = c3 - c5 r21 / r20    r31 = c1 - c5 r22 / r20
 *   r40 = r21 - r20 r31 / r30  r41 = r22
 *   r50 = r31 - r30 r41 / r40
 * Every comparison is written "!(x > 0)" so NaN counts as unstable. */
static bool routh6(const float *c)
{
    bool ok = false;
    if (c[0] > 0.0f && c[1] > 0.0f && c[2] > 0.0f && c[3] > 0.0f && c[4] > 0.0f && c[5] > 0.0f &&
        c[6] > 0.0f) {
        const float r20 = c[4] - c[6] * c[3] / c[5];
        const float r21 = c[2] - c[6] * c[1] / c[5];
        if (r20 > 0.0f) {
            const float r30 = c[3] - c[5] * r21 / r20;
            const float r31 = c[1] - c[5] * c[0] / r20;
            if (r30 > 0.0f) {
                const float r40 = r21 - r20 * r31 / r30;
                if (r40 > 0.0f) {
                    const float r50 = r31 - r30 * c[0] / r40;
                    ok = (r50 > 0.0f) && tow_finite(r50);
                }
            }
        }
    }
    return ok;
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
    float c[7];
    bool st = false;
    if (w != NULL && b != NULL) {
        tow_sextic39(w->a1, w->b2, w->P, b, c);
        st = tow_routh_stable(c, 6);
    }
    return st;
}

bool tow_lat_stable(float beta, const tow_body_nd_t *b)
{
    float c[5];
    bool st = false;
    if (b != NULL && beta > 0.0f && tow_finite(beta)) {
        tow_quartic61(1.0f / beta, b, c);
        st = tow_routh_stable(c, 4);
    }
    return st;
}

/* what a column or an interpolated point says */
static bool holds51(float B, float t, const tow_body_nd_t *b, float need)
{
    return b->mu_mw >= need * tow_rhs51_bt(B, t, b);
}

static bool sextic_ok(const sextic_pre_t *s, float a1, float b2, float P)
{
    float c[7];
    sextic_coeffs(s, a1, b2, P, c);
    return routh6(c);
}

/* The four ln-columns col - 1 .. col + 2 around cell [col, col + 1]. */
static void stencil_columns(const tow_phi_w_t *pw, int32_t col, float g4[4][TOW_TBL_NQ])
{
    int32_t k;
    for (k = 0; k < 4; ++k) (void)tow_table_column(pw, col - 1 + k, g4[k]);
}

/* one tabulated function at position x of the stencil (cubic in ln sigma) */
static float cell_q(float g4[4][TOW_TBL_NQ], const float wu[4], int32_t q)
{
    return wu[0] * g4[0][q] + wu[1] * g4[1][q] + wu[2] * g4[2][q] + wu[3] * g4[3][q];
}

/* mu m_w - need RHS(51) at stencil position x: > 0 where (51) holds */
static float g51_at(float g4[4][TOW_TBL_NQ], float x, const tow_body_nd_t *b, float need)
{
    float wu[4];
    tow_lagrange4(x, wu);
    return b->mu_mw - need * tow_rhs51_bt(expf(cell_q(g4, wu, TOW_Q_B)), cell_q(g4, wu, TOW_Q_T), b);
}

/* (51) crosses inside [col, col + 1] (fails at col, holds at col + 1): the
 * margin function is smooth there, so a fixed number of Illinois
 * (modified regula falsi) steps reach float precision; the result is the
 * last estimate, held inside the bracket. */
static float refine51(const tow_phi_w_t *pw, int32_t col, const tow_body_nd_t *b, float need)
{
    float g4[4][TOW_TBL_NQ];
    float lo = 1.0f, hi = 2.0f, flo, fhi, x = 2.0f;
    int32_t k, side = 0;
    stencil_columns(pw, col, g4);
    flo = g51_at(g4, lo, b, need);
    fhi = g51_at(g4, hi, b, need);
    for (k = 0; k < TOW_ILLINOIS_51 && flo < 0.0f && fhi >= 0.0f; ++k) {
        float fx;
        x = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(x > lo && x < hi)) x = 0.5f * (lo + hi);
        fx = g51_at(g4, x, b, need);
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
    return expf(TOW_TBL_U0 + ((float)(col - 1) + hi) * TOW_TBL_DU);
}

/* The sextic's stability is a yes/no answer: bisect inside the cell with
 * a1, b2, P interpolated, and return the stable end. */
static float refine_exact(const tow_phi_w_t *pw, int32_t col, const sextic_pre_t *s)
{
    float g4[4][TOW_TBL_NQ];
    float lo = 1.0f, hi = 2.0f;
    int32_t k;
    stencil_columns(pw, col, g4);
    for (k = 0; k < TOW_BISECT_EXACT; ++k) {
        const float mid = 0.5f * (lo + hi);
        float wu[4];
        tow_lagrange4(mid, wu);
        if (sextic_ok(s, expf(cell_q(g4, wu, TOW_Q_A1)), expf(cell_q(g4, wu, TOW_Q_B2)),
                      expf(cell_q(g4, wu, TOW_Q_P)))) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return expf(TOW_TBL_U0 + ((float)(col - 1) + hi) * TOW_TBL_DU);
}

tow_status_t tow_long_limits(float phi_rad, const tow_body_nd_t *b, float margin,
                             tow_long_limits_t *out)
{
    tow_status_t st = TOW_OK;
    tow_phi_w_t pw;
    if (out == NULL || b == NULL || !tow_finite(margin) || !tow_finite(b->k_d) ||
        !tow_finite(b->z_w) || !tow_finite(b->m_q) || !tow_finite(b->mu_mw)) {
        st = TOW_ERR_ARG;
    } else {
        st = tow_table_phi_weights(phi_rad, &pw);
    }
    if (st == TOW_OK) {
        const float need = 1.0f + margin;
        int32_t j51 = -1, jex = -1, col;
        sextic_pre_t sp;
        sextic_pre(b, &sp);
        /* top down: the first failing column from the top is the last crossing */
        for (col = TOW_TBL_COL_HI; col >= TOW_TBL_COL_LO && (j51 < 0 || jex < 0); --col) {
            float v[TOW_TBL_NQ];
            (void)tow_table_column_raw(&pw, col, v);
            if (j51 < 0 && !holds51(v[TOW_Q_B], v[TOW_Q_T], b, need)) j51 = col;
            if (jex < 0 && !sextic_ok(&sp, v[TOW_Q_A1], v[TOW_Q_B2], v[TOW_Q_P])) jex = col;
        }
        if (j51 < 0) {
            out->sigma51 = NAN;
        } else if (j51 == TOW_TBL_COL_HI) {
            out->sigma51 = INFINITY;
        } else {
            out->sigma51 = refine51(&pw, j51, b, need);
        }
        if (jex < 0) {
            out->sigma_exact = NAN;
        } else if (jex == TOW_TBL_COL_HI) {
            out->sigma_exact = INFINITY;
        } else {
            out->sigma_exact = refine_exact(&pw, jex, &sp) * (1.0f + TOW_EXACT_GUARD);
        }
    } else if (out != NULL) {
        out->sigma51 = out->sigma_exact = NAN;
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
            const float qq = -0.5f * (qb + copysignf(sqrtf(disc), qb));
            const float r1 = qq / qa, r2 = qc / qq;
            const float g1 = fminf(r1, r2), g2 = fmaxf(r1, r2);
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
