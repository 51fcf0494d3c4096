/* tow_plan_chart.c - towplan's chart (PNG, SVG) and the crew's card (PDF),
 * drawn by gnuplot (its pngcairo, svg and pdfcairo terminals) from data
 * files in a private temporary directory. Black on white throughout: the
 * altitudes differ by dash pattern and hatching, the limit that binds by
 * the marker on s_min, so the chart reads the same printed in grey.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tow_gnuplot.h"
#include "tow_plan.h"

#define KT_MPS 0.514444
#define FT_M 0.3048
#define MAX_CARD_ROWS 14

/* ---- table of contents ---- */
typedef tow_gp_t gp_t;
static void write_data(const gp_t *g, const tow_plan_t *p);
static double length_top(const tow_plan_t *p);
static void lumped_series(const gp_t *g, const tow_plan_t *p, double top);
static void band_panel(const gp_t *g, const tow_plan_t *p, bool small);
static void vmin_panel(const gp_t *g, const tow_plan_t *p);

/* display units */
static double vk(const tow_plan_t *p)
{
    return p->aviation ? 1.0 / KT_MPS : 1.0;
}
static double lk(const tow_plan_t *p)
{
    return p->aviation ? 1.0 / FT_M : 1.0;
}
static const char *vu(const tow_plan_t *p)
{
    return p->aviation ? "kt" : "m/s";
}
static const char *lu(const tow_plan_t *p)
{
    return p->aviation ? "ft" : "m";
}

/* one altitude's name, as in the key and the card */
static void atm_name(const tow_plan_t *p, int i, char *buf, size_t n)
{
    const tow_plan_atm_t *a = &p->atm[i];
    if (isnan(a->alt_m)) {
        snprintf(buf, n, "%.1f hPa, %.1f K", (double)a->p_hpa, (double)a->sat_k);
    } else if (p->aviation) {
        snprintf(buf, n, "%.0f ft (%.0f hPa)", a->alt_m / FT_M, (double)a->p_hpa);
    } else {
        snprintf(buf, n, "%.0f m (%.0f hPa)", a->alt_m, (double)a->p_hpa);
    }
}

/* band.dat: one block per altitude (index i): x s_min s_max bind no_safe,
 * a blank line where the core gives no limits; s_min +Inf as 1e9 (off the
 * top). fill.dat: per altitude, its safe runs (blank lines between, two
 * blank lines between altitudes). vmin.dat, sortie.dat likewise. */
static void write_data(const gp_t *g, const tow_plan_t *p)
{
    FILE *b = tow_gp_data(g, "band.dat"), *fl = tow_gp_data(g, "fill.dat"), *v = tow_gp_data(g, "vmin.dat");
    for (int i = 0; i < p->n_atm; ++i) {
        bool in_run = false;
        for (int j = 0; j < p->n_tas; ++j) {
            const tow_plan_pt_t *pt = &p->band[i][j];
            const double x = pt->tas_mps * vk(p);
            if (!pt->ok) {
                fputc('\n', b);
            } else {
                const double smin = isinf(pt->a.s_min_m) ? 1e9 : pt->a.s_min_m * lk(p);
                /* 6, 7: the lumped limits (nan: none); 8: the heavy wire unstable at its range's top; 9: (39) */
                fprintf(b, "%.6g %.6g %.6g %d %d %.6g %.6g %d %.6g\n", x, smin, pt->a.s_max_m * lk(p), (int)pt->bind,
                        pt->no_safe, pt->lm_ok && isfinite(pt->lm_heavy_m) ? pt->lm_heavy_m * lk(p) : NAN,
                        pt->lm_ok && isfinite(pt->lm_full_m) ? pt->lm_full_m * lk(p) : NAN,
                        pt->lm_ok && isinf(pt->lm_heavy_m), pt->a.s_min_exact_m * lk(p));
            }
            if (pt->ok && !pt->no_safe) {
                fprintf(fl, "%.6g %.6g %.6g\n", x, pt->a.s_min_m * lk(p), pt->a.s_max_m * lk(p));
                in_run = true;
            } else if (in_run) {
                fputc('\n', fl);
                in_run = false;
            }
        }
        fputs("\n\n", b);
        fputs(in_run ? "\n\n" : "\n", fl);
        /* a run-less altitude still needs its block for the index: one
         * point outside every range */
        fprintf(fl, "-1e9 -1e9 -1e9\n\n\n");
        for (int j = 0; j < p->n_len; ++j) {
            const tow_plan_pt_t *pt = &p->vmin[i][j];
            if (isfinite(pt->a.v_min_mps)) {
                fprintf(v, "%.6g %.6g\n", pt->cable_m * lk(p), pt->a.v_min_mps * vk(p));
            } else {
                fputc('\n', v);
            }
        }
        fputs("\n\n", v);
    }
    fclose(b);
    fclose(fl);
    fclose(v);
    if (p->sortie_path != NULL) {
        FILE *s = tow_gp_data(g, "sortie.dat");
        for (int k = 0; k < p->n_sortie; ++k) {
            const tow_plan_pt_t *pt = &p->sortie[k].p;
            fprintf(s, "%.6g %.6g %d\n", pt->tas_mps * vk(p), pt->cable_m * lk(p), p->sortie[k].outside);
        }
        fclose(s);
    }
}

