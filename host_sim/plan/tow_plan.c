/* tow_plan.c - towplan's points: the float core and the exact path (see
 * tow_plan.h). */
#include "tow_plan.h"

#include <math.h>
#include <string.h>
#include <time.h>

#include "tow_isa.h"
#include "tow_scn.h"

const char *const tow_bind_names[TOW_BIND_COUNT] = {"51",       "exact",     "lateral",        "min_length",
                                                    "envelope", "tolerance", "OUT_OF_ENVELOPE"};

/* the replay gives each CSV row at its own time; one evaluation needs one */
#define PLAN_T_MS 1000u

/* what sets s_min in the core's record (tow_advisor.c lower_limit's order) */
static tow_bind_t binding(const tow_config_t *cfg, const tow_advisory_t *a)
{
    tow_bind_t b = TOW_BIND_ENVELOPE;
    if (isnan(a->s_min_m)) {
        b = TOW_BIND_NONE;
    } else if (a->flags & TOW_F_MIN_BY_TOLERANCE) {
        b = TOW_BIND_TOLERANCE;
    } else if (a->flags & TOW_F_MIN_BY_LATERAL) {
        b = TOW_BIND_LATERAL;
    } else if (a->flags & TOW_F_MIN_BY_EXACT) {
        b = TOW_BIND_EXACT;
    } else if (a->s_min_m == a->s_min51_m) {
        b = TOW_BIND_51;
    } else if (a->s_min_m == cfg->min_length_m) {
        b = TOW_BIND_MIN_LENGTH;
    }
    return b;
}

/* one evaluation by a fresh advisor: the inputs at one instant */
static int core(const tow_config_t *cfg, const tow_plan_atm_t *at, float cable_m, float tas_mps,
                float radio_m, tow_advisory_t *out)
{
    static tow_adv_t adv; /* 30 KB: not on the stack */
    tow_cfg_err_t e;
    int rc = 0;
    if (tow_adv_init(&adv, cfg, &e) != TOW_OK) return -1;
    if (tow_adv_set_input(&adv, TOW_IN_TAS, tas_mps, PLAN_T_MS) != TOW_OK) rc = -1;
    if (tow_adv_set_input(&adv, TOW_IN_P_STATIC, at->p_hpa, PLAN_T_MS) != TOW_OK) rc = -1;
    if (tow_adv_set_input(&adv, TOW_IN_SAT, at->sat_k, PLAN_T_MS) != TOW_OK) rc = -1;
    if (tow_adv_set_input(&adv, TOW_IN_CABLE, cable_m, PLAN_T_MS) != TOW_OK) rc = -1;
    if (!isnan(radio_m) && tow_adv_set_input(&adv, TOW_IN_RADIO_HEIGHT, radio_m, PLAN_T_MS) != TOW_OK)
        rc = -1;
    (void)tow_adv_update(&adv, PLAN_T_MS, out);
    return rc;
}

int tow_plan_point(const tow_config_t *cfg, const tow_plan_atm_t *at, float cable_m, float tas_mps,
                   float radio_m, tow_plan_pt_t *pt)
{
    memset(pt, 0, sizeof *pt);
    pt->tas_mps = tas_mps;
    pt->cable_m = cable_m;
    int rc = core(cfg, at, cable_m, tas_mps, radio_m, &pt->a);
    pt->ok = rc == 0 && !isnan(pt->a.s_min_m);
    pt->no_safe = pt->ok && !(pt->a.s_min_m <= pt->a.s_max_m);
    pt->bind = pt->ok ? binding(cfg, &pt->a) : TOW_BIND_NONE;
    return rc;
}

void tow_plan_check(const tow_config_t *cfg, const tow_plan_atm_t *at, tow_plan_pt_t *pt)
{
    tow_config_t nc = *cfg;
    nc.tol_cd = nc.tol_czw = nc.tol_cma = nc.tol_cmq = nc.tol_inertia = 0.0f;
    pt->nom = pt->a;
    if (tow_config_has_tolerance(cfg)) (void)core(&nc, at, pt->cable_m, pt->tas_mps, NAN, &pt->nom);
    /* the density as the core forms it, in double */
    const double rho = (double)at->p_hpa * 100.0 / ((double)TOW_R_AIR * (double)at->sat_k);
    pt->ref_ok = ref_advise(&nc, (double)pt->cable_m, (double)pt->tas_mps, rho, &pt->ref) == 0;
}

/* |a / b - 1| of two limits; both non-finite alike: 0; one only: -1 */
static double rel(float a, double b)
{
    const bool fa = isfinite(a), fb = isfinite(b);
    double d = -1.0;
    if (fa && fb) {
        d = fabs((double)a / b - 1.0);
    } else if (!fa && !fb && (isnan(a) == isnan(b))) {
        d = 0.0;
    }
    return d;
}

static void take(double *worst, int *mismatch, double d)
{
    if (d < 0.0) {
        ++*mismatch;
    } else if (d > *worst) {
        *worst = d;
    }
}

