/* tow_advisor.h - inputs, freshness, plausibility, payout limits, command
 * with hysteresis, status flags (docs/design.md).
 *
 * Time is an input (milliseconds of any monotonic clock, wrapping at 2^32):
 * the advisor never reads a clock, so the daemon, the replay and the target
 * self-test give the same advisory for the same timed inputs.
 * Memory: one tow_adv_t, owned by the caller; no heap, no globals.
 */
#ifndef TOW_ADVISOR_H
#define TOW_ADVISOR_H

#include "tow_chain.h"
#include "tow_config.h"
#include "tow_port.h"
#include "tow_signals.h"
#include "tow_box.h"
#include "tow_search.h"

/* Command (TOW_CMD_LIST in tow_signals.h); 0 is INVALID so a zeroed record
 * can never read as advice: INVALID inputs missing, stale or implausible,
 * or phi off the table; PAY_OUT s < s_min; HOLD s_min <= s <= s_max;
 * REEL_IN s > s_max; NO_SAFE_RANGE s_min > s_max at this airspeed (see
 * v_min). */
typedef enum {
#define TOW_X_CMD(name, value) TOW_CMD_##name = (value),
    TOW_CMD_LIST(TOW_X_CMD)
#undef TOW_X_CMD
    TOW_CMD_COUNT
} tow_cmd_t;

/* Status flags TOW_F_<NAME> = 1 << bit (TOW_FLAG_LIST in tow_signals.h,
 * with each one's meaning); 24 bits, frame 203 carries command | flags << 8. */
enum {
#define TOW_X_FLAG(name, bit, dbc, meaning) TOW_F_##name = 1 << (bit),
    TOW_FLAG_LIST(TOW_X_FLAG)
#undef TOW_X_FLAG
#define TOW_X_FLAG(name, bit, dbc, meaning) | (1 << (bit))
    TOW_F_ALL = 0 TOW_FLAG_LIST(TOW_X_FLAG)
#undef TOW_X_FLAG
};

/* Inputs TOW_IN_<NAME> (TOW_INPUT_LIST in tow_signals.h: CAN id, unit,
 * plausible range, stale flag of each). */
typedef enum {
#define TOW_X_IN(name, id, csv, msg, sig, sender, unit, lo, hi, scale, lo_open, stale, req, dmin, \
                 dmax, cyc)                                                                      \
    TOW_IN_##name,
    TOW_INPUT_LIST(TOW_X_IN)
#undef TOW_X_IN
    TOW_IN_COUNT
} tow_input_t;

/* The advisory reads the inputs before the body IMU's (TOW_INPUT_LIST puts
 * those last): only these set its stale and implausible flags. A refused
 * IMU value is counted in rejected[] and fails its input like any other,
 * but leaves the advisory's flags alone. */
#define TOW_IN_ADVISORY_COUNT ((int32_t)TOW_IN_BODY_AZ)

/* What an input's plausible range scales with (TOW_INPUT_LIST's scale). */
typedef enum {
    TOW_SCALE_ONE = 0,      /* constant */
    TOW_SCALE_TAS_MAX,      /* the configured tas_max_mps */
    TOW_SCALE_DRUM,         /* drum_length_m */
    TOW_SCALE_WORKING_LOAD  /* wire_working_load_n */
} tow_scale_t;

/* One input's facts, from TOW_INPUT_LIST: tow_inputs[TOW_IN_<NAME>]. */
typedef struct {
    const char *csv;     /* CSV column (docs/interface.md) */
    const char *unit;
    uint32_t can_id;
    float lo, hi;        /* plausible: lo S <= v <= hi S, S by scale */
    tow_scale_t scale;
    uint32_t stale_flag; /* set while missing or stale; 0: none */
    bool lo_open;        /* lo S < v */
    bool required;       /* the advisory is INVALID without it */
} tow_input_desc_t;
extern const tow_input_desc_t tow_inputs[TOW_IN_COUNT];

/* cd_implied is given only where the load cell determines it this well:
 * dC_D / C_D = T dT / D^2 <= this (the paper, docs/design.md: ill-conditioned for small phi) */
#define TOW_CD_IMPLIED_REL 0.2f

/* Limits for the length-counter checks (the paper says nothing of them: docs/design.md). */
#define TOW_LEN_RATE_MAX_MPS 20.0f   /* faster than any winch: a jump */
#define TOW_LEN_FROZEN_RATE_MPS 0.5f /* winch reports at least this ... */
#define TOW_LEN_FROZEN_MS 2000u      /* ... for this long with no change in length */

/* One evaluation. Lengths m, speeds m/s, periods s; NaN where a value does
 * not exist (see the advisory CSV (docs/interface.md): empty), +INFINITY for "no stable length". */
