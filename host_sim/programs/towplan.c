/* towplan - pre-flight planning (docs/programs.md): the safe payout band against
 * airspeed at each planned altitude, V_min against cable length, a chart
 * and a one-page card for the crew, all from the float core the aircraft
 * runs, cross-checked against the double-precision exact path.
 *
 *   towplan --config FILE [--tas MIN:MAX:STEP] [--altitude-m LIST |
 *           --altitude-ft LIST | --p-hpa P --sat-k T] [--margin X]
 *           [--cable MIN:MAX:STEP] [-o TABLE.csv] [--vmin-out FILE.csv]
 *           [--exact-out FILE.csv] [--plot CHART.png|.svg] [--card CARD.pdf]
 *           [--units si|aviation] [--sortie SCENARIO] [--date TEXT]
 *
 * The table goes to -o (default stdout), the summary to stderr. Numbers
 * are printed with nine significant digits: a float reads back bit for
 * bit. Exit 0; 2 bad command line; 3 configuration; 4 the wire table fails
 * its built-in test; 1 a file cannot be written or gnuplot fails.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tow_cli.h"
#include "tow_isa.h"
#include "tow_lumped.h"
#include "tow_plan.h"
#include "tow_table.h"

#define PROG "towplan"
#define FT_M 0.3048

/* ---- table of contents ---- */
static int parse_range(const char *opt, const char *s, double lo, double hi, double v[3]);
static int parse_list(const char *opt, const char *s, double scale, tow_plan_t *p);
static void cell(FILE *f, double v);
static int write_band(const tow_plan_t *p, const char *path);
static int write_vmin(const tow_plan_t *p, const char *path);
static int write_exact(const tow_plan_t *p, const char *path);
static void summary(const tow_plan_t *p);
static int lumped_points(tow_plan_t *p);

static tow_plan_t plan; /* 10 MB of points: static */

static void usage(FILE *f)
{
    fprintf(f,
            "Usage: towplan --config FILE [options]\n"
            "Pre-flight planning: the safe payout band against airspeed, V_min against length, from the core.\n"
            "  -c, --config FILE      body, wire, limits (required)\n"
            "      --tas MIN:MAX:STEP airspeeds, m/s (default: the configured plausible range in 5 m/s steps)\n"
            "      --altitude-m LIST  ISA altitudes, m, comma-separated, -500 .. 11000 (default 0)\n"
            "      --altitude-ft LIST ISA altitudes, ft, comma-separated (instead of --altitude-m)\n"
            "      --p-hpa P          static pressure, hPa, with --sat-k (instead of an altitude)\n"
            "      --sat-k T          static air temperature, K, with --p-hpa\n"
            "      --margin X         required (51) margin, 0 .. 10 (default: the config's)\n"
            "      --cable MIN:MAX:STEP lengths of the V_min table, m (default: 20 steps up to the drum)\n"
            "  -o, --output FILE      the band table, CSV (default: stdout)\n"
            "      --vmin-out FILE    V_min against cable length, CSV (default: none)\n"
            "      --exact-out FILE   the double-precision exact path at the same points, CSV (default: none)\n"
            "  -p, --plot FILE        the chart, PNG or SVG by the name's ending (default: none)\n"
            "      --card FILE        the crew's one-page A5 card, PDF (default: none)\n"
            "      --units U          si or aviation (kt, ft) on the chart and card (default si)\n"
            "      --sortie FILE      a planned flight (towsim scenario) over the chart, its segments\n"
            "                         outside the band listed (default: none)\n"
            "      --date TEXT        the date on the card (default: today, UTC)\n"
            "      --lumped           also the lumped-mass model's limits (beyond the paper, not validated\n"
            "                         by flight data): columns s_min_full_drag_m (light wire, full drag)\n"
            "                         and s_min_heavy_wire_m (the config's wire with its weight and its\n"
            "                         inertia, quasi-static drag, judged on the body's modes), and on the\n"
            "                         chart and the card (up to 2 s a point)\n"
            "  -h, --help             this text\n"
            "  -V, --version          the version and the wire table's CRC\n");
}

/* ---- command line ---- */

