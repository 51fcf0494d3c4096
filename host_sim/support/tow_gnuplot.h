/* tow_gnuplot.h - a gnuplot run: a private temporary directory for the
 * data files and the script, gnuplot spawned on it (no shell: the names
 * may hold anything), and everything removed after; kept, and named, when
 * gnuplot fails. Shared by towplan's chart and card and towid's plots. */
#ifndef TOW_GNUPLOT_H
#define TOW_GNUPLOT_H

#include <stdio.h>

typedef struct {
    char dir[64];   /* the directory: data files go here (tow_gp_data) */
    char path[128]; /* its plot.gp */
    FILE *f;        /* the script, open for writing */
    const char *prog;
} tow_gp_t;

/* tow_gp_open: the directory and the script; -1 (said on stderr, as prog) */
int tow_gp_open(tow_gp_t *g, const char *prog);
/* tow_gp_data: a data file NAME in the directory, open for writing, or NULL */
FILE *tow_gp_data(const tow_gp_t *g, const char *name);
/* tow_gp_run: close the script, run gnuplot on it; 0 and the directory
 * removed, or -1 (said; the script and data kept for a look) */
int tow_gp_run(tow_gp_t *g);
/* tow_gp_str: s as a gnuplot string literal (single quotes, a quote doubled) */
void tow_gp_str(FILE *f, const char *s);

#endif
