/* tow_box.c - the criteria over the tolerance box (see tow_box.h). */
#include "tow_box.h"

/* ---- table of contents ---- */
static void body_box(const tow_config_t *cfg, const tow_body_nd_t *b, tow_body_nd_t *lo,
                     tow_body_nd_t *hi);
static void corner(const tow_box_t *box, int32_t k, int32_t c, tow_body_nd_t *b);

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

tow_status_t tow_box_make(const tow_config_t *cfg, float cable_m, float tas_mps, float rho_kgm3,
                          tow_box_t *box)
{
    tow_status_t st = TOW_OK;
    if (cfg == NULL || box == NULL) {
        st = TOW_ERR_ARG;
    } else {
        box->cfg = *cfg;
        box->n = (cfg->tol_cd > 0.0f) ? 2 : 1;
        box->cd[0] = cfg->cd * ((box->n == 2) ? 1.0f - cfg->tol_cd : 1.0f);
        box->cd[1] = cfg->cd * (1.0f + cfg->tol_cd);
        for (int32_t k = 0; k < box->n && st == TOW_OK; ++k) {
            box->cfg.cd = box->cd[k];
            st = tow_chain_eval(&box->cfg, cable_m, tas_mps, rho_kgm3, &box->ch[k]);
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

bool tow_box_long_stable(const tow_box_t *box, int32_t k, const tow_wire_t *w)
{
    return box != NULL && w != NULL && k >= 0 && k < box->n && tow_long_stable(w, &box->worst[k][0]) &&
           tow_long_stable(w, &box->worst[k][1]);
}

bool tow_box_lat_stable(const tow_box_t *box, int32_t k, float beta)
{
    bool ok = box != NULL && k >= 0 && k < box->n;
    int32_t c;
    for (c = 0; ok && c < 8; ++c) {
        tow_body_nd_t b;
        corner(box, k, c, &b);
        ok = tow_lat_stable(beta, &b);
    }
    return ok;
}
