/* towsim - flight logs from a scenario, and time-domain runs of the linear
 * equations of motion (docs/programs.md).
 *
 *   towsim SCENARIO [--candump OUT.log] [--csv OUT.csv] [--config FILE]
 *   towsim --integrate --config FILE --tas V --cable S [--rho R] [--lateral] [--tau T]
 *
 * SCENARIO: the scenario file of tow_scn.h (the one reader towplan shares).
 * With --config the tension (T = sqrt(W^2 + D^2), light wire) is sent too.
 * The payout rate frame is the slope of cable_m.
 *
 * --lumped: the first-principles lumped-mass model of wire and body
 * (tow_lumped.h): --limit prints the lower limit, --cable S the modes,
 * --cable S --integrate (full drag, a wire with mass) a nonlinear run.
 *
 * --integrate: RK4 in the paper's time unit tau of (37) with z_q = 0 in the
 * form of (39) (pitch scaled as zeta' = -mu zeta), or of (57) in the form of
 * (61) with --lateral, for the configured body at V, s (and rho, default
 * 1.225), from a small initial displacement; prints the measured growth
 * rate of the oscillation (slope of ln of the state's norm over the last
 * half) and the largest real part of the polynomial's roots. Exit 0.
 */
#define _GNU_SOURCE
#include <complex.h>
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tow_frames.h"
#include "tow_ini.h"
#include "tow_candump.h"
#include "ref_advise.h"
#include "ref_exact.h"
#include "tow_cli.h"
#include "tow_isa.h"
#include "tow_json.h"
#include "tow_fly.h"
#include "tow_lumped.h"
#include "tow_rng.h"
#include "tow_scn.h"

/* the load cell's tension at t (N): the body's weight and drag, with the
 * scenario's icing, snag, parted cable and turbulence noise */
static double scenario_tension(const tow_scn_t *s, const tow_config_t *cfg, double t, double tas, double rho)
{
    double cd_now = cfg->cd;
    if (s->ice_t1 >= 0 && t > s->ice_t1) /* the drag the iced body really has */
        cd_now *= 1.0 + (s->ice_f - 1.0) * fmin((t - s->ice_t1) / (s->ice_t2 - s->ice_t1), 1.0);
    double W = cfg->mass_kg * 9.80665, D = cd_now * 0.5 * rho * tas * tas * cfg->ref_area_m2;
    double tension = sqrt(W * W + D * D);
    if (s->snag_t >= 0 && t >= s->snag_t) tension *= s->snag_f;
    if (s->part_t >= 0 && t >= s->part_t) tension = s->part_f * W;
    if (s->noise_a > 0) {
        const double w = 2.0 * M_PI * s->noise_hz * t;
        tension *= 1.0 + s->noise_a * (0.5 * sin(w + s->noise_ph[0]) + 0.3 * sin(1.7 * w + s->noise_ph[1]) +
                                       0.2 * sin(2.9 * w + s->noise_ph[2]));
    }
    return tension;
}

/* each input's value at t and whether the scenario sends it, by tow_input_t
 * (cfg NULL: no tension); *frozen_val carries the frozen length counter */
static void scenario_inputs(const tow_scn_t *s, const tow_config_t *cfg, double t, double *frozen_val,
                            double v[TOW_IN_COUNT], bool on[TOW_IN_COUNT])
{
    double tas = tow_scn_at(&s->tas, t, 0), cab = tow_scn_at(&s->cable, t, 0);
    double dt = 0.5 / s->rate;
    double rate = (tow_scn_at(&s->cable, t + dt, 0) - tow_scn_at(&s->cable, t - dt, 0)) / (2 * dt);
    double h = tow_scn_at(&s->alt, t, 0), terr = tow_scn_at(&s->terrain, t, 0), p, tk;
    (void)tow_isa(h, &p, &tk); /* h within the ISA range: tow_scn_read */
    if (s->jump_t >= 0 && t >= s->jump_t) cab += s->jump_d;
    if (s->frz1 >= 0 && t >= s->frz1 && t <= s->frz2) {
        if (isnan(*frozen_val)) *frozen_val = cab;
        cab = *frozen_val;
    }
    const double rho = s->no_air ? 1.225 : tow_isa_rho(p, tk);
    v[TOW_IN_TAS] = tas, on[TOW_IN_TAS] = !(s->drop1 >= 0 && t >= s->drop1 && t <= s->drop2);
    v[TOW_IN_P_STATIC] = p, on[TOW_IN_P_STATIC] = !s->no_air;
    v[TOW_IN_SAT] = tk, on[TOW_IN_SAT] = !s->no_air;
    v[TOW_IN_RADIO_HEIGHT] = h - terr, on[TOW_IN_RADIO_HEIGHT] = !s->no_radio;
    v[TOW_IN_CABLE] = cab, on[TOW_IN_CABLE] = true;
    v[TOW_IN_TENSION] = cfg ? scenario_tension(s, cfg, t, tas, rho) : NAN, on[TOW_IN_TENSION] = cfg != NULL;
    v[TOW_IN_PAYOUT_RATE] = rate, on[TOW_IN_PAYOUT_RATE] = true;
}

/* input `in`'s value v as its CANaerospace frame at t_s (epoch seconds)
 * from node on iface, the input's message code counted in code[] */
static void put_frame(FILE *f, const char *iface, uint8_t node, uint8_t *code, tow_input_t in, double t_s, double v)
{
    tow_can_frame_t fr;
    tow_encode_float(&fr, tow_inputs[in].can_id, node, code[in]++, (float)v);
    tow_candump_write(f, (uint64_t)llround(t_s * 1e6), iface, &fr);
}

static int make_logs(const tow_scn_t *s, const char *cd, const char *csv, const tow_config_t *cfg)
{
    FILE *fc = cd ? fopen(cd, "w") : NULL, *fv = csv ? fopen(csv, "w") : NULL;
    if ((cd && !fc) || (csv && !fv)) {
        fprintf(stderr, "towsim: cannot write output: %s\n", strerror(errno));
        return TOW_EXIT_RUNTIME;
    }
    static char b1[1 << 16], b2[1 << 16];
    if (fc) setvbuf(fc, b1, _IOFBF, sizeof b1);
    if (fv) setvbuf(fv, b2, _IOFBF, sizeof b2);
    if (fv) {
        fputs("t_s", fv);
        for (int i = 0; i < TOW_IN_COUNT; ++i) fprintf(fv, ",%s", tow_inputs[i].csv);
        fputc('\n', fv);
    }
    uint8_t code[TOW_IN_COUNT] = {0};
    long n = (long)floor(s->duration * s->rate + 1e-9);
    double frozen_val = NAN;
    for (long k = 0; k <= n; ++k) {
        const double t = k / s->rate;
        double v[TOW_IN_COUNT];
        bool on[TOW_IN_COUNT];
        scenario_inputs(s, cfg, t, &frozen_val, v, on);
        for (int i = 0; fc && i < TOW_IN_COUNT; ++i)
            if (on[i]) put_frame(fc, s->iface, (uint8_t)s->node, code, (tow_input_t)i, s->epoch + t, v[i]);
        if (fv) {
            fprintf(fv, "%.3f", t);
            for (int i = 0; i < TOW_IN_COUNT; ++i) {
                if (on[i])
                    fprintf(fv, ",%.9g", (double)(float)v[i]);
                else
                    fputc(',', fv);
            }
            fputc('\n', fv);
        }
    }
    int rc = TOW_EXIT_OK;
    if (fc && fclose(fc)) rc = TOW_EXIT_RUNTIME;
    if (fv && fclose(fv)) rc = TOW_EXIT_RUNTIME;
    return rc;
}

