/* tow_candump.c - see tow_candump.h. */
#include "tow_candump.h"

#include <stdlib.h>
#include <string.h>

#include "tow_lines.h"
#include "tow_logrd.h"

/* ---- the grammar's parts: each takes p at its start and returns where
 * the next begins, or NULL with why said ---- */

/* "(SECONDS.UUUUUU)" into *t_us */
static inline const char *cd_stamp(const char *p, uint64_t *t_us, char *why, size_t whylen)
{
    const char *end;
    if (*p != '(') {
        snprintf(why, whylen, "expected '(' and a time stamp at the start");
        return NULL;
    }
    ++p;
    if (!tow_is_digit(*p)) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return NULL;
    }
    unsigned long long sec = 0;
    bool over = false;
    for (end = p; tow_is_digit(*end); ++end) sec = sec * 10u + (unsigned)(*end - '0');
    if (end - p > 19) { /* 19 digits cannot overflow; more may: strtoull's range, again with the check */
        sec = 0;
        for (const char *q = p; q < end; ++q) {
            const unsigned d = (unsigned)(*q - '0');
            if (sec > (~0ULL - d) / 10u) over = true;
            sec = sec * 10u + d;
        }
    }
    if (over || *end != '.' || !tow_is_digit(end[1])) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return NULL;
    }
    p = end + 1;
    /* exactly six digits: p[0] is one (above); the && stops at the first
     * non-digit, NUL included, so nothing past the string is read */
    if (!(tow_is_digit(p[1]) && tow_is_digit(p[2]) && tow_is_digit(p[3]) && tow_is_digit(p[4]) && tow_is_digit(p[5])) ||
        p[6] != ')' || sec > 4000000000ULL) {
        snprintf(why, whylen, "time stamp needs 6 digits of microseconds and ')'");
        return NULL;
    }
    const unsigned long long usec =
        (unsigned)(p[0] - '0') * 100000u + (unsigned)(p[1] - '0') * 10000u + (unsigned)(p[2] - '0') * 1000u +
        (unsigned)(p[3] - '0') * 100u + (unsigned)(p[4] - '0') * 10u + (unsigned)(p[5] - '0');
    *t_us = sec * 1000000ULL + usec;
    return p + 7;
}

/* " IFACE " */
static inline const char *cd_iface(const char *p, char *why, size_t whylen)
{
    if (*p != ' ') {
        snprintf(why, whylen, "expected ' IFACE' after the time stamp");
        return NULL;
    }
    while (*p == ' ') ++p;
    const char *ifs = p;
    while (!tow_is_space_or_nul(*p)) ++p;
    if (p == ifs || p - ifs > 15) {
        snprintf(why, whylen, "missing or over-long interface name");
        return NULL;
    }
    while (*p == ' ') ++p;
    return p;
}

/* "ID#" (3 or 8 hex digits) into *id, *idlen; returns past the '#' */
static inline const char *cd_id(const char *fr, uint32_t *id, int *idlen, char *why, size_t whylen)
{
    /* the identifier's hex digits up to the first '#'; anything else there
     * takes the slow path below, which finds the first '#' and says why */
    const char *hash = fr;
    uint32_t v = 0;
    while (tow_hex1(*hash) != 0u) v = (v << 4) | (uint32_t)(tow_hex1(*hash++) - 1u);
    *id = v;
    *idlen = (int)(hash - fr);
    if (*hash != '#' || (*idlen != 3 && *idlen != 8)) {
        while (*hash != '\0' && *hash != '#') ++hash;
        if (*hash == '\0') {
            snprintf(why, whylen, "frame has no '#'");
            return NULL;
        }
        *idlen = (int)(hash - fr);
        if (*idlen != 3 && *idlen != 8) {
            snprintf(why, whylen, "identifier must be 3 (11-bit) or 8 (29-bit) hex digits");
        } else {
            snprintf(why, whylen, "identifier is not hexadecimal");
        }
        return NULL;
    }
    if (*idlen == 3 && *id > 0x7FFu) {
        snprintf(why, whylen, "11-bit identifier above 7FF");
        return NULL;
    }
    return hash + 1;
}