typedef struct {
    uint32_t t_ms;
    tow_cmd_t command;
    uint32_t flags;
    float cable_m, tas_mps, rho_kgm3, phi_deg, c_m, sigma, tension_n;
    float s_min_m, s_max_m;
    float margin;      /* mu m_w / RHS(51) - 1 at the present length, before the configured margin */
    float v_min_mps;   /* lowest airspeed at which the present length is stable */
    float p_b_s, p_a_s, p_l_s;
    bool exact_stable; /* (39) and (61) both stable at the present length; false outside the tables */
    float s_min51_m, s_min_exact_m, s_min_lateral_m, s_max_lateral_m;
    float s_max_drum_m, s_max_ground_m, s_max_light_m, s_max_envelope_m, s_min_envelope_m;
    float cd_implied;      /* C_D from the measured tension, sqrt(T^2 - W^2) / (q S_ref); NaN
                              unless the load cell's accuracy determines it to 20 % */
    float s_min_nominal_m; /* s_min of the nominal body (= s_min_m without a tolerance box) */
    /* the damping watch's (tow_watch.h; tow_app fills them, the advisor
     * leaves them NaN): the bowing mode's damping ratio, the lower end of
     * its 90 % interval, its frequency; NaN while there is no estimate */
    float zeta_bowing, zeta_bowing_lo, f_bowing_hz;
} tow_advisory_t;

typedef struct {
    float value;
    uint32_t t_ms;      /* time of the last accepted value */
    uint32_t bad_t_ms;  /* time of the last rejected value */
    bool seen, bad_seen;
    bool failed;        /* refused since the last good value: that value is not used */
} tow_in_slot_t;

/* the built-in test's state (tow_bit.h) */
typedef struct {
    uint32_t cfg_crc; /* the configuration's CRC when it was validated */
    uint32_t pos;     /* bytes of the present pass: the table's, then the configuration's */
    uint32_t crc;     /* the pass's running CRC */
    uint32_t passes;  /* complete continuous passes */
    bool failed;      /* a mismatch, at init or since: flag 20, INVALID (latched) */
} tow_bit_state_t;

typedef struct {
    tow_config_t cfg;
    bool cfg_ok;            /* false: every update is INVALID */
    tow_bit_state_t bit;
    tow_in_slot_t in[TOW_IN_COUNT];
    uint32_t rejected[TOW_IN_COUNT]; /* implausible values per input */
    tow_cmd_t last_cmd;
    /* length-counter watch */
    float len_ref_m;        /* length at len_ref_t_ms */
    uint32_t len_ref_t_ms;  /* start of the present no-change interval */
    uint32_t len_jump_t_ms;
    bool len_jump_seen;
    uint32_t rate_on_t_ms;  /* since when the payout rate has been >= the frozen threshold */
    uint32_t foreign_t_ms;  /* the latest frame from a foreign node, or of a source conflict */
    bool foreign_seen;
    /* scratch of one update (here, not on the stack: the stack budget is 1 KiB) */
    tow_chain_t ch;
    /* the tension monitor (flags 17, 18): times are the tension samples' */
    struct {
        bool low;          /* the latest sample is below tension_low_fraction x W with the body out */
        uint32_t low_t_ms; /* ... since this sample */
        bool parted;       /* flag 17 holds (latched until the tension has been back low_ms) */
        bool back;         /* parted, and the tension is back ... */
        uint32_t back_t_ms; /* ... since this sample */
        bool dev;          /* the latest sample is off the model by more than tension_tolerance */
        uint32_t dev_t_ms; /* ... since this sample */
        bool modeled;      /* this update compared the tension with the model */
    } mon;
    /* V_min owed by the latest tow_adv_update_partial (see there) */
    bool vmin_due;
    float vmin_sigma_req;
    /* the tolerance box ([tolerance] > 0): its shapes, each one's V_min
     * requirement, and one update's scratch (here: the stack budget) */
    bool box_on;
    tow_box_t box;
    float box_sigma_req[TOW_BOX_SHAPES];
    tow_long_limits_t box_L, nom_L;
    float beta_lo, beta_hi;           /* the nominal body's lateral band (also for V_min) */
    float box_lat[TOW_BOX_SHAPES][2]; /* each shape's (the hull of its corners') */
    tow_advisory_t box_o; /* one shape's limits before they are combined */
} tow_adv_t;


/* tow_adv_init
 * Copies *cfg after validating it, and takes the configuration copy's CRC
 * for the built-in test (tow_bit.h; the table itself is checked once a
 * program, by tow_app_init, not once an advisor: a tool that makes an
 * advisor per point would read the table thousands of times). Returns
 * TOW_OK, TOW_ERR_ARG for NULL, TOW_ERR_CONFIG when tow_config_validate
 * fails (*err, if not NULL, gets the reason; the advisor is then unusable
 * and every update gives INVALID). */
