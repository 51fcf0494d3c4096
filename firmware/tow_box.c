/* tow_box.c - the criteria over the tolerance box (see tow_box.h). */
#include "tow_box.h"

/* ---- table of contents ---- */
static void body_box(const tow_config_t *cfg, const tow_body_nd_t *b, tow_body_nd_t *lo,
                     tow_body_nd_t *hi);
static void corner(const tow_box_t *box, int32_t k, int32_t c, tow_body_nd_t *b);
static void mu_direction(const tow_wire_t *w, float k_d, float y[5]);
static bool box_wire_stable(const tow_box_t *box, int32_t k, const tow_wire_t *w);

/* Delta5's samples along mu m_w's interval: its degree, 4, plus one */
#define TOW_MU_SAMPLES 5
/* a Bernstein coefficient must exceed this fraction of the largest
 * sample: the samples' own rounding (the Routh form of Delta5 cancels near
 * the boundary) times the largest row sum of the matrix that makes the
 * coefficients, 15.2, with room */
#define TOW_MU_BERN_TOL 1.0e-4f
/* box_wire_stable's lanes: two z_w ends, TOW_MU_SAMPLES samples each,
 * padded to whole vectors of four */
#define TOW_MU_LANES 12

float tow_box_worst_lo(float a, float b)
{
    float r = (b > a) ? b : a;
    if (a != a) r = b; /* NaN: no limit */
    if (b != b) r = a;
    return r; /* INFINITY is the largest */
}

float tow_box_worst_hi(float a, float b)
{
    float r = (b < a) ? b : a;
    if (a != a) r = b;
    if (b != b) r = a;
    return r;
}

/* the intervals of z_w, m_q and mu m_w at one shape (k_D is the shape's):
 * z_w with C_Zw, m_q with C_mq / B, mu m_w with C_ma / B */
static void body_box(const tow_config_t *cfg, const tow_body_nd_t *b, tow_body_nd_t *lo,
                     tow_body_nd_t *hi)
{
    const float bl = 1.0f - cfg->tol_inertia, bh = 1.0f + cfg->tol_inertia;
    lo->k_d = hi->k_d = b->k_d;
    lo->z_w = b->z_w * (1.0f - cfg->tol_czw);
    hi->z_w = b->z_w * (1.0f + cfg->tol_czw);
    lo->m_q = b->m_q * (1.0f - cfg->tol_cmq) / bh;
    hi->m_q = b->m_q * (1.0f + cfg->tol_cmq) / bl;
    lo->mu_mw = b->mu_mw * (1.0f - cfg->tol_cma) / bh;
    hi->mu_mw = b->mu_mw * (1.0f + cfg->tol_cma) / bl;
}

tow_status_t tow_box_make(const tow_config_t *cfg, const tow_chain_t *nominal, tow_box_t *box)
{
    tow_status_t st = TOW_OK;
    if (cfg == NULL || nominal == NULL || box == NULL) {
        st = TOW_ERR_ARG;
    } else {
        box->cfg = *cfg;
        box->n = (cfg->tol_cd > 0.0f) ? 2 : 1;
        box->n_test = (box->n == 2) ? 3 : 1;
        box->k_nom = box->n_test - 1; /* the last shape: 0 alone, or 2 after the two ends */
        box->cd[0] = cfg->cd * ((box->n == 2) ? 1.0f - cfg->tol_cd : 1.0f);
        box->cd[1] = cfg->cd * (1.0f + cfg->tol_cd);
        box->cd[2] = cfg->cd;
        for (int32_t k = 0; k < box->n_test && st == TOW_OK; ++k) {
            box->cfg.cd = box->cd[k];
            if (k == box->k_nom) {
                box->ch[k] = *nominal;
            } else {
                st = tow_chain_eval(&box->cfg, nominal->cable_m, nominal->tas_mps, nominal->rho_kgm3, &box->ch[k]);
            }
            if (st == TOW_OK) {
                body_box(cfg, &box->ch[k].body, &box->lo[k], &box->hi[k]);
                box->worst[k][0] = box->worst[k][1] = box->lo[k];
                box->worst[k][1].z_w = box->hi[k].z_w;
            }
        }
    }
    return st;
}

