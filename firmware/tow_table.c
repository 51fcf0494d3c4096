/* tow_table.c - lookup and interpolation of the wire tables. */
#include "tow_table.h"

#include "tow_math.h"

/* Four-point Lagrange weights at position x (0 <= x <= 3) relative to the
 * first node of the stencil. */
void tow_lagrange4(float x, float w[4])
{
    tow_lagrange4_inline(x, w, 1);
}

/* Stencil of four nodes around pos (0 <= pos <= n - 1): centred where it
 * can be, shifted inwards at the edges (still interpolation, never beyond
 * the table). Returns the first node; *x gets pos from it. */
static int32_t stencil_at(float pos, int32_t n, float *x)
{
    int32_t cell = (int32_t)pos;
    int32_t start;
    if (cell > n - 2) cell = n - 2;
    start = cell - 1;
    if (start < 0) start = 0;
    if (start > n - 4) start = n - 4;
    *x = pos - (float)start;
    return start;
}

static int32_t stencil(float pos, int32_t n, float w[4])
{
    float x;
    const int32_t start = stencil_at(pos, n, &x);
    tow_lagrange4(x, w);
    return start;
}

/* d/dx of the Lagrange weights at x */
static void lagrange4_slope(float x, float d[4])
{
    const float x1 = x - 1.0f, x2 = x - 2.0f, x3 = x - 3.0f;
    d[0] = -(x2 * x3 + x1 * x3 + x1 * x2) * (1.0f / 6.0f);
    d[1] = (x2 * x3 + x * x3 + x * x2) * 0.5f;
    d[2] = -(x1 * x3 + x * x3 + x * x1) * 0.5f;
    d[3] = (x1 * x2 + x * x2 + x * x1) * (1.0f / 6.0f);
}

static void set_nan(tow_wire_t *w)
{
    w->a1 = w->b2 = w->ab = w->P = w->A = w->B = w->p = w->q = w->beta = NAN;
}

/* phi's position in the table's rows (row i at i TOW_TBL_PHI_STEP_DEG) */
static float phi_pos(float phi_rad)
{
    return phi_rad * (180.0f / TOW_PI_F) * (1.0f / TOW_TBL_PHI_STEP_DEG);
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
        out->row0 = stencil(phi_pos(phi_rad), TOW_TBL_NP, out->w);
    }
    return st;
}

/* One quantity q at the four columns col0 .. col0 + 3, along phi: a loop
 * over four floats contiguous in the table, which GCC turns into packed
 * SSE operations (one instruction for four columns). */
static inline void block_at_q(const tow_phi_w_t *pw, int32_t col0, int32_t q, float *restrict g)
{
    const float w0 = pw->w[0], w1 = pw->w[1], w2 = pw->w[2], w3 = pw->w[3];
    const float *r0 = &tow_wire_tbl[pw->row0][q][col0];
    const float *r1 = &tow_wire_tbl[pw->row0 + 1][q][col0];
    const float *r2 = &tow_wire_tbl[pw->row0 + 2][q][col0];
    const float *r3 = &tow_wire_tbl[pw->row0 + 3][q][col0];
    int32_t k;
    for (k = 0; k < TOW_BLK; ++k) g[k] = w0 * r0[k] + w1 * r1[k] + w2 * r2[k] + w3 * r3[k];
}

static void block_at(const tow_phi_w_t *pw, int32_t col0, float g[TOW_TBL_NQ][TOW_BLK])
{
    int32_t q;
    for (q = 0; q < TOW_TBL_NQ; ++q) block_at_q(pw, col0, q, g[q]);
}

static bool pw_ok(const tow_phi_w_t *pw)
{
    return pw->row0 >= 0 && pw->row0 <= TOW_TBL_NP - 4;
}

tow_status_t tow_table_block(const tow_phi_w_t *pw, int32_t col0, float g[TOW_TBL_NQ][TOW_BLK])
{
    tow_status_t st = TOW_OK;
    if (pw == NULL || g == NULL) {
        st = TOW_ERR_ARG;
    } else if (col0 < 0 || col0 > TOW_TBL_NU - TOW_BLK || !pw_ok(pw)) {
        int32_t q, k;
        st = TOW_ERR_RANGE;
        for (q = 0; q < TOW_TBL_NQ; ++q)
            for (k = 0; k < TOW_BLK; ++k) g[q][k] = NAN;
    } else {
        block_at(pw, col0, g);
    }
    return st;
}

