/* tow_advisor.c - from timed inputs to the payout advisory. */
#include "tow_advisor.h"

#include "tow_math.h"

/* V_min is bracketed within [V0 / span, V0 span] around the closed-form
 * estimate; the estimate is off only by how much the limit in sigma moves
 * with phi between the present and the V_min airspeed (measured: < 4 %). */
#define VMIN_SPAN 1.25f
#define VMIN_STEPS 9     /* fallback bisection: span^2 / 2^9, 0.3 % */
#define VMIN_GUARD 1.0e-3f /* the Newton answer is claimed 0.1 % above its root */
#define VMIN_NEWTON 3      /* Newton steps at most (one is usual) */
#define VMIN_ABOVE 2.0e-3f /* a claim at most this far (of V) above the root stands */

static const char *const cmd_names[TOW_CMD_COUNT] = {
#define TOW_X_CMD(name, value) [value] = #name,
    TOW_CMD_LIST(TOW_X_CMD)
#undef TOW_X_CMD
};

const tow_input_desc_t tow_inputs[TOW_IN_COUNT] = {
#define TOW_X_IN(name, id, csv, msg, sig, sender, unit, lo, hi, scale, lo_open, stale, req, dmin, \
                 dmax, cyc)                                                                      \
    {csv, unit, id, lo, hi, scale, stale, (lo_open) != 0, (req) != 0},
    TOW_INPUT_LIST(TOW_X_IN)
#undef TOW_X_IN
};

const char *tow_cmd_name(tow_cmd_t c)
{
    const char *n = cmd_names[0];
    if ((unsigned)c < (unsigned)TOW_CMD_COUNT) n = cmd_names[c];
    return n;
}

/* the configuration value an input's range scales with */
static float range_scale(const tow_config_t *c, tow_scale_t s)
{
    float k = 1.0f;
    switch (s) {
    case TOW_SCALE_TAS_MAX: k = c->tas_max_mps; break;
    case TOW_SCALE_DRUM: k = c->drum_length_m; break;
    case TOW_SCALE_WORKING_LOAD: k = c->wire_working_load_n; break;
    case TOW_SCALE_ONE:
    default: k = 1.0f; break;
    }
    return k;
}

static bool in_range(const tow_config_t *c, tow_input_t which, float v)
{
    const tow_input_desc_t *d = &tow_inputs[which];
    const float k = range_scale(c, d->scale), lo = d->lo * k, hi = d->hi * k;
    return (d->lo_open ? v > lo : v >= lo) && v <= hi;
}

/* wrap-safe age; a time stamp from the future counts as stale */
static bool fresh(const tow_adv_t *a, tow_input_t which, uint32_t now_ms)
{
    const tow_in_slot_t *s = &a->in[which];
    return s->seen && (uint32_t)(now_ms - s->t_ms) <= (uint32_t)a->cfg.stale_ms;
}

static bool recent(uint32_t t_ms, bool seen, uint32_t now_ms, uint32_t window_ms)
{
    return seen && (uint32_t)(now_ms - t_ms) <= window_ms;
}

tow_status_t tow_adv_init(tow_adv_t *a, const tow_config_t *cfg, tow_cfg_err_t *err)
{
    tow_status_t st = TOW_OK;
    tow_cfg_err_t e = TOW_CFG_NOT_FINITE;
    if (a == NULL || cfg == NULL) {
        st = TOW_ERR_ARG;
    } else {
        e = tow_config_validate(cfg);
        a->cfg = *cfg;
        a->cfg_ok = (e == TOW_CFG_OK);
        if (!a->cfg_ok) {
            a->cfg.stale_ms = 0.0f; /* nothing is ever fresh either */
            st = TOW_ERR_CONFIG;
        }
        for (int32_t i = 0; i < TOW_IN_COUNT; ++i) {
            a->in[i].value = NAN;
            a->in[i].t_ms = a->in[i].bad_t_ms = 0u;
            a->in[i].seen = a->in[i].bad_seen = false;
            a->rejected[i] = 0u;
        }
        a->last_cmd = TOW_CMD_INVALID;
        a->len_ref_m = NAN;
        a->len_ref_t_ms = a->len_jump_t_ms = 0u;
        a->len_jump_seen = false;
        a->rate_on_t_ms = 0u;
        a->vmin_due = false;
        a->mon.low = a->mon.parted = a->mon.back = a->mon.dev = false;
        a->mon.low_t_ms = a->mon.back_t_ms = a->mon.dev_t_ms = 0u;
        a->vmin_sigma_req = NAN;
    }
    if (err != NULL) *err = e;
    return st;
}

