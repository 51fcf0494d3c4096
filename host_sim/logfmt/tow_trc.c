/* tow_trc.c - PEAK's TRC log (PCAN-View, PCAN-Explorer, PCAN-Trace,
 * PCAN-Basic, python-can's TRCWriter), every version PEAK's "TRC file
 * format" document defines, as a log format (tow_logrd.h).
 *
 * The header, ";"-lines before the first message:
 *   ;$FILEVERSION=V      1.1, 1.2, 1.3, 2.0, 2.1; absent: 1.0
 *   ;$STARTTIME=DAYS     days since 1899-12-30 (the log's clock; 1.1 on; a
 *                        trailing ';' as 1.2's example writes it)
 *   ;$COLUMNS=...        2.0, 2.1: the order of the columns (required)
 *   ; anything else      a comment
 * The messages (OFFSET: milliseconds since the start; 1.0 whole, 1.1 one
 * decimal, the rest to the microsecond; times are relative to
 * $STARTTIME, or to 0 in 1.0, which has none):
 *   1.0  N) OFFSET ID DLC DATA       DATA the bytes, "RTR" (remote) or
 *                                    "ERROR b0 .." (an error frame); ID
 *                                    FFFFFFFF a bus event (BUSLIGHT ...)
 *   1.1  N) OFFSET TYPE ID DLC DATA  TYPE Rx, Tx (frames), Warng, Error
 *   1.2  N) OFFSET BUS TYPE ID DLC DATA   BUS 1 .. 16
 *   1.3  N) OFFSET BUS TYPE ID - DLC DATA ("-" reserved)
 *   2.x  the columns in $COLUMNS order: N number, O offset, T type, B bus,
 *        I id, d Rx/Tx, R reserved, L DLC, l data length (2.0), D the data
 *        bytes (last); T DT a data frame, RR remote, FD/FB/FE/BI CAN FD,
 *        ST/EC/ER/EV status, error counters, error frames, events (which
 *        may leave the id out)
 * A data frame with an id of 4 hex digits or fewer is 11-bit (PEAK writes
 * 4, python-can 4.1 4), more is 29-bit (PEAK 8, python-can 7): not ours,
 * and neither are remote, error, CAN FD frames and events.
 * python-can 4.1 writes $STARTTIME as "now + the first time stamp", a date
 * decades ahead, with the milliseconds of the day where the day's fraction
 * belongs: a start after the reading's own time is not a clock (taken 0).
 */
#define _GNU_SOURCE
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tow_logrd.h"

#define MAXTOK 24

static bool trc_probe(const char *head, size_t n)
{
    size_t i = 0;
    while (i < n && (head[i] == '\n' || head[i] == '\r' || head[i] == ' ')) ++i;
    return i < n && head[i] == ';';
}

static const char COLUMNS[] = "NOTBIdRLlD";

/* ";$KEY=VALUE" lines; NULL, or why the header cannot be read on */
static const char *directive(tow_logrd_t *r, char *line)
{
    if (strncmp(line, ";$FILEVERSION=", 14) == 0) {
        static const struct {
            const char *name;
            int code;
        } versions[] = {{"1.1", 11}, {"1.2", 12}, {"1.3", 13}, {"2.0", 20}, {"2.1", 21}};
        const char *v = line + 14;
        r->st.trc.version = 0;
        for (size_t i = 0; i < sizeof versions / sizeof versions[0]; ++i)
            if (strcmp(v, versions[i].name) == 0) r->st.trc.version = versions[i].code;
        if (r->st.trc.version == 0) {
            snprintf(r->why, sizeof r->why, "TRC version '%.20s' is not one PEAK defines (1.1, 1.2, 1.3, 2.0, 2.1; "
                                            "none: 1.0)", v);
            return r->why;
        }
    } else if (strncmp(line, ";$STARTTIME=", 12) == 0) {
        char *end;
        const double days = strtod(line + 12, &end);
        const double s = (days - 25569.0) * 86400.0; /* 25569: 1899-12-30 to 1970-01-01 */
        if (*end == ';') ++end; /* 1.2's example ends the value with ';' */
        if (end == line + 12 || *end != '\0' || !(days >= 0.0)) {
            snprintf(r->why, sizeof r->why, "$STARTTIME is not days since 1899-12-30: '%.40s'", line + 12);
            return r->why;
        }
        r->st.trc.start_us = (s >= 315532800.0 && s <= (double)time(NULL) + 86400.0) ? (uint64_t)(s * 1e6 + 0.5) : 0u;
    } else if (strncmp(line, ";$COLUMNS=", 10) == 0) {
        const char *p = line + 10;
        r->st.trc.ncol = 0;
        while (*p != '\0') {
            if (strchr(COLUMNS, *p) == NULL || r->st.trc.ncol >= (int)sizeof r->st.trc.col) {
                snprintf(r->why, sizeof r->why, "unknown column '%c' in $COLUMNS (known: N,O,T,B,I,d,R,L,l,D)", *p);
                return r->why;
            }
            r->st.trc.col[r->st.trc.ncol++] = *p++;
            if (*p == ',') ++p;
        }
        const size_t nc = (size_t)r->st.trc.ncol;
        if (nc == 0 || memchr(r->st.trc.col, 'O', nc) == NULL || memchr(r->st.trc.col, 'T', nc) == NULL ||
            memchr(r->st.trc.col, 'I', nc) == NULL ||
            (memchr(r->st.trc.col, 'L', nc) == NULL && memchr(r->st.trc.col, 'l', nc) == NULL) ||
            r->st.trc.col[nc - 1] != 'D') {
            snprintf(r->why, sizeof r->why, "$COLUMNS needs O, T, I, L (or l) and D last");
            return r->why;
        }
    }
    return NULL;
}

