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
    /* [monitor], optional (docs/configuration.md): the tension monitor, flags 17 and 18 */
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
    /* [can], optional (docs/interface.md, Sources): the CANaerospace node-ID each input
     * must come from, in TOW_INPUT_LIST's order (node_tas ... node_body_r),
     * 1 .. 255; 0 (the default): unbound, the first node heard is taken.
     * node_id: our own frames' node-ID, 1 .. 255; 0 (the default): the
     * program's (towadvd --node-id, default 1). Whole numbers. */
    float node_in[TOW_CFG_INPUTS];
    float node_id;
    /* [watch], optional: the in-flight damping watch (tow_watch.h, docs/watch.md) */
    bool watch_enabled;     /* default true: on when the body IMU's frames arrive */
    float watch_window_s;   /* the sliding window, [60, 7200]; default 900 */
    float watch_zeta_alarm; /* flag 22 below this damping ratio, [0, 0.5]; default 0.02 */
    float watch_min_cycles; /* bowing periods a window must hold for an estimate, [0, 10000];
                               default 60 */
} tow_config_t;

/* ---- the configuration's keys: one list ----
 * X(section, key, field, type, unit, need, deflt, check, lo, hi, err, first, text, meaning)
 *   section, key: the INI file's names; field: the member of tow_config_t
 *     (of tow_ini_text_t for type T);
 *   type: F a float, B a boolean, N a node-ID (a float, 0 or a whole 1 .. 255),
 *     T text (the host's tow_ini_text_t; the core never sees it);
 *   unit: for the documentation;
 *   need: REQ (must be given; NaN until it is) or OPT (deflt when absent);
 *   check: the valid range, with lo and hi: GT v > lo, GE v >= lo, LT v < lo,
 *     OC lo < v <= hi, OO lo < v < hi, CC lo <= v <= hi, CO lo <= v < hi,
 *     BELOW 0 <= v < the field lo, ABOVE v > the field lo, NODE a node-ID,
 *     NONE (B and T: the loader's own parse);
 *   err: the tow_cfg_err_t it fails with (TOW_CFG_err); first: Y where the
 *     row names that error (the enum, text), N where an earlier row did;
 *   text: the error's sentence; meaning: the documentation's.
 * Validation checks the rows in this order; a new key is one line here plus
 * its use. docs/configuration.md's table and towadvisor.ini(5) are made
 * from these rows (tools/mkconfig_doc.py). */