/* ---- --fly: the lumped model flown in time (tow_fly.h) ----
 * The log: each segment flown from its steady state, FLY_GAP_S apart (the
 * reel and the change of airspeed between them not flown: only the winch
 * and air data frames, ramping, no IMU or tension); IMU 1803-1806 at 50 Hz
 * with up to 2 ms of arrival jitter, tension, length, payout rate and air
 * data at 5 Hz; noise on each as FLY_NOISE says. 1805 and 1806 carry noise
 * only: the model is two-dimensional. */
#define FLY_STEP_S 0.01
#define FLY_PATH_MAX 4096    /* an output's path and its ".part" */
#define FLY_SLACK_SHARE 0.1  /* a failure under this share of the steady tension: a slack wire */
#define FLY_IMU_EVERY 2   /* steps: 50 Hz */
#define FLY_SLOW_EVERY 20 /* steps: 5 Hz */
#define FLY_GAP_S 30.0
#define FLY_EPOCH_S 1766000000.0
#define FLY_NODE 0x21u
#define FLY_JITTER_S 0.002
/* sensor noise (white, RMS): az, q, ay, r in their units, the tension as a fraction */
static const double fly_noise[5] = {0.05, 0.002, 0.05, 0.002, 0.002};

typedef struct {
    FILE *f;
    uint8_t code[TOW_IN_COUNT];
    double t0_s, p_hpa, sat_k, tas_mps;
    long k;
    tow_rng_t rng; /* the sensors' and the jitter's (the turbulence has its own) */
} fly_out_t;

static void fly_frame(fly_out_t *o, double t_s, tow_input_t in, double v)
{
    put_frame(o->f, "can0", FLY_NODE, o->code, in, FLY_EPOCH_S + t_s, v);
}

static void fly_slow(fly_out_t *o, double t_s, double cable_m, double payout_mps)
{
    fly_frame(o, t_s, TOW_IN_TAS, o->tas_mps);
    fly_frame(o, t_s, TOW_IN_P_STATIC, o->p_hpa);
    fly_frame(o, t_s, TOW_IN_SAT, o->sat_k);
    fly_frame(o, t_s, TOW_IN_CABLE, cable_m);
    fly_frame(o, t_s, TOW_IN_PAYOUT_RATE, payout_mps);
}

static void fly_sink(void *ctx, const tow_fly_sample_t *s)
{
    fly_out_t *o = ctx;
    const double t = o->t0_s + s->t_s;
    ++o->k;
    if (o->k % FLY_SLOW_EVERY == 0) {
        fly_slow(o, t, s->cable_m, s->payout_mps);
        fly_frame(o, t, TOW_IN_TENSION, s->tension_n * (1 + fly_noise[4] * tow_rng_normal(&o->rng)));
    }
    if (o->k % FLY_IMU_EVERY) return;
    const double tj = t + FLY_JITTER_S * tow_rng_uniform(&o->rng);
    fly_frame(o, tj, TOW_IN_BODY_AZ, s->az_mps2 + fly_noise[0] * tow_rng_normal(&o->rng));
    fly_frame(o, tj, TOW_IN_BODY_Q, s->q_radps + fly_noise[1] * tow_rng_normal(&o->rng));
    fly_frame(o, tj, TOW_IN_BODY_AY, s->ay_mps2 + fly_noise[2] * tow_rng_normal(&o->rng));
    fly_frame(o, tj, TOW_IN_BODY_R, s->r_radps + fly_noise[3] * tow_rng_normal(&o->rng));
}

static double fly_normal(void *rng) { return tow_rng_normal(rng); }

/* "CABLE:TAS:SECONDS[:PULSES[:REEL_TO:FROM_S:TO_S]...]" into *g; false (said) on a bad one */
static bool fly_parse_seg(const char *arg, tow_fly_seg_t *g)
{
    enum { MAXV = 4 + 3 * TOW_FLY_REEL_LEGS };
    double v[MAXV] = {NAN, NAN, NAN, 0.0};
    const char *p = arg;
    int n = 0;
    bool whole = false; /* the text ended just after a number */
    while (n < MAXV && !whole) {
        char *end;
        v[n++] = strtod(p, &end);
        if (end == p || (*end != ':' && *end != '\0')) break;
        whole = *end == '\0';
        p = end + 1;
    }
    memset(g, 0, sizeof *g);
    g->cable_m = v[0], g->tas_mps = v[1], g->duration_s = v[2], g->pulses = (int)v[3];
    bool legs_ok = n == 3 || n == 4 || (n > 4 && (n - 4) % 3 == 0);
    for (int k = 0; legs_ok && 4 + 3 * k < n; ++k) {
        g->reel[k] = (tow_fly_leg_t){v[4 + 3 * k], v[5 + 3 * k], v[6 + 3 * k]};
        g->n_reel = k + 1;
        legs_ok = g->reel[k].to_m <= 1e5;
    }
    if (whole && legs_ok && tow_fly_reel_ok(g) && g->cable_m > 0 && g->cable_m <= 1e5 && g->tas_mps > 0 &&
        g->tas_mps <= 1000 && g->duration_s >= 1 && g->duration_s <= 1e6 && v[3] >= 0 && v[3] <= 1000 &&
        v[3] == floor(v[3]))
        return true;
    fprintf(stderr, "towsim: --fly: segment '%s' is not CABLE:TAS:SECONDS[:PULSES[:REEL_TO:FROM_S:TO_S]...] (cable "
                    "and REEL_TO in (0, 1e5] m, airspeed in (0, 1000] m/s, 1 .. 1e6 s, 0 .. 1000 pulses, "
                    "at most %d legs, each 0 <= FROM_S < TO_S <= SECONDS and from the one before's TO_S on)\n",
            arg, TOW_FLY_REEL_LEGS);
    return false;
}

static void fly_modes(FILE *ft, const tow_md_pred_t *m, int n)
{
    for (int k = 0; k < n; ++k)
        fprintf(ft, "%s{\"name\": \"%s\", \"f_hz\": %.12g, \"zeta\": %.12g}", k ? ", " : "", m[k].name, m[k].f_hz,
                m[k].zeta);
}