/* "MIN:MAX:STEP" with lo <= MIN <= MAX <= hi, STEP > 0 */
static int parse_range(const char *opt, const char *s, double lo, double hi, double v[3])
{
    char buf[128];
    char *f[3], *save = NULL;
    int n = 0;
    if (strlen(s) >= sizeof buf) return -1;
    strcpy(buf, s);
    for (char *t = strtok_r(buf, ":", &save); t != NULL && n < 3; t = strtok_r(NULL, ":", &save)) f[n++] = t;
    if (n != 3 || strtok_r(NULL, ":", &save) != NULL) {
        fprintf(stderr, PROG ": %s: '%s' is not MIN:MAX:STEP\n", opt, s);
        return -1;
    }
    for (int i = 0; i < 3; ++i)
        if (!tow_cli_number(PROG, opt, f[i], -1.0e9, 1.0e9, &v[i])) return -1;
    if (!(v[2] > 0.0)) {
        fprintf(stderr, PROG ": %s: the step must be above 0 (got %g)\n", opt, v[2]);
        return -1;
    }
    if (v[0] > v[1]) {
        fprintf(stderr, PROG ": %s: MIN %g is above MAX %g\n", opt, v[0], v[1]);
        return -1;
    }
    if (v[0] < lo || v[1] > hi) {
        fprintf(stderr, PROG ": %s: %g .. %g is outside %g .. %g\n", opt, v[0], v[1], lo, hi);
        return -1;
    }
    return 0;
}

/* altitudes "A,B,C" times scale (ft to m) within the ISA troposphere */
static int parse_list(const char *opt, const char *s, double scale, tow_plan_t *p)
{
    char buf[256];
    char *save = NULL;
    if (strlen(s) >= sizeof buf) return -1;
    strcpy(buf, s);
    p->n_atm = 0;
    for (char *t = strtok_r(buf, ",", &save); t != NULL; t = strtok_r(NULL, ",", &save)) {
        double h, ph, tk;
        if (p->n_atm == TOW_PLAN_MAX_ATM) {
            fprintf(stderr, PROG ": %s: at most %d altitudes\n", opt, TOW_PLAN_MAX_ATM);
            return -1;
        }
        if (!tow_cli_number(PROG, opt, t, -1.0e9, 1.0e9, &h)) return -1;
        if (tow_isa(h * scale, &ph, &tk) != 0) {
            fprintf(stderr, PROG ": %s: %g is outside the ISA troposphere (-500 .. 11000 m)\n", opt, h);
            return -1;
        }
        tow_plan_atm_t *a = &p->atm[p->n_atm++];
        a->alt_m = h * scale;
        a->p_hpa = (float)ph;
        a->sat_k = (float)tk;
    }
    if (p->n_atm == 0) {
        fprintf(stderr, PROG ": %s: no altitude in '%s'\n", opt, s);
        return -1;
    }
    return 0;
}

/* the values of a range, MIN + k STEP up to MAX (within a millionth of a step) */
static int fill(float *out, int cap, const double r[3], const char *opt)
{
    const double n = floor((r[1] - r[0]) / r[2] + 1e-6) + 1.0;
    if (n > cap) {
        fprintf(stderr, PROG ": %s: %.0f values, at most %d\n", opt, n, cap);
        return -1;
    }
    for (int k = 0; k < (int)n; ++k) out[k] = (float)(r[0] + k * r[2]);
    return (int)n;
}

/* ---- tables ---- */

/* ",V": nine digits (a float reads back exactly); empty for NaN */
static void cell(FILE *f, double v)
{
    if (isnan(v)) {
        fputc(',', f);
    } else {
        fprintf(f, ",%.9g", v);
    }
}

static FILE *open_out(const char *path)
{
    FILE *f = (path == NULL || strcmp(path, "-") == 0) ? stdout : fopen(path, "w");
    if (f == NULL) fprintf(stderr, PROG ": %s: %s\n", path, strerror(errno));
    return f;
}

static int close_out(FILE *f, const char *path)
{
    int bad = ferror(f);
    if (f != stdout) {
        bad |= fclose(f);
    } else {
        bad |= fflush(f);
    }
    if (bad) fprintf(stderr, PROG ": %s: write failed\n", path ? path : "stdout");
    return bad ? -1 : 0;
}