/* the data's hex pairs (dots allowed) into data[0..*n-1], at most maxn */
static inline const char *cd_data(const char *p, int maxn, uint8_t data[64], int *n_out, char *why, size_t whylen)
{
    int n = 0;
    memset(data, 0, 8);
    /* plain pairs first (what candump writes); the loop below takes any
     * rest: dots, errors, FD lengths */
    while (n < 8) {
        const unsigned hi = tow_hex1(p[0]), lo = (hi != 0u) ? tow_hex1(p[1]) : 0u;
        if (lo == 0u) break;
        data[n++] = (uint8_t)((hi - 1u) << 4 | (lo - 1u));
        p += 2;
    }
    while (!tow_is_space_or_nul(*p)) {
        if (*p == '.') {
            ++p;
            continue;
        }
        const unsigned hi = tow_hex1(p[0]), lo = (hi != 0u) ? tow_hex1(p[1]) : 0u;
        if (hi == 0u || lo == 0u) {
            snprintf(why, whylen, "data is not pairs of hex digits");
            return NULL;
        }
        if (n >= maxn) {
            snprintf(why, whylen, "more than %d data bytes", maxn);
            return NULL;
        }
        data[n++] = (uint8_t)((hi - 1u) << 4 | (lo - 1u));
        p += 2;
    }
    *n_out = n;
    return p;
}

/* what may follow the frame: blanks, a direction R or T, blanks */
static inline const char *cd_tail(const char *p, char *why, size_t whylen)
{
    while (*p == ' ' || *p == '\t') ++p;
    /* newer candump may mark direction with a trailing R or T */
    if ((*p == 'R' || *p == 'T') && tow_is_space_or_nul(p[1])) ++p;
    while (tow_is_space(*p)) ++p;
    if (*p != '\0') {
        snprintf(why, whylen, "unexpected text after the frame");
        return NULL;
    }
    return p;
}

tow_cd_t tow_candump_parse(const char *line, uint64_t *t_us, tow_can_frame_t *f, char *why,
                           size_t whylen)
{
    uint32_t id;
    int idlen;
    const char *p = cd_stamp(line, t_us, why, whylen);
    if (p != NULL) p = cd_iface(p, why, whylen);
    if (p != NULL) p = cd_id(p, &id, &idlen, why, whylen);
    if (p == NULL) return TOW_CD_BAD;
    tow_cd_t kind = (idlen == 8) ? TOW_CD_OTHER : TOW_CD_FRAME; /* 29-bit (or error frame): none of ours */
    if (*p == '#') {                                          /* CAN FD: flags nibble then data */
        kind = TOW_CD_OTHER;
        ++p;
        if (tow_hex1(*p) == 0u) {
            snprintf(why, whylen, "CAN FD frame without its flags digit");
            return TOW_CD_BAD;
        }
        ++p;
    } else if (*p == 'R' || *p == 'r') { /* a remote frame: none of ours */
        ++p;
        if (tow_is_digit(*p)) ++p;
        return cd_tail(p, why, whylen) ? TOW_CD_OTHER : TOW_CD_BAD;
    }
    uint8_t data[64];
    int n;
    p = cd_data(p, kind == TOW_CD_FRAME ? 8 : 64, data, &n, why, whylen);
    if (p == NULL) return TOW_CD_BAD;
    if (kind == TOW_CD_FRAME) {
        f->id = id;
        f->dlc = (uint8_t)n;
        memcpy(f->data, data, 8); /* the bytes after n are zero */
    }
    return cd_tail(p, why, whylen) ? kind : TOW_CD_BAD;
}

void tow_candump_write(FILE *out, uint64_t t_us, const char *iface, const tow_can_frame_t *f)
{
    fprintf(out, "(%010llu.%06llu) %s %03X#", (unsigned long long)(t_us / 1000000u),
            (unsigned long long)(t_us % 1000000u), iface, (unsigned)f->id);
    for (int i = 0; i < f->dlc && i < 8; ++i) fprintf(out, "%02X", f->data[i]);
    fputc('\n', out);
}

/* ---- the log format (tow_logrd.h) ---- */

/* the first line that is not empty starts with '(' */
static bool cd_probe(const char *head, size_t n)
{
    size_t i = 0;
    while (i < n && (head[i] == '\n' || head[i] == '\r')) ++i;
    return i < n && head[i] == '(';
}

static bool cd_next(tow_logrd_t *r, tow_rec_t *rec)
{
    size_t len;
    const char *line = tow_logrd_line(r, rec, &len);
    if (line != NULL && rec->kind != TOW_REC_BAD && len > 0) {
        switch (tow_candump_parse(line, &rec->t_us, &rec->frame, r->why, sizeof r->why)) {
        case TOW_CD_FRAME:
            rec->kind = TOW_REC_FRAME;
            (void)tow_rx_decode(&rec->frame, &rec->u.dec); /* no state: the reader thread can do it */
            break;
        case TOW_CD_OTHER: rec->kind = TOW_REC_OTHER; break;
        default: rec->kind = TOW_REC_BAD; break;
        }
    }
    return line != NULL;
}

const tow_log_format_t tow_fmt_candump = {"candump", "candump", "line", cd_probe, cd_next, NULL};