/* length counter: a change faster than any winch is a jump; the reference
 * point moves whenever the length really moves (by more than 5 cm) */
static void watch_length(tow_adv_t *a, float len_m, uint32_t t_ms)
{
    const tow_in_slot_t *s = &a->in[TOW_IN_CABLE];
    if (s->seen) {
        const float dt_s = (float)(uint32_t)(t_ms - s->t_ms) * 0.001f;
        if (fabsf(len_m - s->value) > TOW_LEN_RATE_MAX_MPS * dt_s + 1.0f) {
            a->len_jump_t_ms = t_ms;
            a->len_jump_seen = true;
        }
    }
    if (!(fabsf(len_m - a->len_ref_m) <= 0.05f)) { /* also when len_ref_m is NaN */
        a->len_ref_m = len_m;
        a->len_ref_t_ms = t_ms;
    }
}

/* ---- the tension monitor (SPEC 2 "Tension and uncertainty") ---- */

/* One tension sample: is it too low for a body on the wire (with more
 * than min_length_m out)? The low and back timers start at the sample
 * that begins the run, so a run is judged from its first sample. */
static void monitor_sample(tow_adv_t *a, float tension_n, uint32_t t_ms)
{
    const tow_config_t *cfg = &a->cfg;
    const bool out = fresh(a, TOW_IN_CABLE, t_ms) && a->in[TOW_IN_CABLE].value > cfg->min_length_m;
    const bool low = out && tension_n < cfg->tension_low_fraction * cfg->mass_kg * TOW_G_MPS2;
    if (low) {
        if (!a->mon.low) a->mon.low_t_ms = t_ms;
        a->mon.low = true;
        a->mon.back = false;
    } else {
        a->mon.low = false;
        if (a->mon.parted && !a->mon.back) {
            a->mon.back = true;
            a->mon.back_t_ms = t_ms;
        }
    }
}

/* flag 17 at now_ms from the samples' timers; without fresh tension (no
 * load cell, or it stopped) the monitor is off and forgets */
static uint32_t monitor_low(tow_adv_t *a, uint32_t now_ms)
{
    const uint32_t hold = (uint32_t)a->cfg.tension_low_ms;
    if (!fresh(a, TOW_IN_TENSION, now_ms)) {
        a->mon.low = a->mon.parted = a->mon.back = a->mon.dev = false;
    } else {
        if (a->mon.low && (uint32_t)(now_ms - a->mon.low_t_ms) >= hold) a->mon.parted = true;
        if (a->mon.parted && a->mon.back && (uint32_t)(now_ms - a->mon.back_t_ms) >= hold) {
            a->mon.parted = a->mon.back = false;
        }
    }
    return a->mon.parted ? (uint32_t)TOW_F_TENSION_LOW : 0u;
}

/* flag 18 and cd_implied once the model's tension is known (fresh tension
 * only: otherwise the monitor is off) */
static void monitor_model(tow_adv_t *a, const tow_chain_t *ch, uint32_t now_ms, tow_advisory_t *o)
{
    const tow_config_t *cfg = &a->cfg;
    if (fresh(a, TOW_IN_TENSION, now_ms)) {
        const tow_in_slot_t *t = &a->in[TOW_IN_TENSION];
        a->mon.modeled = true;
        const float w = ch->weight_n, d2 = (t->value - w) * (t->value + w);
        const bool dev = fabsf(t->value / ch->tension_n - 1.0f) > cfg->tension_tolerance;
        if (dev && !a->mon.dev) a->mon.dev_t_ms = t->t_ms;
        a->mon.dev = dev;
        if (dev && (uint32_t)(now_ms - a->mon.dev_t_ms) >= (uint32_t)cfg->tension_persist_ms) {
            o->flags |= TOW_F_TENSION_MODEL;
        }
        /* D = sqrt(T^2 - W^2) only where dD / D = T dT / D^2 is small enough */
        if (d2 > 0.0f && t->value * tow_config_accuracy_n(cfg) <= TOW_CD_IMPLIED_REL * d2) {
            o->cd_implied = cfg->cd * sqrtf(d2) / ch->drag_n;
        }
    }
}