tow_status_t tow_table_column(const tow_phi_w_t *pw, int32_t col, float g[TOW_TBL_NQ])
{
    tow_status_t st = TOW_OK;
    int32_t q;
    if (pw == NULL || g == NULL) {
        st = TOW_ERR_ARG;
    } else if (col < 0 || col >= TOW_TBL_NU || !pw_ok(pw)) {
        st = TOW_ERR_RANGE;
        for (q = 0; q < TOW_TBL_NQ; ++q) g[q] = NAN;
    } else {
        /* the rows' weights and addresses once: the compiler cannot know
         * that g does not alias pw */
        const float w0 = pw->w[0], w1 = pw->w[1], w2 = pw->w[2], w3 = pw->w[3];
        const float (*r0)[TOW_TBL_NU] = tow_wire_tbl[pw->row0];
        const float (*r1)[TOW_TBL_NU] = tow_wire_tbl[pw->row0 + 1];
        const float (*r2)[TOW_TBL_NU] = tow_wire_tbl[pw->row0 + 2];
        const float (*r3)[TOW_TBL_NU] = tow_wire_tbl[pw->row0 + 3];
        for (q = 0; q < TOW_TBL_NQ; ++q) {
            g[q] = w0 * r0[q][col] + w1 * r1[q][col] + w2 * r2[q][col] + w3 * r3[q][col];
        }
    }
    return st;
}

static float dot4(const float *v, const float wu[4])
{
    return wu[0] * v[0] + wu[1] * v[1] + wu[2] * v[2] + wu[3] * v[3];
}

/* the four-column stencil g4 (as block_at gives it) at Lagrange weights wu */
static void stencil_dot(float g4[TOW_TBL_NQ][TOW_BLK], const float wu[4], float g[TOW_TBL_NQ])
{
    int32_t q;
    for (q = 0; q < TOW_TBL_NQ; ++q) g[q] = dot4(g4[q], wu);
}

tow_status_t tow_table_cell(float g4[TOW_TBL_NQ][TOW_BLK], float x, tow_wire_t *w)
{
    tow_status_t st = TOW_ERR_ARG;
    if (g4 != NULL && w != NULL && x >= 0.0f && x <= 3.0f) {
        float wu[4], g[TOW_TBL_NQ];
        tow_lagrange4(x, wu);
        stencil_dot(g4, wu, g);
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
        if (tan_phi >= 0.0f) {
            /* asinh a - asinh t = ln((a + Sa) / (t + St)), a = sigma + t,
             * S = sqrt(1 + x^2); the ratio less one is
             * sigma (1 + (a + t) / (Sa + St)) / (t + St), a sum of positive
             * terms: one log1p and no cancellation */
            const float a = sigma + tan_phi;
            const float sa = sqrtf(1.0f + a * a), st = sqrtf(1.0f + tan_phi * tan_phi);
            b = tow_log1p(sigma * (1.0f + (a + tan_phi) / (sa + st)) / (tan_phi + st));
        } else {
            b = tow_asinh(sigma + tan_phi) - tow_asinh(tan_phi);
        }
    }
    return b;
}

float tow_sigma_of_beta(float sin_phi, float cos_phi, float beta)
{
    float s = NAN;
    if (tow_finite(sin_phi) && tow_finite(cos_phi) && tow_finite(beta) && beta >= 0.0f &&
        cos_phi > 0.0f) {
        /* sinh b = 2 sh ch, cosh b - 1 = 2 sh^2 with sh = sinh(b / 2),
         * ch = sqrt(1 + sh^2): one sinh */
        const float sh = tow_sinh(0.5f * beta);
        s = 2.0f * sh * (sqrtf(1.0f + sh * sh) + sh * sin_phi) / cos_phi;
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
        float e[TOW_BLK], d;
        int32_t q;
        bool in = true;
        for (q = TOW_Q_A1; q <= TOW_Q_B; ++q) in = in & (fabsf(g[q]) <= 80.0f); /* NaN fails */
        for (q = 0; q < TOW_BLK; ++q) e[q] = g[q]; /* A1, B2, P, B are the first four */
        tow_exp_lanes(e, 1);
        w->a1 = e[TOW_Q_A1];
        w->b2 = e[TOW_Q_B2];
        w->P = e[TOW_Q_P];
        w->B = e[TOW_Q_B];
        w->A = w->P / w->B;
        d = w->B - w->A; /* p + q, > 0 for every wire */
        w->p = t * d;
        w->q = (1.0f - t) * d;
        w->ab = w->p * w->q;
        if (!in || !(d > 0.0f && t >= -1.0f && t <= 1.0f)) {
            st = TOW_ERR_RANGE;
            w->a1 = w->b2 = w->ab = w->P = w->A = w->B = w->p = w->q = NAN;
        }
    }
    return st;
}