static void atm_cells(FILE *f, const tow_plan_atm_t *at, const tow_advisory_t *a)
{
    if (!isnan(at->alt_m)) fprintf(f, "%.10g", at->alt_m); /* empty: given as p and T */
    cell(f, at->p_hpa);
    cell(f, at->sat_k);
    cell(f, a->rho_kgm3);
}

static int write_band(const tow_plan_t *p, const char *path)
{
    FILE *f = open_out(path);
    if (f == NULL) return -1;
    fputs("altitude_m,p_static_hpa,sat_k,rho_kgm3,tas_mps,s_min_m,s_max_m,s_min51_m,s_min_exact_m,"
          "s_min_lateral_m,s_max_lateral_m,binding",
          f);
    fputs(p->lumped ? ",s_min_full_drag_m,s_min_heavy_wire_m\n" : "\n", f);
    for (int i = 0; i < p->n_atm; ++i) {
        for (int j = 0; j < p->n_tas; ++j) {
            const tow_plan_pt_t *pt = &p->band[i][j];
            const tow_advisory_t *a = &pt->a;
            atm_cells(f, &p->atm[i], a);
            cell(f, pt->tas_mps);
            cell(f, a->s_min_m);
            cell(f, a->s_max_m);
            cell(f, a->s_min51_m);
            cell(f, a->s_min_exact_m);
            cell(f, a->s_min_lateral_m);
            cell(f, a->s_max_lateral_m);
            fprintf(f, ",%s", pt->no_safe ? "NO_SAFE_RANGE" : tow_bind_names[pt->bind]);
            if (p->lumped) {
                cell(f, pt->lm_full_m);
                cell(f, pt->lm_heavy_m);
            }
            fputc('\n', f);
        }
    }
    return close_out(f, path);
}

/* --lumped: each band point's limits by the lumped-mass model, at the
 * point's airspeed and the density the core used. A point the model
 * fails at (no steady shape) is left empty and said on stderr. */
static int lumped_points(tow_plan_t *p)
{
    int rc = 0;
    for (int i = 0; i < p->n_atm; ++i)
        for (int j = 0; j < p->n_tas; ++j) {
            tow_plan_pt_t *pt = &p->band[i][j];
            pt->lm_full_m = pt->lm_heavy_m = NAN;
            pt->lm_ok = false;
            if (!pt->ok) continue;
            tow_lm_t m;
            double h[3];
            /* the config's heavy wire, weight and inertia: 20, 40, 80 segments, extrapolated
             * (1: beyond the light-wire limit from sigma 0.3: empty) */
            tow_lm_from_config(&p->cfg, pt->tas_mps, pt->a.rho_kgm3, 80, TOW_LM_QUASI_STATIC, &m);
            int e = tow_lm_limit_richardson(&m, 60, h, &pt->lm_heavy_m);
            tow_lm_from_config(&p->cfg, pt->tas_mps, pt->a.rho_kgm3, 40, TOW_LM_FULL, &m);
            m.wire_mass_per_m_kg = 0.0;
            if (e >= 0 && tow_lm_limit(&m, 60, &pt->lm_full_m) < 0) e = -1;
            if (e < 0) {
                fprintf(stderr, "towplan: --lumped: the lumped model failed at %g m/s (no steady shape)\n",
                        (double)pt->tas_mps);
                pt->lm_full_m = pt->lm_heavy_m = NAN;
                rc = -1;
                continue;
            }
            pt->lm_ok = true;
        }
    return rc;
}

static int write_vmin(const tow_plan_t *p, const char *path)
{
    FILE *f = open_out(path);
    if (f == NULL) return -1;
    fputs("altitude_m,p_static_hpa,sat_k,rho_kgm3,cable_m,tas_mps,v_min_mps\n", f);
    for (int i = 0; i < p->n_atm; ++i) {
        for (int j = 0; j < p->n_len; ++j) {
            const tow_plan_pt_t *pt = &p->vmin[i][j];
            atm_cells(f, &p->atm[i], &pt->a);
            cell(f, pt->cable_m);
            cell(f, pt->tas_mps);
            cell(f, pt->a.v_min_mps);
            fputc('\n', f);
        }
    }
    return close_out(f, path);
}

/* the exact path's values at every point of both tables, beside the nominal
 * body's float values they are compared with */