tow_status_t tow_box_long_limits(tow_box_t *box, int32_t k, float margin, tow_long_limits_t *out)
{
    tow_status_t st = TOW_OK;
    if (out != NULL) out->sigma51 = out->sigma_exact = NAN;
    if (box == NULL || out == NULL || k < 0 || k >= box->n) {
        st = TOW_ERR_ARG;
    } else {
        for (int32_t i = 0; i < 2 && st == TOW_OK; ++i) {
            st = tow_long_limits(box->ch[k].phi_rad, &box->worst[k][i], margin, &box->L);
            if (st == TOW_OK) {
                out->sigma51 = (i == 0) ? box->L.sigma51 : tow_box_worst_lo(out->sigma51, box->L.sigma51);
                out->sigma_exact =
                    (i == 0) ? box->L.sigma_exact : tow_box_worst_lo(out->sigma_exact, box->L.sigma_exact);
            }
        }
        if (st != TOW_OK) out->sigma51 = out->sigma_exact = NAN;
    }
    return st;
}

/* corner c (bits: z_w, m_q, mu m_w high) of the box at shape k */
static void corner(const tow_box_t *box, int32_t k, int32_t c, tow_body_nd_t *b)
{
    *b = box->lo[k];
    if ((c & 1) != 0) b->z_w = box->hi[k].z_w;
    if ((c & 2) != 0) b->m_q = box->hi[k].m_q;
    if ((c & 4) != 0) b->mu_mw = box->hi[k].mu_mw;
}

tow_status_t tow_box_lateral_band(const tow_box_t *box, int32_t k, float *beta_lo, float *beta_hi)
{
    tow_status_t st = TOW_OK;
    if (beta_lo != NULL) *beta_lo = NAN;
    if (beta_hi != NULL) *beta_hi = NAN;
    if (box == NULL || beta_lo == NULL || beta_hi == NULL || k < 0 || k >= box->n) {
        st = TOW_ERR_ARG;
    } else {
        for (int32_t c = 0; c < 8 && st == TOW_OK; ++c) {
            tow_body_nd_t b;
            float lo, hi;
            corner(box, k, c, &b);
            st = tow_lateral_band(&b, &lo, &hi);
            if (st == TOW_OK && lo == lo) { /* a band: the union's hull (conservative) */
                *beta_lo = (*beta_lo == *beta_lo && *beta_lo < lo) ? *beta_lo : lo;
                *beta_hi = (*beta_hi == *beta_hi && *beta_hi > hi) ? *beta_hi : hi;
            }
        }
    }
    return st;
}

/* The sextic's coefficients c0 .. c4 are affine in mu m_w (in
 * tow_sextic_pre, k = mu (z_w - k_D) cancels every mu z_w product):
 * c(mu) = c(mu_lo) + (mu - mu_lo) y with y = (P, a1 k_D + b2 x_u,
 * a1 + b2 + x_u k_D, x_u + k_D, 1), the same for both z_w ends; c5 does
 * not move. */
static void mu_direction(const tow_wire_t *w, float k_d, float y[5])
{
    const float xu = 2.0f * k_d;
    y[0] = w->P;
    y[1] = w->a1 * k_d + w->b2 * xu;
    y[2] = w->a1 + w->b2 + xu * k_d;
    y[3] = xu + k_d;
    y[4] = 1.0f;
}

/* The sextic at wire w for both z_w ends of shape k (m_q low), each over
 * mu m_w's whole interval, mu = mu_lo + t (mu_hi - mu_lo), t in [0, 1]:
 * stable iff both ends are (Routh) and Delta5 > 0 between them, which is
 * what a root pair needs to cross the imaginary axis (c0 = P mu > 0
 * throughout). Delta5 is a polynomial of degree at most 4 in t (each term
 * of the 5 x 5 Hurwitz determinant takes c5 or c6 from its first column,
 * and neither moves), so its five samples at t = 0, 1/4 .. 1 give it
 * exactly, and its Bernstein coefficients on [0, 1] all positive prove it
 * positive there. The samples are Delta5 / (c4 .. c1 at t = 1), d5n
 * times the ratios of the coefficients (c5 is the same): no overflow.
 * The ten sextics (two ends, five samples) are lanes of one branch-free
 * pass. */