/* the frame's id, DLC and data bytes from their words; NULL or why */
static const char *frame(tow_rec_t *rec, const char *idw, const char *dlcw, char **data, int ndata)
{
    uint32_t id, dlc, v;
    uint8_t bytes[8];
    const size_t idl = strlen(idw);
    rec->kind = TOW_REC_OTHER;
    if (strcmp(idw, "FFFFFFFF") == 0) return NULL; /* 1.x's bus events (BUSLIGHT, BUSHEAVY, ...) */
    if (idl > 4) return tow_parse_uint(idw, 16, 0x1FFFFFFFu, &id) ? NULL : "29-bit identifier not hexadecimal";
    if (!tow_parse_uint(idw, 16, 0x7FFu, &id)) return "identifier not an 11-bit hex number";
    if (!tow_parse_uint(dlcw, 10, 8u, &dlc)) return "DLC not 0 to 8";
    if (ndata >= 1 && strcmp(data[0], "RTR") == 0) return NULL;   /* 1.x's remote frame */
    if (ndata >= 1 && strcmp(data[0], "ERROR") == 0) return NULL; /* 1.0's error frame */
    if (ndata < (int)dlc) return "fewer data bytes than the DLC says";
    if (ndata > (int)dlc) return "more data bytes than the DLC says";
    for (int i = 0; i < (int)dlc; ++i) {
        if (!tow_parse_uint(data[i], 16, 0xFFu, &v) || strlen(data[i]) != 2) return "data byte not two hex digits";
        bytes[i] = (uint8_t)v;
    }
    tow_rec_frame(rec, id, (uint8_t)dlc, bytes);
    return NULL;
}

/* a bus number column of 1.2 and 1.3: 1 .. 16 */
static bool bus_ok(const char *w)
{
    uint32_t b;
    return tow_parse_uint(w, 10, 16u, &b) && b >= 1u;
}

/* a 1.x message: "N) OFFSET [BUS] [TYPE] ID [-] DLC DATA" by the version */
static const char *message_v1(tow_logrd_t *r, tow_rec_t *rec, char **tok, int n)
{
    const int v = r->st.trc.version;
    const int bus = (v >= 12) ? 2 : -1, type = (v == 10) ? -1 : (v >= 12 ? 3 : 2);
    const int id = (v == 10) ? 2 : type + 1, dlc = id + (v == 13 ? 2 : 1);
    const size_t l0 = strlen(tok[0]);
    uint64_t t;
    if (n < 3 || l0 < 2 || tok[0][l0 - 1] != ')') return "expected 'N) OFFSET ...'";
    if (!tow_parse_fixed(tok[1], 3, &t)) return "time offset is not milliseconds";
    rec->t_us = r->st.trc.start_us + t;
    rec->kind = TOW_REC_OTHER;
    if (bus > 0 && !bus_ok(tok[bus])) return "bus is not a number 1 to 16";
    if (type > 0 && n > type && strcmp(tok[type], "Rx") != 0 && strcmp(tok[type], "Tx") != 0) {
        static const char *const others[] = {"Warng", "Error"}; /* a bus warning, an error frame */
        for (size_t k = 0; k < sizeof others / sizeof others[0]; ++k)
            if (strcmp(tok[type], others[k]) == 0) return NULL;
        return "unknown message type (Rx, Tx, Warng, Error are)";
    }
    if (n <= dlc) return "a frame without its id and DLC";
    if (v == 13 && strcmp(tok[id + 1], "-") != 0) return "the reserved column is not '-'";
    return frame(rec, tok[id], tok[dlc], tok + dlc + 1, n - dlc - 1);
}