/* the point types of the binding markers, by tow_bind_t (0: none drawn) */
static const int bind_pt[TOW_BIND_COUNT] = {6, 9, 5, 1, 1, 13, 0};
static const char *const bind_key[TOW_BIND_COUNT] = {
    "s_min set by (51)", "s_min set by the exact limit (39)", "s_min set by the lateral limit (61)",
    "s_min set by min_length", "s_min set by the envelope", "s_min set by the tolerance box", ""};

/* The top of what the band panel plots, m: the largest s_max, the safe
 * bands' s_min, the planned sortie's lengths and, with --lumped, the
 * finite lumped and (39) limits, each at most the drum (an s_min above
 * s_max, or a limit beyond the drum, runs off the top). The drum when
 * nothing is plotted. */
static double length_top(const tow_plan_t *p)
{
    const double drum = p->cfg.drum_length_m;
    double top = 0.0;
    for (int i = 0; i < p->n_atm; ++i)
        for (int j = 0; j < p->n_tas; ++j) {
            const tow_plan_pt_t *pt = &p->band[i][j];
            if (!pt->ok) continue;
            if (isfinite(pt->a.s_max_m)) top = fmax(top, fmin(drum, pt->a.s_max_m));
            if (!pt->no_safe && isfinite(pt->a.s_min_m)) top = fmax(top, fmin(drum, pt->a.s_min_m));
            if (p->lumped && pt->lm_ok) {
                const double lim[3] = {pt->lm_heavy_m, pt->lm_full_m, pt->a.s_min_exact_m};
                for (int k = 0; k < 3; ++k)
                    if (isfinite(lim[k])) top = fmax(top, fmin(drum, lim[k]));
            }
        }
    for (int k = 0; p->sortie_path != NULL && k < p->n_sortie; ++k)
        if (isfinite(p->sortie[k].p.cable_m)) top = fmax(top, fmin(drum, p->sortie[k].p.cable_m));
    return top > 0 ? top : drum;
}

/* with --lumped: (39) alone and the lumped model's limits, per atmosphere,
 * into the band panel's plot command (top: its length axis's top) */
