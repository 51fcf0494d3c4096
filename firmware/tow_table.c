/* tow_table.c - lookup and interpolation of the wire tables. */
#include "tow_table.h"

#include "tow_math.h"

/* Four-point Lagrange weights at position x (0 <= x <= 3) relative to the
 * first node of the stencil. */
void tow_lagrange4(float x, float w[4])
{
    float x1 = x - 1.0f, x2 = x - 2.0f, x3 = x - 3.0f;
    w[0] = -x1 * x2 * x3 * (1.0f / 6.0f);
    w[1] = x * x2 * x3 * 0.5f;
    w[2] = -x * x1 * x3 * 0.5f;
    w[3] = x * x1 * x2 * (1.0f / 6.0f);
}

/* Stencil of four nodes around pos (0 <= pos <= n - 1): centred where it
 * can be, shifted inwards at the edges (still interpolation, never beyond
 * the table). */
static int32_t stencil(float pos, int32_t n, float w[4])
{
    int32_t cell = (int32_t)pos;
    int32_t start;
    if (cell > n - 2) cell = n - 2;
    start = cell - 1;
    if (start < 0) start = 0;
    if (start > n - 4) start = n - 4;
    tow_lagrange4(pos - (float)start, w);
    return start;
}

static void set_nan(tow_wire_t *w)
{
    w->a1 = w->b2 = w->ab = w->P = w->A = w->B = w->p = w->q = w->beta = NAN;
}

tow_status_t tow_table_phi_weights(float phi_rad, tow_phi_w_t *out)
{
    tow_status_t st = TOW_OK;
    const float deg = phi_rad * (180.0f / TOW_PI_F);
    if (out == NULL || !tow_finite(phi_rad)) {
        st = TOW_ERR_ARG;
    } else if (deg < 0.0f || deg > TOW_TBL_PHI_MAX_DEG) {
        st = TOW_ERR_PHI;
    } else {
        out->row0 = stencil(deg * (1.0f / TOW_TBL_PHI_STEP_DEG), TOW_TBL_NP, out->w);
    }
    return st;
}

/* The five-quantity multiply-add, written out: GCC -O2 keeps a loop over
 * a small array on the stack (8 instructions a term, measured). */
typedef struct {
    float q0, q1, q2, q3, q4;
} acc5_t;

typedef char tow_nq_is_5[(TOW_TBL_NQ == 5) ? 1 : -1]; /* acc5 covers every quantity */

static inline void acc5_add(acc5_t *acc, float w, const float *v)
{
    acc->q0 += w * v[0];
    acc->q1 += w * v[1];
    acc->q2 += w * v[2];
    acc->q3 += w * v[3];
    acc->q4 += w * v[4];
}

static inline void acc5_store(const acc5_t *acc, float g[TOW_TBL_NQ])
{
    g[0] = acc->q0;
    g[1] = acc->q1;
    g[2] = acc->q2;
    g[3] = acc->q3;
    g[4] = acc->q4;
}

tow_status_t tow_table_column(const tow_phi_w_t *pw, int32_t col, float g[TOW_TBL_NQ])
{
    tow_status_t st = TOW_OK;
    int32_t q;
    if (pw == NULL || g == NULL) {
        st = TOW_ERR_ARG;
    } else if (col < 0 || col >= TOW_TBL_NU || pw->row0 < 0 || pw->row0 > TOW_TBL_NP - 4) {
        st = TOW_ERR_RANGE;
        for (q = 0; q < TOW_TBL_NQ; ++q) g[q] = NAN;
    } else {
        acc5_t acc = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
        for (int32_t a = 0; a < 4; ++a) acc5_add(&acc, pw->w[a], tow_wire_tbl[pw->row0 + a][col]);
        acc5_store(&acc, g);
    }
    return st;
}


tow_status_t tow_table_cell(float g4[4][TOW_TBL_NQ], float x, tow_wire_t *w)
{
    tow_status_t st = TOW_ERR_ARG;
    if (g4 != NULL && w != NULL && x >= 0.0f && x <= 3.0f) {
        float wu[4], g[TOW_TBL_NQ];
        acc5_t acc = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
        int32_t k;
        tow_lagrange4(x, wu);
        for (k = 0; k < 4; ++k) acc5_add(&acc, wu[k], g4[k]);
        acc5_store(&acc, g);
        st = tow_wire_derive(g, w);
    }
    return st;
}

float tow_table_sigma_of_col(int32_t col)
{
    float s = NAN;
    if (col >= 0 && col < TOW_TBL_NU) s = tow_exp(TOW_TBL_U0 + (float)col * TOW_TBL_DU);
    return s;
}

