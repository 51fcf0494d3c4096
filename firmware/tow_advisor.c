/* tow_advisor.c - from timed inputs to the payout advisory. */
#include "tow_advisor.h"

#include "tow_bit.h"
#include "tow_math.h"
#include "tow_vmin.h"


const tow_input_desc_t tow_inputs[TOW_IN_COUNT] = {
#define TOW_X_IN(name, id, csv, msg, sig, sender, unit, lo, hi, scale, lo_open, stale, req, dmin, \
                 dmax, cyc)                                                                      \
    {csv, unit, id, lo, hi, scale, stale, (lo_open) != 0, (req) != 0},
    TOW_INPUT_LIST(TOW_X_IN)
#undef TOW_X_IN
};
/* no input the advisory skips (TOW_IN_ADVISORY_COUNT on) is required or
 * has a stale flag: one compile-time check per input */
#define TOW_X_IN(name, id, csv, msg, sig, sender, unit, lo, hi, scale, lo_open, stale, req, dmin, \
                 dmax, cyc)                                                                      \
    typedef char tow_unread_ok_##name[(((int32_t)TOW_IN_##name < TOW_IN_ADVISORY_COUNT) ||         \
                                       ((req) == 0 && (stale) == 0u)) ? 1 : -1];
TOW_INPUT_LIST(TOW_X_IN)
#undef TOW_X_IN

const char *tow_cmd_name(tow_cmd_t c)
{
    static const char *const cmd_names[TOW_CMD_COUNT] = {
#define TOW_X_CMD(name, value) [value] = #name,
        TOW_CMD_LIST(TOW_X_CMD)
#undef TOW_X_CMD
    };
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
    return s->seen && !s->failed && (uint32_t)(now_ms - s->t_ms) <= (uint32_t)a->cfg.stale_ms;
}

static bool recent(uint32_t t_ms, bool seen, uint32_t now_ms, uint32_t window_ms)
{
    return seen && (uint32_t)(now_ms - t_ms) <= window_ms;
}

/* what follows from a configuration just copied into a->cfg (a->cfg_ok
 * set): the box on or off, the V_min requirement to recompute, the
 * built-in test's reference CRC and a fresh pass. Shared by init and
 * reconfigure, which keep everything else apart. */
static void take_config(tow_adv_t *a)
{
    a->box_on = a->cfg_ok && tow_config_has_tolerance(&a->cfg);
    a->vmin_sigma_req = NAN;
    a->bit.cfg_crc = tow_bit_config_crc(&a->cfg);
    a->bit.pos = 0u;
    a->bit.crc = 0u;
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
            a->in[i].seen = a->in[i].bad_seen = a->in[i].failed = false;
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
        a->foreign_t_ms = 0u;
        a->foreign_seen = false;
        take_config(a);
        a->bit.passes = 0u;
        a->bit.failed = false; /* the table is checked once a program, by tow_app_init */
    }
    if (err != NULL) *err = e;
    return st;
}