static void lumped_series(const gp_t *g, const tow_plan_t *p, double top)
{
    FILE *f = g->f;
    for (int i = 0; i < p->n_atm; ++i) {
        bool any_full = false, any_inf = false;
        for (int j = 0; j < p->n_tas; ++j) {
            const tow_plan_pt_t *pt = &p->band[i][j];
            any_inf = any_inf || (pt->lm_ok && isinf(pt->lm_heavy_m));
            any_full = any_full || (pt->lm_ok && isfinite(pt->lm_full_m));
        }
        fprintf(f, "  '%s/band.dat' index %d u 1:9 w lines lw 1 lc rgb '#808080' %s, \\\n", g->dir, i,
                i == 0 ? "t 's_min by (39) alone (the paper)' noenhanced"
                       : "notitle");
        if (any_inf)
            fprintf(f, "  '%s/band.dat' index %d u 1:($8 > 0 ? %g : 1/0) w points pt 11 ps 0.8 lc rgb '#b00000' %s, "
                       "\\\n",
                    g->dir, i, top * 1.04,
                    i == 0 ? "t 'heavy wire (weight and inertia) unstable up to s_max (lumped) *' noenhanced"
                           : "notitle");
        fprintf(f, "  '%s/band.dat' index %d u 1:6 w lines lw 1.5 dt 3 lc rgb '#b00000' %s, \\\n", g->dir, i,
                i == 0 ? "t 's_min, heavy wire: weight and inertia (lumped) *' noenhanced" : "notitle");
        if (any_full)
            fprintf(f, "  '%s/band.dat' index %d u 1:7 w lines lw 1.5 dt 4 lc rgb '#0050b0' %s, \\\n", g->dir, i,
                    i == 0 ? "t 's_min, full wire drag (lumped) *' noenhanced" : "notitle");
        else if (i == 0)
            fputs("  1/0 w lines lw 1.5 dt 4 lc rgb '#0050b0' t 'full wire drag: stable at every length (lumped) *' "
                  "noenhanced, \\\n",
                  f);
    }
}

/* the band panel: x airspeed, y cable length from 0 to a little above
 * what it plots (length_top), the drum drawn where it is in range and
 * named in the key where it is above */
static void band_panel(const gp_t *g, const tow_plan_t *p, bool small)
{
    FILE *f = g->f;
    const double top = length_top(p) * lk(p), drum = p->cfg.drum_length_m * lk(p);
    double ymax = top * 1.08, xmin = 1e30, xmax = -1e30;
    for (int j = 0; j < p->n_tas; ++j) {
        xmin = fmin(xmin, p->tas[j] * vk(p));
        xmax = fmax(xmax, p->tas[j] * vk(p));
    }
    fprintf(f, "set xrange [%g:%g]\nset yrange [0:%g]\n", xmin, xmax, ymax);
    fprintf(f, "set xlabel 'true airspeed (%s)'\nset ylabel 'cable paid out (%s)'\n", vu(p), lu(p));
    fprintf(f, "set grid lc rgb '#b0b0b0'\nset key %s%s\n",
            small ? "outside below horizontal maxrows 4 samplen 2.5 spacing 0.9"
                  : "outside right top vertical samplen 3",
            p->lumped ? " title '* beyond the paper: not validated by flight data' "
                        "textcolor rgb '#b00000'"
                      : "");
    /* which markers occur: only those get a key entry */
    bool seen[TOW_BIND_COUNT] = {false}, nosafe = false;
    for (int i = 0; i < p->n_atm; ++i)
        for (int j = 0; j < p->n_tas; ++j) {
            seen[p->band[i][j].bind] = true;
            nosafe = nosafe || p->band[i][j].no_safe;
        }
    fprintf(f, "plot \\\n");
    {
        char t[96];
        snprintf(t, sizeof t, "drum %.0f %s%s", drum, lu(p), drum <= ymax ? "" : ", above this chart");
        if (drum <= ymax)
            fprintf(f, "  %g w lines lw 1 dt 2 lc rgb '#707070' t ", drum);
        else
            fputs("  1/0 w lines lw 1 dt 2 lc rgb '#707070' t ", f);
        tow_gp_str(f, t);
        fputs(" noenhanced, \\\n", f);
    }
    /* light fills: where bands overlap the grey is darker */
    for (int i = 0; i < p->n_atm; ++i)
        fprintf(f, "  '%s/fill.dat' index %d u 1:2:3 w filledcurves fs transparent solid 0.14 noborder "
                   "fc rgb 'black' notitle, \\\n",
                g->dir, i);
    for (int i = 0; i < p->n_atm; ++i) {
        char name[64], t[96];
        atm_name(p, i, name, sizeof name);
        snprintf(t, sizeof t, "band at %s", name);
        fprintf(f, "  '%s/band.dat' index %d u 1:2 w lines lw 2 dt %d lc black t ", g->dir, i, 1 + i % 5);
        tow_gp_str(f, t);
        fprintf(f, " noenhanced, \\\n  '' index %d u 1:3 w lines lw 2 dt %d lc black notitle, \\\n", i,
                1 + i % 5);
    }
    for (int k = 0; k < TOW_BIND_COUNT; ++k) {
        if (bind_pt[k] == 0 || !seen[k]) continue;
        for (int i = 0; i < p->n_atm; ++i) {
            fprintf(f, "  '%s/band.dat' index %d u 1:($4 == %d ? $2 : 1/0) w points pt %d ps %s lc black ", g->dir,
                    i, k, bind_pt[k], small ? "0.6" : "1.0");
            if (i == 0) {
                fputs("t ", f);
                tow_gp_str(f, bind_key[k]);
                fputs(" noenhanced", f);
            } else {
                fputs("notitle", f);
            }
            fputs(", \\\n", f);
        }
    }
    for (int i = 0; nosafe && i < p->n_atm; ++i)
        fprintf(f, "  '%s/band.dat' index %d u 1:($5 > 0 ? $3 : 1/0) w points pt 2 ps %s lw 2 lc black %s, \\\n",
                g->dir, i, small ? "0.8" : "1.3",
                i == 0 ? "t 'x on s_max: no safe payout (s_min above s_max)' noenhanced" : "notitle");
    if (p->lumped) lumped_series(g, p, top);
    if (p->sortie_path != NULL) {
        fprintf(f, "  '%s/sortie.dat' u 1:2 w lines lw 1 lc rgb '#404040' t 'planned sortie', \\\n", g->dir);
        fprintf(f, "  '' u 1:($3 > 0 ? $2 : 1/0) w points pt 3 ps 0.5 lc black t 'planned length outside its band (ground limit included)', \\\n");
    }
    fputs("  1/0 notitle\n", f);
}