#define TOW_CONFIG_LIST(X)                                                                                        \
    X("body", "name", body_name, T, "-", OPT, 0, NONE, 0, 0, OK, N, "",                                          \
      "the body's name, for the card and displays")                  \
    X("body", "mass_kg", mass_kg, F, "kg", REQ, 0, GT, 0, 0, MASS, Y, "mass_kg must be > 0", "body mass m")       \
    X("body", "pitch_inertia_kgm2", pitch_inertia_kgm2, F, "kg m^2", REQ, 0, GT, 0, 0, INERTIA, Y,              \
      "pitch_inertia_kgm2 must be > 0", "pitch moment of inertia B")                                             \
    X("body", "ref_area_m2", ref_area_m2, F, "m^2", REQ, 0, GT, 0, 0, REF_AREA, Y, "ref_area_m2 must be > 0",   \
      "reference area S_ref")                                                                                    \
    X("body", "ref_length_m", ref_length_m, F, "m", REQ, 0, GT, 0, 0, REF_LENGTH, Y,                            \
      "ref_length_m must be > 0", "reference length L_ref")                                                      \
    X("body", "cd", cd, F, "-", REQ, 0, GT, 0, 0, CD, Y, "cd must be > 0", "drag on 1/2 rho V^2 S_ref")          \
    X("body", "czw", czw, F, "1/rad", REQ, 0, GT, 0, 0, CZW, Y, "czw must be > 0",                              \
      "normal-force slope plus drag, per rad")                                                                   \
    X("body", "cma", cma, F, "1/rad", REQ, 0, LT, 0, 0, CMA_UNSTABLE, Y,                                        \
      "cma must be < 0 (cma >= 0: body is statically unstable)",                                                 \
      "pitch stiffness per rad (>= 0: statically unstable, refused)")                                            \
    X("body", "cmq", cmq, F, "-", REQ, 0, LT, 0, 0, CMQ, Y, "cmq must be < 0 (cmq >= 0: body has no pitch damping)", \
      "pitch damping per q L_ref / V")                                                                           \
    X("wire", "diameter_m", wire_diameter_m, F, "m", REQ, 0, GT, 0, 0, DIAMETER, Y, "diameter_m must be > 0",   \
      "wire diameter d")                                                                                         \
    X("wire", "cd_normal", wire_cd_normal, F, "-", REQ, 0, GT, 0, 0, CD_NORMAL, Y, "cd_normal must be > 0",     \
      "normal drag on 1/2 rho V^2 d (k_R = cd_normal / 2)")                                                      \
    X("wire", "mass_per_m_kg", wire_mass_per_m_kg, F, "kg/m", REQ, 0, GE, 0, 0, WIRE_MASS, Y,                   \
      "mass_per_m_kg must be >= 0", "wire mass per metre (the light-wire limit)")                                \
    X("wire", "working_load_n", wire_working_load_n, F, "N", REQ, 0, GT, 0, 0, WORKING_LOAD, Y,                 \
      "working_load_n must be > 0", "tension limit (flag 6)")                                                    \
    X("limits", "drum_length_m", drum_length_m, F, "m", REQ, 0, GT, 0, 0, DRUM, Y, "drum_length_m must be > 0",  \
      "usable drum")                                                                                             \
    X("limits", "min_length_m", min_length_m, F, "m", REQ, 0, BELOW, drum_length_m, 0, MIN_LENGTH, Y,           \
      "min_length_m must be >= 0 and below drum_length_m", "shortest payout allowed")                            \
    X("limits", "ground_clearance_m", ground_clearance_m, F, "m", REQ, 0, GE, 0, 0, CLEARANCE, Y,               \
      "ground_clearance_m must be >= 0", "the wire's depth must stay below radio height minus this")             \
    X("limits", "light_wire_fraction", light_wire_fraction, F, "-", REQ, 0, OC, 0, 1, LIGHT_WIRE, Y,            \
      "light_wire_fraction must be in (0, 1]",                                                                   \
      "wire weight / body weight allowed at the present length (s_max, flag 10). The limits use a light "       \
      "wire: by the lumped model a heavy wire (its weight and its inertia) moves s_min shorter where bowing "    \
      "sets it (0.4-2.4 % at a wire weight at s_min of 0.01 of the body's, 4-19 % at 0.1), but where (39)'s "    \
      "pendulum limit binds it can leave no stable length at all; check such a body with towplan --lumped")     \
    X("advisor", "margin", margin, F, "-", REQ, 0, CC, 0, 10, MARGIN, Y, "margin must be in [0, 10]",            \
      "stable means mu m_w >= (1 + margin) RHS(51)")                                                             \
    X("advisor", "rate_hz", rate_hz, F, "Hz", REQ, 0, OC, 0, 1000, RATE, Y, "rate_hz must be in (0, 1000]",      \
      "advisory rate")                                                                                           \
    X("advisor", "stale_ms", stale_ms, F, "ms", REQ, 0, CC, 1, 60000, STALE, Y, "stale_ms must be in [1, 60000]", \
      "input timeout")                                                                                           \
    X("advisor", "hysteresis_m", hysteresis_m, F, "m", REQ, 0, BELOW, drum_length_m, 0, HYSTERESIS, Y,          \
      "hysteresis_m must be >= 0 and below drum_length_m", "command hysteresis")                                 \
    X("advisor", "allow_isa", allow_isa, B, "-", OPT, true, NONE, 0, 0, OK, N, "",                              \
      "rho = 1.225 when static pressure and temperature are absent")                                             \
    X("advisor", "tas_min_mps", tas_min_mps, F, "m/s", OPT, 0, GE, 0, 0, TAS_RANGE, Y,                          \
      "tas_min_mps must be >= 0 and below tas_max_mps", "plausible airspeed, and V_min's range: lowest")        \
    X("advisor", "tas_max_mps", tas_max_mps, F, "m/s", OPT, 200, ABOVE, tas_min_mps, 0, TAS_RANGE, N, "",       \
      "plausible airspeed, and V_min's range: highest")                                                          \
    X("monitor", "tension_low_fraction", tension_low_fraction, F, "-", OPT, 0.5, OO, 0, 1, TENSION_LOW_FRACTION, \
      Y, "tension_low_fraction must be in (0, 1)", "flag 17 below this x W")                                    \
    X("monitor", "tension_low_ms", tension_low_ms, F, "ms", OPT, 1000, CC, 0, 60000, TENSION_LOW_MS, Y,         \
      "tension_low_ms must be in [0, 60000]", "... held this long with more than min_length_m out")             \
    X("monitor", "tension_tolerance", tension_tolerance, F, "-", OPT, 0.25, OC, 0, 10, TENSION_TOLERANCE, Y,    \
      "tension_tolerance must be in (0, 10]", "flag 18 when |T / T_exp - 1| is above this")                     \
    X("monitor", "tension_persist_ms", tension_persist_ms, F, "ms", OPT, 5000, CC, 0, 600000,                   \
      TENSION_PERSIST_MS, Y, "tension_persist_ms must be in [0, 600000]", "... held this long")                 \
    X("monitor", "tension_accuracy_n", tension_accuracy_n, F, "N", OPT, 0, GE, 0, 0, TENSION_ACCURACY, Y,       \
      "tension_accuracy_n must be >= 0 (0: 2 % of working_load_n)",                                              \
      "the load cell's accuracy (cd_implied); 0: 2 % of working_load_n")                                         \
    X("tolerance", "cd", tol_cd, F, "-", OPT, 0, CO, 0, 0.5, TOL_CD, Y, "the cd tolerance must be in [0, 0.5)", \
      "C_D anywhere within +-f of its value")                                                                    \
    X("tolerance", "czw", tol_czw, F, "-", OPT, 0, CO, 0, 0.5, TOL_CZW, Y,                                      \
      "the czw tolerance must be in [0, 0.5)", "C_Zw anywhere within +-f of its value")                         \
    X("tolerance", "cma", tol_cma, F, "-", OPT, 0, CO, 0, 0.5, TOL_CMA, Y,                                      \
      "the cma tolerance must be in [0, 0.5)", "C_ma anywhere within +-f of its value")                         \
    X("tolerance", "cmq", tol_cmq, F, "-", OPT, 0, CO, 0, 0.5, TOL_CMQ, Y,                                      \
      "the cmq tolerance must be in [0, 0.5)", "C_mq anywhere within +-f of its value")                         \
    X("tolerance", "pitch_inertia", tol_inertia, F, "-", OPT, 0, CO, 0, 0.5, TOL_INERTIA, Y,                    \
      "the pitch_inertia tolerance must be in [0, 0.5)", "B anywhere within +-f of its value")                  \
    X("can", "node_tas", node_in[TOW_CFG_IN_TAS], N, "-", OPT, 0, NODE, 0, 0, NODE, Y,                          \
      "a node-ID must be a whole number in [1, 255]", "the node-ID the airspeed must come from (0: unbound)")   \
    X("can", "node_p_static", node_in[TOW_CFG_IN_P_STATIC], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",            \
      "the node-ID the static pressure must come from")                                                          \
    X("can", "node_sat", node_in[TOW_CFG_IN_SAT], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",                      \
      "the node-ID the static air temperature must come from")                                                   \
    X("can", "node_radio_height", node_in[TOW_CFG_IN_RADIO_HEIGHT], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",    \
      "the node-ID the radio height must come from")                                                             \
    X("can", "node_cable", node_in[TOW_CFG_IN_CABLE], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",                  \
      "the node-ID the cable length must come from")                                                             \
    X("can", "node_tension", node_in[TOW_CFG_IN_TENSION], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",              \
      "the node-ID the tension must come from")                                                                  \
    X("can", "node_payout_rate", node_in[TOW_CFG_IN_PAYOUT_RATE], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",      \
      "the node-ID the payout rate must come from")                                                              \
    X("can", "node_body_az", node_in[TOW_CFG_IN_BODY_AZ], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",               \
      "the node-ID the body IMU's normal acceleration must come from")                                           \
    X("can", "node_body_q", node_in[TOW_CFG_IN_BODY_Q], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",                 \
      "the node-ID the body IMU's pitch rate must come from")                                                    \
    X("can", "node_body_ay", node_in[TOW_CFG_IN_BODY_AY], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",               \
      "the node-ID the body IMU's lateral acceleration must come from")                                          \
    X("can", "node_body_r", node_in[TOW_CFG_IN_BODY_R], N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",                 \
      "the node-ID the body IMU's yaw rate must come from")                                                      \
    X("can", "node_id", node_id, N, "-", OPT, 0, NODE, 0, 0, NODE, N, "",                                       \
      "our frames' node-ID (towadvd's --node-id overrides; 0: the program's, 0x50)")                             \
    X("watch", "enabled", watch_enabled, B, "-", OPT, true, NONE, 0, 0, OK, N, "",                              \
      "the damping watch: follows the bowing mode's damping from the body IMU's normal acceleration "           \
      "(1803), or from the tension (1801) while no IMU is heard; false: off, frames 207-209 NaN")                  \
    X("watch", "window_s", watch_window_s, F, "s", OPT, 900, CC, 60, 7200, WATCH_WINDOW, Y,                     \
      "window_s must be in [60, 7200]", "the watch's sliding window")                                            \
    X("watch", "zeta_alarm", watch_zeta_alarm, F, "-", OPT, 0.02, CC, 0, 0.5, WATCH_ALARM, Y,                   \
      "zeta_alarm must be in [0, 0.5]",                                                                          \
      "flag 22 while the bowing damping estimate is below this in two windows in a row")                           \
    X("watch", "min_cycles", watch_min_cycles, F, "-", OPT, 60, CC, 0, 10000, WATCH_CYCLES, Y,                  \
      "min_cycles must be in [0, 10000]", "bowing periods the window must hold before it gives an estimate")

/* an enum entry (and its text) for the rows that name an error */
#define TOW_CFG_ENUM_Y(e) e,
#define TOW_CFG_ENUM_N(e)

/* Validation results: each names the first field found wrong; in the
 * list's order after NOT_FINITE. */
typedef enum {
    TOW_CFG_OK = 0,
    TOW_CFG_NOT_FINITE, /* a float field is NaN or infinite (a required key never set) */
#define TOW_X_CFG_ERR(sec, key, field, type, unit, need, deflt, check, lo, hi, err, first, text, meaning) \
    TOW_CFG_ENUM_##first(TOW_CFG_##err)
    TOW_CONFIG_LIST(TOW_X_CFG_ERR)
#undef TOW_X_CFG_ERR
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