tow_status_t tow_adv_reconfigure(tow_adv_t *a, const tow_config_t *cfg, tow_cfg_err_t *err)
{
    tow_status_t st = TOW_ERR_ARG;
    tow_cfg_err_t e = TOW_CFG_NOT_FINITE;
    if ((a != NULL) && (cfg != NULL)) {
        e = tow_config_validate(cfg);
        st = TOW_ERR_CONFIG;
        if (e == TOW_CFG_OK) {
            st = TOW_OK;
            a->cfg = *cfg;
            a->cfg_ok = true;
            take_config(a);
        }
    }
    if (err != NULL) {
        *err = e;
    }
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

/* ---- the tension monitor (the paper, docs/design.md "Tension and uncertainty") ---- */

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
    if (!a->in[TOW_IN_TENSION].seen) {
        /* no load cell has spoken: nothing to forget */
    } else if (!fresh(a, TOW_IN_TENSION, now_ms)) {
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

/* a reading of `which` refused at t_ms: counted, flag 4 for stale_ms, and
 * the input fails until its next good reading (docs/interface.md) */
static void refuse(tow_adv_t *a, tow_input_t which, uint32_t t_ms)
{
    a->rejected[which]++;
    a->in[which].bad_t_ms = t_ms;
    a->in[which].bad_seen = true;
    a->in[which].failed = true;
}

bool tow_input_plausible(const tow_config_t *cfg, tow_input_t which, float value)
{
    return (cfg != NULL) && ((unsigned)which < (unsigned)TOW_IN_COUNT) && tow_finite(value) &&
           in_range(cfg, which, value);
}

tow_status_t tow_adv_set_input(tow_adv_t *a, tow_input_t which, float value, uint32_t t_ms)
{
    tow_status_t st = TOW_OK;
    if (a == NULL || (unsigned)which >= (unsigned)TOW_IN_COUNT) {
        st = TOW_ERR_ARG;
    } else if (!tow_finite(value) || !in_range(&a->cfg, which, value)) {
        st = tow_finite(value) ? TOW_ERR_RANGE : TOW_ERR_ARG;
        refuse(a, which, t_ms);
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
        a->in[which].failed = false;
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
    o->zeta_bowing = o->zeta_bowing_lo = o->f_bowing_hz = NAN; /* the watch's (tow_app.c) */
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
    for (i = 0; i < TOW_IN_ADVISORY_COUNT; ++i) {
        if (!fresh(a, (tow_input_t)i, now_ms)) f |= tow_inputs[i].stale_flag;
        if (recent(a->in[i].bad_t_ms, a->in[i].bad_seen, now_ms, stale)) f |= TOW_F_IMPLAUSIBLE;
    }
    if (recent(a->len_jump_t_ms, a->len_jump_seen, now_ms, stale)) f |= TOW_F_LENGTH_JUMP;
    if (recent(a->foreign_t_ms, a->foreign_seen, now_ms, stale)) f |= TOW_F_FOREIGN_SOURCE;
    if (fresh(a, TOW_IN_PAYOUT_RATE, now_ms) && fresh(a, TOW_IN_CABLE, now_ms) &&
        fabsf(a->in[TOW_IN_PAYOUT_RATE].value) >= TOW_LEN_FROZEN_RATE_MPS &&
        (uint32_t)(now_ms - a->len_ref_t_ms) >= TOW_LEN_FROZEN_MS &&
        (uint32_t)(now_ms - a->rate_on_t_ms) >= TOW_LEN_FROZEN_MS) {
        f |= TOW_F_LENGTH_FROZEN;
    }
    return f;
}

/* the present length stable for the box: at each shape's own phi and
 * sigma, the sextic for both z_w ends over mu m_w's interval and the
 * quartic at its eight corners (tow_box.h; a shape off the table: not
 * known stable) */
static bool box_present_stable(const tow_adv_t *a, const tow_wire_t *w_nom)
{
    const tow_box_t *box = &a->box;
    bool ok = true;
    int32_t k;
    for (k = 0; ok && k < box->n_test; ++k) {
        const tow_chain_t *c = &box->ch[k];
        tow_wire_t w = *w_nom; /* shape k_nom's chain is the nominal one */
        if (k != box->k_nom) {
            ok = tow_table_lookup(c->phi_rad, c->sigma, &w) == TOW_OK;
            w.beta = tow_beta_of_sigma(c->tan_phi, c->sigma);
        }
        ok = ok && tow_box_long_stable(box, k, &w) && tow_box_lat_stable(box, k, w.beta);
    }
    return ok;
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
        if (a->box_on) o->exact_stable = o->exact_stable && box_present_stable(a, &w);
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

/* one shape's limits in metres from its scans and lateral band, into the
 * per-limit fields of x */
static void shape_lims(const tow_adv_t *a, const tow_chain_t *ch, const tow_long_limits_t *L,
                       float beta_lo, float beta_hi, uint32_t flags, tow_advisory_t *x)
{
    const tow_config_t *cfg = &a->cfg;
    const float c = ch->c_m;
    x->s_min51_m = L->sigma51 * c;
    x->s_min_exact_m = L->sigma_exact * c;
    x->s_min_lateral_m = x->s_max_lateral_m = x->s_max_ground_m = NAN;
    if (tow_finite(beta_hi)) {
        x->s_min_lateral_m = tow_sigma_of_beta(ch->sin_phi, ch->cos_phi, beta_hi) * c;
    } else if (tow_finite(beta_lo)) {
        x->s_max_lateral_m = tow_sigma_of_beta(ch->sin_phi, ch->cos_phi, beta_lo) * c;
    } else {
        /* none of the above */
    }
    x->s_min_envelope_m = TOW_TBL_SIGMA_LO * c;
    x->s_max_envelope_m = TOW_TBL_SIGMA_HI * c;
    if ((flags & TOW_F_NO_RADIO) == 0u) {
        const float beta_max = (a->in[TOW_IN_RADIO_HEIGHT].value - cfg->ground_clearance_m) / c;
        x->s_max_ground_m =
            (beta_max > 0.0f) ? tow_sigma_of_beta(ch->sin_phi, ch->cos_phi, beta_max) * c : 0.0f;
    }
}

/* what V_min needs in sigma at the present phi: stability only, (51), the
 * exact and the lateral lower limits (or the table's floor); lat_m: the
 * lateral lower limit in metres (NaN: none), c_m the shape's c */
static float vmin_sigma_req(const tow_long_limits_t *L, float lat_m, float c_m)
{
    return max_lim(max_lim(max_lim(TOW_TBL_SIGMA_LO, L->sigma51), L->sigma_exact), lat_m / c_m);
}

/* the shortest safe payout of the limits in o; sets flags 11, 12 when given flags */
static float lower_limit(const tow_advisory_t *o, const tow_config_t *cfg, uint32_t *flags)
{
    float s = max_lim(max_lim(o->s_min_envelope_m, cfg->min_length_m), o->s_min51_m);
    if (flags != NULL && o->s_min_exact_m > s) *flags |= TOW_F_MIN_BY_EXACT;
    s = max_lim(s, o->s_min_exact_m);
    if (flags != NULL && o->s_min_lateral_m > s) *flags |= TOW_F_MIN_BY_LATERAL;
    return max_lim(s, o->s_min_lateral_m);
}

/* The limits over the tolerance box: each one the worst of the nominal
 * body's and of every shape's (tow_box.h); false when a shape cannot be
 * evaluated (the inputs outside the model for one end of C_D). Scratch in
 * a (the stack budget). */
static bool box_limits(tow_adv_t *a, const tow_chain_t *ch, tow_advisory_t *o)
{
    const tow_config_t *cfg = &a->cfg;
    tow_box_t *box = &a->box;
    tow_advisory_t *x = &a->box_o;
    int32_t k;
    bool ok = tow_box_make(cfg, ch, box) == TOW_OK;
    for (k = 0; ok && k < box->n; ++k) {
        float *lat = a->box_lat[k];
        ok = tow_box_long_limits(box, k, cfg->margin, &a->box_L) == TOW_OK &&
             tow_box_lateral_band(box, k, &lat[0], &lat[1]) == TOW_OK;
        if (ok) {
            shape_lims(a, &box->ch[k], &a->box_L, lat[0], lat[1], o->flags, x);
            o->s_min51_m = tow_box_worst_lo(o->s_min51_m, x->s_min51_m);
            o->s_min_exact_m = tow_box_worst_lo(o->s_min_exact_m, x->s_min_exact_m);
            o->s_min_lateral_m = tow_box_worst_lo(o->s_min_lateral_m, x->s_min_lateral_m);
            o->s_min_envelope_m = tow_box_worst_lo(o->s_min_envelope_m, x->s_min_envelope_m);
            o->s_max_lateral_m = tow_box_worst_hi(o->s_max_lateral_m, x->s_max_lateral_m);
            o->s_max_envelope_m = tow_box_worst_hi(o->s_max_envelope_m, x->s_max_envelope_m);
            o->s_max_ground_m = tow_box_worst_hi(o->s_max_ground_m, x->s_max_ground_m);
            a->box_sigma_req[k] = vmin_sigma_req(&a->box_L, x->s_min_lateral_m, box->ch[k].c_m);
        }
    }
    return ok;
}

/* limits and present-length checks once the chain is known; false (flag
 * 5, the command stays INVALID) when a limit cannot be computed */
static bool evaluate(tow_adv_t *a, const tow_chain_t *ch, tow_advisory_t *o)
{
    const tow_config_t *cfg = &a->cfg;
    tow_long_limits_t *L = &a->nom_L; /* scratch in a: the stack budget */
    float s_min, s_max, s_nom;
    const tow_status_t st_long = tow_long_limits(ch->phi_rad, &ch->body, cfg->margin, L);
    const tow_status_t st_lat = tow_lateral_band(&ch->body, &a->beta_lo, &a->beta_hi);

    /* the caller checked phi against the envelope (the same expression as
     * the table's) and the chain the body: neither can fail here. Were one
     * to, its limits would be NaN, which the min / max below read as "no
     * limit": so a failure is INVALID, never an advisory without it. */
    TOW_ASSERT(st_long == TOW_OK && st_lat == TOW_OK);
    if (st_long != TOW_OK || st_lat != TOW_OK) {
        o->flags |= TOW_F_OUT_OF_ENVELOPE;
        return false;
    }
    shape_lims(a, ch, L, a->beta_lo, a->beta_hi, o->flags, o);
    o->s_max_drum_m = cfg->drum_length_m;
    if (cfg->wire_mass_per_m_kg > 0.0f) {
        /* wire weight s mu g <= fraction W = fraction m g */
        o->s_max_light_m = cfg->light_wire_fraction * cfg->mass_kg / cfg->wire_mass_per_m_kg;
    }
    a->vmin_sigma_req = vmin_sigma_req(L, o->s_min_lateral_m, ch->c_m); /* tow_adv_complete: V_min */
    if (a->box_on) {
        s_nom = lower_limit(o, cfg, NULL);
        if (!box_limits(a, ch, o)) {
            o->flags |= TOW_F_OUT_OF_ENVELOPE;
            return false;
        }
        s_min = lower_limit(o, cfg, &o->flags);
        if (s_min > s_nom) o->flags |= TOW_F_MIN_BY_TOLERANCE;
    } else {
        s_min = s_nom = lower_limit(o, cfg, &o->flags);
    }
    s_max = min_lim(min_lim(o->s_max_envelope_m, o->s_max_drum_m), o->s_max_light_m);
    s_max = min_lim(min_lim(s_max, o->s_max_ground_m), o->s_max_lateral_m);
    o->s_min_m = s_min;
    o->s_min_nominal_m = s_nom;
    o->s_max_m = s_max;
    if (o->s_max_light_m < ch->cable_m) o->flags |= TOW_F_LIGHT_WIRE;

    present_checks(a, ch, o);
    a->vmin_due = true;
    return true;
}

static float nominal_vmin(const tow_adv_t *a)
{
    tow_vmin_member_t m;
    m.cfg = &a->cfg;
    m.ch = &a->ch;
    m.body51[0] = m.body51[1] = &a->ch.body;
    m.n51 = 1;
    m.mu51 = a->ch.body.mu_mw;
    m.box = NULL;
    m.k = 0;
    m.lat_lo = a->beta_lo;
    m.lat_hi = a->beta_hi;
    return tow_vmin(&m, a->vmin_sigma_req);
}

/* V_min over the box: the highest of the nominal body's and every shape's
 * (each with the worse of the shape's two bodies, tow_box.h); none (NaN)
 * when any has none */
TOW_NOINLINE static float box_vmin(tow_adv_t *a)
{
    tow_box_t *box = &a->box;
    float v = nominal_vmin(a);
    int32_t k;
    for (k = 0; k < box->n && v == v; ++k) {
        tow_vmin_member_t m;
        float vk;
        box->cfg.cd = box->cd[k]; /* the shape's C_D for its airspeed path */
        m.cfg = &box->cfg;
        m.ch = &box->ch[k];
        m.body51[0] = &box->worst[k][0]; /* w_lo */
        m.body51[1] = &box->worst[k][1]; /* w_hi */
        m.n51 = 2;
        m.mu51 = box->lo[k].mu_mw;
        m.box = box;
        m.k = k;
        m.lat_lo = a->box_lat[k][0];
        m.lat_hi = a->box_lat[k][1];
        vk = tow_vmin(&m, a->box_sigma_req[k]);
        v = (vk == vk && vk > v) ? vk : ((vk == vk) ? v : NAN);
    }
    return v;
}

tow_status_t tow_adv_complete(tow_adv_t *a, tow_advisory_t *out)
{
    tow_status_t st = TOW_OK;
    if (a == NULL || out == NULL) {
        st = TOW_ERR_ARG;
    } else if (a->vmin_due) {
        a->vmin_due = false;
        out->v_min_mps = a->box_on ? box_vmin(a) : nominal_vmin(a);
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

tow_status_t tow_adv_fail_input(tow_adv_t *a, tow_input_t which, uint32_t t_ms)
{
    tow_status_t st = TOW_OK;
    if (a == NULL || (unsigned)which >= (unsigned)TOW_IN_COUNT) {
        st = TOW_ERR_ARG;
    } else {
        refuse(a, which, t_ms);
    }
    return st;
}

tow_status_t tow_adv_foreign(tow_adv_t *a, tow_input_t which, bool fail, uint32_t t_ms)
{
    tow_status_t st = TOW_OK;
    if (a == NULL || (unsigned)which >= (unsigned)TOW_IN_COUNT) {
        st = TOW_ERR_ARG;
    } else {
        a->foreign_t_ms = t_ms;
        a->foreign_seen = true;
        if (fail) a->in[which].failed = true;
    }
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
                                  TOW_F_LENGTH_FROZEN | TOW_F_TENSION_LOW | TOW_F_BIT_FAILED;
        float rho = NAN;
        tow_chain_t *ch = &a->ch;
        tow_cmd_t cmd = TOW_CMD_INVALID;
        clear_out(out, now_ms);
        out->flags = input_flags(a, now_ms) | monitor_low(a, now_ms) | (a->bit.failed ? TOW_F_BIT_FAILED : 0u);
        a->mon.modeled = false; /* set where the model's tension is compared */
        if (fresh(a, TOW_IN_TAS, now_ms)) out->tas_mps = a->in[TOW_IN_TAS].value;
        if (fresh(a, TOW_IN_CABLE, now_ms)) out->cable_m = a->in[TOW_IN_CABLE].value;
        if ((out->flags & TOW_F_STALE_AIR) == 0u) {
            rho = a->in[TOW_IN_P_STATIC].value * 100.0f / (TOW_R_AIR * a->in[TOW_IN_SAT].value);
        } else if (cfg->allow_isa) {
            rho = TOW_RHO_ISA;
            out->flags |= TOW_F_ISA_RHO;
        } else {
            /* none of the above */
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
            } else {
                /* none of the above */
            }
        } else {
            /* none of the above */
        }
        if (!a->mon.modeled) a->mon.dev = false; /* a run of disagreement must be seen unbroken */
        out->command = cmd;
        a->last_cmd = cmd;
    }
    return st;
}
