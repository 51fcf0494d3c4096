/* towsim - flight logs from a scenario, and time-domain runs of the linear
 * equations of motion (SPEC 5).
 *
 *   towsim SCENARIO [--candump OUT.log] [--csv OUT.csv] [--config FILE]
 *   towsim --integrate --config FILE --tas V --cable S [--rho R] [--lateral] [--tau T]
 *
 * Scenario file: one "key values..." per line, '#' comments, times in s.
 *   duration_s T            length of the log
 *   frame_rate_hz F         every input is sent at F Hz, all at the same instants
 *   start_epoch_s E         candump time stamps start at E (default 1700000000)
 *   iface NAME              interface name in the candump log (default can0)
 *   node_id N               CANaerospace node-ID of the senders (default 10)
 *   tas_mps t v t v ...     piecewise-linear profiles (held before the first
 *   cable_m t v ...          and after the last point)
 *   altitude_m t v ...      pressure altitude (ISA p, T); default 0
 *   terrain_m t v ...       terrain height; radio height = altitude - terrain
 *   no_air_data             do not send static pressure and temperature
 *   no_radio_height         do not send radio height
 *   fault frozen_length T1 T2   counter holds its value from T1 to T2
 *   fault tas_dropout T1 T2     no airspeed frames from T1 to T2
 *   fault length_jump T DELTA   counter reads DELTA more from T on
 *   fault cable_parted T F      from T the tension reads F x W (no body on the wire)
 *   fault snag T F              from T the tension reads F x the model's
 *   fault icing T1 T2 F         the body's drag coefficient grows to F x cd from
 *                               T1 to T2 (linearly), and stays: the tension with it
 *   tension_noise A HZ SEED     the tension times 1 + A n(t): n a sum of three sines
 *                               near HZ with phases from SEED, |n| <= 1 (turbulence)
 * With --config the tension (T = sqrt(W^2 + D^2), light wire) is sent too.
 * The payout rate frame is the slope of cable_m.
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

#define MAXPTS 256

typedef struct {
    int n;
    double t[MAXPTS], v[MAXPTS];
} profile_t;

static double prof(const profile_t *p, double t, double dflt)
{
    if (p->n == 0) return dflt;
    if (t <= p->t[0]) return p->v[0];
    for (int i = 1; i < p->n; ++i) {
        if (t <= p->t[i]) {
            double a = (t - p->t[i - 1]) / (p->t[i] - p->t[i - 1]);
            return p->v[i - 1] + a * (p->v[i] - p->v[i - 1]);
        }
    }
    return p->v[p->n - 1];
}

typedef struct {
    double duration, rate, epoch;
    char iface[16];
    int node;
    profile_t tas, cable, alt, terrain;
    int no_air, no_radio;
    double frz1, frz2, drop1, drop2, jump_t, jump_d;
    double part_t, part_f, snag_t, snag_f, ice_t1, ice_t2, ice_f;
    double noise_a, noise_hz, noise_ph[3];
} scenario_t;

static int fail_line(const char *file, int line, const char *what)
{
    fprintf(stderr, "towsim: %s:%d: %s\n", file, line, what);
    return -1;
}

static int read_scenario(const char *file, scenario_t *s)
{
    FILE *f = fopen(file, "r");
    if (!f) {
        fprintf(stderr, "towsim: %s: %s\n", file, strerror(errno));
        return -1;
    }
    memset(s, 0, sizeof *s);
    s->rate = 10;
    s->epoch = 1700000000;
    strcpy(s->iface, "can0");
    s->node = 10;
    s->frz1 = s->frz2 = s->drop1 = s->drop2 = s->jump_t = -1;
    s->part_t = s->snag_t = s->ice_t1 = -1;
    char line[4096];
    int ln = 0, rc = 0;
    while (rc == 0 && fgets(line, sizeof line, f)) {
        ++ln;
        char *h = strchr(line, '#');
        if (h) *h = '\0';
        char *tok[2 * MAXPTS + 4];
        int n = 0;
        for (char *p = strtok(line, " \t\r\n"); p && n < (int)(sizeof tok / sizeof tok[0]); p = strtok(NULL, " \t\r\n"))
            tok[n++] = p;
        if (n == 0) continue;
        double v[2 * MAXPTS + 2];
        int nv = 0;
        int first = (!strcmp(tok[0], "fault") || !strcmp(tok[0], "iface")) ? 2 : 1;
        for (int i = first; i < n; ++i) {
            char *e;
            v[nv++] = strtod(tok[i], &e);
            if (*e || !isfinite(v[nv - 1])) {
                if (strcmp(tok[0], "iface")) rc = fail_line(file, ln, "value is not a number");
                break;
            }
        }
        if (rc) break;
        profile_t *p = NULL;
        if (!strcmp(tok[0], "duration_s") && nv == 1 && v[0] > 0) {
            s->duration = v[0];
        } else if (!strcmp(tok[0], "frame_rate_hz") && nv == 1 && v[0] > 0 && v[0] <= 1000) {
            s->rate = v[0];
        } else if (!strcmp(tok[0], "start_epoch_s") && nv == 1 && v[0] >= 0) {
            s->epoch = v[0];
        } else if (!strcmp(tok[0], "node_id") && nv == 1 && v[0] >= 0 && v[0] <= 255) {
            s->node = (int)v[0];
        } else if (!strcmp(tok[0], "iface") && n == 2 && strlen(tok[1]) < sizeof s->iface) {
            strcpy(s->iface, tok[1]);
        } else if (!strcmp(tok[0], "no_air_data") && n == 1) {
            s->no_air = 1;
        } else if (!strcmp(tok[0], "no_radio_height") && n == 1) {
            s->no_radio = 1;
        } else if (!strcmp(tok[0], "tas_mps")) {
            p = &s->tas;
        } else if (!strcmp(tok[0], "cable_m")) {
            p = &s->cable;
        } else if (!strcmp(tok[0], "altitude_m")) {
            p = &s->alt;
        } else if (!strcmp(tok[0], "terrain_m")) {
            p = &s->terrain;
        } else if (!strcmp(tok[0], "fault") && n >= 2 && !strcmp(tok[1], "frozen_length") && nv == 2) {
            s->frz1 = v[0], s->frz2 = v[1];
        } else if (!strcmp(tok[0], "fault") && n >= 2 && !strcmp(tok[1], "tas_dropout") && nv == 2) {
            s->drop1 = v[0], s->drop2 = v[1];
        } else if (!strcmp(tok[0], "fault") && n >= 2 && !strcmp(tok[1], "length_jump") && nv == 2) {
            s->jump_t = v[0], s->jump_d = v[1];
        } else if (!strcmp(tok[0], "fault") && n >= 2 && !strcmp(tok[1], "cable_parted") && nv == 2 &&
                   v[0] >= 0 && v[1] >= 0) {
            s->part_t = v[0], s->part_f = v[1];
        } else if (!strcmp(tok[0], "fault") && n >= 2 && !strcmp(tok[1], "snag") && nv == 2 && v[0] >= 0 &&
                   v[1] > 0) {
            s->snag_t = v[0], s->snag_f = v[1];
        } else if (!strcmp(tok[0], "fault") && n >= 2 && !strcmp(tok[1], "icing") && nv == 3 && v[0] >= 0 &&
                   v[1] > v[0] && v[2] > 0) {
            s->ice_t1 = v[0], s->ice_t2 = v[1], s->ice_f = v[2];
        } else if (!strcmp(tok[0], "tension_noise") && nv == 3 && v[0] >= 0 && v[0] < 1 && v[1] > 0 &&
                   v[2] >= 0 && v[2] == floor(v[2])) {
            /* phases from the seed: a 64-bit LCG (Knuth's MMIX constants), top bits */
            uint64_t x = (uint64_t)v[2] * 2862933555777941757ull + 3037000493ull;
            s->noise_a = v[0], s->noise_hz = v[1];
            for (int k = 0; k < 3; ++k) {
                x = x * 6364136223846793005ull + 1442695040888963407ull;
                s->noise_ph[k] = 2.0 * M_PI * (double)(x >> 11) / 9007199254740992.0;
            }
        } else {
            rc = fail_line(file, ln, "unknown key or wrong number of values");
        }
        if (p && rc == 0) {
            if (nv < 2 || nv % 2 || nv / 2 > MAXPTS) {
                rc = fail_line(file, ln, "a profile needs pairs 't v' (at most 256)");
            } else {
                p->n = nv / 2;
                for (int i = 0; i < p->n; ++i) {
                    p->t[i] = v[2 * i];
                    p->v[i] = v[2 * i + 1];
                    if (i && p->t[i] <= p->t[i - 1]) rc = fail_line(file, ln, "profile times must increase");
                }
            }
        }
    }
    fclose(f);
    if (rc == 0 && s->duration <= 0) rc = fail_line(file, 0, "duration_s missing");
    if (rc == 0 && (s->tas.n == 0 || s->cable.n == 0)) rc = fail_line(file, 0, "tas_mps and cable_m profiles are required");
    return rc;
}

