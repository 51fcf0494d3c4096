/* tow_box.c - the criteria over the tolerance box (see tow_box.h). */
#include "tow_box.h"

/* a Bernstein coefficient must exceed this fraction of the largest
 * sample: the samples' own rounding (the Routh form of Delta5 cancels near
 * the boundary) times the largest row sum of the matrix that makes the
 * coefficients from the samples (15.2 for degree 4, along mu m_w), with
 * room; along z_w (degree 5) the same allowance a sample times that
 * matrix's largest row sum, 33.5 */
#define TOW_MU_BERN_TOL 1.0e-4f
#define TOW_ZW_BERN_TOL 2.2e-4f
/* halvings of an edge's interval before its test gives up (pieces of
 * 1/16): enough for the synthetic rectangle of tests/unit/test_box.c, whose
 * mu m_w edge has a coefficient of -0.0016 of the largest sample on the
 * whole interval though the polynomial stays above 0.15 of it */
#define TOW_BERN_DEPTH 4
/* samples of an edge: degree 5 plus one */
#define TOW_EDGE_SAMPLES 6
/* box_edges' lanes: the rectangle's 18 sextics padded to whole vectors
 * of four, in passes of TOW_PASS (the frame holds one pass's arrays: the
 * stack budget of 1 KiB) */
#define TOW_BOX_LANES 20
#define TOW_PASS 4

/* the rectangle's sextics (box_edges): Delta5 at each lane, relative to
 * the (z_hi, mu_hi) corner's coefficients, and the edges' verdicts */
typedef struct {
    float v[TOW_BOX_LANES]; /* one a lane (box_edges' points) */
    float thr[4];  /* the bound a Bernstein coefficient of edge e must exceed */
    uint32_t split; /* bit e: edge e's coefficients on the whole edge do not all clear thr */
} edges_t;

/* ---- table of contents ---- */
static void body_box(const tow_config_t *cfg, const tow_body_nd_t *b, tow_body_nd_t *lo,
                     tow_body_nd_t *hi);
static inline void corners(const tow_box_t *box, int32_t k, float zw[8], float mq[8], float mu[8]);
static void mu_direction(const tow_wire_t *w, float k_d, float y[5]);
TOW_NOINLINE static bool box_edges(const tow_box_t *box, int32_t k, const tow_wire_t *w, edges_t *ed);
TOW_NOINLINE static bool bern_positive(const float *v, int32_t d, float thr);

/* tow_box.h's tow_box_bern; its j = 4 row of degree 4 is not tested
 * (inner[] below) */
const float tow_box_bern[4][6][4] = {
    {{-13.0f / 12.0f, -13.0f / 12.0f, -77.0f / 60.0f, -77.0f / 60.0f},
     {4.0f, 4.0f, 5.0f, 5.0f},
     {-3.0f, -3.0f, -5.0f, -5.0f},
     {4.0f / 3.0f, 4.0f / 3.0f, 10.0f / 3.0f, 10.0f / 3.0f},
     {-0.25f, -0.25f, -1.25f, -1.25f},
     {0.0f, 0.0f, 0.2f, 0.2f}},
    {{13.0f / 18.0f, 13.0f / 18.0f, 269.0f / 240.0f, 269.0f / 240.0f},
     {-32.0f / 9.0f, -32.0f / 9.0f, -145.0f / 24.0f, -145.0f / 24.0f},
     {20.0f / 3.0f, 20.0f / 3.0f, 295.0f / 24.0f, 295.0f / 24.0f},
     {-32.0f / 9.0f, -32.0f / 9.0f, -115.0f / 12.0f, -115.0f / 12.0f},
     {13.0f / 18.0f, 13.0f / 18.0f, 185.0f / 48.0f, 185.0f / 48.0f},
     {0.0f, 0.0f, -77.0f / 120.0f, -77.0f / 120.0f}},
    {{-0.25f, -0.25f, -77.0f / 120.0f, -77.0f / 120.0f},
     {4.0f / 3.0f, 4.0f / 3.0f, 185.0f / 48.0f, 185.0f / 48.0f},
     {-3.0f, -3.0f, -115.0f / 12.0f, -115.0f / 12.0f},
     {4.0f, 4.0f, 295.0f / 24.0f, 295.0f / 24.0f},
     {-13.0f / 12.0f, -13.0f / 12.0f, -145.0f / 24.0f, -145.0f / 24.0f},
     {0.0f, 0.0f, 269.0f / 240.0f, 269.0f / 240.0f}},
    {{0.0f, 0.0f, 0.2f, 0.2f},
     {0.0f, 0.0f, -1.25f, -1.25f},
     {0.0f, 0.0f, 10.0f / 3.0f, 10.0f / 3.0f},
     {0.0f, 0.0f, -5.0f, -5.0f},
     {0.0f, 0.0f, 5.0f, 5.0f},
     {0.0f, 0.0f, -77.0f / 60.0f, -77.0f / 60.0f}}};

