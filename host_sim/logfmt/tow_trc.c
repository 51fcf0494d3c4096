/* tow_trc.c - PEAK's TRC log (PCAN-View, PCAN-Basic, python-can's
 * TRCWriter), versions 1.1 and 2.1, as a log format (tow_logrd.h).
 *
 * The grammar read (PEAK's "PCAN-Trace file format" 1.1 and 2.1):
 *   ;$FILEVERSION=1.1|2.1   before the first message (required)
 *   ;$STARTTIME=DAYS.FRACTION  days since 1899-12-30 (the log's clock)
 *   ;$COLUMNS=N,O,T,B,I,d,R,L,D  2.1: the order of the columns (required)
 *   ; anything else          a comment
 * 1.1:  N) OFFSET TYPE ID DLC B0 .. B(DLC-1) | N) OFFSET TYPE ID DLC RTR
 *       TYPE Rx or Tx a frame; Warng, Error and others not ours
 * 2.1:  the columns in $COLUMNS order: N number, O offset, T type, B bus,
 *       I id, d Rx/Tx, R reserved, L DLC, l data length, D the data
 *       bytes (last); T "DT" a data frame, "RR" remote, FD/FB/FE/BI CAN FD,
 *       ST/EC/ER/EV events: all but DT not ours
 * OFFSET: milliseconds since the start, up to the microsecond. ID: hex, 4
 * digits or fewer an 11-bit one (PEAK writes 4; python-can 4.1 writes 4),
 * more a 29-bit one (PEAK 8, python-can 7): not ours.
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
        const char *v = line + 14;
        if (strcmp(v, "1.1") == 0) {
            r->st.trc.version = 11;
        } else if (strcmp(v, "2.1") == 0) {
            r->st.trc.version = 21;
        } else {
            snprintf(r->why, sizeof r->why, "TRC version '%.20s' is not read (1.1 and 2.1 are)", v);
            return r->why;
        }
    } else if (strncmp(line, ";$STARTTIME=", 12) == 0) {
        char *end;
        const double days = strtod(line + 12, &end);
        const double s = (days - 25569.0) * 86400.0; /* 25569: 1899-12-30 to 1970-01-01 */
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
        if (memchr(r->st.trc.col, 'O', (size_t)r->st.trc.ncol) == NULL ||
            memchr(r->st.trc.col, 'T', (size_t)r->st.trc.ncol) == NULL ||
            memchr(r->st.trc.col, 'I', (size_t)r->st.trc.ncol) == NULL ||
            memchr(r->st.trc.col, 'L', (size_t)r->st.trc.ncol) == NULL ||
            r->st.trc.col[r->st.trc.ncol - 1] != 'D') {
            snprintf(r->why, sizeof r->why, "$COLUMNS needs O, T, I, L and D last");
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
    if (idl > 4) return tow_parse_uint(idw, 16, 0x1FFFFFFFu, &id) ? NULL : "29-bit identifier not hexadecimal";
    if (!tow_parse_uint(idw, 16, 0x7FFu, &id)) return "identifier not an 11-bit hex number";
    if (!tow_parse_uint(dlcw, 10, 8u, &dlc)) return "DLC not 0 to 8";
    if (ndata >= 1 && strcmp(data[0], "RTR") == 0) return NULL; /* 1.1's remote frame */
    if (ndata < (int)dlc) return "fewer data bytes than the DLC says";
    if (ndata > (int)dlc) return "more data bytes than the DLC says";
    for (int i = 0; i < (int)dlc; ++i) {
        if (!tow_parse_uint(data[i], 16, 0xFFu, &v) || strlen(data[i]) != 2) return "data byte not two hex digits";
        bytes[i] = (uint8_t)v;
    }
    tow_rec_frame(rec, id, (uint8_t)dlc, bytes);
    return NULL;
}

/* a message line of the log's version; NULL or why it is malformed */
static const char *message(tow_logrd_t *r, tow_rec_t *rec, char *line)
{
    char *tok[MAXTOK];
    const int n = tow_split(line, tok, MAXTOK);
    uint64_t t;
    if (n > MAXTOK) return "more words than a message has";
    if (r->st.trc.version == 11) {
        const size_t l0 = strlen(tok[0]);
        if (n < 3 || l0 < 2 || tok[0][l0 - 1] != ')') return "expected 'N) OFFSET TYPE ...'";
        if (!tow_parse_fixed(tok[1], 3, &t)) return "time offset is not milliseconds";
        rec->t_us = r->st.trc.start_us + t;
        rec->kind = TOW_REC_OTHER;
        if (strcmp(tok[2], "Rx") != 0 && strcmp(tok[2], "Tx") != 0) return NULL; /* Warng, Error, ... */
        if (n < 5) return "a frame without its id and DLC";
        return frame(rec, tok[3], tok[4], tok + 5, n - 5);
    }
    /* 2.1: by the columns */
    const char *idw = NULL, *dlcw = NULL, *type = NULL, *off = NULL;
    int k, d = -1;
    for (k = 0; k < r->st.trc.ncol && k < n; ++k) {
        switch (r->st.trc.col[k]) {
        case 'O': off = tok[k]; break;
        case 'T': type = tok[k]; break;
        case 'I': idw = tok[k]; break;
        case 'L': dlcw = tok[k]; break;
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
    if (idw == NULL || dlcw == NULL) return "a data frame without its id and DLC";
    if (d < 0) d = n; /* no data bytes at all (DLC 0) */
    return frame(rec, idw, dlcw, tok + d, n - d);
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
    if (r->st.trc.version == 0) {
        why = "a message before ;$FILEVERSION (TRC 1.1 or 2.1)";
        rec->fatal = true;
    } else if (r->st.trc.version == 21 && r->st.trc.ncol == 0) {
        why = "a TRC 2.1 message before ;$COLUMNS";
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