static int write_exact(const tow_plan_t *p, const char *path)
{
    FILE *f = open_out(path);
    if (f == NULL) return -1;
    fputs("table,altitude_m,tas_mps,cable_m,s_min51_m,s_min_exact_m,s_min_lateral_m,s_max_lateral_m,"
          "v_min_mps,core_s_min51_m,core_s_min_exact_m,core_s_min_lateral_m,core_s_max_lateral_m,"
          "core_v_min_mps\n",
          f);
    for (int t = 0; t < 2; ++t) {
        for (int i = 0; i < p->n_atm; ++i) {
            const int n = t ? p->n_len : p->n_tas;
            for (int j = 0; j < n; ++j) {
                const tow_plan_pt_t *pt = t ? &p->vmin[i][j] : &p->band[i][j];
                const ref_advice_t *x = &pt->ref;
                const tow_advisory_t *a = &pt->nom;
                if (!pt->ref_ok) continue;
                fprintf(f, "%s,", t ? "vmin" : "band");
                if (!isnan(p->atm[i].alt_m)) fprintf(f, "%.10g", p->atm[i].alt_m);
                cell(f, pt->tas_mps);
                cell(f, pt->cable_m);
                fprintf(f, ",%.12g,%.12g,%.12g,%.12g", x->s_min51_m, x->s_min_exact_m, x->s_min_lateral_m,
                        x->s_max_lateral_m);
                if (t) {
                    fprintf(f, ",%.12g", x->v_min_mps);
                } else {
                    fputc(',', f);
                }
                cell(f, a->s_min51_m);
                cell(f, a->s_min_exact_m);
                cell(f, a->s_min_lateral_m);
                cell(f, a->s_max_lateral_m);
                cell(f, t ? a->v_min_mps : NAN);
                fputc('\n', f);
            }
        }
    }
    return close_out(f, path);
}

/* ---- summary ---- */

static const char *outside_text[] = {"inside", "below s_min", "above s_max", "no safe range", "no limits"};

static void summary(const tow_plan_t *p)
{
    const tow_config_t *c = &p->cfg;
    const double vk = p->aviation ? 1.0 / 0.514444 : 1.0;
    const char *vu = p->aviation ? "kt" : "m/s";
    fprintf(stderr, PROG ": %s (sha256 %s)\n", p->cfg_path, p->sha256);
    fprintf(stderr, "  body %s; margin %g; tolerance", p->text.body_name[0] ? p->text.body_name : "(unnamed)",
            (double)c->margin);
    if (tow_config_has_tolerance(c)) {
        fprintf(stderr, " cd %g, czw %g, cma %g, cmq %g, inertia %g\n", (double)c->tol_cd, (double)c->tol_czw,
                (double)c->tol_cma, (double)c->tol_cmq, (double)c->tol_inertia);
    } else {
        fprintf(stderr, " none\n");
    }
    fprintf(stderr, "  %d atmosphere%s x %d airspeeds, V_min at %d lengths: core %.4f s, cross-check %.3f s\n",
            p->n_atm, p->n_atm == 1 ? "" : "s", p->n_tas, p->n_len, p->core_s, p->check_s);
    for (int i = 0; i < p->n_atm; ++i) {
        const tow_plan_atm_t *at = &p->atm[i];
        int first = -1, nosafe = 0;
        for (int j = 0; j < p->n_tas; ++j) {
            const tow_plan_pt_t *pt = &p->band[i][j];
            if (pt->ok && !pt->no_safe && first < 0) first = j;
            nosafe += pt->no_safe;
        }
        if (isnan(at->alt_m)) {
            fprintf(stderr, "  %.2f hPa, %.2f K:", (double)at->p_hpa, (double)at->sat_k);
        } else {
            fprintf(stderr, "  %g m (%.2f hPa, %.2f K):", at->alt_m, (double)at->p_hpa, (double)at->sat_k);
        }
        if (first < 0) {
            fprintf(stderr, " no safe payout at any airspeed of the table\n");
        } else {
            const tow_plan_pt_t *pt = &p->band[i][first];
            fprintf(stderr, " safe payout from %.4g %s (%.4g .. %.4g m, s_min by %s)", pt->tas_mps * vk, vu,
                    (double)pt->a.s_min_m, (double)pt->a.s_max_m, tow_bind_names[pt->bind]);
            fprintf(stderr, "; %d airspeed%s with no safe range\n", nosafe, nosafe == 1 ? "" : "s");
        }
    }
    const tow_plan_diff_t *d = &p->diff;
    fprintf(stderr,
            "  float core vs double exact path, %d points: largest relative difference (51) %.2g, exact %.2g, "
            "lateral %.2g, V_min %.2g; %d where only one has a limit\n",
            d->n, d->d51, d->dexact, d->dlat, d->dvmin, d->mismatch);
    if (p->sortie_path == NULL) return;
    int segs = 0;
    for (int k = 0; k < p->n_sortie;) {
        const int o = p->sortie[k].outside;
        int e = k;
        while (e + 1 < p->n_sortie && p->sortie[e + 1].outside == o) ++e;
        if (o != 0) {
            float worst = p->sortie[k].p.cable_m, lim = NAN;
            for (int j = k; j <= e; ++j) {
                const tow_plan_pt_t *pt = &p->sortie[j].p;
                if (o == 1 && !(pt->a.s_min_m - pt->cable_m < lim - worst)) worst = pt->cable_m, lim = pt->a.s_min_m;
                if (o == 2 && !(pt->cable_m - pt->a.s_max_m < worst - lim)) worst = pt->cable_m, lim = pt->a.s_max_m;
            }
            if (segs++ == 0) fprintf(stderr, "  sortie %s: outside the band\n", p->sortie_path);
            fprintf(stderr, "    t %.1f .. %.1f s: %s", p->sortie[k].t_s, p->sortie[e].t_s, outside_text[o]);
            if (o == 1 || o == 2)
                fprintf(stderr, " (worst: cable %.1f m against %s %.1f m)", (double)worst,
                        o == 1 ? "s_min" : "s_max", (double)lim);
            fputc('\n', stderr);
        }
        k = e + 1;
    }
    if (segs == 0) fprintf(stderr, "  sortie %s: inside the band throughout\n", p->sortie_path);
}

