/* test_config.c - configuration validation: every error code from a bad
 * value of its field, and the defaults. */
#include "tcheck.h"

#include <string.h>

#include "example_config.h"
#include "tow_advisor.h"

typedef struct {
    size_t off;     /* field offset in tow_config_t */
    float bad;      /* a value that must be refused */
    tow_cfg_err_t want;
} bad_t;

#define F(name) offsetof(tow_config_t, name)

static const bad_t rows[] = {
    {F(mass_kg), 0.0f, TOW_CFG_MASS},
    {F(mass_kg), -20.0f, TOW_CFG_MASS},
    {F(pitch_inertia_kgm2), 0.0f, TOW_CFG_INERTIA},
    {F(ref_area_m2), -0.05f, TOW_CFG_REF_AREA},
    {F(ref_length_m), 0.0f, TOW_CFG_REF_LENGTH},
    {F(cd), 0.0f, TOW_CFG_CD},
    {F(czw), -3.4f, TOW_CFG_CZW},
    {F(cma), 0.0f, TOW_CFG_CMA_UNSTABLE},
    {F(cma), 0.54f, TOW_CFG_CMA_UNSTABLE},
    {F(cmq), 0.0f, TOW_CFG_CMQ},
    {F(wire_diameter_m), 0.0f, TOW_CFG_DIAMETER},
    {F(wire_cd_normal), 0.0f, TOW_CFG_CD_NORMAL},
    {F(wire_mass_per_m_kg), -0.01f, TOW_CFG_WIRE_MASS},
    {F(wire_working_load_n), 0.0f, TOW_CFG_WORKING_LOAD},
    {F(drum_length_m), 0.0f, TOW_CFG_DRUM},
    {F(min_length_m), -1.0f, TOW_CFG_MIN_LENGTH},
    {F(min_length_m), 600.0f, TOW_CFG_MIN_LENGTH},
    {F(ground_clearance_m), -5.0f, TOW_CFG_CLEARANCE},
    {F(light_wire_fraction), 0.0f, TOW_CFG_LIGHT_WIRE},
    {F(light_wire_fraction), 1.5f, TOW_CFG_LIGHT_WIRE},
    {F(margin), -0.1f, TOW_CFG_MARGIN},
    {F(margin), 11.0f, TOW_CFG_MARGIN},
    {F(rate_hz), 0.0f, TOW_CFG_RATE},
    {F(rate_hz), 2000.0f, TOW_CFG_RATE},
    {F(stale_ms), 0.5f, TOW_CFG_STALE},
    {F(stale_ms), 1e6f, TOW_CFG_STALE},
    {F(hysteresis_m), -1.0f, TOW_CFG_HYSTERESIS},
    {F(hysteresis_m), 700.0f, TOW_CFG_HYSTERESIS},
    {F(tas_min_mps), -1.0f, TOW_CFG_TAS_RANGE},
    {F(tas_max_mps), 0.0f, TOW_CFG_TAS_RANGE},
    {F(mass_kg), NAN, TOW_CFG_NOT_FINITE},
    {F(cma), INFINITY, TOW_CFG_NOT_FINITE},
    {F(margin), -INFINITY, TOW_CFG_NOT_FINITE},
    {F(node_in[TOW_IN_TAS]), 10.5f, TOW_CFG_NODE},
    {F(node_in[TOW_IN_PAYOUT_RATE]), 256.0f, TOW_CFG_NODE},
    {F(node_in[TOW_IN_CABLE]), -1.0f, TOW_CFG_NODE},
    {F(node_in[TOW_IN_SAT]), NAN, TOW_CFG_NODE},
    {F(node_id), 0.5f, TOW_CFG_NODE},
};

static void test_example_is_valid(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    assert_int_equal(tow_config_validate(&c), TOW_CFG_OK);
    assert_int_equal(tow_config_validate(NULL), TOW_CFG_NOT_FINITE);
}

static void test_each_bad_value(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; ++i) {
        tow_config_t c;
        example_config(&c);
        memcpy((char *)&c + rows[i].off, &rows[i].bad, sizeof(float));
        tow_cfg_err_t e = tow_config_validate(&c);
        if (e != rows[i].want) {
            print_error("row %zu: value %g gave %d (%s), want %d (%s)\n", i, (double)rows[i].bad,
                        e, tow_config_error_text(e), rows[i].want, tow_config_error_text(rows[i].want));
            fail();
        }
    }
}

static void test_defaults_leave_required_unset(void **state)
{
    (void)state;
    tow_config_t c;
    tow_config_defaults(&c);
    assert_int_equal(tow_config_validate(&c), TOW_CFG_NOT_FINITE);
    assert_true(c.allow_isa);
    assert_true(c.tas_min_mps == 0.0f && c.tas_max_mps == 200.0f);
}

static void test_error_texts(void **state)
{
    (void)state;
    for (int i = 0; i < TOW_CFG_COUNT; ++i) {
        const char *t = tow_config_error_text((tow_cfg_err_t)i);
        assert_non_null(t);
        assert_true(strlen(t) > 1);
        for (int j = 0; j < i; ++j) assert_string_not_equal(t, tow_config_error_text((tow_cfg_err_t)j));
    }
    assert_string_equal(tow_config_error_text((tow_cfg_err_t)99), "unknown configuration error");
    assert_non_null(strstr(tow_config_error_text(TOW_CFG_CMA_UNSTABLE), "statically unstable"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_example_is_valid),
        cmocka_unit_test(test_each_bad_value),
        cmocka_unit_test(test_defaults_leave_required_unset),
        cmocka_unit_test(test_error_texts),
    };
    return cmocka_run_group_tests_name("config", tests, NULL, NULL);
}