/* one segment's true modes as the truth JSON's object */
static void fly_truth(FILE *ft, const tow_fly_seg_t *g, double t0, double rho, const tow_fly_truth_t *tr, int first)
{
    fprintf(ft, "%s\n    {\"t0_s\": %.3f, \"t1_s\": %.3f, \"cable_m\": %.9g, \"tas_mps\": %.9g, \"rho_kgm3\": %.9g, "
                "\"steps\": %ld, \"newton\": %ld, \"jacobians\": %ld, \"modes\": [",
            first ? "" : ",", FLY_EPOCH_S + t0, FLY_EPOCH_S + t0 + g->duration_s, g->cable_m, g->tas_mps, rho,
            tr->steps, tr->newton, tr->jacobians);
    fly_modes(ft, tr->mode, tr->n);
    fputs("], \"mean_state_modes\": [", ft);
    fly_modes(ft, tr->mean, tr->n_mean);
    fputs("]", ft);
    if (g->n_reel > 0) {
        fprintf(ft, ", \"reel_to_m\": %.9g, \"reel\": [", g->reel[g->n_reel - 1].to_m);
        for (int j = 0; j < tr->n_reel; ++j) {
            fprintf(ft, "%s\n      {\"t_s\": %.3f, \"cable_m\": %.9g, \"modes\": [", j ? "," : "",
                    FLY_EPOCH_S + t0 + tr->reel[j].t_s, tr->reel[j].cable_m);
            fly_modes(ft, tr->reel[j].mode, tr->reel[j].n);
            fputs("]}", ft);
        }
        fputs("]", ft);
    }
    fputs("}", ft);
}

/* ---- time-domain integration ---- */

typedef struct {
    double a1, b1, a2, b2, xu, zw, kd, mq, mu, gamma;
    int lateral;
} sys_t;

/* state: long: x, x', y, y', z, z' (z = -mu zeta); lat: e, e', p, p' */
static void deriv(const sys_t *s, const double *q, double *d)
{
    if (!s->lateral) {
        d[0] = q[1];
        d[1] = -s->xu * q[1] - s->a1 * q[0] - s->a2 * q[2];
        d[2] = q[3];
        d[3] = -s->zw * q[3] - s->b1 * q[0] - s->b2 * q[2] - (s->zw - s->kd) * q[4];
        d[4] = q[5];
        d[5] = -s->mq * q[5] - s->mu * q[4] - s->mu * q[3];
    } else {
        /* (61): [l^2 + z_w l + gamma, z_w - k_D; mu l, l^2 + m_q l + mu] */
        d[0] = q[1];
        d[1] = -s->zw * q[1] - s->gamma * q[0] - (s->zw - s->kd) * q[2];
        d[2] = q[3];
        d[3] = -s->mq * q[3] - s->mu * q[2] - s->mu * q[1];
    }
}

/* roots of c[0] + ... + c[n] x^n (c[n] = 1) by Durand-Kerner */
static double max_real_root(const double *c, int n)
{
    double complex z[8];
    for (int i = 0; i < n; ++i) z[i] = cpow(0.4 + 0.9 * I, i) * (1.0 + fabs(c[0]));
    for (int it = 0; it < 5000; ++it) {
        double delta = 0;
        for (int i = 0; i < n; ++i) {
            double complex num = c[n], den = 1;
            for (int k = n - 1; k >= 0; --k) num = num * z[i] + c[k];
            for (int j = 0; j < n; ++j)
                if (j != i) den *= z[i] - z[j];
            double complex dz = num / den;
            z[i] -= dz;
            delta = fmax(delta, cabs(dz));
        }
        if (delta < 1e-14) break;
    }
    double m = -INFINITY;
    for (int i = 0; i < n; ++i) m = fmax(m, creal(z[i]));
    return m;
}