tow_status_t tow_adv_set_input(tow_adv_t *a, tow_input_t which, float value, uint32_t t_ms)
{
    tow_status_t st = TOW_OK;
    if (a == NULL || (unsigned)which >= (unsigned)TOW_IN_COUNT) {
        st = TOW_ERR_ARG;
    } else if (!tow_finite(value) || !in_range(&a->cfg, which, value)) {
        st = tow_finite(value) ? TOW_ERR_RANGE : TOW_ERR_ARG;
        a->rejected[which]++;
        a->in[which].bad_t_ms = t_ms;
        a->in[which].bad_seen = true;
    } else {
        if (which == TOW_IN_CABLE) watch_length(a, value, t_ms);
        if (which == TOW_IN_TENSION) monitor_sample(a, value, t_ms);
        if (which == TOW_IN_PAYOUT_RATE && fabsf(value) >= TOW_LEN_FROZEN_RATE_MPS &&
            !(fresh(a, which, t_ms) && fabsf(a->in[which].value) >= TOW_LEN_FROZEN_RATE_MPS)) {
            a->rate_on_t_ms = t_ms; /* the winch starts moving now */
        }
        a->in[which].value = value;
        a->in[which].t_ms = t_ms;
        a->in[which].seen = true;
    }
    return st;
}

static void clear_out(tow_advisory_t *o, uint32_t now_ms)
{
    o->t_ms = now_ms;
    o->command = TOW_CMD_INVALID;
    o->flags = 0u;
    o->cable_m = o->tas_mps = o->rho_kgm3 = o->phi_deg = o->c_m = o->sigma = NAN;
    o->tension_n = NAN;
    o->s_min_m = o->s_max_m = o->margin = o->v_min_mps = NAN;
    o->p_b_s = o->p_a_s = o->p_l_s = NAN;
    o->exact_stable = false;
    o->s_min51_m = o->s_min_exact_m = o->s_min_lateral_m = o->s_max_lateral_m = NAN;
    o->s_max_drum_m = o->s_max_ground_m = o->s_max_light_m = NAN;
    o->s_max_envelope_m = o->s_min_envelope_m = NAN;
    o->cd_implied = o->s_min_nominal_m = NAN;
}

/* larger / smaller of a limit and a candidate that may be NaN ("none") */
static float max_lim(float lim, float cand)
{
    return (cand > lim) ? cand : lim;
}
static float min_lim(float lim, float cand)
{
    return (cand < lim) ? cand : lim;
}

/* The wire's shape at airspeed v for the present length and density, and
 * its rates with v. The body coefficients do not depend on V (SPEC 2: they
 * scale with sqrt(rho) only), so only the shape moves. With D and R both
 * proportional to V^2 and W fixed: tan phi = D / W gives
 * dphi/dV = 2 sin phi cos phi / V, and sigma = s R / sqrt(W^2 + D^2) gives
 * d(ln sigma)/dV = 2 cos^2 phi / V. */
typedef struct {
    float phi_rad, sigma;
    float dphi, dlns; /* per m/s */
} shape_t;

static void shape_at_tas(const tow_adv_t *a, const tow_chain_t *ch, float v, shape_t *sh)
{
    const tow_config_t *cfg = &a->cfg;
    const float qbar = 0.5f * ch->rho_kgm3 * v * v;
    const float r = cfg->wire_cd_normal * cfg->wire_diameter_m * qbar;
    const float d = cfg->cd * qbar * cfg->ref_area_m2, w = ch->weight_n;
    const float t2 = w * w + d * d, k = 2.0f / (t2 * v);
    sh->phi_rad = tow_atan(d / w);
    sh->sigma = ch->cable_m * r / sqrtf(t2);
    sh->dphi = k * d * w;
    sh->dlns = k * w * w;
}

/* (51) margin function at airspeed v, mu m_w - need RHS(51), and its slope
 * dg/dV from the table's slopes along the shape's path: -INF and NaN
 * off the table. */
