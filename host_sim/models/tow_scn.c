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
        char *tok[2 * TOW_SCN_MAXPTS + 4];
        int n = 0;
        for (char *p = strtok(line, " \t\r\n"); p && n < (int)(sizeof tok / sizeof tok[0]); p = strtok(NULL, " \t\r\n"))
            tok[n++] = p;
        if (n == 0) continue;
        double v[2 * TOW_SCN_MAXPTS + 2];
        int nv = 0;
        int first = (!strcmp(tok[0], "fault") || !strcmp(tok[0], "iface")) ? 2 : 1;
        for (int i = first; i < n; ++i) {
            char *e;
            v[nv++] = strtod(tok[i], &e);
            if (*e || !isfinite(v[nv - 1])) {
                if (strcmp(tok[0], "iface")) rc = fail_line(prog, file, ln, "value is not a number");
                break;
            }
        }
        if (rc) break;
        tow_scn_profile_t *p = NULL;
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
            rc = fail_line(prog, file, ln, "unknown key or wrong number of values");
        }
        if (p && rc == 0) {
            if (nv < 2 || nv % 2 || nv / 2 > TOW_SCN_MAXPTS) {
                rc = fail_line(prog, file, ln, "a profile needs pairs 't v' (at most 256)");
            } else {
                p->n = nv / 2;
                for (int i = 0; i < p->n; ++i) {
                    p->t[i] = v[2 * i];
                    p->v[i] = v[2 * i + 1];
                    if (i && p->t[i] <= p->t[i - 1]) rc = fail_line(prog, file, ln, "profile times must increase");
                }
            }
        }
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