/* each edge's samples in order, as box_edges' lanes, an edge a column
 * (edges 0, 1: the mu m_w edges at z_lo, z_hi; 2, 3: the z_w edges at
 * mu_lo, mu_hi; a mu m_w edge's sixth repeats its fifth, with weight 0 in
 * tow_box_bern) */
static const int32_t at[TOW_EDGE_SAMPLES][4] = {
    {0, 4, 0, 8}, {1, 5, 10, 14}, {2, 6, 11, 15}, {3, 7, 12, 16}, {8, 9, 13, 17}, {8, 9, 4, 9}};
/* edge e's bit in edges_t.split */
static const uint32_t bit[4] = {1u, 2u, 4u, 8u};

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
                tow_sextic_pre(&box->worst[k][0], &box->pre[k][0]);
                tow_sextic_pre(&box->worst[k][1], &box->pre[k][1]);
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

/* the eight corners of shape k's box (bit 0 of c: z_w high, bit 1: m_q,
 * bit 2: mu m_w), as lanes */
static inline void corners(const tow_box_t *box, int32_t k, float zw[8], float mq[8], float mu[8])
{
    const tow_body_nd_t *lo = &box->lo[k], *hi = &box->hi[k];
    int32_t c;
    for (c = 0; c < 8; ++c) {
        zw[c] = ((c & 1) != 0) ? hi->z_w : lo->z_w;
        mq[c] = ((c & 2) != 0) ? hi->m_q : lo->m_q;
        mu[c] = ((c & 4) != 0) ? hi->mu_mw : lo->mu_mw;
    }
}

/* the eight corners' bands in lanes, branch-free: at each tow_lat62, as
 * tow_lateral_band, so each corner's band is the same to the bit; a
 * corner without a band is masked out */