float tow_beta_of_sigma(float tan_phi, float sigma)
{
    float b = NAN;
    if (tow_finite(tan_phi) && tow_finite(sigma) && sigma > 0.0f) {
        b = tow_asinh(sigma + tan_phi) - tow_asinh(tan_phi);
    }
    return b;
}

float tow_sigma_of_beta(float sin_phi, float cos_phi, float beta)
{
    float s = NAN;
    if (tow_finite(sin_phi) && tow_finite(cos_phi) && tow_finite(beta) && beta >= 0.0f &&
        cos_phi > 0.0f) {
        const float sh = tow_sinh(0.5f * beta);
        s = (tow_sinh(beta) + 2.0f * sh * sh * sin_phi) / cos_phi;
    }
    return s;
}

tow_status_t tow_wire_derive(const float g[TOW_TBL_NQ], tow_wire_t *w)
{
    tow_status_t st = TOW_OK;
    if (w == NULL || g == NULL) {
        st = TOW_ERR_ARG;
    } else {
        const float t = g[TOW_Q_T];
        float d;
        w->a1 = tow_exp(g[TOW_Q_A1]);
        w->b2 = tow_exp(g[TOW_Q_B2]);
        w->P = tow_exp(g[TOW_Q_P]);
        w->B = tow_exp(g[TOW_Q_B]);
        w->A = w->P / w->B;
        d = w->B - w->A; /* p + q, > 0 for every wire */
        w->p = t * d;
        w->q = (1.0f - t) * d;
        w->ab = w->p * w->q;
        if (!(d > 0.0f && t >= -1.0f && t <= 1.0f) || !tow_finite(w->a1 + w->b2 + w->P + w->B)) {
            st = TOW_ERR_RANGE;
            w->a1 = w->b2 = w->ab = w->P = w->A = w->B = w->p = w->q = NAN;
        }
    }
    return st;
}

/* Envelope checks and stencils shared by both lookups. */
static tow_status_t locate(float phi_rad, float sigma, tow_phi_w_t *pw, int32_t *col0, float wu[4])
{
    tow_status_t st = TOW_OK;
    if (!tow_finite(phi_rad) || !tow_finite(sigma)) {
        st = TOW_ERR_ARG;
    } else {
        st = tow_table_phi_weights(phi_rad, pw);
        if (st == TOW_OK && sigma < TOW_TBL_SIGMA_LO) st = TOW_ERR_SIGMA_LOW;
        if (st == TOW_OK && sigma > TOW_TBL_SIGMA_HI) st = TOW_ERR_SIGMA_HIGH;
    }
    if (st == TOW_OK) {
        *col0 = stencil((tow_log(sigma) - TOW_TBL_U0) * (1.0f / TOW_TBL_DU), TOW_TBL_NU, wu);
    }
    return st;
}

tow_status_t tow_table_lookup_bt(float phi_rad, float sigma, float *b_out, float *t_out)
{
    tow_status_t st = TOW_ERR_ARG;
    tow_phi_w_t pw;
    float wu[4];
    int32_t col0 = 0;
    if (b_out != NULL && t_out != NULL) {
        st = locate(phi_rad, sigma, &pw, &col0, wu);
        *b_out = *t_out = NAN;
    }
    if (st == TOW_OK) {
        float lnb = 0.0f, t = 0.0f;
        for (int32_t a = 0; a < 4; ++a) {
            for (int32_t b = 0; b < 4; ++b) {
                const float *v = tow_wire_tbl[pw.row0 + a][col0 + b];
                const float w = pw.w[a] * wu[b];
                lnb += w * v[TOW_Q_B];
                t += w * v[TOW_Q_T];
            }
        }
        *b_out = tow_exp(lnb);
        *t_out = t;
    }
    return st;
}

tow_status_t tow_table_lookup(float phi_rad, float sigma, tow_wire_t *out)
{
    tow_status_t st = TOW_ERR_ARG;
    tow_phi_w_t pw;
    float wu[4];
    int32_t col0 = 0;
    if (out != NULL) st = locate(phi_rad, sigma, &pw, &col0, wu);
    if (st != TOW_OK) {
        if (out != NULL) set_nan(out);
    } else {
        float g[TOW_TBL_NQ];
        acc5_t acc = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
        for (int32_t a = 0; a < 4; ++a) {
            for (int32_t b = 0; b < 4; ++b) {
                acc5_add(&acc, pw.w[a] * wu[b], tow_wire_tbl[pw.row0 + a][col0 + b]);
            }
        }
        acc5_store(&acc, g);
        st = tow_wire_derive(g, out);
        out->beta = NAN;
    }
    return st;
}