/* Envelope checks and stencils shared by both lookups; *xu: the position
 * in the sigma stencil. */
static tow_status_t locate(float phi_rad, float sigma, tow_phi_w_t *pw, int32_t *col0, float wu[4],
                           float *xu)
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
        *col0 = stencil_at((tow_ln(sigma) - TOW_TBL_U0) * (1.0f / TOW_TBL_DU), TOW_TBL_NU, xu);
        tow_lagrange4(*xu, wu);
    }
    return st;
}

tow_status_t tow_table_lookup_bt(float phi_rad, float sigma, float *b_out, float *t_out,
                                 float grad[4])
{
    tow_status_t st = TOW_ERR_ARG;
    tow_phi_w_t pw = {0, {0.0f, 0.0f, 0.0f, 0.0f}}; /* locate fills it (cppcheck cannot see that) */
    float wu[4], xu = 0.0f;
    int32_t col0 = 0;
    if (b_out != NULL && t_out != NULL) {
        int32_t i;
        st = locate(phi_rad, sigma, &pw, &col0, wu, &xu);
        *b_out = *t_out = NAN;
        for (i = 0; grad != NULL && i < 4; ++i) grad[i] = NAN;
    }
    if (st == TOW_OK) {
        float vb[TOW_BLK], vt[TOW_BLK];
        block_at_q(&pw, col0, TOW_Q_B, vb);
        block_at_q(&pw, col0, TOW_Q_T, vt);
        *b_out = tow_exp(dot4(vb, wu));
        *t_out = dot4(vt, wu);
        if (grad != NULL) {
            /* the same cubics' slopes: along sigma from the columns already
             * interpolated in phi, along phi from the slope weights */
            tow_phi_w_t dpw;
            float du[4];
            const float kp = (180.0f / TOW_PI_F) * (1.0f / TOW_TBL_PHI_STEP_DEG);
            const float ku = 1.0f / TOW_TBL_DU;
            lagrange4_slope(xu, du);
            grad[1] = dot4(vb, du) * ku;
            grad[3] = dot4(vt, du) * ku;
            dpw.row0 = pw.row0; /* the same phi stencil, its slope weights */
            lagrange4_slope(phi_pos(phi_rad) - (float)pw.row0, dpw.w);
            block_at_q(&dpw, col0, TOW_Q_B, vb);
            block_at_q(&dpw, col0, TOW_Q_T, vt);
            grad[0] = dot4(vb, wu) * kp;
            grad[2] = dot4(vt, wu) * kp;
        }
    }
    return st;
}

tow_status_t tow_table_lookup(float phi_rad, float sigma, tow_wire_t *out)
{
    tow_status_t st = TOW_ERR_ARG;
    tow_phi_w_t pw;
    float wu[4], xu;
    int32_t col0 = 0;
    if (out != NULL) st = locate(phi_rad, sigma, &pw, &col0, wu, &xu);
    if (st != TOW_OK) {
        if (out != NULL) set_nan(out);
    } else {
        float g4[TOW_TBL_NQ][TOW_BLK], g[TOW_TBL_NQ];
        block_at(&pw, col0, g4);
        stencil_dot(g4, wu, g);
        st = tow_wire_derive(g, out);
        out->beta = NAN;
    }
    return st;
}

uint32_t tow_crc32(uint32_t crc, const void *p, size_t n)
{
    /* the reflected polynomial's remainders of the 16 nibbles */
    static const uint32_t nib[16] = {
        0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu, 0x76DC4190u, 0x6B6B51F4u,
        0x4DB26158u, 0x5005713Cu, 0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu,
        0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu};
    const uint8_t *b = (const uint8_t *)p; /* the object's bytes (MISRA 11.5: docs/misra.md) */
    uint32_t c = crc ^ 0xFFFFFFFFu;
    size_t i;
    for (i = 0; b != NULL && i < n; ++i) {
        c ^= b[i];
        c = (c >> 4) ^ nib[c & 15u];
        c = (c >> 4) ^ nib[c & 15u];
    }
    return (b != NULL) ? (c ^ 0xFFFFFFFFu) : crc;
}

uint32_t tow_table_crc32(void)
{
    return tow_crc32(0u, tow_wire_tbl, sizeof tow_wire_tbl);
}
