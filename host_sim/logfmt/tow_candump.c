/* tow_candump.c - see tow_candump.h. */
#include "tow_candump.h"

#include <stdlib.h>
#include <string.h>

#include "tow_lines.h"
#include "tow_logrd.h"

tow_cd_t tow_candump_parse(const char *line, uint64_t *t_us, tow_can_frame_t *f, char *why,
                           size_t whylen)
{
    const char *p = line;
    const char *end;
    if (*p != '(') {
        snprintf(why, whylen, "expected '(' and a time stamp at the start");
        return TOW_CD_BAD;
    }
    ++p;
    if (!tow_is_digit(*p)) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return TOW_CD_BAD;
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
        return TOW_CD_BAD;
    }
    p = end + 1;
    /* exactly six digits: p[0] is one (above); the && stops at the first
     * non-digit, NUL included, so nothing past the string is read */
    if (!(tow_is_digit(p[1]) && tow_is_digit(p[2]) && tow_is_digit(p[3]) && tow_is_digit(p[4]) && tow_is_digit(p[5])) ||
        p[6] != ')' || sec > 4000000000ULL) {
        snprintf(why, whylen, "time stamp needs 6 digits of microseconds and ')'");
        return TOW_CD_BAD;
    }
    {
        const unsigned long long usec =
            (unsigned)(p[0] - '0') * 100000u + (unsigned)(p[1] - '0') * 10000u + (unsigned)(p[2] - '0') * 1000u +
            (unsigned)(p[3] - '0') * 100u + (unsigned)(p[4] - '0') * 10u + (unsigned)(p[5] - '0');
        *t_us = sec * 1000000ULL + usec;
    }
    p += 7;
    if (*p != ' ') {
        snprintf(why, whylen, "expected ' IFACE' after the time stamp");
        return TOW_CD_BAD;
    }
    while (*p == ' ') ++p;
    const char *ifs = p;
    while (!tow_is_space_or_nul(*p)) ++p;
    if (p == ifs || p - ifs > 15) {
        snprintf(why, whylen, "missing or over-long interface name");
        return TOW_CD_BAD;
    }
    while (*p == ' ') ++p;
    const char *fr = p;
    /* the identifier's hex digits up to the first '#'; anything else there
     * takes the slow path below, which finds the first '#' and says why */
    uint32_t id = 0;
    const char *hash = fr;
    while (tow_hex1(*hash) != 0u) id = (id << 4) | (uint32_t)(tow_hex1(*hash++) - 1u);
    int idlen = (int)(hash - fr);
    if (*hash != '#' || (idlen != 3 && idlen != 8)) {
        while (*hash != '\0' && *hash != '#') ++hash;
        if (*hash == '\0') {
            snprintf(why, whylen, "frame has no '#'");
            return TOW_CD_BAD;
        }
        idlen = (int)(hash - fr);
        if (idlen != 3 && idlen != 8) {
            snprintf(why, whylen, "identifier must be 3 (11-bit) or 8 (29-bit) hex digits");
        } else {
            snprintf(why, whylen, "identifier is not hexadecimal");
        }
        return TOW_CD_BAD;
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
        if (tow_hex1(*p) == 0u) {
            snprintf(why, whylen, "CAN FD frame without its flags digit");
            return TOW_CD_BAD;
        }
        ++p;
    } else if (*p == 'R' || *p == 'r') {
        kind = TOW_CD_OTHER;
        ++p;
        if (tow_is_digit(*p)) ++p;
        goto tail;
    }
    {
        int n = 0;
        const int maxn = (kind == TOW_CD_FRAME) ? 8 : 64;
        uint8_t data[64];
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
                return TOW_CD_BAD;
            }
            if (n >= maxn) {
                snprintf(why, whylen, "more than %d data bytes", maxn);
                return TOW_CD_BAD;
            }
            data[n++] = (uint8_t)((hi - 1u) << 4 | (lo - 1u));
            p += 2;
        }
        if (kind == TOW_CD_FRAME) {
            f->id = id;
            f->dlc = (uint8_t)n;
            memcpy(f->data, data, 8); /* the bytes after n are zero */
        }
    }
tail:
    while (*p == ' ' || *p == '\t') ++p;
    /* newer candump may mark direction with a trailing R or T */
    if ((*p == 'R' || *p == 'T') && tow_is_space_or_nul(p[1])) ++p;
    while (tow_is_space(*p)) ++p;
    if (*p != '\0') {
        snprintf(why, whylen, "unexpected text after the frame");
        return TOW_CD_BAD;
    }
    return kind;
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