/* the V_min panel: x cable length, y V_min */
static void vmin_panel(const gp_t *g, const tow_plan_t *p)
{
    FILE *f = g->f;
    fprintf(f, "set xrange [0:%g]\nset autoscale y\nset yrange [0:*]\n", p->cfg.drum_length_m * lk(p));
    fprintf(f, "set xlabel 'cable paid out (%s)'\nset ylabel 'V_{min} (%s)'\n", lu(p), vu(p));
    fprintf(f, "set key outside right top vertical samplen 3\nplot \\\n");
    for (int i = 0; i < p->n_atm; ++i) {
        char name[64];
        atm_name(p, i, name, sizeof name);
        fprintf(f, "  '%s/vmin.dat' index %d u 1:2 w linespoints lw 2 dt %d pt 7 ps 0.5 lc black t ", g->dir, i,
                1 + i % 5);
        char t[96];
        snprintf(t, sizeof t, "V_min at %s", name);
        tow_gp_str(f, t);
        fputs(" noenhanced, \\\n", f);
    }
    fputs("  1/0 notitle\n", f);
}

int tow_plan_chart(const tow_plan_t *p, const char *path)
{
    gp_t g;
    if (tow_gp_open(&g, "towplan") != 0) return -1;
    write_data(&g, p);
    FILE *f = g.f;
    const bool svg = strlen(path) > 4 && strcmp(path + strlen(path) - 4, ".svg") == 0;
    fprintf(f, "set terminal %s size 1280,960 font 'DejaVu Sans,12'%s\nset output ",
            svg ? "svg" : "pngcairo", svg ? " dynamic background rgb 'white'" : " background rgb 'white'");
    tow_gp_str(f, path);
    fputs("\nset datafile missing 'nan'\nset multiplot\n", f);
    fputs("set origin 0,0.36\nset size 1,0.64\n", f);
    char title[200];
    snprintf(title, sizeof title, "towplan: safe payout band for %s (margin %g)",
             p->text.body_name[0] ? p->text.body_name : p->cfg_path, (double)p->cfg.margin);
    /* at the image's left edge: a title centred on the plot ran off it when long */
    fputs("set tmargin 2.5\nset label 1 at screen 0.01,0.985 left ", f);
    tow_gp_str(f, title);
    fputs(" noenhanced\n", f);
    band_panel(&g, p, false);
    if (p->lumped) fputs("set key title ''\n", f);
    fputs("unset label 1\nunset tmargin\nset origin 0,0\nset size 1,0.36\n", f);
    vmin_panel(&g, p);
    fputs("unset multiplot\n", f);
    return tow_gp_run(&g);
}

