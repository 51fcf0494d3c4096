/* tow_asc.c - Vector's ASC log (CANalyzer, CANoe, can-utils' log2asc) as
 * a log format (tow_logrd.h).
 *
 * The grammar read (one event a line; the header's keywords any case):
 *   date WEEKDAY MONTH DAY HH:MM:SS[.mmm] [am|pm] YEAR   the start (UTC)
 *   base hex|dec [timestamps absolute|relative]  ids and data bytes in that
 *                 base; relative: each time stamp counts from the last event
 *   [no] internal events logged | // comment | Begin/End Triggerblock ...
 *   TIME CH ID[x] Rx|Tx d DLC B0 .. B(DLC-1) [anything]   a data frame
 *   TIME CH ID[x] Rx|Tx r [DLC]                            a remote frame
 *   TIME CH ErrorFrame ... | TIME CANFD ... | TIME WORD ...  not ours
 * TIME: seconds with up to 9 decimals (to the microsecond, half up). An ID
 * ending in 'x' is a 29-bit one (not ours). Another line in the log's
 * body is malformed.
 */
#define _GNU_SOURCE
#include <string.h>
#include <strings.h>
#include <time.h>

#include "tow_logrd.h"

#define MAXTOK 24

static bool word_is(const char *line, const char *w)
{
    const size_t n = strlen(w);
    return strncasecmp(line, w, n) == 0 && (line[n] == '\0' || line[n] == ' ' || line[n] == '\t');
}

/* the first line that is not empty is the header's "date" or "base" */
static bool asc_probe(const char *head, size_t n)
{
    size_t i = 0;
    while (i < n && (head[i] == '\n' || head[i] == '\r' || head[i] == ' ')) ++i;
    return i + 5 <= n && (strncasecmp(head + i, "date ", 5) == 0 || strncasecmp(head + i, "base ", 5) == 0);
}

/* "date Sat Dec 13 10:00:00 2025" (log2asc), "date Mon Jan 01 12:00:00.000 pm 2024" (Vector):
 * the start in microseconds since 1970 (taken as UTC), 0 when unreadable */
static uint64_t parse_date(char **tok, int n)
{
    static const char months[] = "JanFebMarAprMayJunJulAugSepOctNovDec";
    struct tm tm;
    uint32_t day, h, m, sec, ms = 0, year;
    int i = 5;
    char hms[16], *mon, *dot, *c1, *c2;
    memset(&tm, 0, sizeof tm);
    if (n < 6 || strlen(tok[2]) != 3 || (mon = strstr(months, tok[2])) == NULL || (mon - months) % 3 != 0 ||
        !tow_parse_uint(tok[3], 10, 31u, &day) || day < 1u || strlen(tok[4]) >= sizeof hms)
        return 0;
    memcpy(hms, tok[4], strlen(tok[4]) + 1);
    if ((c1 = strchr(hms, ':')) == NULL || (c2 = strchr(c1 + 1, ':')) == NULL) return 0;
    *c1 = *c2 = '\0';
    if ((dot = strchr(c2 + 1, '.')) != NULL) {
        *dot = '\0';
        if (!tow_parse_uint(dot + 1, 10, 999u, &ms)) return 0;
    }
    if (!tow_parse_uint(hms, 10, 23u, &h) || !tow_parse_uint(c1 + 1, 10, 59u, &m) ||
        !tow_parse_uint(c2 + 1, 10, 60u, &sec))
        return 0;
    if (i < n && (strcasecmp(tok[i], "am") == 0 || strcasecmp(tok[i], "pm") == 0)) {
        if (h == 0u || h > 12u) return 0;
        h = (h % 12u) + (strcasecmp(tok[i], "pm") == 0 ? 12u : 0u);
        ++i;
    }
    if (i >= n || !tow_parse_uint(tok[i], 10, 2200u, &year) || year < 1980u) return 0;
    tm.tm_mon = (int)((mon - months) / 3);
    tm.tm_mday = (int)day;
    tm.tm_year = (int)year - 1900;
    tm.tm_hour = (int)h;
    tm.tm_min = (int)m;
    tm.tm_sec = (int)sec;
    const time_t t = timegm(&tm);
    return t < 0 ? 0 : (uint64_t)t * 1000000u + (uint64_t)ms * 1000u;
}

static void bad(tow_logrd_t *r, tow_rec_t *rec, const char *why, const char *what)
{
    rec->kind = TOW_REC_BAD;
    snprintf(r->why, sizeof r->why, "%s%s%s", why, what != NULL ? ": " : "", what != NULL ? what : "");
}