static bool box_wire_stable(const tow_box_t *box, int32_t k, const tow_wire_t *w)
{
    /* lanes 0-3: the low z_w end at t = 0, 1/4, 1/2, 3/4; lanes 4-7: the
     * high end there; lanes 8, 9: each end at t = 1 (10, 11 repeat them):
     * three vectors of four */
    /* the inverse of the Bernstein basis of degree 4 at t = 0, 1/4, 1/2,
     * 3/4, 1 (exact fractions): the coefficients from the five samples */
    static const float bern4[TOW_MU_SAMPLES][TOW_MU_SAMPLES] = {
        {1.0f, 0.0f, 0.0f, 0.0f, 0.0f},
        {-13.0f / 12.0f, 4.0f, -3.0f, 4.0f / 3.0f, -0.25f},
        {13.0f / 18.0f, -32.0f / 9.0f, 20.0f / 3.0f, -32.0f / 9.0f, 13.0f / 18.0f},
        {-0.25f, 4.0f / 3.0f, -3.0f, 4.0f, -13.0f / 12.0f},
        {0.0f, 0.0f, 0.0f, 0.0f, 1.0f}};
    static const float t4[TOW_BLK] = {0.0f, 0.25f, 0.5f, 0.75f};
    static const int32_t at[2][TOW_MU_SAMPLES] = {{0, 1, 2, 3, 8}, {4, 5, 6, 7, 9}};
    const float dmu = box->hi[k].mu_mw - box->lo[k].mu_mw;
    float y[5], clo[2][5], c[5][TOW_MU_LANES], c5[TOW_MU_LANES], d3n[TOW_MU_LANES], v[TOW_MU_LANES];
    tow_sextic_pre_t pre[2]; /* the two bodies' parts at mu_lo */
    bool ok = true;
    int32_t i, j, n;
    tow_sextic_pre(&box->worst[k][0], &pre[0]);
    tow_sextic_pre(&box->worst[k][1], &pre[1]);
    mu_direction(w, box->lo[k].k_d, y);
    tow_sextic_c04(&pre[0], w->a1, w->b2, w->P, clo[0], 1);
    tow_sextic_c04(&pre[1], w->a1, w->b2, w->P, clo[1], 1);
    for (j = 0; j < 5; ++j) {
        for (n = 0; n < TOW_BLK; ++n) {
            c[j][n] = clo[0][j] + (dmu * t4[n]) * y[j];
            c[j][n + TOW_BLK] = clo[1][j] + (dmu * t4[n]) * y[j];
        }
        c[j][8] = clo[0][j] + dmu * y[j];
        c[j][9] = clo[1][j] + dmu * y[j];
        c[j][10] = c[j][8];
        c[j][11] = c[j][9];
    }
    for (n = 0; n < TOW_BLK; ++n) {
        c5[n] = pre[0].c5;
        c5[n + TOW_BLK] = pre[1].c5;
    }
    c5[8] = pre[0].c5;
    c5[9] = pre[1].c5;
    c5[10] = pre[0].c5;
    c5[11] = pre[1].c5;
    for (n = 0; n < TOW_MU_LANES; ++n) {
        tow_routh6_core(c[0][n], c[1][n], c[2][n], c[3][n], c[4][n], c5[n], &d3n[n], &v[n]);
    }
    for (i = 0; i < 2 && ok; ++i) {
        const int32_t top = at[i][TOW_MU_SAMPLES - 1];
        const float s = 1.0f / (c[1][top] * c[2][top] * c[3][top] * c[4][top]);
        float vi[TOW_MU_SAMPLES], vmax = 0.0f;
        for (n = 0; n < TOW_MU_SAMPLES; ++n) {
            const int32_t l = at[i][n];
            vi[n] = v[l] * (c[1][l] * c[2][l] * c[3][l] * c[4][l]) * s;
            ok = ok && (v[l] > 0.0f) && tow_finite(vi[n]);
            vmax = (vi[n] > vmax) ? vi[n] : vmax;
        }
        for (j = 1; j < TOW_MU_SAMPLES - 1; ++j) { /* the end coefficients are the end samples */
            float bj = 0.0f;
            for (n = 0; n < TOW_MU_SAMPLES; ++n) bj += bern4[j][n] * vi[n];
            ok = ok && (bj > TOW_MU_BERN_TOL * vmax);
        }
    }
    return ok;
}

bool tow_box_long_stable(const tow_box_t *box, int32_t k, const tow_wire_t *w)
{
    return box != NULL && w != NULL && k >= 0 && k < box->n_test && box_wire_stable(box, k, w);
}

bool tow_box_lat_stable(const tow_box_t *box, int32_t k, float beta)
{
    bool ok = box != NULL && k >= 0 && k < box->n_test;
    int32_t c;
    for (c = 0; ok && c < 8; ++c) {
        tow_body_nd_t b;
        corner(box, k, c, &b);
        ok = tow_lat_stable(beta, &b);
    }
    return ok;
}
