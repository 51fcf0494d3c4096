/* tow_scn.c - the scenario file (see tow_scn.h). */
#include "tow_scn.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tow_isa.h"

double tow_scn_at(const tow_scn_profile_t *p, double t, double dflt)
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

static int fail_line(const char *prog, const char *file, int line, const char *what)
{
    fprintf(stderr, "%s: %s:%d: %s\n", prog, file, line, what);
    return -1;
}

/* a "fault NAME ..." line's values v[0..nv-1] into *s: 0, or -1 (not a
 * known fault with valid values) */
static int fault_line(tow_scn_t *s, const char *name, const double *v, int nv)
{
    if (!strcmp(name, "frozen_length") && nv == 2) {
        s->frz1 = v[0], s->frz2 = v[1];
    } else if (!strcmp(name, "tas_dropout") && nv == 2) {
        s->drop1 = v[0], s->drop2 = v[1];
    } else if (!strcmp(name, "length_jump") && nv == 2) {
        s->jump_t = v[0], s->jump_d = v[1];
    } else if (!strcmp(name, "cable_parted") && nv == 2 && v[0] >= 0 && v[1] >= 0) {
        s->part_t = v[0], s->part_f = v[1];
    } else if (!strcmp(name, "snag") && nv == 2 && v[0] >= 0 && v[1] > 0) {
        s->snag_t = v[0], s->snag_f = v[1];
    } else if (!strcmp(name, "icing") && nv == 3 && v[0] >= 0 && v[1] > v[0] && v[2] > 0) {
        s->ice_t1 = v[0], s->ice_t2 = v[1], s->ice_f = v[2];
    } else {
        return -1;
    }
    return 0;
}

/* a line of key tok[0] (n tokens, nv numbers v) that is not a profile into
 * *s: 0, or -1 (unknown, or the wrong values) */
static int setting_line(tow_scn_t *s, char **tok, int n, const double *v, int nv)
{
    const char *k = tok[0];
    if (!strcmp(k, "duration_s") && nv == 1 && v[0] > 0) {
        s->duration = v[0];
    } else if (!strcmp(k, "frame_rate_hz") && nv == 1 && v[0] > 0 && v[0] <= 1000) {
        s->rate = v[0];
    } else if (!strcmp(k, "start_epoch_s") && nv == 1 && v[0] >= 0) {
        s->epoch = v[0];
    } else if (!strcmp(k, "node_id") && nv == 1 && v[0] >= 0 && v[0] <= 255) {
        s->node = (int)v[0];
    } else if (!strcmp(k, "iface") && n == 2 && strlen(tok[1]) < sizeof s->iface) {
        strcpy(s->iface, tok[1]);
    } else if (!strcmp(k, "no_air_data") && n == 1) {
        s->no_air = 1;
    } else if (!strcmp(k, "no_radio_height") && n == 1) {
        s->no_radio = 1;
    } else if (!strcmp(k, "fault") && n >= 2) {
        return fault_line(s, tok[1], v, nv);
    } else if (!strcmp(k, "tension_noise") && nv == 3 && v[0] >= 0 && v[0] < 1 && v[1] > 0 && v[2] >= 0 &&
               v[2] == floor(v[2])) {
        /* phases from the seed: a 64-bit LCG (Knuth's MMIX constants), top bits */
        uint64_t x = (uint64_t)v[2] * 2862933555777941757ull + 3037000493ull;
        s->noise_a = v[0], s->noise_hz = v[1];
        for (int i = 0; i < 3; ++i) {
            x = x * 6364136223846793005ull + 1442695040888963407ull;
            s->noise_ph[i] = 2.0 * M_PI * (double)(x >> 11) / 9007199254740992.0;
        }
    } else {
        return -1;
    }
    return 0;
}

/* the profile named k (NULL: not a profile) */
static tow_scn_profile_t *profile_of(tow_scn_t *s, const char *k)
{
    if (!strcmp(k, "tas_mps")) return &s->tas;
    if (!strcmp(k, "cable_m")) return &s->cable;
    if (!strcmp(k, "altitude_m")) return &s->alt;
    if (!strcmp(k, "terrain_m")) return &s->terrain;
    return NULL;
}

/* one line (comments cut) at ln: 0, or -1 (said) */
static int scn_line(const char *prog, const char *file, int ln, char *line, tow_scn_t *s)
{
    char *tok[2 * TOW_SCN_MAXPTS + 4];
    int n = 0;
    for (char *p = strtok(line, " \t\r\n"); p && n < (int)(sizeof tok / sizeof tok[0]); p = strtok(NULL, " \t\r\n"))
        tok[n++] = p;
    if (n == 0) return 0;
    double v[2 * TOW_SCN_MAXPTS + 2];
    int nv = 0;
    int first = (!strcmp(tok[0], "fault") || !strcmp(tok[0], "iface")) ? 2 : 1;
    for (int i = first; i < n; ++i) {
        char *e;
        v[nv++] = strtod(tok[i], &e);
        if (*e || !isfinite(v[nv - 1])) {
            if (strcmp(tok[0], "iface")) return fail_line(prog, file, ln, "value is not a number");
            break;
        }
    }
    tow_scn_profile_t *p = profile_of(s, tok[0]);
    if (p == NULL)
        return setting_line(s, tok, n, v, nv) == 0 ? 0 : fail_line(prog, file, ln, "unknown key or wrong number of values");
    if (nv < 2 || nv % 2 || nv / 2 > TOW_SCN_MAXPTS) return fail_line(prog, file, ln, "a profile needs pairs 't v' (at most 256)");
    p->n = nv / 2;
    int rc = 0;
    for (int i = 0; i < p->n; ++i) {
        p->t[i] = v[2 * i];
        p->v[i] = v[2 * i + 1];
        if (i && p->t[i] <= p->t[i - 1]) rc = fail_line(prog, file, ln, "profile times must increase");
    }
    return rc;
}

int tow_scn_read(const char *prog, const char *file, tow_scn_t *s)
{
    FILE *f = fopen(file, "r");
    if (!f) {
        fprintf(stderr, "%s: %s: %s\n", prog, file, strerror(errno));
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
        rc = scn_line(prog, file, ln, line, s);
    }
    fclose(f);
    if (rc == 0 && s->duration <= 0) rc = fail_line(prog, file, 0, "duration_s missing");
    if (rc == 0 && (s->tas.n == 0 || s->cable.n == 0)) rc = fail_line(prog, file, 0, "tas_mps and cable_m profiles are required");
    for (int i = 0; rc == 0 && i < s->alt.n; ++i) {
        double p, t;
        if (tow_isa(s->alt.v[i], &p, &t) != 0)
            rc = fail_line(prog, file, 0, "altitude_m outside the ISA troposphere (-500 .. 11000 m)");
    }
    return rc;
}

