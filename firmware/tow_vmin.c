/* tow_vmin.c - V_min, the lowest airspeed at which the present length is
 * stable (see tow_vmin.h). */
#include "tow_vmin.h"

#include "tow_math.h"

/* V_min is bracketed within [V0 / span, V0 span] around the closed-form
 * estimate; the estimate is off only by how much the limit in sigma moves
 * with phi between the present and the V_min airspeed (measured: < 4 %). */
#define VMIN_SPAN 1.25f
#define VMIN_STEPS 9     /* fallback bisection: span^2 / 2^9, 0.3 % */
#define VMIN_GUARD 1.0e-3f /* the Newton answer is claimed 0.1 % above its root */
#define VMIN_NEWTON 3      /* Newton steps at most (one is usual) */
#define VMIN_ABOVE 2.0e-3f /* a claim at most this far (of V) above the root stands */

/* ---- table of contents ---- */
typedef struct shape shape_t;
static void shape_at_tas(const tow_vmin_member_t *m, float v, shape_t *sh);
static float g51_at_tas(const tow_vmin_member_t *m, float v, float *dg);
static bool lat_ok(const tow_vmin_member_t *m, const shape_t *sh);
static bool stable_at_tas(const tow_vmin_member_t *m, float v, float *g51);
static float bisect_tas(const tow_vmin_member_t *m, float lo, float hi);

/* The wire's shape at airspeed v for the present length and density, and
 * its rates with v. The body coefficients do not depend on V (the paper, docs/design.md: they
 * scale with sqrt(rho) only), so only the shape moves. With D and R both
 * proportional to V^2 and W fixed: tan phi = D / W gives
 * dphi/dV = 2 sin phi cos phi / V, and sigma = s R / sqrt(W^2 + D^2) gives
 * d(ln sigma)/dV = 2 cos^2 phi / V. */
struct shape {
    float phi_rad, tan_phi, sigma;
    float dphi, dlns; /* per m/s */
};

static void shape_at_tas(const tow_vmin_member_t *m, float v, shape_t *sh)
{
    const tow_config_t *cfg = m->cfg;
    const tow_chain_t *ch = m->ch;
    const float qbar = 0.5f * ch->rho_kgm3 * v * v;
    const float r = cfg->wire_cd_normal * cfg->wire_diameter_m * qbar;
    const float d = cfg->cd * qbar * cfg->ref_area_m2, w = ch->weight_n;
    const float t2 = w * w + d * d, k = 2.0f / (t2 * v);
    sh->tan_phi = d / w;
    sh->phi_rad = tow_atan(sh->tan_phi);
    sh->sigma = ch->cable_m * r / sqrtf(t2);
    sh->dphi = k * d * w;
    sh->dlns = k * w * w;
}

/* one (51) body's margin function mu51 - need B F(w, t) and its slope */
static inline float g51_of(const tow_vmin_member_t *m, const tow_body_nd_t *b, float B, float t,
                           float dlnb, float dt, float *dg)
{
    const float need = 1.0f + m->cfg->margin;
    const float rhs = tow_rhs51_bt(B, t, b);
    *dg = -need * (rhs * dlnb + B * tow_f51_dt(tow_w51(b), t) * dt);
    return m->mu51 - need * rhs;
}

/* (51) margin function at airspeed v, mu m_w - need RHS(51), and its slope
 * dg/dV from the table's slopes along the shape's path: -INF and NaN
 * off the table. For the box, the worse of its two (51) bodies. */
static float g51_at_tas(const tow_vmin_member_t *m, float v, float *dg)
{
    shape_t sh;
    float B, t, gr[4], g = -INFINITY;
    *dg = NAN;
    shape_at_tas(m, v, &sh);
    if (v > 0.0f && tow_table_lookup_bt(sh.phi_rad, sh.sigma, &B, &t, gr) == TOW_OK) {
        /* RHS = B F(w, t): dRHS = RHS dln B + B dF/dt dt */
        const float dlnb = gr[0] * sh.dphi + gr[1] * sh.dlns;
        const float dt = gr[2] * sh.dphi + gr[3] * sh.dlns;
        g = g51_of(m, m->body51[0], B, t, dlnb, dt, dg);
        if (m->n51 > 1) {
            float dg2;
            const float g2 = g51_of(m, m->body51[1], B, t, dlnb, dt, &dg2);
            if (g2 < g) {
                g = g2;
                *dg = dg2;
            }
        }
    }
    return g;
}