static float g51_at_tas(const tow_adv_t *a, const tow_chain_t *ch, float v, float *dg)
{
    shape_t sh;
    float B, t, gr[4], g = -INFINITY;
    *dg = NAN;
    shape_at_tas(a, ch, v, &sh);
    if (v > 0.0f && tow_table_lookup_bt(sh.phi_rad, sh.sigma, &B, &t, gr) == TOW_OK) {
        /* RHS = B F(t), F = 1 + w t / (2 - t), F' = 2 w / (2 - t)^2 */
        const float need = 1.0f + a->cfg.margin;
        const float w = tow_w51(&ch->body), u = 2.0f - t;
        const float rhs = tow_rhs51_bt(B, t, &ch->body);
        const float dlnb = gr[0] * sh.dphi + gr[1] * sh.dlns;
        const float dt = gr[2] * sh.dphi + gr[3] * sh.dlns;
        g = ch->body.mu_mw - need * rhs;
        *dg = -need * (rhs * dlnb + B * (2.0f * w / (u * u)) * dt);
    }
    return g;
}

/* The present length stable at airspeed v: (51) with margin and the
 * sextic. *g51 (may be NULL) gets the (51) margin function there, as
 * g51_at_tas gives it (NaN off the table). */
static bool stable_at_tas(const tow_adv_t *a, const tow_chain_t *ch, float v, float *g51)
{
    tow_wire_t w;
    shape_t sh;
    float g = NAN;
    bool ok = false;
    shape_at_tas(a, ch, v, &sh);
    if (v > 0.0f && tow_table_lookup(sh.phi_rad, sh.sigma, &w) == TOW_OK) {
        g = ch->body.mu_mw - (1.0f + a->cfg.margin) * tow_rhs51(&w, &ch->body);
        ok = (g >= 0.0f) && tow_long_stable(&w, &ch->body);
    }
    if (g51 != NULL) *g51 = g;
    return ok;
}