/* ISA troposphere: T = 288.15 - 0.0065 h, p = 1013.25 (T/288.15)^5.25588 hPa */
static void isa(double h, double *p_hpa, double *t_k)
{
    *t_k = 288.15 - 0.0065 * h;
    *p_hpa = 1013.25 * pow(*t_k / 288.15, 5.25588);
}

static int make_logs(const scenario_t *s, const char *cd, const char *csv, const tow_config_t *cfg)
{
    FILE *fc = cd ? fopen(cd, "w") : NULL, *fv = csv ? fopen(csv, "w") : NULL;
    if ((cd && !fc) || (csv && !fv)) {
        fprintf(stderr, "towsim: cannot write output: %s\n", strerror(errno));
        return 1;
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
        double t = k / s->rate;
        double tas = prof(&s->tas, t, 0), cab = prof(&s->cable, t, 0);
        double dt = 0.5 / s->rate;
        double rate = (prof(&s->cable, t + dt, 0) - prof(&s->cable, t - dt, 0)) / (2 * dt);
        double h = prof(&s->alt, t, 0), terr = prof(&s->terrain, t, 0), p, tk;
        isa(h, &p, &tk);
        if (s->jump_t >= 0 && t >= s->jump_t) cab += s->jump_d;
        if (s->frz1 >= 0 && t >= s->frz1 && t <= s->frz2) {
            if (isnan(frozen_val)) frozen_val = cab;
            cab = frozen_val;
        }
        bool send_tas = !(s->drop1 >= 0 && t >= s->drop1 && t <= s->drop2);
        double tension = NAN;
        if (cfg) {
            double rho = s->no_air ? 1.225 : p * 100.0 / (287.053 * tk);
            double cd_now = cfg->cd;
            if (s->ice_t1 >= 0 && t > s->ice_t1) /* the drag the iced body really has */
                cd_now *= 1.0 + (s->ice_f - 1.0) * fmin((t - s->ice_t1) / (s->ice_t2 - s->ice_t1), 1.0);
            double W = cfg->mass_kg * 9.80665, D = cd_now * 0.5 * rho * tas * tas * cfg->ref_area_m2;
            tension = sqrt(W * W + D * D);
            if (s->snag_t >= 0 && t >= s->snag_t) tension *= s->snag_f;
            if (s->part_t >= 0 && t >= s->part_t) tension = s->part_f * W;
            if (s->noise_a > 0) {
                const double w = 2.0 * M_PI * s->noise_hz * t;
                tension *= 1.0 + s->noise_a * (0.5 * sin(w + s->noise_ph[0]) + 0.3 * sin(1.7 * w + s->noise_ph[1]) +
                                               0.2 * sin(2.9 * w + s->noise_ph[2]));
            }
        }
        /* each input's value and whether the scenario sends it, by tow_input_t */
        double v[TOW_IN_COUNT];
        bool on[TOW_IN_COUNT];
        v[TOW_IN_TAS] = tas, on[TOW_IN_TAS] = send_tas;
        v[TOW_IN_P_STATIC] = p, on[TOW_IN_P_STATIC] = !s->no_air;
        v[TOW_IN_SAT] = tk, on[TOW_IN_SAT] = !s->no_air;
        v[TOW_IN_RADIO_HEIGHT] = h - terr, on[TOW_IN_RADIO_HEIGHT] = !s->no_radio;
        v[TOW_IN_CABLE] = cab, on[TOW_IN_CABLE] = true;
        v[TOW_IN_TENSION] = tension, on[TOW_IN_TENSION] = cfg != NULL;
        v[TOW_IN_PAYOUT_RATE] = rate, on[TOW_IN_PAYOUT_RATE] = true;
        if (fc) {
            for (int i = 0; i < TOW_IN_COUNT; ++i) {
                if (!on[i]) continue;
                tow_can_frame_t fr;
                tow_encode_float(&fr, tow_inputs[i].can_id, (uint8_t)s->node, code[i]++, (float)v[i]);
                tow_candump_write(fc, (uint64_t)llround((s->epoch + t) * 1e6), s->iface, &fr);
            }
        }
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
    int rc = 0;
    if (fc && fclose(fc)) rc = 1;
    if (fv && fclose(fv)) rc = 1;
    return rc;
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
    printf("mode %s V %.3f s %.3f sigma %.5f phi_deg %.4f mu_mw %.4f tau_end %.1f growth_rate %.6g max_real_root %.6g %s\n",
           lateral ? "lateral" : "longitudinal", v, s, ch.sigma, ch.phi_rad * 180 / M_PI, ch.body.mu_mw, tau_end,
           growth, re, growth > 0 ? "GROWING" : "DECAYING");
    return 0;
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: towsim SCENARIO [--candump OUT.log] [--csv OUT.csv] [--config FILE]\n"
            "       towsim --integrate --config FILE --tas V --cable S [--rho R] [--tau T] [--lateral]\n"
            "Makes flight logs from a scenario, or integrates the linear equations of motion.\n"
            "      --candump FILE  write the scenario's input frames as a candump log (default: none)\n"
            "      --csv FILE      write the scenario's inputs as a CSV log (default: none)\n"
            "  -c, --config FILE   body and wire (needed for tension frames and --integrate)\n"
            "      --integrate     integrate (37) (or (57) with --lateral) from a small disturbance\n"
            "      --lateral       the lateral equations (57) instead of the longitudinal (37)\n"
            "      --tas V         airspeed, m/s (--integrate; required)\n"
            "      --cable S       cable length, m (--integrate; required)\n"
            "      --rho R         air density, kg/m^3 (default 1.225)\n"
            "      --tau T         non-dimensional time to integrate to (default: 40 / the largest\n"
            "                      real part of the roots, within 60 .. 4000)\n"
            "  -h, --help          this text\n"
            "  -V, --version       the version and the wire table's CRC\n");
}

