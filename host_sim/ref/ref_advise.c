/* ref_advise.c - exact double path of the advisory (see ref_advise.h). */
#include "ref_advise.h"

#include <math.h>

#include "tow_table.h" /* the envelope limits only */

#define SIG_LO ((double)TOW_TBL_SIGMA_LO)
#define SIG_HI ((double)TOW_TBL_SIGMA_HI)

int ref_chain(const tow_config_t *c, double s, double v, double rho, ref_chain_t *o)
{
    if (!(s >= 0 && v > 0 && rho > 0)) return -1;
    double qbar = 0.5 * rho * v * v, m = c->mass_kg;
    double R = (double)c->wire_cd_normal * c->wire_diameter_m * qbar;
    double D = (double)c->cd * qbar * c->ref_area_m2, W = m * 9.80665;
    double T = sqrt(W * W + D * D), tau2 = m / R, tau = sqrt(tau2);
    double hrvs = 0.5 * rho * v * c->ref_area_m2, L = c->ref_length_m, B = c->pitch_inertia_kgm2;
    o->tan_phi = D / W;
    o->phi_rad = atan(D / W);
    o->tension_n = T;
    o->c_m = T / R;
    o->sigma = s / o->c_m;
    o->body.k_d = D / (m * v) * tau;
    o->body.z_w = hrvs * c->czw / m * tau;
    o->body.m_q = -hrvs * L * L * c->cmq / B * tau;
    o->body.mu_mw = -v * hrvs * L * c->cma / B * tau2;
    return 0;
}

static bool ok51(double phi, double sigma, const ref_body_t *b, double need)
{
    ref_wire_t w;
    ref_wire_from_sigma(phi, sigma, &w);
    return b->mu_mw >= need * ref_rhs51(&w, b);
}

static bool pred(int which, double phi, double sigma, const ref_body_t *b, double need)
{
    return which ? ref_long_stable(phi, sigma, b) : ok51(phi, sigma, b, need);
}

static double last_crossing(int which, double phi, const ref_body_t *b, double need, int n)
{
    double u0 = log(SIG_LO), u1 = log(SIG_HI);
    if (!pred(which, phi, SIG_HI, b, need)) return INFINITY;
    for (int i = n - 1; i >= 0; --i) {
        double ua = u0 + (u1 - u0) * i / n;
        if (!pred(which, phi, exp(ua), b, need)) {
            double lo = ua, hi = u0 + (u1 - u0) * (i + 1) / n;
            for (int k = 0; k < 60; ++k) {
                double mid = 0.5 * (lo + hi);
                if (pred(which, phi, exp(mid), b, need))
                    hi = mid;
                else
                    lo = mid;
            }
            return exp(hi);
        }
    }
    return NAN;
}

void ref_long_limits(double phi_rad, const ref_body_t *b, double margin, int n, double *s51,
                    double *sex)
{
    *s51 = last_crossing(0, phi_rad, b, 1.0 + margin, n);
    *sex = last_crossing(1, phi_rad, b, 1.0 + margin, n);
}

static double lat_sigma(const ref_chain_t *ch, double beta)
{
    return ref_sigma_of_beta(ch->phi_rad, beta);
}

static bool stable_at(const tow_config_t *c, double s, double v, double rho)
{
    ref_chain_t ch;
    ref_wire_t w;
    if (ref_chain(c, s, v, rho, &ch) != 0 || ch.sigma < SIG_LO || ch.sigma > SIG_HI ||
        ch.phi_rad * 180.0 / M_PI > (double)TOW_TBL_PHI_MAX_DEG)
        return false;
    ref_wire_from_sigma(ch.phi_rad, ch.sigma, &w);
    return ch.body.mu_mw >= (1.0 + c->margin) * ref_rhs51(&w, &ch.body) &&
           ref_long_stable(ch.phi_rad, ch.sigma, &ch.body) && ref_lat_stable(ch.phi_rad, ch.sigma, &ch.body);
}