/* ---- main ---- */

/* ---- the command line ---- */

typedef struct {
    const char *out, *vmin_out, *exact_out, *plot, *card;
    const char *tas_s, *cable_s, *alt_s, *units, *date;
    double alt_scale, ph, tk, margin;
} args_t;

/* a file name that must end in one of the endings (NULL: none given) */
static bool ends_in(const char *opt, const char *path, const char *e1, const char *e2)
{
    const char *dot = path ? strrchr(path, '.') : NULL;
    if (path == NULL || (dot != NULL && (strcmp(dot, e1) == 0 || (e2 && strcmp(dot, e2) == 0)))) return true;
    fprintf(stderr, PROG ": %s: '%s' does not end in %s%s%s\n", opt, path, e1, e2 ? " or " : "", e2 ? e2 : "");
    return false;
}

/* the options into *a and the plan's own fields; false on a usage error (said) */
static bool parse_args(int argc, char **argv, args_t *a, tow_plan_t *p, int *exit_now)
{
    enum { O_TAS = 256, O_ALT_M, O_ALT_FT, O_P, O_T, O_MARGIN, O_CABLE, O_VMIN, O_EXACT, O_CARD, O_UNITS,
           O_SORTIE, O_DATE, O_LUMPED };
    static const struct option opts[] = {
        {"config", required_argument, 0, 'c'},      {"tas", required_argument, 0, O_TAS},
        {"altitude-m", required_argument, 0, O_ALT_M}, {"altitude-ft", required_argument, 0, O_ALT_FT},
        {"p-hpa", required_argument, 0, O_P},       {"sat-k", required_argument, 0, O_T},
        {"margin", required_argument, 0, O_MARGIN}, {"cable", required_argument, 0, O_CABLE},
        {"output", required_argument, 0, 'o'},      {"vmin-out", required_argument, 0, O_VMIN},
        {"exact-out", required_argument, 0, O_EXACT}, {"plot", required_argument, 0, 'p'},
        {"card", required_argument, 0, O_CARD},     {"units", required_argument, 0, O_UNITS},
        {"sortie", required_argument, 0, O_SORTIE}, {"date", required_argument, 0, O_DATE},
        {"lumped", no_argument, 0, O_LUMPED},
        {"help", no_argument, 0, 'h'},              {"version", no_argument, 0, 'V'},
        {0, 0, 0, 0}};
    static const args_t none = {NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, "si", NULL, 1.0, NAN, NAN, NAN};
    bool ok = true;
    int c;
    *a = none;
    *exit_now = -1;
    opterr = 0;
    while (ok && (c = getopt_long(argc, argv, ":c:o:p:hV", opts, NULL)) != -1) {
        switch (c) {
        case 'c': p->cfg_path = optarg; break;
        case O_TAS: a->tas_s = optarg; break;
        case O_ALT_M:
        case O_ALT_FT:
            if (a->alt_s != NULL) {
                fprintf(stderr, PROG ": give --altitude-m or --altitude-ft once\n");
                ok = false;
            }
            a->alt_s = optarg;
            a->alt_scale = (c == O_ALT_FT) ? FT_M : 1.0;
            break;
        case O_P: ok = tow_cli_number(PROG, "--p-hpa", optarg, 50.0, 1200.0, &a->ph); break;
        case O_T: ok = tow_cli_number(PROG, "--sat-k", optarg, 150.0, 350.0, &a->tk); break;
        case O_MARGIN: ok = tow_cli_number(PROG, "--margin", optarg, 0.0, 10.0, &a->margin); break;
        case O_CABLE: a->cable_s = optarg; break;
        case 'o': a->out = optarg; break;
        case O_VMIN: a->vmin_out = optarg; break;
        case O_EXACT: a->exact_out = optarg; break;
        case 'p': a->plot = optarg; break;
        case O_CARD: a->card = optarg; break;
        case O_UNITS: a->units = optarg; break;
        case O_SORTIE: p->sortie_path = optarg; break;
        case O_DATE: a->date = optarg; break;
        case O_LUMPED: p->lumped = true; break;
        case 'h': usage(stdout); *exit_now = TOW_EXIT_OK; return true;
        case 'V': tow_cli_version(PROG); *exit_now = TOW_EXIT_OK; return true;
        case ':': fprintf(stderr, PROG ": option '%s' needs a value\n", argv[optind - 1]); ok = false; break;
        default: fprintf(stderr, PROG ": bad argument '%s'\n", argv[optind - 1]); ok = false; break;
        }
    }
    if (ok && optind < argc) {
        fprintf(stderr, PROG ": bad argument '%s'\n", argv[optind]);
        ok = false;
    }
    if (ok && p->cfg_path == NULL) {
        fprintf(stderr, PROG ": --config FILE is required\n");
        ok = false;
    }
    if (ok && strcmp(a->units, "si") != 0 && strcmp(a->units, "aviation") != 0) {
        fprintf(stderr, PROG ": --units: '%s' is not si or aviation\n", a->units);
        ok = false;
    }
    if (ok && (isnan(a->ph) != isnan(a->tk))) {
        fprintf(stderr, PROG ": --p-hpa and --sat-k go together\n");
        ok = false;
    }
    if (ok && !isnan(a->ph) && a->alt_s != NULL) {
        fprintf(stderr, PROG ": give altitudes or --p-hpa/--sat-k, not both\n");
        ok = false;
    }
    ok = ok && ends_in("--plot", a->plot, ".png", ".svg") && ends_in("--card", a->card, ".pdf", NULL);
    if (ok && a->alt_s != NULL)
        ok = parse_list(a->alt_scale == 1.0 ? "--altitude-m" : "--altitude-ft", a->alt_s, a->alt_scale, p) == 0;
    return ok;
}

