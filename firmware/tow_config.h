/* tow_config.h - body, wire, limits and advisor settings, and their checks.
 *
 * SI units throughout; the names carry the unit. The INI loader (host_sim)
 * fills this struct key by key; tow_config_validate is the single place that
 * decides whether a configuration is usable.
 */
#ifndef TOW_CONFIG_H
#define TOW_CONFIG_H

#include "tow_port.h"
#include "tow_signals.h"

/* the number of inputs (TOW_INPUT_LIST), for [can]'s per-input keys
 * (tow_advisor.h's TOW_IN_COUNT, which tow_ini.c checks is the same) */
enum {
#define TOW_X_CFG_IN(name, ...) TOW_CFG_IN_##name,
    TOW_INPUT_LIST(TOW_X_CFG_IN)
#undef TOW_X_CFG_IN
    TOW_CFG_INPUTS
};

typedef struct {
    /* [body] */
    float mass_kg;            /* m, > 0 */
    float pitch_inertia_kgm2; /* B, > 0 */
    float ref_area_m2;        /* S_ref, > 0 */
    float ref_length_m;       /* L_ref, > 0 */
    float cd;                 /* drag coefficient on 1/2 rho V^2 S_ref, > 0 */
    float czw;                /* normal-force slope plus drag, per rad, > 0 */
    float cma;                /* pitch stiffness per rad, < 0 (statically stable) */
    float cmq;                /* pitch damping per q L_ref / V, < 0 */
    /* [wire] */
    float wire_diameter_m;     /* d, > 0 */
    float wire_cd_normal;      /* normal drag coefficient, > 0; k_R = cd_normal / 2 */
    float wire_mass_per_m_kg;  /* >= 0 */
    float wire_working_load_n; /* > 0 */
    /* [limits] */
    float drum_length_m;       /* usable drum length, > 0 */
    float min_length_m;        /* >= 0, < drum_length_m */
    float ground_clearance_m;  /* >= 0 */
    float light_wire_fraction; /* wire weight / body weight allowed, (0, 1] */
    /* [advisor] */
    float margin;        /* stable means mu m_w >= (1 + margin) RHS(51); [0, 10] */
    float rate_hz;       /* advisory output rate, (0, 1000] */
    float stale_ms;      /* input timeout, [1, 60000] */
    float hysteresis_m;  /* command hysteresis, [0, drum_length_m) */
    /* optional [advisor] keys (defaults in tow_config_defaults) */
    bool allow_isa;      /* use rho = 1.225 when static p / T are absent (default true) */
    float tas_min_mps;   /* plausible airspeed range (defaults 0 .. 200); */
    float tas_max_mps;   /*  V_min is searched in [tas_min, tas_max] */
    /* [monitor], optional (SPEC 5): the tension monitor, flags 17 and 18 */
    float tension_low_fraction; /* flag 17 below this x W, (0, 1); default 0.5 */
    float tension_low_ms;       /* ... held this long while more than min_length_m
                                   is out, [0, 60000]; default 1000 */
    float tension_tolerance;    /* flag 18 when |T / T_exp - 1| is above this, (0, 10];
                                   default 0.25 */
    float tension_persist_ms;   /* ... held this long, [0, 600000]; default 5000 */
    float tension_accuracy_n;   /* load-cell accuracy, N, >= 0; 0 (the default): 2 % of
                                   wire_working_load_n (tow_config_accuracy_n) */
    /* [tolerance], optional: each coefficient anywhere within +-f of its
     * value, f in [0, 0.5); default 0 (the nominal body, today's advisory) */
    float tol_cd, tol_czw, tol_cma, tol_cmq, tol_inertia;
    /* [can], optional (SPEC 4 "Sources"): the CANaerospace node-ID each input
     * must come from, in TOW_INPUT_LIST's order (node_tas ... node_payout_rate),
     * 1 .. 255; 0 (the default): unbound, the first node heard is taken.
     * node_id: our own frames' node-ID, 1 .. 255; 0 (the default): the
     * program's (towadvd --node-id, default 1). Whole numbers. */
    float node_in[TOW_CFG_INPUTS];
    float node_id;
} tow_config_t;