/* a header or comment line (not an event): true when it is one */
static bool header_line(tow_logrd_t *r, tow_rec_t *rec, char *line)
{
    char *tok[MAXTOK];
    int n;
    if (line[0] == '/' && line[1] == '/') return true;
    if (word_is(line, "date")) {
        n = tow_split(line, tok, MAXTOK);
        r->st.asc.start_us = parse_date(tok, n);
        return true;
    }
    if (word_is(line, "base")) {
        n = tow_split(line, tok, MAXTOK);
        if (n < 2 || (strcasecmp(tok[1], "hex") != 0 && strcasecmp(tok[1], "dec") != 0)) {
            bad(r, rec, "base is neither 'hex' nor 'dec'", n >= 2 ? tok[1] : NULL);
            rec->fatal = true; /* nothing after it can be read */
        } else if (n >= 4 && strcasecmp(tok[2], "timestamps") == 0 && strcasecmp(tok[3], "absolute") != 0 &&
                   strcasecmp(tok[3], "relative") != 0) {
            bad(r, rec, "timestamps neither 'absolute' nor 'relative'", tok[3]);
            rec->fatal = true;
        } else {
            r->st.asc.base = strcasecmp(tok[1], "dec") == 0 ? 10 : 16;
            r->st.asc.relative = n >= 4 && strcasecmp(tok[3], "relative") == 0;
        }
        return true;
    }
    return word_is(line, "internal") || word_is(line, "no") || word_is(line, "begin") || word_is(line, "end");
}

/* an event line: TIME CH ... into *rec; NULL, or why it is malformed
 * (with *what, the word at fault, or NULL) */
static const char *event_line(tow_logrd_t *r, tow_rec_t *rec, char *line, const char **what)
{
    char *tok[MAXTOK];
    const int base = r->st.asc.base != 0 ? r->st.asc.base : 16;
    uint64_t t;
    uint32_t ch, id, dlc, v;
    uint8_t bytes[8];
    int n = tow_split(line, tok, MAXTOK), i;
    *what = tok[0];
    if (!tow_parse_fixed(tok[0], 6, &t)) return "time stamp is not seconds with decimals";
    if (r->st.asc.relative) t += r->st.asc.last_us;
    r->st.asc.last_us = t;
    rec->t_us = r->st.asc.start_us + t;
    rec->kind = TOW_REC_OTHER; /* unless it is a data frame of ours */
    *what = NULL;
    if (n < 2) return "an event without a channel or type";
    if (n < 4 || !tow_parse_uint(tok[1], 10, 0xFFFFu, &ch)) return NULL; /* CANFD, Statistic, Start of measurement ... */
    if (strcasecmp(tok[2], "ErrorFrame") == 0) return NULL;
    if (strcmp(tok[3], "Rx") != 0 && strcmp(tok[3], "Tx") != 0) return NULL; /* ChipStatus, J1939, ... */
    const size_t idl = strlen(tok[2]);
    *what = tok[2];
    if (idl > 1 && (tok[2][idl - 1] == 'x' || tok[2][idl - 1] == 'X')) {
        tok[2][idl - 1] = '\0';
        return tow_parse_uint(tok[2], base, 0x1FFFFFFFu, &id) ? NULL : "29-bit identifier not a number"; /* not ours */
    }
    if (!tow_parse_uint(tok[2], base, 0x7FFu, &id)) return "identifier not an 11-bit number in the log's base";
    *what = n >= 5 ? tok[4] : NULL;
    if (n < 5 || (strcmp(tok[4], "d") != 0 && strcmp(tok[4], "r") != 0))
        return "expected 'd' (data) or 'r' (remote) after the direction";
    if (tok[4][0] == 'r') return NULL; /* remote: not ours */
    *what = n >= 6 ? tok[5] : NULL;
    if (n < 6 || !tow_parse_uint(tok[5], 16, 8u, &dlc)) return "DLC not 0 to 8";
    *what = NULL;
    if (n > MAXTOK || n < 6 + (int)dlc) return "fewer data bytes than the DLC says";
    for (i = 0; i < (int)dlc; ++i) {
        *what = tok[6 + i];
        if (!tow_parse_uint(tok[6 + i], base, 0xFFu, &v)) return "data byte not a byte in the log's base";
        bytes[i] = (uint8_t)v;
    }
    tow_rec_frame(rec, id, (uint8_t)dlc, bytes);
    return NULL;
}

static bool asc_next(tow_logrd_t *r, tow_rec_t *rec)
{
    size_t len;
    char *line = tow_logrd_line(r, rec, &len);
    if (line != NULL && rec->kind != TOW_REC_BAD) {
        while (*line == ' ' || *line == '\t') ++line;
        if (*line == '\0' || header_line(r, rec, line)) return true;
        if (!tow_is_digit(*line)) {
            bad(r, rec, "not an ASC event (no time stamp first) nor a header line", NULL);
        } else {
            const char *what, *why = event_line(r, rec, line, &what);
            if (why != NULL) bad(r, rec, why, what);
        }
    }
    return line != NULL;
}

const tow_log_format_t tow_fmt_asc = {"asc", "Vector ASC", "line", asc_probe, asc_next, NULL};