void tow_plan_diff_add(tow_plan_diff_t *d, const tow_plan_pt_t *pt, bool vmin)
{
    if (!pt->ref_ok || isnan(pt->nom.s_min_m)) return;
    const tow_advisory_t *a = &pt->nom;
    const ref_advice_t *x = &pt->ref;
    ++d->n;
    if (vmin) {
        take(&d->dvmin, &d->mismatch, rel(a->v_min_mps, x->v_min_mps));
    } else {
        take(&d->d51, &d->mismatch, rel(a->s_min51_m, x->s_min51_m));
        take(&d->dexact, &d->mismatch, rel(a->s_min_exact_m, x->s_min_exact_m));
        take(&d->dlat, &d->mismatch, rel(a->s_min_lateral_m, x->s_min_lateral_m));
        take(&d->dlat, &d->mismatch, rel(a->s_max_lateral_m, x->s_max_lateral_m));
    }
}

/* V_min at length s as the advisor tells an aircraft flying at about V_min:
 * evaluated at the reference airspeed, then again at the V_min found (the
 * core's V_min starts from the present airspeed's shape) */
static void vmin_point(const tow_plan_t *p, const tow_plan_atm_t *at, float s, tow_plan_pt_t *pt)
{
    (void)tow_plan_point(&p->cfg, at, s, p->vmin_ref_tas, NAN, pt);
    const float v1 = pt->a.v_min_mps;
    if (isfinite(v1) && v1 > p->cfg.tas_min_mps && v1 <= p->cfg.tas_max_mps)
        (void)tow_plan_point(&p->cfg, at, s, v1, NAN, pt);
}

static double since(const struct timespec *t0)
{
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0->tv_nsec);
}

/* the planned flight at the scenario's frame rate (at most MAX_SORTIE samples) */
static int sortie_run(tow_plan_t *p)
{
    static tow_scn_t s;
    if (tow_scn_read("towplan", p->sortie_path, &s) != 0) return -1;
    long n = (long)floor(s.duration * s.rate + 1e-9) + 1;
    double dt = 1.0 / s.rate;
    if (n > TOW_PLAN_MAX_SORTIE) {
        n = TOW_PLAN_MAX_SORTIE;
        dt = s.duration / (double)(n - 1);
    }
    p->n_sortie = (int)n;
    for (long k = 0; k < n; ++k) {
        const double t = (double)k * dt, h = tow_scn_at(&s.alt, t, 0.0);
        double ph, tk;
        tow_plan_atm_t at;
        (void)tow_isa(h, &ph, &tk); /* h within the ISA range: tow_scn_read */
        at.alt_m = h;
        at.p_hpa = (float)ph;
        at.sat_k = (float)tk;
        const float radio = s.no_radio ? NAN : (float)(h - tow_scn_at(&s.terrain, t, 0.0));
        tow_plan_pt_t *pt = &p->sortie[k].p;
        const float tas = (float)tow_scn_at(&s.tas, t, 0.0), cab = (float)tow_scn_at(&s.cable, t, 0.0);
        int out = 4;
        if (tow_plan_point(&p->cfg, &at, cab, tas, radio, pt) == 0 && cab <= p->cfg.min_length_m) {
            out = 0; /* stowed (or at the shortest tow): not a payout to judge */
        } else if (pt->ok) {
            if (pt->no_safe) {
                out = 3;
            } else if (cab < pt->a.s_min_m) {
                out = 1;
            } else if (cab > pt->a.s_max_m) {
                out = 2;
            } else {
                out = 0;
            }
        }
        p->sortie[k].t_s = t;
        p->sortie[k].alt_m = h;
        p->sortie[k].outside = out;
    }
    return 0;
}

int tow_plan_run(tow_plan_t *p)
{
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0; i < p->n_atm; ++i) {
        for (int j = 0; j < p->n_tas; ++j)
            (void)tow_plan_point(&p->cfg, &p->atm[i], p->cable_ref_m, p->tas[j], NAN, &p->band[i][j]);
        for (int j = 0; j < p->n_len; ++j) vmin_point(p, &p->atm[i], p->len[j], &p->vmin[i][j]);
    }
    p->core_s = since(&t0);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    memset(&p->diff, 0, sizeof p->diff);
    for (int i = 0; i < p->n_atm; ++i) {
        for (int j = 0; j < p->n_tas; ++j) {
            tow_plan_check(&p->cfg, &p->atm[i], &p->band[i][j]);
            tow_plan_diff_add(&p->diff, &p->band[i][j], false);
        }
        for (int j = 0; j < p->n_len; ++j) {
            tow_plan_check(&p->cfg, &p->atm[i], &p->vmin[i][j]);
            tow_plan_diff_add(&p->diff, &p->vmin[i][j], true);
        }
    }
    p->check_s = since(&t0);
    return (p->sortie_path != NULL) ? sortie_run(p) : 0;
}
