/* tow_chain.c - measurements to non-dimensional quantities. */
#include "tow_chain.h"

#include "tow_math.h"

tow_status_t tow_chain_eval(const tow_config_t *cfg, float cable_m, float tas_mps,
                            float rho_kgm3, tow_chain_t *out)
{
    tow_status_t st = TOW_OK;
    if (cfg == NULL || out == NULL || !tow_finite(cable_m) || !tow_finite(tas_mps) ||
        !tow_finite(rho_kgm3)) {
        st = TOW_ERR_ARG;
    } else if (cable_m < 0.0f || tas_mps <= 0.0f || rho_kgm3 <= 0.0f) {
        st = TOW_ERR_RANGE;
    } else {
        const float qbar = 0.5f * rho_kgm3 * tas_mps * tas_mps; /* dynamic pressure, Pa */
        const float m = cfg->mass_kg;
        const float half_rho_v_s = 0.5f * rho_kgm3 * tas_mps * cfg->ref_area_m2;
        float tau2;
        out->cable_m = cable_m;
        out->tas_mps = tas_mps;
        out->rho_kgm3 = rho_kgm3;
        /* R = k_R d rho V^2 with k_R = cd_normal / 2: the config's 1/2 rho V^2 convention */
        out->r_npm = cfg->wire_cd_normal * cfg->wire_diameter_m * qbar;
        out->drag_n = cfg->cd * qbar * cfg->ref_area_m2;
        out->weight_n = m * TOW_G_MPS2;
        out->tension_n = sqrtf(out->weight_n * out->weight_n + out->drag_n * out->drag_n);
        out->tan_phi = out->drag_n / out->weight_n;
        out->sin_phi = out->drag_n / out->tension_n;
        out->cos_phi = out->weight_n / out->tension_n;
        out->phi_rad = tow_atan(out->tan_phi);
        out->c_m = out->tension_n / out->r_npm;
        out->sigma = cable_m / out->c_m;
        tau2 = m / out->r_npm;
        out->tau_s = sqrtf(tau2);
        /* (36) with Z_w = -1/2 rho V S czw, M_q = 1/2 rho V S L^2 cmq,
         * M_w = 1/2 rho V S L cma */
        out->body.k_d = out->drag_n / (m * tas_mps) * out->tau_s;
        out->body.z_w = half_rho_v_s * cfg->czw / m * out->tau_s;
        out->body.m_q = -half_rho_v_s * cfg->ref_length_m * cfg->ref_length_m * cfg->cmq /
                        cfg->pitch_inertia_kgm2 * out->tau_s;
        out->body.mu_mw = -tas_mps * half_rho_v_s * cfg->ref_length_m * cfg->cma /
                          cfg->pitch_inertia_kgm2 * tau2;
        /* a valid configuration gives positive values unless the products
         * under- or overflow: then the model has nothing to say */
        if (!(out->r_npm > 0.0f) || !tow_finite(out->c_m) || !tow_finite(out->tau_s) ||
            !(out->body.k_d > 0.0f) || !tow_finite(out->body.k_d) || !tow_finite(out->body.z_w) ||
            !tow_finite(out->body.m_q) || !(out->body.mu_mw > 0.0f) || !tow_finite(out->body.mu_mw)) {
            st = TOW_ERR_RANGE;
        }
    }
    if (st != TOW_OK && out != NULL) {
        out->cable_m = out->tas_mps = out->rho_kgm3 = out->r_npm = NAN;
        out->drag_n = out->weight_n = out->tension_n = NAN;
        out->tan_phi = out->sin_phi = out->cos_phi = out->phi_rad = NAN;
        out->c_m = out->sigma = out->tau_s = NAN;
        out->body.k_d = out->body.z_w = out->body.m_q = out->body.mu_mw = NAN;
    }
    return st;
}

float tow_chain_tas_for_sigma(const tow_config_t *cfg, float cable_m, float rho_kgm3,
                              float sigma)
{
    float v = NAN;
    if (cfg != NULL && tow_finite(cable_m) && tow_finite(rho_kgm3) && tow_finite(sigma) &&
        cable_m > 0.0f && rho_kgm3 > 0.0f && sigma > 0.0f) {
        /* with x = V^2: R = k x, D = K x, T = sqrt(W^2 + K^2 x^2),
         * sigma = s k x / T  =>  x = sigma W / sqrt(s^2 k^2 - sigma^2 K^2) */
        const float k = 0.5f * rho_kgm3 * cfg->wire_cd_normal * cfg->wire_diameter_m;
        const float kk = 0.5f * rho_kgm3 * cfg->cd * cfg->ref_area_m2;
        const float w = cfg->mass_kg * TOW_G_MPS2;
        const float sk = cable_m * k, sg = sigma * kk;
        const float den = (sk - sg) * (sk + sg);
        if (den > 0.0f) v = sqrtf(sigma * w / sqrtf(den));
    }
    return v;
}
