/* tow_config.c - configuration defaults and validation. */
#include "tow_config.h"


/* 0 (unbound) or a whole node-ID 1 .. 255 */
static bool node_ok(float n)
{
    return n == 0.0f || (n >= 1.0f && n <= 255.0f && (float)(int32_t)n == n);
}

void tow_config_defaults(tow_config_t *cfg)
{
    if (cfg != NULL) {
        cfg->mass_kg = cfg->pitch_inertia_kgm2 = cfg->ref_area_m2 = cfg->ref_length_m = NAN;
        cfg->cd = cfg->czw = cfg->cma = cfg->cmq = NAN;
        cfg->wire_diameter_m = cfg->wire_cd_normal = NAN;
        cfg->wire_mass_per_m_kg = cfg->wire_working_load_n = NAN;
        cfg->drum_length_m = cfg->min_length_m = cfg->ground_clearance_m = NAN;
        cfg->light_wire_fraction = NAN;
        cfg->margin = cfg->rate_hz = cfg->stale_ms = cfg->hysteresis_m = NAN;
        cfg->allow_isa = true;
        cfg->tas_min_mps = 0.0f;
        cfg->tas_max_mps = 200.0f;
        cfg->tension_low_fraction = 0.5f;
        cfg->tension_low_ms = 1000.0f;
        cfg->tension_tolerance = 0.25f;
        cfg->tension_persist_ms = 5000.0f;
        cfg->tension_accuracy_n = 0.0f;
        cfg->tol_cd = cfg->tol_czw = cfg->tol_cma = cfg->tol_cmq = cfg->tol_inertia = 0.0f;
        for (int32_t i = 0; i < TOW_CFG_INPUTS; ++i) cfg->node_in[i] = 0.0f;
        cfg->node_id = 0.0f;
    }
}

tow_cfg_err_t tow_config_validate(const tow_config_t *c)
{
    tow_cfg_err_t e = TOW_CFG_OK;
    if (c == NULL) {
        e = TOW_CFG_NOT_FINITE;
    } else {
        const float all[] = {c->mass_kg, c->pitch_inertia_kgm2, c->ref_area_m2, c->ref_length_m,
                             c->cd, c->czw, c->cma, c->cmq, c->wire_diameter_m,
                             c->wire_cd_normal, c->wire_mass_per_m_kg, c->wire_working_load_n,
                             c->drum_length_m, c->min_length_m, c->ground_clearance_m,
                             c->light_wire_fraction, c->margin, c->rate_hz, c->stale_ms,
                             c->hysteresis_m, c->tas_min_mps, c->tas_max_mps,
                             c->tension_low_fraction, c->tension_low_ms, c->tension_tolerance,
                             c->tension_persist_ms, c->tension_accuracy_n, c->tol_cd, c->tol_czw,
                             c->tol_cma, c->tol_cmq, c->tol_inertia};
        size_t i;
        for (i = 0; i < sizeof all / sizeof all[0]; ++i) {
            if (!tow_finite(all[i])) e = TOW_CFG_NOT_FINITE;
        }
        /* the first failing check wins; the chain reads top to bottom */
        if (e != TOW_CFG_OK) {
        } else if (!(c->mass_kg > 0.0f)) {
            e = TOW_CFG_MASS;
        } else if (!(c->pitch_inertia_kgm2 > 0.0f)) {
            e = TOW_CFG_INERTIA;
        } else if (!(c->ref_area_m2 > 0.0f)) {
            e = TOW_CFG_REF_AREA;
        } else if (!(c->ref_length_m > 0.0f)) {
            e = TOW_CFG_REF_LENGTH;
        } else if (!(c->cd > 0.0f)) {
            e = TOW_CFG_CD;
        } else if (!(c->czw > 0.0f)) {
            e = TOW_CFG_CZW;
        } else if (!(c->cma < 0.0f)) {
            e = TOW_CFG_CMA_UNSTABLE;
        } else if (!(c->cmq < 0.0f)) {
            e = TOW_CFG_CMQ;
        } else if (!(c->wire_diameter_m > 0.0f)) {
            e = TOW_CFG_DIAMETER;
        } else if (!(c->wire_cd_normal > 0.0f)) {
            e = TOW_CFG_CD_NORMAL;
        } else if (!(c->wire_mass_per_m_kg >= 0.0f)) {
            e = TOW_CFG_WIRE_MASS;
        } else if (!(c->wire_working_load_n > 0.0f)) {
            e = TOW_CFG_WORKING_LOAD;
        } else if (!(c->drum_length_m > 0.0f)) {
            e = TOW_CFG_DRUM;
        } else if (!(c->min_length_m >= 0.0f && c->min_length_m < c->drum_length_m)) {
            e = TOW_CFG_MIN_LENGTH;
        } else if (!(c->ground_clearance_m >= 0.0f)) {
            e = TOW_CFG_CLEARANCE;
        } else if (!(c->light_wire_fraction > 0.0f && c->light_wire_fraction <= 1.0f)) {
            e = TOW_CFG_LIGHT_WIRE;
        } else if (!(c->margin >= 0.0f && c->margin <= 10.0f)) {
            e = TOW_CFG_MARGIN;
        } else if (!(c->rate_hz > 0.0f && c->rate_hz <= 1000.0f)) {
            e = TOW_CFG_RATE;
        } else if (!(c->stale_ms >= 1.0f && c->stale_ms <= 60000.0f)) {
            e = TOW_CFG_STALE;
        } else if (!(c->hysteresis_m >= 0.0f && c->hysteresis_m < c->drum_length_m)) {
            e = TOW_CFG_HYSTERESIS;
        } else if (!(c->tas_min_mps >= 0.0f && c->tas_max_mps > c->tas_min_mps)) {
            e = TOW_CFG_TAS_RANGE;
        } else if (!(c->tension_low_fraction > 0.0f && c->tension_low_fraction < 1.0f)) {
            e = TOW_CFG_TENSION_LOW_FRACTION;
        } else if (!(c->tension_low_ms >= 0.0f && c->tension_low_ms <= 60000.0f)) {
            e = TOW_CFG_TENSION_LOW_MS;
        } else if (!(c->tension_tolerance > 0.0f && c->tension_tolerance <= 10.0f)) {
            e = TOW_CFG_TENSION_TOLERANCE;
        } else if (!(c->tension_persist_ms >= 0.0f && c->tension_persist_ms <= 600000.0f)) {
            e = TOW_CFG_TENSION_PERSIST_MS;
        } else if (!(c->tension_accuracy_n >= 0.0f)) {
            e = TOW_CFG_TENSION_ACCURACY;
        } else if (!(c->tol_cd >= 0.0f && c->tol_cd < 0.5f)) {
            e = TOW_CFG_TOL_CD;
        } else if (!(c->tol_czw >= 0.0f && c->tol_czw < 0.5f)) {
            e = TOW_CFG_TOL_CZW;
        } else if (!(c->tol_cma >= 0.0f && c->tol_cma < 0.5f)) {
            e = TOW_CFG_TOL_CMA;
        } else if (!(c->tol_cmq >= 0.0f && c->tol_cmq < 0.5f)) {
            e = TOW_CFG_TOL_CMQ;
        } else if (!(c->tol_inertia >= 0.0f && c->tol_inertia < 0.5f)) {
            e = TOW_CFG_TOL_INERTIA;
        } else {
            bool nodes = node_ok(c->node_id);
            for (i = 0; i < (size_t)TOW_CFG_INPUTS; ++i) nodes = nodes && node_ok(c->node_in[i]);
            e = nodes ? TOW_CFG_OK : TOW_CFG_NODE;
        }
    }
    return e;
}