/* Validation results: each names the first field found wrong. */
typedef enum {
    TOW_CFG_OK = 0,
    TOW_CFG_NOT_FINITE,   /* a field is NaN or infinite */
    TOW_CFG_MASS,         /* mass_kg <= 0 */
    TOW_CFG_INERTIA,      /* pitch_inertia_kgm2 <= 0 */
    TOW_CFG_REF_AREA,     /* ref_area_m2 <= 0 */
    TOW_CFG_REF_LENGTH,   /* ref_length_m <= 0 */
    TOW_CFG_CD,           /* cd <= 0 */
    TOW_CFG_CZW,          /* czw <= 0 */
    TOW_CFG_CMA_UNSTABLE, /* cma >= 0: statically unstable body */
    TOW_CFG_CMQ,          /* cmq >= 0: no pitch damping */
    TOW_CFG_DIAMETER,     /* wire_diameter_m <= 0 */
    TOW_CFG_CD_NORMAL,    /* wire_cd_normal <= 0 */
    TOW_CFG_WIRE_MASS,    /* wire_mass_per_m_kg < 0 */
    TOW_CFG_WORKING_LOAD, /* wire_working_load_n <= 0 */
    TOW_CFG_DRUM,         /* drum_length_m <= 0 */
    TOW_CFG_MIN_LENGTH,   /* min_length_m < 0 or >= drum_length_m */
    TOW_CFG_CLEARANCE,    /* ground_clearance_m < 0 */
    TOW_CFG_LIGHT_WIRE,   /* light_wire_fraction outside (0, 1] */
    TOW_CFG_MARGIN,       /* margin outside [0, 10] */
    TOW_CFG_RATE,         /* rate_hz outside (0, 1000] */
    TOW_CFG_STALE,        /* stale_ms outside [1, 60000] */
    TOW_CFG_HYSTERESIS,   /* hysteresis_m < 0 or >= drum_length_m */
    TOW_CFG_TAS_RANGE,    /* tas_min_mps < 0 or tas_max_mps <= tas_min_mps */
    TOW_CFG_TENSION_LOW_FRACTION, /* outside (0, 1) */
    TOW_CFG_TENSION_LOW_MS,       /* outside [0, 60000] */
    TOW_CFG_TENSION_TOLERANCE,    /* outside (0, 10] */
    TOW_CFG_TENSION_PERSIST_MS,   /* outside [0, 600000] */
    TOW_CFG_TENSION_ACCURACY,     /* < 0 */
    TOW_CFG_TOL_CD,               /* each tolerance outside [0, 0.5) */
    TOW_CFG_TOL_CZW,
    TOW_CFG_TOL_CMA,
    TOW_CFG_TOL_CMQ,
    TOW_CFG_TOL_INERTIA,
    TOW_CFG_NODE,                 /* a [can] node key not 0 or a whole number in [1, 255] */
    TOW_CFG_COUNT
} tow_cfg_err_t;

/* tow_config_defaults: fills every field with the documented defaults of the
 * optional keys and NaN for the required ones, so a loader can tell a key
 * that was never set (NaN fails validation with TOW_CFG_NOT_FINITE). */
void tow_config_defaults(tow_config_t *cfg);

/* tow_config_validate: TOW_CFG_OK or the first error, in the order of the
 * enum. NULL gives TOW_CFG_NOT_FINITE. O(1). */
TOW_CHECKRETURN tow_cfg_err_t tow_config_validate(const tow_config_t *cfg);

/* tow_config_accuracy_n: the load cell's accuracy in N (the configured
 * value, or 2 % of the working load when it is 0). No checks. */
static inline float tow_config_accuracy_n(const tow_config_t *cfg)
{
    return (cfg->tension_accuracy_n > 0.0f) ? cfg->tension_accuracy_n
                                             : 0.02f * cfg->wire_working_load_n;
}

/* tow_config_has_tolerance: any tolerance above 0 (the robust limits are on) */
static inline bool tow_config_has_tolerance(const tow_config_t *cfg)
{
    return cfg->tol_cd > 0.0f || cfg->tol_czw > 0.0f || cfg->tol_cma > 0.0f || cfg->tol_cmq > 0.0f ||
           cfg->tol_inertia > 0.0f;
}

/* tow_config_error_text: a constant English sentence for an error code
 * ("cma >= 0: body is statically unstable"); never NULL. */
const char *tow_config_error_text(tow_cfg_err_t err);

#endif
