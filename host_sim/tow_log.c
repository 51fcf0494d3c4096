/* tow_log.c - log readers and the advisory CSV writer (see tow_log.h). */
#include "tow_log.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int hexval(int c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

tow_cd_t tow_log_parse_candump(const char *line, uint64_t *t_us, tow_can_frame_t *f, char *why,
                               size_t whylen)
{
    const char *p = line;
    char *end;
    if (*p != '(') {
        snprintf(why, whylen, "expected '(' and a time stamp at the start");
        return TOW_CD_BAD;
    }
    ++p;
    if (!isdigit((unsigned char)*p)) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return TOW_CD_BAD;
    }
    errno = 0;
    unsigned long long sec = strtoull(p, &end, 10);
    if (errno || *end != '.' || !isdigit((unsigned char)end[1])) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return TOW_CD_BAD;
    }
    p = end + 1;
    unsigned long long usec = 0;
    int nd = 0;
    while (isdigit((unsigned char)*p) && nd < 6) usec = usec * 10 + (unsigned)(*p++ - '0'), ++nd;
    if (nd != 6 || *p != ')' || sec > 4000000000ULL) {
        snprintf(why, whylen, "time stamp needs 6 digits of microseconds and ')'");
        return TOW_CD_BAD;
    }
    *t_us = sec * 1000000ULL + usec;
    ++p;
    if (*p != ' ') {
        snprintf(why, whylen, "expected ' IFACE' after the time stamp");
        return TOW_CD_BAD;
    }
    while (*p == ' ') ++p;
    const char *ifs = p;
    while (*p && !isspace((unsigned char)*p)) ++p;
    if (p == ifs || p - ifs > 15) {
        snprintf(why, whylen, "missing or over-long interface name");
        return TOW_CD_BAD;
    }
    while (*p == ' ') ++p;
    const char *fr = p;
    const char *hash = strchr(fr, '#');
    if (hash == NULL) {
        snprintf(why, whylen, "frame has no '#'");
        return TOW_CD_BAD;
    }
    int idlen = (int)(hash - fr);
    if (idlen != 3 && idlen != 8) {
        snprintf(why, whylen, "identifier must be 3 (11-bit) or 8 (29-bit) hex digits");
        return TOW_CD_BAD;
    }
    uint32_t id = 0;
    for (int i = 0; i < idlen; ++i) {
        int h = hexval(fr[i]);
        if (h < 0) {
            snprintf(why, whylen, "identifier is not hexadecimal");
            return TOW_CD_BAD;
        }
        id = (id << 4) | (uint32_t)h;
    }
    if (idlen == 3 && id > 0x7FFu) {
        snprintf(why, whylen, "11-bit identifier above 7FF");
        return TOW_CD_BAD;
    }
    p = hash + 1;
    tow_cd_t kind = TOW_CD_FRAME;
    if (idlen == 8) kind = TOW_CD_OTHER; /* 29-bit (or error frame): none of ours */
    if (*p == '#') {                     /* CAN FD: flags nibble then data */
        kind = TOW_CD_OTHER;
        ++p;
        if (hexval(*p) < 0) {
            snprintf(why, whylen, "CAN FD frame without its flags digit");
            return TOW_CD_BAD;
        }
        ++p;
    } else if (*p == 'R' || *p == 'r') {
        kind = TOW_CD_OTHER;
        ++p;
        if (isdigit((unsigned char)*p)) ++p;
        goto tail;
    }
    {
        int n = 0, maxn = (kind == TOW_CD_FRAME) ? 8 : 64;
        uint8_t data[64];
        while (*p && !isspace((unsigned char)*p)) {
            if (*p == '.') {
                ++p;
                continue;
            }
            int hi = hexval(p[0]), lo = (hi >= 0) ? hexval(p[1]) : -1;
            if (hi < 0 || lo < 0) {
                snprintf(why, whylen, "data is not pairs of hex digits");
                return TOW_CD_BAD;
            }
            if (n >= maxn) {
                snprintf(why, whylen, "more than %d data bytes", maxn);
                return TOW_CD_BAD;
            }
            data[n++] = (uint8_t)(hi << 4 | lo);
            p += 2;
        }
        if (kind == TOW_CD_FRAME) {
            f->id = id;
            f->dlc = (uint8_t)n;
            memset(f->data, 0, sizeof f->data);
            memcpy(f->data, data, (size_t)n);
        }
    }
tail:
    while (*p == ' ' || *p == '\t') ++p;
    /* newer candump may mark direction with a trailing R or T */
    if ((*p == 'R' || *p == 'T') && (p[1] == '\0' || isspace((unsigned char)p[1]))) ++p;
    while (*p && isspace((unsigned char)*p)) ++p;
    if (*p != '\0') {
        snprintf(why, whylen, "unexpected text after the frame");
        return TOW_CD_BAD;
    }
    return kind;
}

static const char *const colname[C_COUNT] = {"t_s", "cable_m", "tas_mps", "p_static_hpa",
                                             "sat_k", "radio_height_m", "tension_n", "payout_rate_mps"};

tow_input_t tow_log_csv_input(tow_csv_col_t c)
{
    static const tow_input_t map[C_COUNT] = {TOW_IN_COUNT, TOW_IN_CABLE, TOW_IN_TAS,
                                             TOW_IN_P_STATIC, TOW_IN_SAT, TOW_IN_RADIO_HEIGHT,
                                             TOW_IN_TENSION, TOW_IN_PAYOUT_RATE};
    return map[c];
}