/* the built-in test, the configuration and its digest: TOW_EXIT_OK or the exit code */
static int load(tow_plan_t *p, const args_t *a)
{
    /* the built-in test at start (its advisors are made per point: tow_adv_init
     * leaves the table to the program) */
    if (tow_table_crc32() != tow_wire_tbl_crc32) {
        tow_cli_bit_failed(PROG);
        return TOW_EXIT_BIT;
    }
    char err[512];
    if (tow_ini_load_text(p->cfg_path, &p->cfg, &p->text, err, sizeof err) != 0) {
        fprintf(stderr, PROG ": %s\n", err);
        return TOW_EXIT_CONFIG;
    }
    if (tow_sha256_file(p->cfg_path, p->sha256) != 0) {
        fprintf(stderr, PROG ": %s: %s\n", p->cfg_path, strerror(errno));
        return TOW_EXIT_CONFIG;
    }
    if (!isnan(a->margin)) p->cfg.margin = (float)a->margin;
    p->aviation = strcmp(a->units, "aviation") == 0;
    return TOW_EXIT_OK;
}

/* the atmospheres, airspeeds, lengths and the date: TOW_EXIT_OK or TOW_EXIT_USAGE */
static int grids(tow_plan_t *p, const args_t *a)
{
    const tow_config_t *cfg = &p->cfg;
    /* the atmospheres: ISA sea level by default */
    if (!isnan(a->ph)) {
        p->n_atm = 1;
        p->atm[0].alt_m = NAN;
        p->atm[0].p_hpa = (float)a->ph;
        p->atm[0].sat_k = (float)a->tk;
    } else if (a->alt_s == NULL) {
        (void)parse_list("--altitude-m", "0", 1.0, p);
    }
    /* the airspeeds: within the configured plausible range (the core refuses others) */
    double r[3];
    const double vlo = cfg->tas_min_mps, vhi = cfg->tas_max_mps;
    if (a->tas_s != NULL) {
        if (parse_range("--tas", a->tas_s, vlo, vhi, r) != 0) return TOW_EXIT_USAGE;
        if (!(r[0] > vlo)) {
            fprintf(stderr, PROG ": --tas: %g is not above the configured tas_min_mps %g\n", r[0], vlo);
            return TOW_EXIT_USAGE;
        }
    } else {
        r[0] = 5.0 * (floor(vlo / 5.0) + 1.0);
        r[1] = 5.0 * floor(vhi / 5.0);
        r[2] = 5.0;
    }
    if ((p->n_tas = fill(p->tas, TOW_PLAN_MAX_TAS, r, "--tas")) < 0) return TOW_EXIT_USAGE;
    /* the V_min table's lengths; the band's points carry the midpoint of the drum */
    const double drum = cfg->drum_length_m;
    if (a->cable_s != NULL) {
        if (parse_range("--cable", a->cable_s, 0.0, drum, r) != 0) return TOW_EXIT_USAGE;
    } else {
        r[2] = drum / 20.0;
        r[0] = fmax(r[2], (double)cfg->min_length_m);
        r[1] = drum;
    }
    if ((p->n_len = fill(p->len, TOW_PLAN_MAX_LEN, r, "--cable")) < 0) return TOW_EXIT_USAGE;
    p->cable_ref_m = (float)(0.5 * drum);
    p->vmin_ref_tas = p->tas[p->n_tas / 2];
    if (a->date != NULL) {
        snprintf(p->date, sizeof p->date, "%s", a->date);
    } else {
        const time_t now = time(NULL);
        struct tm tmv;
        gmtime_r(&now, &tmv);
        strftime(p->date, sizeof p->date, "%Y-%m-%d", &tmv);
    }
    return TOW_EXIT_OK;
}