int ref_advise(const tow_config_t *c, double s, double v, double rho, ref_advice_t *o)
{
    ref_chain_t *ch = &o->ch;
    if (ref_chain(c, s, v, rho, ch) != 0) return -1;
    if (ch->phi_rad * 180.0 / M_PI > (double)TOW_TBL_PHI_MAX_DEG) return -1;
    const ref_body_t *b = &ch->body;
    double cc = ch->c_m;
    ref_long_limits(ch->phi_rad, b, c->margin, 3000, &o->sigma51, &o->sigma_exact);
    o->s_min51_m = o->sigma51 * cc;
    o->s_min_exact_m = o->sigma_exact * cc;
    o->s_min_lateral_m = o->s_max_lateral_m = NAN;
    {
        double a = b->z_w + b->m_q, mu = b->mu_mw, kd = b->k_d, zw = b->z_w, mq = b->m_q;
        double qa = mq * zw;
        double qb = a * ((mu + zw * mq) * mq + mu * kd) - 2 * mq * mu * kd - mu * a * a;
        double qc = a * (mu + zw * mq) * mu * kd - mu * mu * kd * kd;
        double d = qb * qb - 4 * qa * qc;
        if (qa > 0 && d > 0) {
            double qq = -0.5 * (qb + copysign(sqrt(d), qb));
            double g1 = fmin(qq / qa, qc / qq), g2 = fmax(qq / qa, qc / qq);
            if (g2 > 0) {
                if (g1 > 0)
                    o->s_min_lateral_m = lat_sigma(ch, 1.0 / g1) * cc;
                else
                    o->s_max_lateral_m = lat_sigma(ch, 1.0 / g2) * cc;
            }
        }
    }
    double smin = fmax(SIG_LO * cc, c->min_length_m);
    if (o->s_min51_m > smin) smin = o->s_min51_m;
    if (o->s_min_exact_m > smin) smin = o->s_min_exact_m;
    if (o->s_min_lateral_m > smin) smin = o->s_min_lateral_m;
    double smax = fmin(SIG_HI * cc, c->drum_length_m);
    if (c->wire_mass_per_m_kg > 0) smax = fmin(smax, (double)c->light_wire_fraction * c->mass_kg / c->wire_mass_per_m_kg);
    if (o->s_max_lateral_m < smax) smax = o->s_max_lateral_m;
    o->s_min_m = smin;
    o->s_max_m = smax;
    o->margin = NAN;
    o->exact_stable = false;
    o->p_l_s = o->p_a_s = o->p_b_s = NAN;
    if (ch->sigma >= SIG_LO && ch->sigma <= SIG_HI) {
        ref_wire_t w;
        ref_wire_from_sigma(ch->phi_rad, ch->sigma, &w);
        o->margin = b->mu_mw / ref_rhs51(&w, b) - 1.0;
        o->exact_stable = ref_long_stable(ch->phi_rad, ch->sigma, b) && ref_lat_stable(ch->phi_rad, ch->sigma, b);
        double k = 2 * M_PI * sqrt(cc / 9.80665), cp = cos(ch->phi_rad);
        o->p_l_s = k * sqrt(w.beta);
        o->p_a_s = k * sqrt(cp / w.A);
        o->p_b_s = k * sqrt(cp / w.B);
    }
    /* V_min, the lowest airspeed at which the length is stable by (51),
     * (39) and (61): scan up from tas_min in 0.1 m/s to the first stable
     * airspeed, bisect. No assumption that stability, once reached, holds
     * on to tas_max (a body whose exact limit rises again at high speed). */
    o->v_min_mps = NAN;
    double vh = c->tas_max_mps, vl = fmax(c->tas_min_mps, 0.5);
    if (stable_at(c, s, vl, rho)) {
        o->v_min_mps = vl;
    } else {
        for (double vv = vl + 0.1; vv <= vh; vv += 0.1) {
            if (stable_at(c, s, vv, rho)) {
                double lo = vv - 0.1, hi = vv;
                for (int k = 0; k < 50; ++k) {
                    double mid = 0.5 * (lo + hi);
                    if (stable_at(c, s, mid, rho))
                        hi = mid;
                    else
                        lo = mid;
                }
                o->v_min_mps = hi;
                break;
            }
        }
    }
    return 0;
}
