/* same_record.h - two advisory records equal field for field, floats by
 * their bits (NaN equal to NaN): for tests that claim "bit for bit". */
#ifndef SAME_RECORD_H
#define SAME_RECORD_H

#include <string.h>

#include "tow_advisor.h"

static inline bool same_record(const tow_advisory_t *x, const tow_advisory_t *y)
{
    const float fx[] = {x->cable_m, x->tas_mps, x->rho_kgm3, x->phi_deg, x->c_m, x->sigma, x->tension_n,
                        x->s_min_m, x->s_max_m, x->margin, x->v_min_mps, x->p_b_s, x->p_a_s, x->p_l_s,
                        x->s_min51_m, x->s_min_exact_m, x->s_min_lateral_m, x->s_max_lateral_m,
                        x->s_max_drum_m, x->s_max_ground_m, x->s_max_light_m, x->s_max_envelope_m,
                        x->s_min_envelope_m};
    const float fy[] = {y->cable_m, y->tas_mps, y->rho_kgm3, y->phi_deg, y->c_m, y->sigma, y->tension_n,
                        y->s_min_m, y->s_max_m, y->margin, y->v_min_mps, y->p_b_s, y->p_a_s, y->p_l_s,
                        y->s_min51_m, y->s_min_exact_m, y->s_min_lateral_m, y->s_max_lateral_m,
                        y->s_max_drum_m, y->s_max_ground_m, y->s_max_light_m, y->s_max_envelope_m,
                        y->s_min_envelope_m};
    return x->t_ms == y->t_ms && x->command == y->command && x->flags == y->flags &&
           x->exact_stable == y->exact_stable && memcmp(fx, fy, sizeof fx) == 0;
}

#endif