const char *tow_config_error_text(tow_cfg_err_t err)
{
    static const char *const err_text[TOW_CFG_COUNT] = {
        "ok",
        "a required value is missing, NaN or infinite",
        "mass_kg must be > 0",
        "pitch_inertia_kgm2 must be > 0",
        "ref_area_m2 must be > 0",
        "ref_length_m must be > 0",
        "cd must be > 0",
        "czw must be > 0",
        "cma must be < 0 (cma >= 0: body is statically unstable)",
        "cmq must be < 0 (cmq >= 0: body has no pitch damping)",
        "diameter_m must be > 0",
        "cd_normal must be > 0",
        "mass_per_m_kg must be >= 0",
        "working_load_n must be > 0",
        "drum_length_m must be > 0",
        "min_length_m must be >= 0 and below drum_length_m",
        "ground_clearance_m must be >= 0",
        "light_wire_fraction must be in (0, 1]",
        "margin must be in [0, 10]",
        "rate_hz must be in (0, 1000]",
        "stale_ms must be in [1, 60000]",
        "hysteresis_m must be >= 0 and below drum_length_m",
        "tas_min_mps must be >= 0 and below tas_max_mps",
        "tension_low_fraction must be in (0, 1)",
        "tension_low_ms must be in [0, 60000]",
        "tension_tolerance must be in (0, 10]",
        "tension_persist_ms must be in [0, 600000]",
        "tension_accuracy_n must be >= 0 (0: 2 % of working_load_n)",
        "the cd tolerance must be in [0, 0.5)",
        "the czw tolerance must be in [0, 0.5)",
        "the cma tolerance must be in [0, 0.5)",
        "the cmq tolerance must be in [0, 0.5)",
        "the pitch_inertia tolerance must be in [0, 0.5)",
        "a node-ID must be a whole number in [1, 255]",
    };

    const char *t = "unknown configuration error";
    if ((unsigned)err < (unsigned)TOW_CFG_COUNT) t = err_text[err];
    return t;
}