int main(int argc, char **argv)
{
    tow_plan_t *p = &plan;
    args_t a;
    int rc;
    if (!parse_args(argc, argv, &a, p, &rc)) {
        usage(stderr);
        return TOW_EXIT_USAGE;
    }
    if (rc >= 0) return rc; /* --help, --version */
    if ((rc = load(p, &a)) != TOW_EXIT_OK || (rc = grids(p, &a)) != TOW_EXIT_OK) return rc;
    if (tow_plan_run(p) != 0) return TOW_EXIT_USAGE; /* the sortie's scenario file */
    if (p->lumped && lumped_points(p) != 0) rc = TOW_EXIT_RUNTIME;
    if (write_band(p, a.out) != 0) rc = TOW_EXIT_RUNTIME;
    if (a.vmin_out && write_vmin(p, a.vmin_out) != 0) rc = TOW_EXIT_RUNTIME;
    if (a.exact_out && write_exact(p, a.exact_out) != 0) rc = TOW_EXIT_RUNTIME;
    if (a.plot && tow_plan_chart(p, a.plot) != 0) rc = TOW_EXIT_RUNTIME;
    if (a.card && tow_plan_card(p, a.card) != 0) rc = TOW_EXIT_RUNTIME;
    summary(p);
    return rc;
}