/* The lateral test at a shape: stable unless beta lies inside the band.
 * beta = asinh(t + sigma) - asinh(t), t = tan phi, lies within
 * [sigma / sqrt(1 + (t + sigma)^2), sigma / sqrt(1 + t^2)] (the mean value
 * theorem, asinh' = 1 / sqrt(1 + x^2) falling): where that interval is
 * clear of the band, which is nearly always, no asinh is needed. */
static bool lat_ok(const tow_vmin_member_t *m, const shape_t *sh)
{
    bool ok = true;
    if (m->lat_lo == m->lat_lo) {
        const float t = sh->tan_phi, s = sh->sigma, u = t + s;
        /* the usual case first: the whole interval above the band */
        if (s / sqrtf(1.0f + u * u) < m->lat_hi && s / sqrtf(1.0f + t * t) > m->lat_lo) {
            const float beta = tow_beta_of_sigma(t, s);
            ok = !(beta > m->lat_lo && beta < m->lat_hi);
        }
    }
    return ok;
}

/* The present length stable at airspeed v: (51) with margin, the sextic
 * and the lateral band. *g51 (may be NULL) gets the (51) margin function there, as
 * g51_at_tas gives it (NaN off the table). */
static bool stable_at_tas(const tow_vmin_member_t *m, float v, float *g51)
{
    tow_wire_t w;
    shape_t sh;
    float g = NAN;
    bool ok = false;
    shape_at_tas(m, v, &sh);
    if (v > 0.0f && tow_table_lookup(sh.phi_rad, sh.sigma, &w) == TOW_OK) {
        const float need = 1.0f + m->cfg->margin;
        g = m->mu51 - need * tow_rhs51(&w, m->body51[0]);
        if (m->n51 > 1) {
            const float g2 = m->mu51 - need * tow_rhs51(&w, m->body51[1]);
            g = (g2 < g) ? g2 : g;
        }
        ok = (g >= 0.0f) &&
             ((m->box != NULL) ? tow_box_long_stable(m->box, m->k, &w) : tow_long_stable(&w, m->body51[0])) &&
             lat_ok(m, &sh);
    }
    if (g51 != NULL) *g51 = g;
    return ok;
}

/* bisect "stable at airspeed" on [lo, hi] (unstable at lo, stable at hi) */
static float bisect_tas(const tow_vmin_member_t *m, float lo_in, float hi_in)
{
    float lo = lo_in, hi = hi_in;
    int32_t k;
    for (k = 0; k < VMIN_STEPS; ++k) {
        const float mid = 0.5f * (lo + hi);
        if (stable_at_tas(m, mid, NULL)) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return hi;
}

float tow_vmin(const tow_vmin_member_t *m, float sigma_req)
{
    float v = NAN;
    const tow_config_t *cfg = m->cfg;
    const float v0 = tow_chain_tas_for_sigma(cfg, m->ch->cable_m, m->ch->rho_kgm3, sigma_req);
    if (tow_finite(v0) && v0 > 0.0f) {
        float x = v0;
        int32_t k;
        for (k = 0; k < VMIN_NEWTON && !(v > 0.0f); ++k) {
            float dg = NAN, gx = NAN;
            const float g = g51_at_tas(m, x, &dg);
            const float dx = g / dg; /* NaN or Inf when off the table or flat */
            if (!(dg > 0.0f) || !tow_finite(dx)) break;
            x = (x - dx) * (1.0f + VMIN_GUARD);
            if (!(x <= cfg->tas_max_mps && x >= cfg->tas_min_mps)) break;
            if (stable_at_tas(m, x, &gx)) {
                if (gx <= VMIN_ABOVE * x * dg) v = x;
            } else if (gx >= 0.0f) {
                break; /* (51) holds, the sextic or the lateral test not: that limit binds */
            } else {
                /* none of the above */
            }
        }
        if (!(v > 0.0f)) {
            float lo = v0 / VMIN_SPAN, hi = v0 * VMIN_SPAN;
            if (hi > cfg->tas_max_mps) hi = cfg->tas_max_mps;
            if (lo < cfg->tas_min_mps) lo = cfg->tas_min_mps;
            if (lo > 0.0f && lo < hi && stable_at_tas(m, hi, NULL)) {
                v = stable_at_tas(m, lo, NULL) ? lo : bisect_tas(m, lo, hi);
            }
        }
    }
    return v;
}

