/* tow_criteria.c - the criteria at one wire shape (see tow_criteria.h). */
#include "tow_criteria.h"

#include "tow_math.h"

float tow_rhs51_bt(float B, float t, const tow_body_nd_t *b)
{
    float r = NAN;
    if (b != NULL && b->k_d > 0.0f && t < 2.0f) {
        r = B * tow_f51(tow_w51(b), t);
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

void tow_sextic_pre(const tow_body_nd_t *b, tow_sextic_pre_t *s)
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

static void sextic_coeffs(const tow_sextic_pre_t *s, float a1, float b2, float P, float c[7])
{
    c[6] = 1.0f;
    c[5] = s->c5;
    tow_sextic_c04(s, a1, b2, P, c, 1);
}

void tow_sextic39(float a1, float b2, float P, const tow_body_nd_t *b, float c[7])
{
    tow_sextic_pre_t s;
    tow_sextic_pre(b, &s);
    sextic_coeffs(&s, a1, b2, P, c);
}

void tow_quartic61(float gamma, const tow_body_nd_t *b, float c[5])
{
    tow_quartic61_c(gamma, b->z_w, b->m_q, b->mu_mw, b->k_d, c);
}

/* one sextic with c6 > 0 */
static bool routh6(const float *c)
{
    float d3n, d5n;
    const float k = 1.0f / c[6];
    tow_routh6_core(c[0] * k, c[1] * k, c[2] * k, c[3] * k, c[4] * k, c[5] * k, &d3n, &d5n);
    return (c[6] > 0.0f) && (d5n > 0.0f);
}

bool tow_routh_stable(const float *c, int32_t n)
{
    bool ok = false;
    if (c != NULL && n == 6) {
        ok = routh6(c);
    } else if (c != NULL && n == 4) {
        ok = tow_routh4_holds(c);
    } else {
        /* none of the above */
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


tow_status_t tow_lateral_band(const tow_body_nd_t *b, float *beta_lo, float *beta_hi)
{
    tow_status_t st = TOW_OK;
    if (b == NULL || beta_lo == NULL || beta_hi == NULL || !tow_finite(b->k_d) ||
        !tow_finite(b->z_w) || !tow_finite(b->m_q) || !tow_finite(b->mu_mw)) {
        st = TOW_ERR_ARG;
    } else {
        const tow_lat62_t q = tow_lat62(b->z_w, b->m_q, b->mu_mw, b->k_d);
        *beta_lo = q.band ? q.beta_lo : NAN;
        *beta_hi = q.band ? q.beta_hi : NAN;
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