/* ---- the card ---- */

/* s_min .. s_max at one point for the card's table */
static void card_cell(const tow_plan_pt_t *pt, const tow_plan_t *p, char *buf, size_t n)
{
    static const char code[TOW_BIND_COUNT] = {' ', 'E', 'L', 'M', ' ', 'T', ' '};
    if (!pt->ok) {
        snprintf(buf, n, "%13s", "-");
    } else if (pt->no_safe) {
        snprintf(buf, n, "%13s", "no safe range");
    } else {
        snprintf(buf, n, "%5.0f-%5.0f %c", pt->a.s_min_m * lk(p), pt->a.s_max_m * lk(p), code[pt->bind]);
    }
}

/* The card's PDF creation date set to its printed date (YYYY-MM-DD, at
 * 00:00:00 UTC), so the same configuration and date give the same bytes;
 * cairo 1.16 stamps the present time. The field is rewritten in place, the
 * same length, so the file's cross-reference offsets stand. Any other date
 * text leaves the stamp as cairo wrote it. */
static int stamp_pdf(const char *path, const char *date)
{
    static const char key[] = "/CreationDate (D:";
    char digits[16];
    int y, m, d, rc = 0;
    char tail;
    if (sscanf(date, "%4d-%2d-%2d%c", &y, &m, &d, &tail) != 3) return 0;
    snprintf(digits, sizeof digits, "%04d%02d%02d000000", y, m, d);
    FILE *f = fopen(path, "r+b");
    if (f == NULL) return -1;
    static char buf[1 << 20];
    const size_t n = fread(buf, 1, sizeof buf, f);
    const char *at = memmem(buf, n, key, sizeof key - 1);
    if (at != NULL && (size_t)(at - buf) + sizeof key - 1 + 14 <= n) {
        const long off = (long)(at - buf) + (long)sizeof key - 1;
        rc = (fseek(f, off, SEEK_SET) == 0 && fwrite(digits, 1, 14, f) == 14) ? 0 : -1;
    }
    if (fclose(f) != 0) rc = -1;
    return rc;
}

/* one line of the card's text: label *lab at y, in font (NULL: the default) */
static void card_label(FILE *f, int *lab, double y, const char *text, const char *font)
{
    fprintf(f, "set label %d at screen 0.05,%g ", (*lab)++, y);
    tow_gp_str(f, text);
    if (font)
        fprintf(f, " font '%s' noenhanced\n", font);
    else
        fputs(" noenhanced\n", f);
}