TOW_CHECKRETURN tow_status_t tow_adv_init(tow_adv_t *a, const tow_config_t *cfg, tow_cfg_err_t *err);

/* tow_adv_reconfigure
 * A new configuration for a running advisor (the daemon's SIGHUP): *cfg is
 * validated first, and on any error nothing changes (TOW_ERR_CONFIG, *err
 * the reason). Otherwise it is copied in force from the next update; the
 * inputs, their freshness, the length-sensor and tension monitors' state
 * and the command's hysteresis carry on, so the advisory has no gap; the
 * built-in test takes the new copy's CRC and starts its pass again.
 * TOW_ERR_ARG for NULL. Cost: one validation and one CRC of the struct. */
TOW_CHECKRETURN tow_status_t tow_adv_reconfigure(tow_adv_t *a, const tow_config_t *cfg, tow_cfg_err_t *err);

/* tow_adv_set_input
 * Records a measurement taken at t_ms. A NaN, Inf or out-of-range value is
 * refused: the input fails at once (its last good value is not used until
 * a good one arrives: docs/interface.md), rejected[] is counted, TOW_F_IMPLAUSIBLE
 * shows for stale_ms, and TOW_ERR_RANGE (finite but out of range) or
 * TOW_ERR_ARG (NaN/Inf, bad input id, NULL) returns. */
tow_status_t tow_adv_set_input(tow_adv_t *a, tow_input_t which, float value, uint32_t t_ms);

/* tow_input_plausible
 * Whether tow_adv_set_input would take value for input which under cfg:
 * finite and within the input's plausible range (tow_signals.h's, the
 * scaled ones by cfg's drum length, airspeed limit or working load). For
 * host tools that read what the advisory reads (towid). false for a bad
 * input id or NULL cfg. Cost: a few comparisons. */
bool tow_input_plausible(const tow_config_t *cfg, tow_input_t which, float value);

/* tow_adv_fail_input
 * The sender marked a reading of input `which` at t_ms as not usable (the
 * frame's service code, data type or length; tow_rx_apply calls this): as
 * for a refused value, the input fails at once, its last good value is not
 * used, rejected[] counts it and TOW_F_IMPLAUSIBLE shows for stale_ms.
 * TOW_ERR_ARG for NULL or a bad input id, else TOW_OK. O(1). */
tow_status_t tow_adv_fail_input(tow_adv_t *a, tow_input_t which, uint32_t t_ms);

/* tow_adv_foreign
 * A frame of input `which` at t_ms came from a node that is not its source
 * (tow_rx_apply decides, docs/interface.md, Sources): TOW_F_FOREIGN_SOURCE shows for
 * stale_ms. fail: two nodes are sending it (a conflict): the input also
 * fails at once, its last good value not used until a good reading of its
 * source arrives. TOW_ERR_ARG for NULL or a bad input id, else TOW_OK. O(1). */
tow_status_t tow_adv_foreign(tow_adv_t *a, tow_input_t which, bool fail, uint32_t t_ms);

/* tow_adv_update
 * Evaluates the advisory at now_ms from the inputs fresh at that time.
 * Always fills *out (command INVALID with its flags when inputs are
 * missing); returns TOW_OK, or TOW_ERR_ARG for NULL. Bounded time: one
 * table scan (tow_long_limits) plus a fixed number of lookups. */
tow_status_t tow_adv_update(tow_adv_t *a, uint32_t now_ms, tow_advisory_t *out);

/* tow_adv_update_partial / tow_adv_complete
 * tow_adv_update in two steps, for a caller that may need only the command:
 * the partial update fills *out and updates the command state exactly as
 * tow_adv_update does, except that out->v_min_mps stays NaN and
 * TOW_F_VMIN_NONE unset; tow_adv_complete(a, out) then adds them to that
 * record, and the pair gives tow_adv_update's record bit for bit. V_min is
 * about a sixth of an update; the daemon's evaluations between scheduled
 * sets are sent only when the command changed (tow_app.h). Call complete
 * before the next update of a (inputs may change in between: V_min uses
 * only the state the partial update computed). complete with nothing owed
 * (after a full update, an update that stopped before the limits, or a
 * second time) changes nothing. Both: TOW_ERR_ARG for NULL, else TOW_OK. */
tow_status_t tow_adv_update_partial(tow_adv_t *a, uint32_t now_ms, tow_advisory_t *out);
tow_status_t tow_adv_complete(tow_adv_t *a, tow_advisory_t *out);

/* Name of a command ("PAY_OUT", ...); "INVALID" for unknown values. */
const char *tow_cmd_name(tow_cmd_t c);

#endif
