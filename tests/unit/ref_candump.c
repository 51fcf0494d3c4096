/* ref_candump.c - the candump line parser as it was before the table-driven
 * one (commit 577c640, host_sim/tow_log.c), kept unchanged as the oracle the
 * fast parser must match: kind, time stamp, frame and the reason text, on
 * every line (test_logfmt's mutated lines, fuzz_candump's inputs). */
#include "ref_candump.h"

#include <stdio.h>

/* C-locale classes without the locale lookup of <ctype.h> */
static bool ref_is_digit(int c)
{
    return c >= '0' && c <= '9';
}
static bool ref_is_space(int c)
{
    return c == ' ' || (c >= '\t' && c <= '\r');
}

static int ref_hexval(int c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

tow_cd_t ref_parse_candump(const char *line, uint64_t *t_us, tow_can_frame_t *f, char *why,
                               size_t whylen)
{
    const char *p = line;
    char *end;
    if (*p != '(') {
        snprintf(why, whylen, "expected '(' and a time stamp at the start");
        return TOW_CD_BAD;
    }
    ++p;
    if (!ref_is_digit(*p)) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return TOW_CD_BAD;
    }
    unsigned long long sec = 0;
    bool over = false;
    for (end = (char *)p; ref_is_digit(*end); ++end) { /* strtoull's range: over on overflow */
        const unsigned d = (unsigned)(*end - '0');
        if (sec > (~0ULL - d) / 10u) over = true;
        sec = sec * 10u + d;
    }
    if (over || *end != '.' || !ref_is_digit(end[1])) {
        snprintf(why, whylen, "time stamp is not 'seconds.microseconds'");
        return TOW_CD_BAD;
    }
    p = end + 1;
    unsigned long long usec = 0;
    int nd = 0;
    while (ref_is_digit(*p) && nd < 6) usec = usec * 10 + (unsigned)(*p++ - '0'), ++nd;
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
    while (*p && !ref_is_space(*p)) ++p;
    if (p == ifs || p - ifs > 15) {
        snprintf(why, whylen, "missing or over-long interface name");
        return TOW_CD_BAD;
    }
    while (*p == ' ') ++p;
    const char *fr = p;
    const char *hash = fr;
    while (*hash != '\0' && *hash != '#') ++hash;
    if (*hash == '\0') hash = NULL;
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
        int h = ref_hexval(fr[i]);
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
        if (ref_hexval(*p) < 0) {
            snprintf(why, whylen, "CAN FD frame without its flags digit");
            return TOW_CD_BAD;
        }
        ++p;
    } else if (*p == 'R' || *p == 'r') {
        kind = TOW_CD_OTHER;
        ++p;
        if (ref_is_digit(*p)) ++p;
        goto tail;
    }
    {
        int n = 0, maxn = (kind == TOW_CD_FRAME) ? 8 : 64;
        uint8_t data[64];
        while (*p && !ref_is_space(*p)) {
            if (*p == '.') {
                ++p;
                continue;
            }
            int hi = ref_hexval(p[0]), lo = (hi >= 0) ? ref_hexval(p[1]) : -1;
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
            for (int i = 0; i < 8; ++i) f->data[i] = (i < n) ? data[i] : 0u; /* no libc call per line */
        }
    }
tail:
    while (*p == ' ' || *p == '\t') ++p;
    /* newer candump may mark direction with a trailing R or T */
    if ((*p == 'R' || *p == 'T') && (p[1] == '\0' || ref_is_space(p[1]))) ++p;
    while (*p && ref_is_space(*p)) ++p;
    if (*p != '\0') {
        snprintf(why, whylen, "unexpected text after the frame");
        return TOW_CD_BAD;
    }
    return kind;
}
