/* ref_advise.h - the exact double path of the whole advisory (host only).
 *
 * Same definitions as firmware/tow_advisor.c, computed without tables:
 * wire coefficients from ref_exact.c, limits by dense scans in sigma (the
 * last crossing) refined by bisection to 1e-12, the lateral band in closed
 * form, V_min by a dense scan in airspeed. The tests and `make bench` use it
 * as the reference for the float table path.
 */
#ifndef REF_ADVISE_H
#define REF_ADVISE_H

#include <stdbool.h>

#include "tow_config.h"
#include "ref_exact.h"

typedef struct {
    double phi_rad, c_m, sigma, tension_n, tan_phi;
    ref_body_t body;
} ref_chain_t;

typedef struct {
    ref_chain_t ch;
    double sigma51, sigma_exact;     /* NaN: holds over the envelope; INF: never */
    double s_min51_m, s_min_exact_m, s_min_lateral_m, s_max_lateral_m;
    double s_min_m, s_max_m;         /* without ground clearance (no radio height) */
    double margin;                   /* mu m_w / RHS(51) - 1 at s */
    bool exact_stable;
    double v_min_mps;
    double p_l_s, p_a_s, p_b_s;
} ref_advice_t;

/* measurements to the chain, in double; -1 on bad input */
int ref_chain(const tow_config_t *cfg, double cable_m, double tas_mps, double rho, ref_chain_t *o);

/* lower limits in sigma at phi for body b: scan n points of ln sigma over
 * the envelope from the top down, then bisect; margin applies to (51). */
void ref_long_limits(double phi_rad, const ref_body_t *b, double margin, int n,
                    double *sigma51, double *sigma_exact);

/* The whole advisory (limits, margin, exact check, periods, V_min) without
 * radio height; returns -1 on bad input or phi beyond the envelope. */
int ref_advise(const tow_config_t *cfg, double cable_m, double tas_mps, double rho,
              ref_advice_t *o);

#endif