/* the card's heading and its six lines of facts, from *y down */
static void card_heading(FILE *f, const tow_plan_t *p, int *lab, double *y)
{
    const tow_config_t *c = &p->cfg;
    char line[256];
    const char *name = p->text.body_name[0] ? p->text.body_name : "(unnamed body)";
    snprintf(line, sizeof line, "Payout card: %s", name);
    card_label(f, lab, *y, line, "DejaVu Sans Bold,12");
    char buf[6][200];
    int nl = 0;
    snprintf(buf[nl++], sizeof buf[0], "Configuration %s, date %s", p->cfg_path, p->date);
    snprintf(buf[nl++], sizeof buf[0], "SHA-256 %s", p->sha256);
    snprintf(buf[nl++], sizeof buf[0],
             "Body %.3g kg, C_D %.3g, C_Zw %.3g, C_ma %.3g, C_mq %.3g; wire %.4g mm, C_n %.3g, %.3g kg/m", (double)c->mass_kg,
             (double)c->cd, (double)c->czw, (double)c->cma, (double)c->cmq, (double)c->wire_diameter_m * 1000.0,
             (double)c->wire_cd_normal, (double)c->wire_mass_per_m_kg);
    if (tow_config_has_tolerance(c)) {
        snprintf(buf[nl++], sizeof buf[0],
                 "Margin %g on (51); tolerance: C_D %g, C_Zw %g, C_ma %g, C_mq %g, inertia %g", (double)c->margin,
                 (double)c->tol_cd, (double)c->tol_czw, (double)c->tol_cma, (double)c->tol_cmq, (double)c->tol_inertia);
    } else {
        snprintf(buf[nl++], sizeof buf[0], "Margin %g on (51); tolerance: none (nominal coefficients)", (double)c->margin);
    }
    snprintf(buf[nl++], sizeof buf[0], "Drum %.0f m, min length %.0f m; ISA atmosphere (ICAO Doc 7488); no ground limit "
             "(radio height is live only)", (double)c->drum_length_m, (double)c->min_length_m);
    snprintf(buf[nl++], sizeof buf[0],
             "Float core vs double exact path: largest relative difference (51) %.1e, exact %.1e, lateral %.1e, "
             "V_min %.1e", p->diff.d51, p->diff.dexact, p->diff.dlat, p->diff.dvmin);
    *y -= 0.03;
    for (int i = 0; i < nl; ++i, *y -= 0.02) card_label(f, lab, *y, buf[i], NULL);
}

/* the table: round airspeeds (10 kt or 10 m/s), computed, not read off the chart */
static void card_table(FILE *f, const tow_plan_t *p, int *lab, double *y)
{
    const double step = p->aviation ? 10.0 * KT_MPS : 10.0;
    double vlo = p->tas[0], vhi = p->tas[p->n_tas - 1];
    double first = ceil(vlo / step - 1e-9) * step;
    int rows = (int)floor((vhi - first) / step + 1e-9) + 1;
    double stride = 1.0;
    if (rows > MAX_CARD_ROWS) { /* keep the A5 table legible: every 2nd, 3rd ... */
        stride = ceil((double)rows / MAX_CARD_ROWS);
        rows = (int)ceil(rows / stride);
    }
    const int ncol = p->n_atm < 4 ? p->n_atm : 4;
    *y -= 0.01;
    char hdr[256];
    int o = snprintf(hdr, sizeof hdr, "%4s %5s ", "kt", "m/s");
    for (int i = 0; i < ncol; ++i) {
        char nm[64];
        const tow_plan_atm_t *a = &p->atm[i];
        if (isnan(a->alt_m)) {
            snprintf(nm, sizeof nm, "%.0f hPa", (double)a->p_hpa);
        } else {
            snprintf(nm, sizeof nm, "%.0f %s", p->aviation ? a->alt_m / FT_M : a->alt_m, lu(p));
        }
        o += snprintf(hdr + o, sizeof hdr - (size_t)o, "| %-14s", nm);
    }
    card_label(f, lab, *y, hdr, "DejaVu Sans Mono Bold,7.5");
    *y -= 0.017;
    for (int r = 0; r < rows; ++r, *y -= 0.0165) {
        const float v = (float)(first + r * stride * step);
        char row[256];
        o = snprintf(row, sizeof row, "%4.0f %5.1f ", v / KT_MPS, (double)v);
        for (int i = 0; i < ncol; ++i) {
            tow_plan_pt_t pt;
            char cellb[32];
            (void)tow_plan_point(&p->cfg, &p->atm[i], p->cable_ref_m, v, NAN, &pt);
            card_cell(&pt, p, cellb, sizeof cellb);
            o += snprintf(row + o, sizeof row - (size_t)o, "| %-14s", cellb);
        }
        card_label(f, lab, *y, row, "DejaVu Sans Mono,7.5");
    }
    char line[256];
    snprintf(line, sizeof line, "s_min-s_max in %s; s_min set by (51) unless marked E exact (39), L lateral (61), "
             "M min length, T tolerance box", lu(p));
    card_label(f, lab, *y - 0.003, line, "DejaVu Sans,6.5");
}