/* bisect "stable at airspeed" on [lo, hi] (unstable at lo, stable at hi) */
static float bisect_tas(const tow_adv_t *a, const tow_chain_t *ch, float lo, float hi)
{
    int32_t k;
    for (k = 0; k < VMIN_STEPS; ++k) {
        const float mid = 0.5f * (lo + hi);
        if (stable_at_tas(a, ch, mid, NULL)) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return hi;
}

/* V_min, the lowest airspeed at which the present length is stable ((51)
 * with margin and the exact sextic), density held.
 * 1. v0: the airspeed at which s/c reaches the present phi's longitudinal
 *    requirement (closed form). The true answer differs only because the
 *    requirement in sigma moves with phi (about 1 % from 5 to 11 deg).
 * 2. The (51) margin g is smooth in V and its slope comes with the lookup:
 *    a Newton step from v0, and the answer is claimed at x = the step's
 *    root (1 + VMIN_GUARD).
 * 3. The full check at x (both tests) also gives g(x): the claim stands
 *    if both hold and x lies within VMIN_ABOVE of g's root by the slope
 *    (the slope from the last Newton point is good to a few per cent over
 *    the step, ample for a distance of 0.1 %). Otherwise one more Newton
 *    step from x, up to VMIN_NEWTON in all.
 * 4. Failing that (the exact limit binds: (51) holds at x and the sextic
 *    not; no convergence; the estimate left the table), bisect both tests on [v0 / span, v0 span].
 * NaN when no airspeed in that bracket makes the length stable. */
TOW_NOINLINE static float v_min(const tow_adv_t *a, const tow_chain_t *ch, float sigma_req)
{
    float v = NAN;
    const float v0 = tow_chain_tas_for_sigma(&a->cfg, ch->cable_m, ch->rho_kgm3, sigma_req);
    if (tow_finite(v0) && v0 > 0.0f) {
        float x = v0;
        int32_t k;
        for (k = 0; k < VMIN_NEWTON && !(v > 0.0f); ++k) {
            float dg = NAN, gx = NAN;
            const float g = g51_at_tas(a, ch, x, &dg);
            const float dx = g / dg; /* NaN or Inf when off the table or flat */
            if (!(dg > 0.0f) || !tow_finite(dx)) break;
            x = (x - dx) * (1.0f + VMIN_GUARD);
            if (!(x <= a->cfg.tas_max_mps && x >= a->cfg.tas_min_mps)) break;
            if (stable_at_tas(a, ch, x, &gx)) {
                if (gx <= VMIN_ABOVE * x * dg) v = x;
            } else if (gx >= 0.0f) {
                break; /* (51) holds, the sextic does not: the exact limit binds */
            }
        }
        if (!(v > 0.0f)) {
            float lo = v0 / VMIN_SPAN, hi = v0 * VMIN_SPAN;
            if (hi > a->cfg.tas_max_mps) hi = a->cfg.tas_max_mps;
            if (lo < a->cfg.tas_min_mps) lo = a->cfg.tas_min_mps;
            if (lo > 0.0f && lo < hi && stable_at_tas(a, ch, hi, NULL)) {
                v = stable_at_tas(a, ch, lo, NULL) ? lo : bisect_tas(a, ch, lo, hi);
            }
        }
    }
    return v;
}

/* command from the zone and the previous command; HOLD only inside the band
 * and only where the exact tests pass at the present length itself (a band
 * of instability too thin for the scan: pay out past it, or no safe range
 * when the band reaches s_max) */
static tow_cmd_t command(tow_cmd_t prev, float s, float s_min, float s_max, float hyst,
                         bool exact_ok)
{
    tow_cmd_t c = TOW_CMD_HOLD;
    if (!(s_min <= s_max)) {
        c = TOW_CMD_NO_SAFE_RANGE;
    } else if (s < s_min || (prev == TOW_CMD_PAY_OUT && s < s_min + hyst && s <= s_max)) {
        c = TOW_CMD_PAY_OUT; /* below s_min, or still within hysteresis_m past it */
    } else if (s > s_max || (prev == TOW_CMD_REEL_IN && s > s_max - hyst)) {
        c = TOW_CMD_REEL_IN;
    } else {
        c = TOW_CMD_HOLD;
    }
    if (c == TOW_CMD_HOLD && !exact_ok) {
        c = (s + hyst < s_max) ? TOW_CMD_PAY_OUT : TOW_CMD_NO_SAFE_RANGE;
    }
    return c;
}

static uint32_t input_flags(const tow_adv_t *a, uint32_t now_ms)
{
    uint32_t f = 0u;
    const uint32_t stale = (uint32_t)a->cfg.stale_ms;
    int32_t i;
    for (i = 0; i < TOW_IN_COUNT; ++i) {
        if (!fresh(a, (tow_input_t)i, now_ms)) f |= tow_inputs[i].stale_flag;
        if (recent(a->in[i].bad_t_ms, a->in[i].bad_seen, now_ms, stale)) f |= TOW_F_IMPLAUSIBLE;
    }
    if (recent(a->len_jump_t_ms, a->len_jump_seen, now_ms, stale)) f |= TOW_F_LENGTH_JUMP;
    if (fresh(a, TOW_IN_PAYOUT_RATE, now_ms) && fresh(a, TOW_IN_CABLE, now_ms) &&
        fabsf(a->in[TOW_IN_PAYOUT_RATE].value) >= TOW_LEN_FROZEN_RATE_MPS &&
        (uint32_t)(now_ms - a->len_ref_t_ms) >= TOW_LEN_FROZEN_MS &&
        (uint32_t)(now_ms - a->rate_on_t_ms) >= TOW_LEN_FROZEN_MS) {
        f |= TOW_F_LENGTH_FROZEN;
    }
    return f;
}

/* The present length's own checks: (51) margin, the exact tests, the
 * periods. Kept out of evaluate's frame, which the scan sits on. */
TOW_NOINLINE static void present_checks(const tow_adv_t *a, const tow_chain_t *ch,
                                        tow_advisory_t *o)
{
    const tow_config_t *cfg = &a->cfg;
    tow_wire_t w;
    tow_periods_t per;
    const tow_status_t lk = tow_table_lookup(ch->phi_rad, ch->sigma, &w);
    if (lk == TOW_OK) {
        const float rhs = tow_rhs51(&w, &ch->body);
        const bool ok51 = ch->body.mu_mw >= (1.0f + cfg->margin) * rhs;
        o->margin = ch->body.mu_mw / rhs - 1.0f;
        w.beta = tow_beta_of_sigma(ch->tan_phi, ch->sigma);
        o->exact_stable = tow_long_stable(&w, &ch->body) && tow_lat_stable(w.beta, &ch->body);
        if (!o->exact_stable) o->flags |= TOW_F_EXACT_UNSTABLE;
        if (ok51 != o->exact_stable) o->flags |= TOW_F_DISAGREE;
        tow_periods(&w, ch->cos_phi, ch->c_m, &per);
        o->p_a_s = per.p_a_s;
        o->p_b_s = per.p_b_s;
        o->p_l_s = per.p_l_s;
    } else {
        /* outside the tables the exact state is unknown, not unstable:
         * exact_stable stays false (never HOLD), the envelope flag says why */
        o->flags |= TOW_F_OUT_OF_ENVELOPE;
    }
}

/* limits and present-length checks once the chain is known; false (flag
 * 5, the command stays INVALID) when a limit cannot be computed */
static bool evaluate(tow_adv_t *a, const tow_chain_t *ch, tow_advisory_t *o)
{
    const tow_config_t *cfg = &a->cfg;
    const float c = ch->c_m;
    tow_long_limits_t L;
    float beta_lo, beta_hi, s_min, s_max, sigma_req;
    const tow_status_t st_long = tow_long_limits(ch->phi_rad, &ch->body, cfg->margin, &L);
    const tow_status_t st_lat = tow_lateral_band(&ch->body, &beta_lo, &beta_hi);

    /* the caller checked phi against the envelope (the same expression as
     * the table's) and the chain the body: neither can fail here. Were one
     * to, its limits would be NaN, which the min / max below read as "no
     * limit": so a failure is INVALID, never an advisory without it. */
    TOW_ASSERT(st_long == TOW_OK && st_lat == TOW_OK);
    if (st_long != TOW_OK || st_lat != TOW_OK) {
        o->flags |= TOW_F_OUT_OF_ENVELOPE;
        return false;
    }
    o->s_min51_m = L.sigma51 * c;
    o->s_min_exact_m = L.sigma_exact * c;
    if (tow_finite(beta_hi)) {
        o->s_min_lateral_m = tow_sigma_of_beta(ch->sin_phi, ch->cos_phi, beta_hi) * c;
    } else if (tow_finite(beta_lo)) {
        o->s_max_lateral_m = tow_sigma_of_beta(ch->sin_phi, ch->cos_phi, beta_lo) * c;
    }
    o->s_min_envelope_m = TOW_TBL_SIGMA_LO * c;
    o->s_max_envelope_m = TOW_TBL_SIGMA_HI * c;
    o->s_max_drum_m = cfg->drum_length_m;
    if (cfg->wire_mass_per_m_kg > 0.0f) {
        /* wire weight s mu g <= fraction W = fraction m g */
        o->s_max_light_m = cfg->light_wire_fraction * cfg->mass_kg / cfg->wire_mass_per_m_kg;
    }
    if ((o->flags & TOW_F_NO_RADIO) == 0u) {
        const float beta_max = (a->in[TOW_IN_RADIO_HEIGHT].value - cfg->ground_clearance_m) / c;
        o->s_max_ground_m =
            (beta_max > 0.0f) ? tow_sigma_of_beta(ch->sin_phi, ch->cos_phi, beta_max) * c : 0.0f;
    }

    s_min = max_lim(max_lim(o->s_min_envelope_m, cfg->min_length_m), o->s_min51_m);
    if (o->s_min_exact_m > s_min) o->flags |= TOW_F_MIN_BY_EXACT;
    s_min = max_lim(s_min, o->s_min_exact_m);
    if (o->s_min_lateral_m > s_min) o->flags |= TOW_F_MIN_BY_LATERAL;
    s_min = max_lim(s_min, o->s_min_lateral_m);
    s_max = min_lim(min_lim(o->s_max_envelope_m, o->s_max_drum_m), o->s_max_light_m);
    s_max = min_lim(min_lim(s_max, o->s_max_ground_m), o->s_max_lateral_m);
    o->s_min_m = s_min;
    o->s_min_nominal_m = s_min;
    o->s_max_m = s_max;
    if (o->s_max_light_m < ch->cable_m) o->flags |= TOW_F_LIGHT_WIRE;

    present_checks(a, ch, o);

    /* V_min concerns stability only: (51) and the exact limit (or the table's
     * floor); tow_adv_complete computes it */
    sigma_req = max_lim(max_lim(TOW_TBL_SIGMA_LO, L.sigma51), L.sigma_exact);
    a->vmin_sigma_req = sigma_req;
    a->vmin_due = true;
    return true;
}

tow_status_t tow_adv_complete(tow_adv_t *a, tow_advisory_t *out)
{
    tow_status_t st = TOW_OK;
    if (a == NULL || out == NULL) {
        st = TOW_ERR_ARG;
    } else if (a->vmin_due) {
        a->vmin_due = false;
        out->v_min_mps = v_min(a, &a->ch, a->vmin_sigma_req);
        if (!tow_finite(out->v_min_mps)) out->flags |= TOW_F_VMIN_NONE;
    } else {
        /* nothing owed */
    }
    return st;
}

tow_status_t tow_adv_update(tow_adv_t *a, uint32_t now_ms, tow_advisory_t *out)
{
    tow_status_t st = tow_adv_update_partial(a, now_ms, out);
    if (st == TOW_OK) st = tow_adv_complete(a, out);
    return st;
}

tow_status_t tow_adv_update_partial(tow_adv_t *a, uint32_t now_ms, tow_advisory_t *out)
{
    tow_status_t st = TOW_OK;
    if (a == NULL || out == NULL) {
        st = TOW_ERR_ARG;
    } else {
        a->vmin_due = false;
        const tow_config_t *cfg = &a->cfg;
        const uint32_t blocking = TOW_F_STALE_TAS | TOW_F_STALE_CABLE | TOW_F_LENGTH_JUMP |
                                  TOW_F_LENGTH_FROZEN | TOW_F_TENSION_LOW;
        float rho = NAN;
        tow_chain_t *ch = &a->ch;
        tow_cmd_t cmd = TOW_CMD_INVALID;
        clear_out(out, now_ms);
        out->flags = input_flags(a, now_ms) | monitor_low(a, now_ms);
        a->mon.modeled = false; /* set where the model's tension is compared */
        if (fresh(a, TOW_IN_TAS, now_ms)) out->tas_mps = a->in[TOW_IN_TAS].value;
        if (fresh(a, TOW_IN_CABLE, now_ms)) out->cable_m = a->in[TOW_IN_CABLE].value;
        if ((out->flags & TOW_F_STALE_AIR) == 0u) {
            rho = a->in[TOW_IN_P_STATIC].value * 100.0f / (TOW_R_AIR * a->in[TOW_IN_SAT].value);
        } else if (cfg->allow_isa) {
            rho = TOW_RHO_ISA;
            out->flags |= TOW_F_ISA_RHO;
        }
        out->rho_kgm3 = rho;
        const bool usable = a->cfg_ok && (out->flags & blocking) == 0u && tow_finite(rho);
        if (usable && tow_chain_eval(cfg, out->cable_m, out->tas_mps, rho, ch) != TOW_OK) {
            out->flags |= TOW_F_OUT_OF_ENVELOPE; /* the inputs together are outside the model */
        } else if (usable) {
            out->phi_deg = ch->phi_rad * (180.0f / TOW_PI_F);
            out->c_m = ch->c_m;
            out->sigma = ch->sigma;
            out->tension_n = ch->tension_n;
            monitor_model(a, ch, now_ms, out);
            if (ch->tension_n > cfg->wire_working_load_n ||
                ((out->flags & TOW_F_STALE_TENSION) == 0u &&
                 a->in[TOW_IN_TENSION].value > cfg->wire_working_load_n)) {
                out->flags |= TOW_F_TENSION_OVER;
            }
            if (out->phi_deg > TOW_TBL_PHI_MAX_DEG) {
                out->flags |= TOW_F_OUT_OF_ENVELOPE; /* phi beyond the table: INVALID */
            } else if (evaluate(a, ch, out)) {
                cmd = command(a->last_cmd, out->cable_m, out->s_min_m, out->s_max_m,
                              cfg->hysteresis_m, out->exact_stable);
            }
        }
        if (!a->mon.modeled) a->mon.dev = false; /* a run of disagreement must be seen unbroken */
        out->command = cmd;
        a->last_cmd = cmd;
    }
    return st;
}
