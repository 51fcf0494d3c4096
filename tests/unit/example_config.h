/* example_config.h - the example body (R&M 1312's typical coefficients, README)
 * as a tow_config_t, shared by the tests. */
#ifndef EXAMPLE_CONFIG_H
#define EXAMPLE_CONFIG_H

#include "tow_config.h"

static inline void example_config(tow_config_t *c)
{
    tow_config_defaults(c);
    c->mass_kg = 20.0f;
    c->pitch_inertia_kgm2 = 1.8f;
    c->ref_area_m2 = 0.05f;
    c->ref_length_m = 1.2f;
    c->cd = 0.34f;
    c->czw = 3.4f;
    c->cma = -0.54f;
    c->cmq = -0.64f;
    c->wire_diameter_m = 0.003f;
    c->wire_cd_normal = 1.2f;
    c->wire_mass_per_m_kg = 0.02f;
    c->wire_working_load_n = 2000.0f;
    c->drum_length_m = 600.0f;
    c->min_length_m = 10.0f;
    c->ground_clearance_m = 50.0f;
    c->light_wire_fraction = 0.5f;
    c->margin = 0.0f;
    c->rate_hz = 10.0f;
    c->stale_ms = 500.0f;
    c->hysteresis_m = 2.0f;
}

#endif