tow_status_t tow_box_lateral_band(const tow_box_t *box, int32_t k, float *beta_lo, float *beta_hi)
{
    tow_status_t st = TOW_OK;
    if (beta_lo != NULL) *beta_lo = NAN;
    if (beta_hi != NULL) *beta_hi = NAN;
    /* a corner with a non-finite value: refused, as tow_lateral_band does */
    if (box == NULL || beta_lo == NULL || beta_hi == NULL || k < 0 || k >= box->n ||
        !tow_finite(box->lo[k].k_d) || !tow_finite(box->lo[k].z_w) || !tow_finite(box->lo[k].m_q) ||
        !tow_finite(box->lo[k].mu_mw) || !tow_finite(box->hi[k].z_w) || !tow_finite(box->hi[k].m_q) ||
        !tow_finite(box->hi[k].mu_mw)) {
        st = TOW_ERR_ARG;
    } else {
        const float kd = box->lo[k].k_d;
        float zw[8], mq[8], mu[8], blo[8], bhi[8];
        bool has[8];
        int32_t c;
        corners(box, k, zw, mq, mu);
        for (c = 0; c < 8; ++c) {
            const tow_lat62_t q = tow_lat62(zw[c], mq[c], mu[c], kd);
            has[c] = q.band;
            blo[c] = q.beta_lo;
            bhi[c] = q.beta_hi;
        }
        for (c = 0; c < 8; ++c) {
            if (has[c]) { /* a band: the union's hull (conservative) */
                *beta_lo = (*beta_lo == *beta_lo && *beta_lo < blo[c]) ? *beta_lo : blo[c];
                *beta_hi = (*beta_hi == *beta_hi && *beta_hi > bhi[c]) ? *beta_hi : bhi[c];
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

/* The sextic at wire w over the rectangle of z_w and mu m_w at shape k
 * (m_q at its smallest). At fixed m_q the coefficients c0 .. c5 are affine
 * in (z_w, mu m_w) jointly (tow_criteria.h: every mu z_w product cancels),
 * so the rectangle's polynomials are a polytope whose edges are the
 * rectangle's four: its two mu m_w edges (the z_w ends) and its two z_w
 * edges (mu m_w's ends). c6 = 1 throughout, so by the edge theorem
 * (Bartlett, Hollot and Lin 1988) the whole rectangle is stable iff every
 * edge is. Along an edge, from a stable end, a root pair can cross the
 * imaginary axis only where Delta5 = 0 (c0 = P mu > 0 throughout), and
 * Delta5 is a polynomial in the edge's parameter t in [0, 1]: of degree at
 * most 4 along mu m_w (each term of the 5 x 5 Hurwitz determinant takes c5
 * or c6 from its first column, and neither moves), at most 5 along z_w (c5
 * moves). Its samples at t = i / degree give it exactly, and its
 * Bernstein coefficients on [0, 1] all positive prove it positive there
 * (where they do not, bern_positive halves the edge). The samples are
 * Delta5 relative to the (z_hi, mu_hi) corner's coefficients: no overflow.
 * The rectangle's 18 sextics (its four corners, three inner samples on
 * each mu m_w edge, four on each z_w edge) are lanes of branch-free
 * passes of TOW_PASS, small enough for the stack budget.
 *
 * box_edges: every edge's samples and the whole edges' verdicts into *ed;
 * false when a sample fails (Routh) or is not finite. */
TOW_NOINLINE static bool box_edges(const tow_box_t *box, int32_t k, const tow_wire_t *w, edges_t *ed)
{
    /* the lanes as points of the rectangle: (z_w, mu m_w) fractions. 0-3:
     * the low z_w end at mu's t = 0, 1/4, 1/2, 3/4; 4-7: the high end
     * there; 8, 9: each end at t = 1; 10-13 and 14-17: the z_w edge at
     * mu_lo and at mu_hi, t = 1/5 .. 4/5; 18, 19 repeat 8, 9 */
    static const float pz[TOW_BOX_LANES] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f, 0.0f, 1.0f,
                                            0.2f, 0.4f, 0.6f, 0.8f, 0.2f, 0.4f, 0.6f, 0.8f, 0.0f, 1.0f};
    static const float pt[TOW_BOX_LANES] = {0.0f,  0.25f, 0.5f, 0.75f, 0.0f, 0.25f, 0.5f, 0.75f, 1.0f, 1.0f,
                                            0.0f,  0.0f,  0.0f, 0.0f,  1.0f, 1.0f,  1.0f, 1.0f,  1.0f, 1.0f};
    /* degree 4 has three inner coefficients: its j = 4 row is not tested */
    static const bool inner[4][4] = {
        {true, true, true, true}, {true, true, true, true}, {true, true, true, true}, {false, false, true, true}};
    static const float tol[4] = {TOW_MU_BERN_TOL, TOW_MU_BERN_TOL, TOW_ZW_BERN_TOL, TOW_ZW_BERN_TOL};
    const float dmu = box->hi[k].mu_mw - box->lo[k].mu_mw;
    const tow_sextic_pre_t *pre = box->pre[k]; /* the two bodies' parts at mu_lo */
    float y[5], clo[2][5], r[5];
    int32_t base, j, n, fails = 0;
    mu_direction(w, box->lo[k].k_d, y);
    tow_sextic_c04(&pre[0], w->a1, w->b2, w->P, clo[0], 1);
    tow_sextic_c04(&pre[1], w->a1, w->b2, w->P, clo[1], 1);
    for (j = 0; j < 4; ++j) r[j] = 1.0f / (clo[1][j + 1] + dmu * y[j + 1]); /* the (z_hi, mu_hi) corner */
    r[4] = 1.0f / pre[1].c5;
    for (j = 0; j < 5; ++j) { /* c at (z, t) = clo[0] + z (clo[1] - clo[0]) + t dmu y */
        y[j] *= dmu;
        clo[1][j] -= clo[0][j];
    }
    for (base = 0; base < TOW_BOX_LANES; base += TOW_PASS) {
        float c[5][TOW_PASS], c5[TOW_PASS], d3n[TOW_PASS], v[TOW_PASS];
        for (j = 0; j < 5; ++j) {
            for (n = 0; n < TOW_PASS; ++n) {
                c[j][n] = clo[0][j] + pz[base + n] * clo[1][j] + pt[base + n] * y[j];
            }
        }
        for (n = 0; n < TOW_PASS; ++n) {
            c5[n] = pre[0].c5 + pz[base + n] * (pre[1].c5 - pre[0].c5);
        }
        for (n = 0; n < TOW_PASS; ++n) {
            tow_routh6_core(c[0][n], c[1][n], c[2][n], c[3][n], c[4][n], c5[n], &d3n[n], &v[n]);
        }
        /* Delta5 = d5n c5 c4 c3 c2 c1, each coefficient relative to the
         * corner's; a lane failing Routh (d5n = -1) fails the rectangle */
        for (n = 0; n < TOW_PASS; ++n) {
            fails |= (v[n] > 0.0f) ? 0 : 1;
            ed->v[base + n] =
                v[n] * ((c[1][n] * r[0]) * (c[2][n] * r[1]) * (c[3][n] * r[2]) * (c[4][n] * r[3]) * (c5[n] * r[4]));
            fails |= tow_finite(ed->v[base + n]) ? 0 : 1;
        }
    }
    {
        float vi[TOW_EDGE_SAMPLES][4], vmax[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        uint32_t split = 0u;
        int32_t e;
        for (n = 0; n < TOW_EDGE_SAMPLES; ++n) {
            for (e = 0; e < 4; ++e) {
                vi[n][e] = ed->v[at[n][e]];
                vmax[e] = (vi[n][e] > vmax[e]) ? vi[n][e] : vmax[e];
            }
        }
        for (j = 0; j < 4; ++j) { /* the four edges' coefficient j at once */
            float bj[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            for (n = 0; n < TOW_EDGE_SAMPLES; ++n) {
                for (e = 0; e < 4; ++e) bj[e] += tow_box_bern[j][n][e] * vi[n][e];
            }
            for (e = 0; e < 4; ++e) split |= (!inner[j][e] || bj[e] > tol[e] * vmax[e]) ? 0u : bit[e];
        }
        for (e = 0; e < 4; ++e) ed->thr[e] = tol[e] * vmax[e];
        ed->split = split;
    }
    return fails == 0;
}

/* tow_box_bern_positive's test (its contract in tow_box.h) once the
 * arguments and the end samples are checked. Depth first with an explicit
 * stack (no recursion): each piece is taken once, at most
 * 2^(TOW_BERN_DEPTH + 1) - 1 of them. */
TOW_NOINLINE static bool bern_positive(const float *v, int32_t d, float thr)
{
    const int32_t e = (d == 4) ? 0 : 2; /* bern's lane of that degree */
    float stk[TOW_BERN_DEPTH + 1][TOW_EDGE_SAMPLES];
    int32_t dep[TOW_BERN_DEPTH + 1];
    int32_t top = 0, i, j, n;
    bool ok = true;
    for (j = 0; j <= d; ++j) { /* the coefficients; the ends are the end samples */
        stk[0][j] = (j == 0 || j == d) ? v[j] : 0.0f;
        for (n = 0; n <= d && j > 0 && j < d; ++n) stk[0][j] += tow_box_bern[j - 1][n][e] * v[n];
    }
    dep[0] = 0;
    while (top >= 0 && ok) {
        float *p = stk[top];
        bool pass = true;
        for (j = 1; j < d; ++j) pass = pass && (p[j] > thr);
        if (pass) {
            --top;
        } else if (dep[top] == TOW_BERN_DEPTH) {
            ok = false;
        } else {
            /* de Casteljau at 1/2: the left half into stk[top + 1], the
             * right half in place */
            float *l = stk[top + 1];
            l[0] = p[0];
            for (i = 1; i <= d; ++i) {
                for (j = 0; j <= d - i; ++j) p[j] = 0.5f * (p[j] + p[j + 1]);
                l[i] = p[0];
            }
            ok = p[0] > thr; /* the value at the split */
            dep[top + 1] = dep[top] + 1;
            dep[top] = dep[top + 1];
            ++top;
        }
    }
    return ok;
}

bool tow_box_bern_positive(const float *v, int32_t degree, float thr)
{
    return v != NULL && (degree == 4 || degree == 5) && v[0] > 0.0f && v[degree] > 0.0f && tow_finite(thr) &&
           thr >= 0.0f && bern_positive(v, degree, thr);
}

bool tow_box_long_stable(const tow_box_t *box, int32_t k, const tow_wire_t *w)
{
    /* the edges' samples live here, and bern_positive runs after
     * box_edges has returned: the two frames are never stacked */
    edges_t ed;
    bool ok = box != NULL && w != NULL && k >= 0 && k < box->n_test && box_edges(box, k, w, &ed);
    int32_t e, n;
    for (e = 0; e < 4 && ok; ++e) {
        if ((ed.split & bit[e]) != 0u) {
            const int32_t d = (e < 2) ? 4 : 5;
            float v[TOW_EDGE_SAMPLES];
            for (n = 0; n <= d; ++n) v[n] = ed.v[at[n][e]];
            ok = bern_positive(v, d, ed.thr[e]);
        }
    }
    return ok;
}

/* the eight corners' quartics (61) in lanes, branch-free: the verdict of
 * tow_lat_stable at each (tow_quartic61_c and tow_routh4_holds, as it) */
bool tow_box_lat_stable(const tow_box_t *box, int32_t k, float beta)
{
    bool ok = box != NULL && k >= 0 && k < box->n_test && beta > 0.0f && tow_finite(beta);
    if (ok) {
        const float g = 1.0f / beta, kd = box->lo[k].k_d;
        float zw[8], mq[8], mu[8];
        int32_t c, fails = 0;
        corners(box, k, zw, mq, mu);
        for (c = 0; c < 8; ++c) {
            float q[5];
            tow_quartic61_c(g, zw[c], mq[c], mu[c], kd, q);
            fails |= tow_routh4_holds(q) ? 0 : 1;
        }
        ok = fails == 0;
    }
    return ok;
}