/* a 2.x message, by the columns */
static const char *message_v2(tow_logrd_t *r, tow_rec_t *rec, char **tok, int n)
{
    const char *idw = NULL, *dlcw = NULL, *lenw = NULL, *type = NULL, *off = NULL, *dir = NULL;
    int k, d = -1;
    uint64_t t;
    for (k = 0; k < r->st.trc.ncol && k < n; ++k) {
        switch (r->st.trc.col[k]) {
        case 'O': off = tok[k]; break;
        case 'T': type = tok[k]; break;
        case 'I': idw = tok[k]; break;
        case 'd': dir = tok[k]; break;
        case 'L': dlcw = tok[k]; break;
        case 'l': lenw = tok[k]; break;
        case 'D': d = k; break;
        default: break;
        }
    }
    if (off == NULL || type == NULL) return "a message without its offset and type";
    if (!tow_parse_fixed(off, 3, &t)) return "time offset is not milliseconds";
    rec->t_us = r->st.trc.start_us + t;
    rec->kind = TOW_REC_OTHER;
    if (strcmp(type, "DT") != 0) {
        static const char *const others[] = {"RR", "FD", "FB", "FE", "BI", "ST", "EC", "ER", "EV"};
        for (k = 0; k < (int)(sizeof others / sizeof others[0]); ++k)
            if (strcmp(type, others[k]) == 0) return NULL;
        return "unknown message type (DT, RR, FD, FB, FE, BI, ST, EC, ER, EV are)";
    }
    if (dlcw == NULL) dlcw = lenw; /* 2.0: the data length, the DLC up to 8 */
    if (idw == NULL || dlcw == NULL) return "a data frame without its id and DLC";
    if (dir != NULL && strcmp(dir, "Rx") != 0 && strcmp(dir, "Tx") != 0) return "direction is not Rx or Tx";
    if (d < 0) d = n; /* no data bytes at all (DLC 0) */
    return frame(rec, idw, dlcw, tok + d, n - d);
}

/* a message line of the log's version; NULL or why it is malformed */
static const char *message(tow_logrd_t *r, tow_rec_t *rec, char *line)
{
    char *tok[MAXTOK];
    const int n = tow_split(line, tok, MAXTOK);
    if (n > MAXTOK) return "more words than a message has";
    return (r->st.trc.version < 20) ? message_v1(r, rec, tok, n) : message_v2(r, rec, tok, n);
}

static bool trc_next(tow_logrd_t *r, tow_rec_t *rec)
{
    size_t len;
    char *line = tow_logrd_line(r, rec, &len);
    if (line == NULL || rec->kind == TOW_REC_BAD) return line != NULL;
    while (*line == ' ' || *line == '\t') ++line;
    if (*line == '\0') return true;
    const char *why = NULL;
    if (*line == ';') {
        if (directive(r, line) != NULL) {
            rec->kind = TOW_REC_BAD;
            rec->fatal = true; /* the messages cannot be read without it */
        }
        return true;
    }
    if (r->st.trc.version == 0) r->st.trc.version = 10; /* no $FILEVERSION before the first message: 1.0 */
    if (r->st.trc.version >= 20 && r->st.trc.ncol == 0) {
        why = "a TRC 2.x message before ;$COLUMNS";
        rec->fatal = true;
    } else {
        why = message(r, rec, line);
    }
    if (why != NULL) {
        rec->kind = TOW_REC_BAD;
        snprintf(r->why, sizeof r->why, "%s", why);
    }
    return true;
}

const tow_log_format_t tow_fmt_trc = {"trc", "PEAK TRC", "line", trc_probe, trc_next, NULL};