/* split on commas into cells (trimmed); returns the count or -1 over max */
static int split(char *s, char **cells, int max)
{
    int n = 0;
    char *p = s;
    for (;;) {
        if (n == max) return -1;
        char *c = strchr(p, ',');
        if (c) *c = '\0';
        while (isspace((unsigned char)*p)) ++p;
        char *e = p + strlen(p);
        while (e > p && isspace((unsigned char)e[-1])) *--e = '\0';
        cells[n++] = p;
        if (!c) break;
        p = c + 1;
    }
    return n;
}

int tow_log_csv_header(const char *line, tow_csv_header_t *h, char *why, size_t whylen)
{
    char buf[1024], *cells[32];
    if (strlen(line) >= sizeof buf) {
        snprintf(why, whylen, "header line too long");
        return -1;
    }
    strcpy(buf, line);
    int n = split(buf, cells, 32);
    if (n < 0) {
        snprintf(why, whylen, "more than 32 columns");
        return -1;
    }
    for (int c = 0; c < C_COUNT; ++c) h->index[c] = -1;
    for (int i = 0; i < n; ++i) {
        int c = 0;
        while (c < C_COUNT && strcmp(cells[i], colname[c]) != 0) ++c;
        if (c == C_COUNT) {
            snprintf(why, whylen, "unknown column '%.40s'", cells[i]);
            return -1;
        }
        if (h->index[c] >= 0) {
            snprintf(why, whylen, "column '%s' given twice", colname[c]);
            return -1;
        }
        h->index[c] = i;
    }
    for (int c = 0; c <= C_TAS; ++c) {
        if (h->index[c] < 0) {
            snprintf(why, whylen, "required column '%s' missing (need t_s,cable_m,tas_mps)", colname[c]);
            return -1;
        }
    }
    h->ncols = n;
    return 0;
}

int tow_log_csv_row(const char *line, const tow_csv_header_t *h, tow_csv_row_t *r, char *why,
                    size_t whylen)
{
    char buf[1024], *cells[32];
    if (strlen(line) >= sizeof buf) {
        snprintf(why, whylen, "line too long");
        return -1;
    }
    strcpy(buf, line);
    int n = split(buf, cells, 32);
    if (n != h->ncols) {
        snprintf(why, whylen, "%d cells, the header has %d", n < 0 ? 33 : n, h->ncols);
        return -1;
    }
    for (int c = 0; c < C_COUNT; ++c) {
        r->v[c] = NAN;
        if (h->index[c] < 0) continue;
        const char *s = cells[h->index[c]];
        if (*s == '\0') {
            if (c == C_T) {
                snprintf(why, whylen, "t_s is empty");
                return -1;
            }
            continue;
        }
        char *end;
        errno = 0;
        double d = strtod(s, &end);
        if (end == s || *end != '\0') {
            snprintf(why, whylen, "%s: '%.30s' is not a number", colname[c], s);
            return -1;
        }
        if (!isfinite(d) || errno == ERANGE) {
            snprintf(why, whylen, "%s: '%.30s' is not finite", colname[c], s);
            return -1;
        }
        if (c != C_T && fabs(d) > 3.0e38) { /* finite as a double, Inf as a float */
            snprintf(why, whylen, "%s: '%.30s' is outside the float range", colname[c], s);
            return -1;
        }
        if (c == C_T) {
            r->t_s = d;
        } else {
            r->v[c] = (float)d;
        }
    }
    return 0;
}

void tow_log_write_candump(FILE *out, uint64_t t_us, const char *iface, const tow_can_frame_t *f)
{
    fprintf(out, "(%010llu.%06llu) %s %03X#", (unsigned long long)(t_us / 1000000u),
            (unsigned long long)(t_us % 1000000u), iface, (unsigned)f->id);
    for (int i = 0; i < f->dlc && i < 8; ++i) fprintf(out, "%02X", f->data[i]);
    fputc('\n', out);
}

void tow_log_write_header(FILE *out)
{
    fputs("t_s,cable_m,tas_mps,rho_kgm3,phi_deg,c_m,sigma,s_min_m,s_max_m,margin,command,flags,"
          "v_min_mps,p_b_s,p_a_s,exact_stable,s_min51_m,s_min_exact_m,s_min_lateral_m,"
          "s_max_lateral_m\n",
          out);
}

/* a value, or an empty cell where it does not exist */
static void cell(FILE *out, float v)
{
    if (isnan(v)) {
        fputc(',', out);
    } else {
        fprintf(out, ",%.7g", (double)v);
    }
}

void tow_log_write_row(FILE *out, double t_s, const tow_advisory_t *a)
{
    fprintf(out, "%.3f", t_s);
    cell(out, a->cable_m);
    cell(out, a->tas_mps);
    cell(out, a->rho_kgm3);
    cell(out, a->phi_deg);
    cell(out, a->c_m);
    cell(out, a->sigma);
    cell(out, a->s_min_m);
    cell(out, a->s_max_m);
    cell(out, a->margin);
    fprintf(out, ",%s,0x%06x", tow_cmd_name(a->command), (unsigned)a->flags);
    cell(out, a->v_min_mps);
    cell(out, a->p_b_s);
    cell(out, a->p_a_s);
    fprintf(out, ",%d", a->exact_stable ? 1 : 0);
    cell(out, a->s_min51_m);
    cell(out, a->s_min_exact_m);
    cell(out, a->s_min_lateral_m);
    cell(out, a->s_max_lateral_m);
    fputc('\n', out);
}