int main(int argc, char **argv)
{
    enum { O_CANDUMP = 256, O_CSV, O_INTEGRATE, O_LATERAL, O_TAS, O_CABLE, O_RHO, O_TAU };
    static const struct option opts[] = {
        {"candump", required_argument, 0, O_CANDUMP}, {"csv", required_argument, 0, O_CSV},
        {"config", required_argument, 0, 'c'},        {"integrate", no_argument, 0, O_INTEGRATE},
        {"lateral", no_argument, 0, O_LATERAL},       {"tas", required_argument, 0, O_TAS},
        {"cable", required_argument, 0, O_CABLE},     {"rho", required_argument, 0, O_RHO},
        {"tau", required_argument, 0, O_TAU},         {"help", no_argument, 0, 'h'},
        {"version", no_argument, 0, 'V'},             {0, 0, 0, 0}};
    const char *scen = NULL, *cd = NULL, *csv = NULL, *cfgp = NULL;
    double tas = NAN, cable = NAN, rho = 1.225, tau = 0;
    int integ = 0, lateral = 0, c;
    bool ok = true;
    opterr = 0;
    while (ok && (c = getopt_long(argc, argv, ":c:hV", opts, NULL)) != -1) {
        switch (c) {
        case O_CANDUMP: cd = optarg; break;
        case O_CSV: csv = optarg; break;
        case 'c': cfgp = optarg; break;
        case O_INTEGRATE: integ = 1; break;
        case O_LATERAL: lateral = 1; break;
        case O_TAS: ok = tow_cli_number("towsim", "--tas", optarg, 0.0, 1000.0, &tas); break;
        case O_CABLE: ok = tow_cli_number("towsim", "--cable", optarg, 0.0, 1.0e5, &cable); break;
        case O_RHO: ok = tow_cli_number("towsim", "--rho", optarg, 0.0, 10.0, &rho); break;
        case O_TAU: ok = tow_cli_number("towsim", "--tau", optarg, 0.0, 1.0e9, &tau); break;
        case 'h': usage(stdout); return TOW_EXIT_OK;
        case 'V': tow_cli_version("towsim"); return TOW_EXIT_OK;
        case ':': fprintf(stderr, "towsim: option '%s' needs a value\n", argv[optind - 1]); ok = false; break;
        default: fprintf(stderr, "towsim: bad argument '%s'\n", argv[optind - 1]); ok = false; break;
        }
    }
    if (ok && optind < argc) scen = argv[optind++];
    if (ok && optind < argc) {
        fprintf(stderr, "towsim: bad argument '%s'\n", argv[optind]);
        ok = false;
    }
    if (!ok) {
        usage(stderr);
        return TOW_EXIT_USAGE;
    }
    tow_config_t cfg;
    char err[512];
    if (cfgp && tow_ini_load(cfgp, &cfg, err, sizeof err) != 0) {
        fprintf(stderr, "towsim: %s\n", err);
        return 3;
    }
    if (integ) {
        if (!cfgp || !(tas > 0) || !(cable > 0) || !(rho > 0)) {
            fprintf(stderr, "usage: towsim --integrate --config FILE --tas V --cable S [--rho R] [--lateral]\n");
            return 2;
        }
        return integrate(&cfg, tas, cable, rho, lateral, tau);
    }
    if (!scen || (!cd && !csv)) {
        fprintf(stderr, "usage: towsim SCENARIO [--candump OUT.log] [--csv OUT.csv] [--config FILE]\n");
        return 2;
    }
    scenario_t s;
    if (read_scenario(scen, &s) != 0) return 1;
    return make_logs(&s, cd, csv, cfgp ? &cfg : NULL);
}
