/* tow_config.c - configuration defaults and validation. */
#include "tow_config.h"


/* 0 (unbound) or a whole node-ID 1 .. 255 */
static bool node_ok(float n)
{
    return n == 0.0f || (n >= 1.0f && n <= 255.0f && (float)(int32_t)n == n);
}

/* ---- the list's expansions ---- */

/* a default: NaN for a required key (a loader tells it was never set) */
#define TOW_CFG_DEF_REQ(f, v) (f) = NAN
#define TOW_CFG_DEF_OPT(f, v) (f) = (v)
#define TOW_CFG_SET_F(c, field, need, v) TOW_CFG_DEF_##need((c)->field, (float)(v));
#define TOW_CFG_SET_N(c, field, need, v) TOW_CFG_DEF_##need((c)->field, (float)(v));
#define TOW_CFG_SET_B(c, field, need, v) TOW_CFG_DEF_##need((c)->field, (v));
#define TOW_CFG_SET_T(c, field, need, v)

void tow_config_defaults(tow_config_t *cfg)
{
    if (cfg != NULL) {
#define TOW_X_CFG_DEF(sec, key, field, type, unit, need, deflt, check, lo, hi, err, first, text, meaning) \
    TOW_CFG_SET_##type(cfg, field, need, deflt)
        TOW_CONFIG_LIST(TOW_X_CFG_DEF)
#undef TOW_X_CFG_DEF
    }
}

/* the range checks of the list, on v (c the configuration, for BELOW and ABOVE) */
#define TOW_CFG_OK_GT(c, v, lo, hi) ((v) > (float)(lo))
#define TOW_CFG_OK_GE(c, v, lo, hi) ((v) >= (float)(lo))
#define TOW_CFG_OK_LT(c, v, lo, hi) ((v) < (float)(lo))
#define TOW_CFG_OK_OC(c, v, lo, hi) ((v) > (float)(lo) && (v) <= (float)(hi))
#define TOW_CFG_OK_OO(c, v, lo, hi) ((v) > (float)(lo) && (v) < (float)(hi))
#define TOW_CFG_OK_CC(c, v, lo, hi) ((v) >= (float)(lo) && (v) <= (float)(hi))
#define TOW_CFG_OK_CO(c, v, lo, hi) ((v) >= (float)(lo) && (v) < (float)(hi))
#define TOW_CFG_OK_BELOW(c, v, lo, hi) ((v) >= 0.0f && (v) < (c)->lo)
#define TOW_CFG_OK_ABOVE(c, v, lo, hi) ((v) > (c)->lo)
#define TOW_CFG_OK_NODE(c, v, lo, hi) node_ok(v)
/* every float must be finite first (NaN: a required key never set) */
#define TOW_CFG_FIN_F(c, field) && tow_finite((c)->field)
#define TOW_CFG_FIN_N(c, field)
#define TOW_CFG_FIN_B(c, field)
#define TOW_CFG_FIN_T(c, field)
/* B and T rows have no range (NONE) and no field of this struct (T) */
#define TOW_CFG_CHECK_F(c, field, check, lo, hi, err) \
    if ((e == TOW_CFG_OK) && !TOW_CFG_OK_##check(c, (c)->field, lo, hi)) e = TOW_CFG_##err;
#define TOW_CFG_CHECK_N(c, field, check, lo, hi, err) TOW_CFG_CHECK_F(c, field, check, lo, hi, err)
#define TOW_CFG_CHECK_B(c, field, check, lo, hi, err)
#define TOW_CFG_CHECK_T(c, field, check, lo, hi, err)

tow_cfg_err_t tow_config_validate(const tow_config_t *c)
{
    tow_cfg_err_t e = TOW_CFG_OK;
    if (c == NULL) {
        e = TOW_CFG_NOT_FINITE;
    } else {
#define TOW_X_CFG_FIN(sec, key, field, type, unit, need, deflt, check, lo, hi, err, first, text, meaning) \
    TOW_CFG_FIN_##type(c, field)
        const bool finite = true TOW_CONFIG_LIST(TOW_X_CFG_FIN);
#undef TOW_X_CFG_FIN
        if (!finite) e = TOW_CFG_NOT_FINITE;
        /* the first failing check wins, in the list's order */
#define TOW_X_CFG_CHK(sec, key, field, type, unit, need, deflt, check, lo, hi, err, first, text, meaning) \
    TOW_CFG_CHECK_##type(c, field, check, lo, hi, err)
        TOW_CONFIG_LIST(TOW_X_CFG_CHK)
#undef TOW_X_CFG_CHK
    }
    return e;
}

#define TOW_CFG_TEXT_Y(t) t,
#define TOW_CFG_TEXT_N(t)

const char *tow_config_error_text(tow_cfg_err_t err)
{
    static const char *const err_text[TOW_CFG_COUNT] = {
        "ok",
        "a required value is missing, NaN or infinite",
#define TOW_X_CFG_TEXT(sec, key, field, type, unit, need, deflt, check, lo, hi, err, first, text, meaning) \
    TOW_CFG_TEXT_##first(text)
        TOW_CONFIG_LIST(TOW_X_CFG_TEXT)
#undef TOW_X_CFG_TEXT
    };

    const char *t = "unknown configuration error";
    if ((unsigned)err < (unsigned)TOW_CFG_COUNT) t = err_text[err];
    return t;
}
