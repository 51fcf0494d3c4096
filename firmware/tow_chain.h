/* tow_chain.h - from measured cable length, airspeed and density to the
 * wire shape parameters and the non-dimensional body coefficients (the paper, docs/design.md,
 * paper eqs (1), (3), (7), (24), (36)).
 */
#ifndef TOW_CHAIN_H
#define TOW_CHAIN_H

#include "tow_config.h"
#include "tow_port.h"

/* Non-dimensional body coefficients (36); x_u = 2 k_D. */
typedef struct {
    float k_d;   /* D/(m V) sqrt(m/R) */
    float z_w;   /* -(Z_w/m) sqrt(m/R) */
    float m_q;   /* -(M_q/B) sqrt(m/R) */
    float mu_mw; /* -(V M_w/B)(m/R) */
} tow_body_nd_t;

typedef struct {
    float cable_m, tas_mps, rho_kgm3; /* the inputs */
    float r_npm;      /* R = k_R d rho V^2, wire normal drag per metre, N/m */
    float drag_n;     /* body drag D = cd 1/2 rho V^2 S_ref */
    float weight_n;   /* W = m g */
    float tension_n;  /* T = sqrt(W^2 + D^2), constant along a light wire */
    float tan_phi, sin_phi, cos_phi, phi_rad; /* tan phi = D / W (7) */
    float c_m;        /* c = T / R (3) */
    float sigma;      /* s / c */
    float tau_s;      /* unit of time sqrt(m / R) (24), seconds */
    tow_body_nd_t body;
} tow_chain_t;

/* tow_chain_eval
 * cfg: validated configuration (tow_config_validate == TOW_CFG_OK).
 * cable_m >= 0, tas_mps > 0, rho_kgm3 > 0, all finite.
 * Returns TOW_OK and fills *out; TOW_ERR_ARG for NULL or non-finite input,
 * TOW_ERR_RANGE for cable_m < 0, tas_mps <= 0 or rho_kgm3 <= 0, and also
 * when the derived quantities are not finite and positive (c, tau, k_D,
 * z_w, m_q, mu m_w: a dynamic pressure that underflows, e.g. an airspeed
 * of 1e-34 m/s, found by fuzzing); then *out is all NaN. O(1): one sqrtf,
 * one atanf, no loops. */
TOW_CHECKRETURN tow_status_t tow_chain_eval(const tow_config_t *cfg, float cable_m, float tas_mps,
                            float rho_kgm3, tow_chain_t *out);

/* tow_chain_tas_for_sigma
 * The airspeed at which the present cable_m would have s/c = sigma at
 * density rho (closed form: sigma = s k V^2 / sqrt(W^2 + K^2 V^4)). NaN when
 * no airspeed reaches that sigma (sigma >= s k_R d / (cd S / 2), the
 * high-speed limit) or on bad input. O(1). */
float tow_chain_tas_for_sigma(const tow_config_t *cfg, float cable_m, float rho_kgm3,
                              float sigma);

#endif