/* with --lumped: the lumped model's range of limits over the table's airspeeds, at the first atmosphere */
static void card_lumped(FILE *f, const tow_plan_t *p, int *lab, double *y)
{
    double h0 = INFINITY, h1 = -INFINITY, f0 = INFINITY, f1 = -INFINITY;
    for (int j = 0; j < p->n_tas; ++j) {
        const tow_plan_pt_t *pt = &p->band[0][j];
        if (!pt->lm_ok) continue;
        if (isfinite(pt->lm_heavy_m)) h0 = fmin(h0, pt->lm_heavy_m), h1 = fmax(h1, pt->lm_heavy_m);
        if (isfinite(pt->lm_full_m)) f0 = fmin(f0, pt->lm_full_m), f1 = fmax(f1, pt->lm_full_m);
    }
    char hv[48], fv[64], line[256];
    if (isfinite(h0))
        snprintf(hv, sizeof hv, "%.0f-%.0f %s", h0 * lk(p), h1 * lk(p), lu(p));
    else
        snprintf(hv, sizeof hv, "none");
    if (isfinite(f0))
        snprintf(fv, sizeof fv, "%.0f-%.0f %s", f0 * lk(p), f1 * lk(p), lu(p));
    else
        snprintf(fv, sizeof fv, "none (stable at every length)");
    snprintf(line, sizeof line, "* BEYOND THE PAPER, NOT VALIDATED BY FLIGHT DATA (lumped model, %s): s_min heavy "
             "wire (weight and inertia) %s; full wire drag: %s", p->n_atm > 1 ? "first altitude" : "all airspeeds", hv, fv);
    card_label(f, lab, *y - 0.018, line, "DejaVu Sans,6.5");
    *y -= 0.015;
}

int tow_plan_card(const tow_plan_t *p, const char *path)
{
    gp_t g;
    if (tow_gp_open(&g, "towplan") != 0) return -1;
    write_data(&g, p);
    FILE *f = g.f;
    fputs("set terminal pdfcairo size 14.8cm,21cm font 'DejaVu Sans,7.5' linewidth 0.8\nset output ", f);
    tow_gp_str(f, path);
    fputs("\nset datafile missing 'nan'\nset multiplot\n", f);
    /* the text: labels in screen coordinates on an empty plot */
    fputs("set origin 0,0\nset size 1,1\nunset border\nunset tics\nunset key\n", f);
    double y = 0.975;
    int lab = 1;
    card_heading(f, p, &lab, &y);
    card_table(f, p, &lab, &y);
    if (p->lumped) card_lumped(f, p, &lab, &y);
    card_label(f, &lab, 0.02, "Planning aid from the aircraft's own core (towplan). In flight, the live advisory governs.",
               "DejaVu Sans,6.5");
    fputs("plot [0:1][0:1] 1/0 notitle\n", f);
    for (int i = 1; i < lab; ++i) fprintf(f, "unset label %d\n", i);
    /* the chart below the table */
    fputs("set border\nset tics\nset tics out nomirror\n", f);
    fprintf(f, "set origin 0,0.035\nset size 1,%g\n", y - 0.05 > 0.3 ? y - 0.05 : 0.3);
    band_panel(&g, p, true);
    fputs("unset multiplot\n", f);
    int rc = tow_gp_run(&g);
    if (rc == 0 && stamp_pdf(path, p->date) != 0) {
        fprintf(stderr, "towplan: %s: %s\n", path, strerror(errno));
        rc = -1;
    }
    return rc;
}
