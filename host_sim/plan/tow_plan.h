/* tow_plan.h - towplan's data: the chart's points, each one computed by
 * the float core the aircraft runs (tow_adv_update, exactly as the replay
 * calls it) and beside it by the double-precision exact path
 * (ref_advise.h) as the cross-check; and the chart and the crew's card
 * drawn from them (tow_plan_chart.c, with gnuplot).
 *
 * Host only. Fixed arrays (TOW_PLAN_MAX_*): no allocation.
 */
#ifndef TOW_PLAN_H
#define TOW_PLAN_H

#include <stdbool.h>

#include "ref_advise.h"
#include "tow_advisor.h"
#include "tow_digest.h"
#include "tow_ini.h"

#define TOW_PLAN_MAX_ATM 8      /* altitudes (or one --p-hpa/--sat-k) */
#define TOW_PLAN_MAX_TAS 401    /* airspeeds of the table */
#define TOW_PLAN_MAX_LEN 401    /* cable lengths of the V_min table */
#define TOW_PLAN_MAX_SORTIE 4001 /* samples of a planned flight */

/* What sets s_min at a point (the table's `binding`, before NO_SAFE_RANGE
 * and OUT_OF_ENVELOPE take its place where they apply). */
typedef enum {
    TOW_BIND_51 = 0,
    TOW_BIND_EXACT,
    TOW_BIND_LATERAL,
    TOW_BIND_MIN_LENGTH,
    TOW_BIND_ENVELOPE,  /* the table's lowest s/c (never seen in the examples) */
    TOW_BIND_TOLERANCE,
    TOW_BIND_NONE,      /* no limits: the point is outside the model */
    TOW_BIND_COUNT
} tow_bind_t;

/* One atmosphere: an ISA altitude, or static pressure and temperature given. */
typedef struct {
    double alt_m;       /* NaN: given as p and T, not as an altitude */
    float p_hpa, sat_k; /* the values the core is given */
} tow_plan_atm_t;

/* One point: the core's record, what binds, the exact path's. */
typedef struct {
    float tas_mps, cable_m;
    tow_advisory_t a;   /* the core's advisory (tolerance box and all) */
    tow_bind_t bind;
    bool ok;            /* the core gave limits (a.s_min_m not NaN) */
    bool no_safe;       /* ok, and s_min > s_max */
    tow_advisory_t nom; /* the nominal body's (the box off): what ref is compared with */
    ref_advice_t ref;   /* the double path at the same p, T, V, s */
    bool ref_ok;
    /* --lumped (band points only): the lumped-mass model's lower limits
     * (tow_lumped.h), to set beside s_min_exact_m: with the wire's own
     * velocity in its drag (light wire, 40 segments), and with the
     * config's heavy wire, its weight and its inertia (quasi-static drag,
     * the body's modes judged; tow_lm_limit_richardson from 20, 40 and 80
     * segments, or the 80 segments' value when one level has none).
     * NaN: stable at every length (or not computed: lm_ok false);
     * INFINITY: unstable at the range's top. */
    double lm_full_m, lm_heavy_m;
    bool lm_ok;
} tow_plan_pt_t;

/* Largest relative differences float core - double path over the chart,
 * and how many points disagree on whether a limit exists at all. */
typedef struct {
    double d51, dexact, dlat, dvmin;
    int mismatch;       /* a limit exists on one side only */
    int n;              /* points compared */
} tow_plan_diff_t;

/* The whole plan: inputs, the two tables, the planned flight, the summary. */
typedef struct {
    const char *cfg_path, *sortie_path;
    tow_config_t cfg;   /* with --margin applied */
    tow_ini_text_t text;
    char sha256[TOW_SHA256_HEX];
    bool aviation;      /* kt, ft on the chart and the card */
    bool lumped;        /* --lumped: the band points' lm_* (beyond the paper) */
    char date[32];      /* on the card */
    int n_atm, n_tas, n_len;
    tow_plan_atm_t atm[TOW_PLAN_MAX_ATM];
    float tas[TOW_PLAN_MAX_TAS];
    float len[TOW_PLAN_MAX_LEN];
    float cable_ref_m;  /* the length given with the band's points (limits do not depend on it) */
    float vmin_ref_tas; /* the airspeed V_min's first evaluation flies at */
    tow_plan_pt_t band[TOW_PLAN_MAX_ATM][TOW_PLAN_MAX_TAS];
    tow_plan_pt_t vmin[TOW_PLAN_MAX_ATM][TOW_PLAN_MAX_LEN];
    tow_plan_diff_t diff;
    /* the planned flight (--sortie), sampled */
    int n_sortie;
    struct {
        double t_s, alt_m;
        tow_plan_pt_t p;
        int outside;    /* 0 inside, 1 below s_min, 2 above s_max, 3 no safe range, 4 no limits */
    } sortie[TOW_PLAN_MAX_SORTIE];
    double core_s, check_s; /* wall time of the core's points and of the cross-check */
} tow_plan_t;

extern const char *const tow_bind_names[TOW_BIND_COUNT];

/* tow_plan_point: the core's advisory at cable_m, tas_mps and atmosphere
 * *at (radio height radio_m; NaN: none), as towreplay computes it for one
 * row of a CSV log holding these values. 0, or -1 when the core refuses
 * an input (pt->ok false). About 10,000 to 45,000 instructions. */
int tow_plan_point(const tow_config_t *cfg, const tow_plan_atm_t *at, float cable_m, float tas_mps,
                   float radio_m, tow_plan_pt_t *pt);

/* tow_plan_check: beside a point's record, the nominal body's (the box
 * off; the same record when there is no box) and the double path's.
 * About 15 M instructions (the exact path's dense scans). */
void tow_plan_check(const tow_config_t *cfg, const tow_plan_atm_t *at, tow_plan_pt_t *pt);

/* tow_plan_run: every point of both tables (and the sortie), and diff. */
int tow_plan_run(tow_plan_t *p);

/* the relative differences of one point into d (band: limits; vmin: V_min) */
void tow_plan_diff_add(tow_plan_diff_t *d, const tow_plan_pt_t *pt, bool vmin);

/* tow_plan_chart: the band (and V_min) chart as PNG or SVG by the name's
 * ending; tow_plan_card: the one-page A5 PDF. 0, or -1 after a message. */
int tow_plan_chart(const tow_plan_t *p, const char *path);
int tow_plan_card(const tow_plan_t *p, const char *path);

#endif