static int integrate(const tow_config_t *cfg, double v, double s, double rho, int lateral, double tau_end)
{
    ref_chain_t ch;
    ref_wire_t w;
    if (ref_chain(cfg, s, v, rho, &ch) != 0 || ref_wire_from_sigma(ch.phi_rad, ch.sigma, &w) != 0) {
        fprintf(stderr, "towsim: no wire shape for V %g, s %g\n", v, s);
        return 1;
    }
    sys_t sy = {w.a1, w.b1, w.a2, w.b2, 2 * ch.body.k_d, ch.body.z_w, ch.body.k_d, ch.body.m_q, ch.body.mu_mw,
                1.0 / w.beta, lateral};
    double c[7];
    int n = lateral ? 4 : 6;
    if (lateral) {
        ref_quartic61(sy.gamma, &ch.body, c);
    } else {
        ref_sextic39(&w, &ch.body, c);
    }
    double re = max_real_root(c, n);
    /* fastest mode sets the step: sqrt(largest coefficient ratio) */
    double wmax = sqrt(fmax(fmax(w.B, ch.body.mu_mw), 1.0 / w.beta + 1.0));
    double h = 0.02 / wmax;
    if (tau_end <= 0) tau_end = fmin(fmax(40.0 / fmax(fabs(re), 1e-3), 60.0), 4000.0);
    long steps = (long)(tau_end / h);
    double q[6] = {0.01, 0, 0.01, 0, 0.01, 0}, k1[6], k2[6], k3[6], k4[6], tmp[6];
    int dim = lateral ? 4 : 6;
    /* fit ln|q| over the last half by least squares, sampled sparsely */
    double sx = 0, sy2 = 0, sxx = 0, sxy = 0, lsc = 0; /* lsc: log of the rescaling so far */
    long cnt = 0;
    for (long i = 0; i < steps; ++i) {
        deriv(&sy, q, k1);
        for (int j = 0; j < dim; ++j) tmp[j] = q[j] + 0.5 * h * k1[j];
        deriv(&sy, tmp, k2);
        for (int j = 0; j < dim; ++j) tmp[j] = q[j] + 0.5 * h * k2[j];
        deriv(&sy, tmp, k3);
        for (int j = 0; j < dim; ++j) tmp[j] = q[j] + h * k3[j];
        deriv(&sy, tmp, k4);
        double norm = 0;
        for (int j = 0; j < dim; ++j) {
            q[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
            norm += q[j] * q[j];
        }
        if (i > steps / 2 && i % 16 == 0) {
            double x = i * h, y = 0.5 * log(norm) + lsc;
            sx += x, sy2 += y, sxx += x * x, sxy += x * y, ++cnt;
        }
        if (norm > 1e100 || norm < 1e-100) { /* rescale, keeping the log of the factor */
            double f = 1.0 / sqrt(norm);
            for (int j = 0; j < dim; ++j) q[j] *= f;
            lsc -= log(f);
        }
    }
    double growth = (cnt * sxy - sx * sy2) / (cnt * sxx - sx * sx);
    printf("mode %s V %.3f s %.3f sigma %.5f phi_deg %.4f mu_mw %.4f tau_end %.1f growth_rate %.6g max_real_root %.9g %s\n",
           lateral ? "lateral" : "longitudinal", v, s, ch.sigma, ch.phi_rad * 180 / M_PI, ch.body.mu_mw, tau_end,
           growth, re, growth > 0 ? "GROWING" : "DECAYING");
    return 0;
}

/* ---- the lumped-mass model ---- */

typedef struct {
    tow_lm_drag_t drag;
    double wire_mass; /* NAN: the config's */
    double ea_over_t, body_share;
    tow_lm_wire_t wire;
    int segments, scan, richardson;
} lumped_opts_t;

/* tow_cli_number, and a whole number */
static bool whole_number(const char *opt, const char *arg, double lo, double hi, double *out)
{
    if (!tow_cli_number("towsim", opt, arg, lo, hi, out)) return false;
    if (*out == floor(*out)) return true;
    fprintf(stderr, "towsim: %s: '%s' is not a whole number\n", opt, arg);
    return false;
}

static const char *drag_word(tow_lm_drag_t d) { return d == TOW_LM_FULL ? "full" : "quasi-static"; }

/* --heavy-wire's words, in tow_lm_wire_t's order */
static const char *const wire_words[] = {"both", "weight-only", "inertia-only"};

/* the model's wire, as the first line of --cable and --integrate says it */
static void print_wire(const tow_lm_t *m)
{
    printf("wire_mass_per_m_kg=%g heavy_wire=%s", m->wire_mass_per_m_kg, wire_words[m->wire]);
}

static void print_len(const char *key, double v, const char *fmt)
{
    if (isnan(v))
        printf("%s=none", key);
    else if (isinf(v))
        printf("%s=inf", key);
    else {
        printf("%s=", key);
        printf(fmt, v);
    }
}

/* --limit: one line, s_min_m=VALUE sigma=VALUE drag=WORD segments=N */
static int lumped_limit(const tow_lm_t *m0, const lumped_opts_t *o)
{
    tow_lm_t m = *m0;
    tow_lm_scale_t sc;
    tow_lm_scale(&m, &sc);
    double v[3] = {NAN, NAN, NAN}, s = NAN;
    const int lv = o->richardson ? tow_lm_richardson_first(o->segments) : 2;
    int e = o->richardson ? tow_lm_limit_richardson(&m, o->scan, v, &s) : tow_lm_limit(&m, o->scan, &s);
    if (e == 1) {
        fprintf(stderr, "towsim: the wire (%g kg/m) is beyond the light-wire limit (light_wire_fraction %g) "
                        "already at sigma 0.3 (%g m): no range to scan\n",
                m.wire_mass_per_m_kg, (double)m.cfg.light_wire_fraction, 0.3 * sc.c_m);
        return TOW_EXIT_RUNTIME;
    }
    if (e != 0) {
        fprintf(stderr, "towsim: the lumped model failed (steady state or eigenvalues) at %d segments or fewer\n",
                m.segments);
        return TOW_EXIT_RUNTIME;
    }
    print_len("s_min_m", s, "%.9g");
    putchar(' ');
    print_len("sigma", s / sc.c_m, "%.9g");
    printf(" drag=%s segments=%d", drag_word(m0->drag), o->segments);
    if (m0->wire_mass_per_m_kg > 0) printf(" heavy_wire=%s", wire_words[m0->wire]);
    if (o->richardson) {
        printf(" richardson=");
        for (int k = lv; k < 3; ++k) printf("%s%d", k > lv ? "," : "", o->segments >> (2 - k));
    }
    putchar('\n');
    return TOW_EXIT_OK;
}

/* --cable S --integrate: the nonlinear model in time beside its eigenvalues */
static int lumped_integrate(const tow_lm_t *m, double cable_m, double tau_end)
{
    double g = NAN, dt = NAN, e = tow_lm_growth(m, cable_m);
    if (isnan(e) || tow_lm_integrate(m, cable_m, tau_end, 1e-5, &g, &dt) != 0) {
        fprintf(stderr, "towsim: the lumped model failed (steady state, eigenvalues or a blow-up) at %g m\n", cable_m);
        return TOW_EXIT_RUNTIME;
    }
    printf("lumped integrate drag=%s segments=%d ", drag_word(m->drag), m->segments);
    print_wire(m);
    printf(" ea_over_t=%g cable_m=%g tau_end=%g dt_tau=%.3g growth_rate=%.6g eigen_growth=%.6g %s\n",
           tow_lm_ea_over_t(m), cable_m, tau_end, dt, g, e, g > 0 ? "GROWING" : "DECAYING");
    return TOW_EXIT_OK;
}

/* --cable S: the modes, named, beside the roots of (39), each with the
 * body's share of its kinetic energy */
static int lumped_modes(const tow_lm_t *m, double cable_m)
{
    tow_lm_scale_t sc;
    tow_lm_scale(m, &sc);
    int cap = 2 * (2 * m->segments + 1) + 8, n = 0;
    double complex *lam = malloc((size_t)cap * sizeof *lam), r39[6];
    double *share = malloc((size_t)cap * sizeof *share);
    const char **nm = malloc((size_t)cap * sizeof *nm), *n39[6];
    int rc = TOW_EXIT_RUNTIME;
    if (!lam || !nm || !share) goto out;
    if (tow_lm_eig(m, cable_m, lam, share, cap, &n) != 0 || tow_lm_sextic_roots(m, cable_m, r39, n39) != 0) {
        fprintf(stderr, "towsim: the lumped model failed (steady state or eigenvalues) at %g m\n", cable_m);
        goto out;
    }
    const bool split = m->drag == TOW_LM_QUASI_STATIC;
    tow_lm_name_modes(m, lam, split ? share : NULL, n, r39, n39, nm);
    printf("lumped drag=%s segments=%d ", drag_word(m->drag), m->segments);
    print_wire(m);
    printf(" ea_over_t=%g tas_mps=%g rho=%g cable_m=%g sigma=%.6g c_m=%.6g tau_s=%.9g body_share=%g\n",
           tow_lm_ea_over_t(m), m->tas_mps, m->rho_kgm3, cable_m, cable_m / sc.c_m, sc.c_m, sc.tau0_s,
           tow_lm_body_share(m));
    printf("eigenvalues in the paper's time unit tau (t / tau_s); the upper root of each pair; share: the body's\n"
           "part of the mode's kinetic energy\n");
    printf("%-9s %15s %15s %15s %15s %9s\n", "mode", "lumped_re", "lumped_im", "sextic39_re", "sextic39_im", "share");
    static const char *const order[] = {"pendulum", "bowing", "pitching", "real"};
    for (int o = 0; o < 4; ++o)
        for (int i = 0; i < n; ++i) {
            if (strcmp(nm[i], order[o]) != 0 || cimag(lam[i]) < 0) continue;
            int j = 0;
            double best = INFINITY;
            for (int k = 0; k < 6; ++k) /* its (39) root: the closest of that name */
                if (strcmp(n39[k], nm[i]) == 0 && cimag(r39[k]) >= 0 && cabs(r39[k] - lam[i]) < best)
                    best = cabs(r39[k] - lam[i]), j = k;
            printf("%-9s %15.9g %15.9g %15.9g %15.9g %9.4f\n", nm[i], creal(lam[i]), cimag(lam[i]), creal(r39[j]),
                   cimag(r39[j]), share[i]);
        }
    for (int i = 0; i < n; ++i) /* the body's modes that (39) does not have (a heavy wire's mixed modes) */
        if (strcmp(nm[i], "body") == 0 && cimag(lam[i]) >= 0)
            printf("%-9s %15.9g %15.9g %15s %15s %9.4f\n", "body", creal(lam[i]), cimag(lam[i]), "-", "-", share[i]);
    int nw = 0;
    for (int i = 0; i < n; ++i) nw += strcmp(nm[i], "wire") == 0;
    double gw = -INFINITY;
    const double g = tow_lm_growth_of(m, lam, split ? share : NULL, n, &gw);
    if (nw > 0) {
        printf("wire      %d modes of the wire's own (upper root of a pair each):\n", nw);
        for (int i = 0; i < n; ++i)
            if (strcmp(nm[i], "wire") == 0 && cimag(lam[i]) >= 0)
                printf("%-9s %15.9g %15.9g %15s %15s %9.4f\n", "wire", creal(lam[i]), cimag(lam[i]), "-", "-",
                       share[i]);
    }
    if (split && tow_lm_wire_inertia(m))
        printf("wire_growth %.9g (the wire's modes: neutral with quasi-static drag, not judged)\n", gw);
    printf("growth %.9g %s\n", g, g > 0 ? "UNSTABLE" : "STABLE");
    rc = TOW_EXIT_OK;
out:
    free(lam);
    free(share);
    free(nm);
    return rc;
}

static void usage(FILE *f)
{
    fprintf(f,
            "Usage: towsim SCENARIO [--candump OUT.log] [--csv OUT.csv] [--config FILE]\n"
            "  or:  towsim --integrate --config FILE --tas V --cable S [--rho R] [--tau T] [--lateral]\n"
            "  or:  towsim --lumped --config FILE --tas V (--limit | --cable S [--integrate]) [--drag WORD] ...\n"
            "  or:  towsim --fly --config FILE --candump OUT.log [options] CABLE:TAS:SECONDS[:PULSES[:REEL]]...\n"
            "Makes flight logs from a scenario, integrates the linear equations of motion, solves the\n"
            "lumped-mass model of wire and body, or flies it in time under turbulence.\n"
            "      --candump FILE  write the scenario's input frames as a candump log (default: none)\n"
            "      --csv FILE      write the scenario's inputs as a CSV log (default: none)\n"
            "  -c, --config FILE   body and wire (needed for tension frames, --integrate and --lumped)\n"
            "      --integrate     integrate (37) (or (57) with --lateral) from a small disturbance; with\n"
            "                      --lumped --cable S and a wire with inertia, the nonlinear lumped model\n"
            "                      (RK4, the body raised 0.01 mm) for --tau T (default 150), its growth rate\n"
            "                      beside its eigenvalues'\n"
            "      --lateral       the lateral equations (57) instead of the longitudinal (37)\n"
            "      --tas V         airspeed, m/s (required with --integrate and --lumped)\n"
            "      --cable S       cable length, m (required with --integrate, and with --lumped but not --limit)\n"
            "      --rho R         air density, kg/m^3 (default 1.225)\n"
            "      --tau T         non-dimensional time to integrate to (default: 40 / the largest\n"
            "                      real part of the roots, within 60 .. 4000; with --lumped 150)\n"
            "      --lumped        the first-principles lumped-mass model of wire and body (beyond the paper)\n"
            "      --limit         with --lumped: print the lower limit, s_min_m=VALUE sigma=VALUE\n"
            "                      drag=WORD segments=N (none: stable over sigma 0.3-300; inf: unstable\n"
            "                      at its top)\n"
            "      --drag WORD     with --lumped: quasi-static (the wire's own velocity left out, the\n"
            "                      paper's assumption) or full (default quasi-static)\n"
            "      --segments N    with --lumped: wire segments, 4 .. 1000 (default 40)\n"
            "      --wire-mass-per-m X\n"
            "                      with --lumped: wire mass per metre, kg/m, >= 0 (default: the\n"
            "                      config's; 0 is the light wire). A heavy wire has its weight and its\n"
            "                      inertia (node masses); with quasi-static drag its own modes are\n"
            "                      neutral and only the body's (--body-share) are judged\n"
            "      --heavy-wire WORD\n"
            "                      with --lumped: both (default: weight and inertia), or, as a diagnostic\n"
            "                      that takes them apart, weight-only or inertia-only\n"
            "      --body-share F  with --lumped: a mode is the body's when the body holds at least F of\n"
            "                      its kinetic energy, 0 < F <= 1 (default 0.5)\n"
            "      --richardson    with --lumped --limit: extrapolate the limits at N/4, N/2 and N to\n"
            "                      infinity\n"
            "      --ea-over-t X   with --lumped: the wire's EA over the tension at the body (default:\n"
            "                      inextensible for a light wire with quasi-static drag, 1e8 otherwise)\n"
            "      --scan K        with --lumped --limit: scan points from sigma 300 down to 0.3\n"
            "                      (default 60)\n"
            "      --fly           fly the lumped model (HHT-alpha, step 0.01 s; default 20 segments,\n"
            "                      EA / T 1e4) through segments CABLE:TAS:SECONDS[:PULSES[:REEL]], each\n"
            "                      from its steady state, 30 s apart; quasi-static drag flies the light\n"
            "                      wire only. REEL is TO_M:FROM_S:TO_S: the cable reeled to TO_M between\n"
            "                      FROM_S and TO_S of the segment (a light wire only); up to 8 of them\n"
            "                      in a row, each leg from where the one before left it. Across the\n"
            "                      plane the paper's lateral system (61), linear. Writes the IMU\n"
            "                      (1803-1806, 50 Hz), tension, length, payout and air data (5 Hz)\n"
            "                      frames, with sensor noise and jitter\n"
            "      --truth FILE    with --fly: each segment's true modes as JSON (the flown model at the\n"
            "                      steady state, at the mean of the states flown, and along a reel)\n"
            "      --turbulence WORD\n"
            "                      with --fly: Dryden (MIL-HDBK-1797) gusts, none, light, moderate or\n"
            "                      severe (W20 0, 15, 30, 45 kt; default moderate), along the wire,\n"
            "                      and across it at the body\n"
            "      --altitude M    with --fly: height above ground, m (default 300): the ISA density\n"
            "                      and the gusts' scale\n"
            "      --seed N        with --fly: the turbulence's and the sensors' seed (default 1)\n"
            "      --pulse-mps V   with --fly: the payout pulses' top rate, 0.01 .. 5 m/s (default 0.5;\n"
            "                      a fast one can slacken the wire: the flight then stops, said)\n"
            "      --multisine-mps V\n"
            "                      with --fly: every segment's payout a multisine of RMS V, 0.01 .. 1\n"
            "                      m/s (period 50 s, 0.04-0.3 Hz; the length moves 6.75 m per m/s),\n"
            "                      for towid's forced response; its segments have no pulses, no reel\n"
            "  -h, --help          this text\n"
            "  -V, --version       the version and the wire table's CRC\n");
}

/* ---- the command line ---- */

enum { O_CANDUMP = 256, O_CSV, O_INTEGRATE, O_LATERAL, O_TAS, O_CABLE, O_RHO, O_TAU, O_LUMPED, O_LIMIT, O_DRAG,
       O_SEGMENTS, O_WIRE_MASS, O_RICHARDSON, O_EA, O_SCAN, O_HEAVY, O_SHARE, O_FLY, O_TRUTH, O_SEED, O_TURB,
       O_ALT, O_PULSE, O_MULTISINE };

typedef struct {
    const char *scen, *cd, *csv, *cfgp;
    double tas, cable, rho, tau, segs, scan;
    int integ, lateral, lumped, limit;
    lumped_opts_t lo;
    int fly, nseg;          /* --fly and its segments (argv's last nseg) */
    char **segv;
    const char *truth;
    double seed, w20_mps, alt_m, pulse_mps, multisine_mps;
} args_t;

/* one of the --lumped model's options (c, its value v) into *a: false on a bad value (said) */
static bool lumped_option(int c, const char *v, args_t *a)
{
    bool ok = true;
    switch (c) {
    case O_DRAG:
        if (strcmp(v, "quasi-static") == 0) {
            a->lo.drag = TOW_LM_QUASI_STATIC;
        } else if (strcmp(v, "full") == 0) {
            a->lo.drag = TOW_LM_FULL;
        } else {
            fprintf(stderr, "towsim: --drag: '%s' is not quasi-static or full\n", v);
            ok = false;
        }
        break;
    case O_SEGMENTS: ok = whole_number("--segments", v, TOW_LM_SEGMENTS_MIN, TOW_LM_SEGMENTS_MAX, &a->segs); break;
    case O_WIRE_MASS: ok = tow_cli_number("towsim", "--wire-mass-per-m", v, 0.0, 1.0e3, &a->lo.wire_mass); break;
    case O_EA: ok = tow_cli_number("towsim", "--ea-over-t", v, 10.0, 1.0e14, &a->lo.ea_over_t); break;
    case O_SCAN: ok = whole_number("--scan", v, 2.0, 100000.0, &a->scan); break;
    case O_HEAVY: {
        size_t w = 0;
        while (w < sizeof wire_words / sizeof wire_words[0] && strcmp(v, wire_words[w]) != 0) ++w;
        if (w == sizeof wire_words / sizeof wire_words[0]) {
            fprintf(stderr, "towsim: --heavy-wire: '%s' is not both, weight-only or inertia-only\n", v);
            ok = false;
        } else {
            a->lo.wire = (tow_lm_wire_t)w;
        }
        break;
    }
    default: /* O_SHARE */
        ok = tow_cli_number("towsim", "--body-share", v, 0.0, 1.0, &a->lo.body_share);
        if (ok && !(a->lo.body_share > 0)) {
            fprintf(stderr, "towsim: --body-share: '%s' is not above 0\n", v);
            ok = false;
        }
        break;
    }
    return ok;
}

/* --turbulence: none, light, moderate or severe as W20 (15, 30, 45 kt) */
static bool turbulence_word(const char *v, double *w20_mps)
{
    static const char *const words[] = {"none", "light", "moderate", "severe"};
    for (int k = 0; k < 4; ++k)
        if (strcmp(v, words[k]) == 0) {
            *w20_mps = 15.0 * k * TOW_FLY_KT_MPS;
            return true;
        }
    fprintf(stderr, "towsim: --turbulence: '%s' is not none, light, moderate or severe\n", v);
    return false;
}

/* the options into *a: -1 to go on, else the exit code */
static int parse_args(int argc, char **argv, args_t *a)
{
    static const struct option opts[] = {
        {"candump", required_argument, 0, O_CANDUMP}, {"csv", required_argument, 0, O_CSV},
        {"config", required_argument, 0, 'c'},        {"integrate", no_argument, 0, O_INTEGRATE},
        {"lateral", no_argument, 0, O_LATERAL},       {"tas", required_argument, 0, O_TAS},
        {"cable", required_argument, 0, O_CABLE},     {"rho", required_argument, 0, O_RHO},
        {"tau", required_argument, 0, O_TAU},         {"lumped", no_argument, 0, O_LUMPED},
        {"limit", no_argument, 0, O_LIMIT},           {"drag", required_argument, 0, O_DRAG},
        {"segments", required_argument, 0, O_SEGMENTS}, {"wire-mass-per-m", required_argument, 0, O_WIRE_MASS},
        {"richardson", no_argument, 0, O_RICHARDSON}, {"ea-over-t", required_argument, 0, O_EA},
        {"scan", required_argument, 0, O_SCAN},       {"heavy-wire", required_argument, 0, O_HEAVY},
        {"body-share", required_argument, 0, O_SHARE}, {"help", no_argument, 0, 'h'},
        {"version", no_argument, 0, 'V'},             {"fly", no_argument, 0, O_FLY},
        {"truth", required_argument, 0, O_TRUTH},     {"seed", required_argument, 0, O_SEED},
        {"turbulence", required_argument, 0, O_TURB}, {"altitude", required_argument, 0, O_ALT},
        {"pulse-mps", required_argument, 0, O_PULSE}, {"multisine-mps", required_argument, 0, O_MULTISINE},
        {0, 0, 0, 0}};
    static const args_t none = {NULL, NULL, NULL, NULL, NAN, NAN, 1.225, 0, 40, 60, 0, 0, 0, 0,
                                {TOW_LM_QUASI_STATIC, NAN, 0.0, 0.0, TOW_LM_WIRE_BOTH, 40, 60, 0},
                                0, 0, NULL, NULL, 1, 30 * TOW_FLY_KT_MPS, 300, TOW_FLY_PULSE_MPS, 0.0};
    bool ok = true;
    int c;
    *a = none;
    opterr = 0;
    while (ok && (c = getopt_long(argc, argv, ":c:hV", opts, NULL)) != -1) {
        switch (c) {
        case O_CANDUMP: a->cd = optarg; break;
        case O_CSV: a->csv = optarg; break;
        case 'c': a->cfgp = optarg; break;
        case O_INTEGRATE: a->integ = 1; break;
        case O_LATERAL: a->lateral = 1; break;
        case O_TAS: ok = tow_cli_number("towsim", "--tas", optarg, 0.0, 1000.0, &a->tas); break;
        case O_CABLE: ok = tow_cli_number("towsim", "--cable", optarg, 0.0, 1.0e5, &a->cable); break;
        case O_RHO: ok = tow_cli_number("towsim", "--rho", optarg, 0.0, 10.0, &a->rho); break;
        case O_TAU: ok = tow_cli_number("towsim", "--tau", optarg, 0.0, 1.0e9, &a->tau); break;
        case O_LUMPED: a->lumped = 1; break;
        case O_LIMIT: a->limit = 1; break;
        case O_RICHARDSON: a->lo.richardson = 1; break;
        case O_DRAG: case O_SEGMENTS: case O_WIRE_MASS: case O_EA: case O_SCAN: case O_HEAVY: case O_SHARE:
            ok = lumped_option(c, optarg, a);
            break;
        case O_FLY: a->fly = 1; break;
        case O_TRUTH: a->truth = optarg; break;
        case O_SEED: ok = whole_number("--seed", optarg, 0.0, 4294967295.0, &a->seed); break;
        case O_TURB: ok = turbulence_word(optarg, &a->w20_mps); break;
        case O_ALT: ok = tow_cli_number("towsim", "--altitude", optarg, 3.048, 11000.0, &a->alt_m); break;
        case O_PULSE: ok = tow_cli_number("towsim", "--pulse-mps", optarg, 0.01, 5.0, &a->pulse_mps); break;
        case O_MULTISINE:
            ok = tow_cli_number("towsim", "--multisine-mps", optarg, 0.01, 1.0, &a->multisine_mps);
            break;
        case 'h': usage(stdout); return TOW_EXIT_OK;
        case 'V': tow_cli_version("towsim"); return TOW_EXIT_OK;
        case ':': fprintf(stderr, "towsim: option '%s' needs a value\n", argv[optind - 1]); ok = false; break;
        default: fprintf(stderr, "towsim: bad argument '%s'\n", argv[optind - 1]); ok = false; break;
        }
    }
    if (ok && a->fly) {
        a->segv = argv + optind, a->nseg = argc - optind;
        return -1;
    }
    if (ok && optind < argc) a->scen = argv[optind++];
    if (ok && optind < argc) {
        fprintf(stderr, "towsim: bad argument '%s'\n", argv[optind]);
        ok = false;
    }
    if (!ok) {
        usage(stderr);
        return TOW_EXIT_USAGE;
    }
    return -1;
}

/* --lumped: the model of the configuration at --tas, --rho */
static int run_lumped(args_t *a, const tow_config_t *cfg)
{
    const bool one = a->limit ? (isnan(a->cable) && !a->integ) : (a->cable > 0);
    if (!a->cfgp || !(a->tas > 0) || !(a->rho > 0) || !one) {
        fprintf(stderr, "Usage: towsim --lumped --config FILE --tas V (--limit | --cable S [--integrate [--tau T]]) "
                        "[--rho R] [--drag WORD] [--segments N] [--wire-mass-per-m X] [--richardson] "
                        "[--heavy-wire WORD] [--body-share F] [--ea-over-t X] [--scan K]\n");
        return TOW_EXIT_USAGE;
    }
    lumped_opts_t *lo = &a->lo;
    lo->segments = (int)a->segs;
    lo->scan = (int)a->scan;
    tow_lm_t m;
    tow_lm_from_config(cfg, a->tas, a->rho, lo->segments, lo->drag, &m);
    if (!isnan(lo->wire_mass)) m.wire_mass_per_m_kg = lo->wire_mass;
    m.ea_over_t = lo->ea_over_t;
    m.wire = lo->wire;
    m.body_share = lo->body_share;
    if (a->integ) {
        if (!tow_lm_wire_inertia(&m)) {
            fprintf(stderr, "towsim: --lumped --integrate needs a wire with inertia (mass per metre above 0, "
                            "not --heavy-wire weight-only): a wire without it has no motion of its own\n");
            return TOW_EXIT_USAGE;
        }
        return lumped_integrate(&m, a->cable, a->tau > 0 ? a->tau : 150.0);
    }
    return a->limit ? lumped_limit(&m, lo) : lumped_modes(&m, a->cable);
}

/* the winch and air data between two segments: the length and the
 * airspeed ramping over FLY_GAP_S from t_s, nothing else sent */
static void fly_gap(fly_out_t *o, double t_s, const tow_fly_seg_t *from, const tow_fly_seg_t *to)
{
    const int n = (int)(FLY_GAP_S * 5);
    const double end_m = from->n_reel > 0 ? from->reel[from->n_reel - 1].to_m : from->cable_m, rate = (to->cable_m - end_m) / FLY_GAP_S;
    for (int k = 1; k < n; ++k) {
        const double f = (double)k / n;
        o->tas_mps = from->tas_mps + f * (to->tas_mps - from->tas_mps);
        fly_slow(o, t_s + f * FLY_GAP_S, end_m + f * (to->cable_m - end_m), rate);
    }
}

/* the flight's model at the first segment's airspeed; false (said) when it cannot fly */
static bool fly_model(const args_t *a, const tow_config_t *cfg, double tas_mps, double rho, tow_lm_t *m)
{
    tow_lm_from_config(cfg, tas_mps, rho, (int)a->segs, a->lo.drag, m);
    if (a->lo.drag == TOW_LM_QUASI_STATIC) {
        if (a->lo.wire_mass > 0) {
            fprintf(stderr, "towsim: --fly: quasi-static drag flies the paper's light wire only (a heavy wire's "
                            "own modes are undamped under it): --wire-mass-per-m 0 or none\n");
            return false;
        }
        m->wire_mass_per_m_kg = 0.0;
    } else if (!isnan(a->lo.wire_mass)) {
        m->wire_mass_per_m_kg = a->lo.wire_mass;
    }
    m->ea_over_t = a->lo.ea_over_t > 0 ? a->lo.ea_over_t : 1e4;
    if (tow_lm_check(m) != 0) {
        fprintf(stderr, "towsim: --fly: the model is out of its ranges\n");
        return false;
    }
    return true;
}

static void fly_truth_head(FILE *ft, const args_t *a, const tow_lm_t *m, const tow_dryden_t *d)
{
    fputs("{\"config\": ", ft);
    tow_json_str(ft, a->cfgp);
    fprintf(ft, ", \"drag\": \"%s\", \"wire_mass_per_m_kg\": %.9g, \"segments_n\": %d, "
                "\"ea_over_t\": %.9g, \"step_s\": %g, \"seed\": %.0f, \"pulse_mps\": %.9g,",
            drag_word(m->drag), m->wire_mass_per_m_kg, m->segments, m->ea_over_t, FLY_STEP_S, a->seed, a->pulse_mps);
    if (a->multisine_mps > 0) fprintf(ft, " \"multisine_mps\": %.9g,", a->multisine_mps);
    fprintf(ft, "\n  \"turbulence\": {\"w20_mps\": %.9g, "
                "\"altitude_m\": %.9g, \"sigma_u_mps\": %.9g, \"sigma_w_mps\": %.9g, \"l_u_m\": %.9g, \"l_w_m\": %.9g},\n"
                "  \"segments\": [",
            a->w20_mps, a->alt_m, d->sigma_u_mps, d->sigma_w_mps, d->l_u_m, d->l_w_m);
}

/* an output written as PATH.part and renamed to PATH whole */
typedef struct {
    FILE *f;
    const char *path;
    char part[FLY_PATH_MAX];
} fly_file_t;

/* opens w->part for w->path; false, said, when it cannot */
static bool fly_part_open(fly_file_t *w, const char *path)
{
    w->path = path, w->f = NULL;
    if (snprintf(w->part, sizeof w->part, "%s.part", path) >= (int)sizeof w->part)
        errno = ENAMETOOLONG;
    else
        w->f = fopen(w->part, "w");
    if (!w->f) fprintf(stderr, "towsim: cannot write %s: %s\n", path, strerror(errno));
    return w->f != NULL;
}

/* closes the n outputs open in w; when rc is TOW_EXIT_OK and every close
 * succeeds renames each part to its path, else (or when a rename fails,
 * said: the ones before it stay renamed) removes the parts; the exit code */
static int fly_parts_close(fly_file_t *w, int n, int rc)
{
    for (int k = 0; k < n; ++k)
        if (w[k].f && fclose(w[k].f) != 0) {
            fprintf(stderr, "towsim: cannot write %s: %s\n", w[k].path, strerror(errno));
            rc = TOW_EXIT_RUNTIME;
        }
    for (int k = 0; k < n; ++k) {
        if (!w[k].f) continue;
        if (rc == TOW_EXIT_OK && rename(w[k].part, w[k].path) != 0) {
            fprintf(stderr, "towsim: cannot write %s: %s\n", w[k].path, strerror(errno));
            rc = TOW_EXIT_RUNTIME;
        }
        if (rc != TOW_EXIT_OK) (void)remove(w[k].part);
    }
    return rc;
}

/* says why segment seg could not be flown */
static void fly_failed(const char *seg, const tow_fly_truth_t *tr)
{
    if (isnan(tr->fail_t_s)) {
        fprintf(stderr, "towsim: --fly: segment %s: the model has no steady state there or no modes (%ld steps "
                        "flown); nothing written\n", seg, tr->steps);
        return;
    }
    fprintf(stderr, "towsim: --fly: segment %s: the integrator cannot follow the flight %.2f s into it (the "
                    "towing point's tension %.1f N, steady %.1f N)", seg, tr->fail_t_s, tr->fail_tension_n,
            tr->steady_tension_n);
    if (tr->fail_tension_n < FLY_SLACK_SHARE * tr->steady_tension_n)
        fputs(": the wire went slack, and a light wire has no shape without tension; less excitation "
              "(--multisine-mps, --pulse-mps, --turbulence) or a heavy wire (--drag full --wire-mass-per-m)", stderr);
    fputs("; nothing written\n", stderr);
}

/* --fly: the candump log and the truth JSON, each written whole or not at all */
static int run_fly(args_t *a, const tow_config_t *cfg)
{
    if (!a->cfgp || !a->cd || a->nseg < 1) {
        fprintf(stderr, "Usage: towsim --fly --config FILE --candump OUT.log [--truth OUT.json] [--drag WORD] "
                        "[--wire-mass-per-m X] [--segments N] [--ea-over-t X] [--seed N] [--turbulence WORD] "
                        "[--altitude M] [--pulse-mps V] [--multisine-mps V] CABLE:TAS:SECONDS[:PULSES[:REEL_TO:FROM_S:TO_S]...]...\n");
        return TOW_EXIT_USAGE;
    }
    if (a->segs == 40) a->segs = 20; /* the flight's default */
    tow_fly_seg_t *g = calloc((size_t)a->nseg, sizeof *g);
    tow_dryden_t d;
    double p, tk;
    tow_lm_t m;
    int rc = TOW_EXIT_USAGE;
    if (!g) return TOW_EXIT_RUNTIME;
    bool reels = false;
    for (int i = 0; i < a->nseg; ++i) {
        if (!fly_parse_seg(a->segv[i], &g[i])) goto out;
        g[i].pulse_mps = a->pulse_mps, g[i].multisine_mps = a->multisine_mps;
        if (a->multisine_mps > 0 && (g[i].pulses > 0 || g[i].n_reel > 0)) {
            fprintf(stderr, "towsim: --fly: segment '%s' has pulses or a reel, which --multisine-mps replaces\n",
                    a->segv[i]);
            goto out;
        }
        reels = reels || g[i].n_reel > 0;
    }
    (void)tow_isa(a->alt_m, &p, &tk); /* within the ISA troposphere: --altitude's range */
    const double rho = tow_isa_rho(p, tk);
    if (tow_dryden_at(a->alt_m, a->w20_mps, &d) != 0 || !fly_model(a, cfg, g[0].tas_mps, rho, &m)) goto out;
    if (reels && tow_lm_wire_inertia(&m)) {
        fprintf(stderr, "towsim: --fly: a reel flies a light wire only (it scales the wire's segments, and a "
                        "heavy wire's node masses would stay): --wire-mass-per-m 0\n");
        goto out;
    }
    fly_file_t w[2] = {{0}}; /* the log, the truth */
    rc = TOW_EXIT_RUNTIME;
    if (!fly_part_open(&w[0], a->cd) || (a->truth && !fly_part_open(&w[1], a->truth))) goto close;
    fly_out_t o = {.f = w[0].f, .p_hpa = p, .sat_k = tk};
    FILE *ft = w[1].f;
    tow_rng_t turb, turb_lat; /* the lateral gust's own stream: the plane's flight as without it */
    tow_rng_seed(&turb, 2 * (uint64_t)a->seed);
    tow_rng_seed(&o.rng, 2 * (uint64_t)a->seed + 1);
    tow_rng_seed(&turb_lat, 2 * (uint64_t)a->seed + (UINT64_C(1) << 62));
    if (ft) fly_truth_head(ft, a, &m, &d);
    double t = 0;
    for (int i = 0; i < a->nseg; ++i) {
        if (i > 0) fly_gap(&o, t, &g[i - 1], &g[i]), t += FLY_GAP_S;
        o.t0_s = t, o.tas_mps = g[i].tas_mps, o.k = 0;
        tow_fly_truth_t tr;
        if (tow_fly_segment(&m, &g[i], FLY_STEP_S, a->w20_mps > 0 ? &d : NULL, fly_normal, &turb, &turb_lat, fly_sink, &o,
                            &tr) != 0) {
            fly_failed(a->segv[i], &tr);
            goto close;
        }
        if (ft) fly_truth(ft, &g[i], t, rho, &tr, i == 0);
        t += g[i].duration_s;
    }
    if (ft) fputs("\n  ]\n}\n", ft);
    rc = TOW_EXIT_OK;
close:
    rc = fly_parts_close(w, 2, rc);
out:
    free(g);
    return rc;
}

int main(int argc, char **argv)
{
    args_t a;
    int rc = parse_args(argc, argv, &a);
    if (rc >= 0) return rc;
    tow_config_t cfg;
    char err[512];
    if (a.cfgp && tow_ini_load(a.cfgp, &cfg, err, sizeof err) != 0) {
        fprintf(stderr, "towsim: %s\n", err);
        return TOW_EXIT_CONFIG;
    }
    if (a.fly) return run_fly(&a, &cfg);
    if (a.lumped) return run_lumped(&a, &cfg);
    if (a.integ) {
        if (!a.cfgp || !(a.tas > 0) || !(a.cable > 0) || !(a.rho > 0)) {
            fprintf(stderr, "Usage: towsim --integrate --config FILE --tas V --cable S [--rho R] [--lateral]\n");
            return TOW_EXIT_USAGE;
        }
        return integrate(&cfg, a.tas, a.cable, a.rho, a.lateral, a.tau);
    }
    if (!a.scen || (!a.cd && !a.csv)) {
        fprintf(stderr, "Usage: towsim SCENARIO [--candump OUT.log] [--csv OUT.csv] [--config FILE]\n");
        return TOW_EXIT_USAGE;
    }
    tow_scn_t s;
    if (tow_scn_read("towsim", a.scen, &s) != 0) return TOW_EXIT_RUNTIME;
    return make_logs(&s, a.cd, a.csv, a.cfgp ? &cfg : NULL);
}
