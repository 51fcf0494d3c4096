/* tow_sqlite.c - python-can's SQLite log (SqliteWriter; Debian's
 * libsqlite3) as a log format (tow_logrd.h).
 *
 * The table read, as python-can 4.1 makes it:
 *   messages(ts REAL, arbitration_id INTEGER, extended INTEGER,
 *            remote INTEGER, error INTEGER, dlc INTEGER, data BLOB)
 * one row a frame, in rowid (insertion) order; ts in seconds since 1970.
 * Rows that are 29-bit, remote or error frames are not ours. The database
 * is opened read-only by its name: a pipe or a compressed stream cannot be
 * one. A record's pos is its row number (1 = first).
 */
#include <math.h>
#include <string.h>

#include <sqlite3.h>

#include "tow_logrd.h"

/* data first: its read parses the whole record header at once, and the
 * other columns then come from the cached offsets (1,130 instructions a
 * row stepped, against 1,370 for the table's own order and 1,498 with the
 * three flags ORed in SQL; callgrind, docs/measurements.md) */
static const char QUERY[] =
    "SELECT data, ts, arbitration_id, dlc, extended, remote, error FROM messages ORDER BY rowid";
enum { COL_DATA, COL_TS, COL_ID, COL_DLC, COL_EXT, COL_RTR, COL_ERR };

static bool sql_probe(const char *head, size_t n)
{
    return n >= 16 && memcmp(head, "SQLite format 3", 16) == 0; /* 15 characters and a NUL */
}

static void fatal(tow_logrd_t *r, tow_rec_t *rec, const char *what, const char *detail)
{
    rec->kind = TOW_REC_BAD;
    rec->fatal = true;
    snprintf(r->why, sizeof r->why, "%s%s%s", what, detail != NULL ? ": " : "", detail != NULL ? detail : "");
}

static bool sql_next(tow_logrd_t *r, tow_rec_t *rec)
{
    rec->kind = TOW_REC_NONE;
    rec->fatal = false;
    rec->pos = r->st.sql.row;
    if (!r->st.sql.opened) {
        r->st.sql.opened = true;
        if (r->path == NULL || r->z.kind != TOW_Z_NONE) {
            fatal(r, rec, "an SQLite log is read from its file, not from a pipe or a compressed stream", NULL);
            return true;
        }
        /* NOMUTEX: the connection is this thread's alone; the serialized
         * mode's lock around every column read was a quarter of a row's cost */
        if (sqlite3_open_v2(r->path, &r->st.sql.db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, NULL) != SQLITE_OK) {
            fatal(r, rec, "cannot open the database", sqlite3_errmsg(r->st.sql.db));
            return true;
        }
        if (sqlite3_prepare_v2(r->st.sql.db, QUERY, -1, &r->st.sql.q, NULL) != SQLITE_OK) {
            fatal(r, rec, "not python-can's table messages(ts, arbitration_id, extended, remote, error, dlc, data)",
                  sqlite3_errmsg(r->st.sql.db));
            return true;
        }
    }
    if (r->st.sql.q == NULL) return false;
    const int rc = sqlite3_step(r->st.sql.q);
    if (rc == SQLITE_DONE) return false;
    rec->pos = ++r->st.sql.row;
    if (rc != SQLITE_ROW) {
        fatal(r, rec, "reading the database", sqlite3_errmsg(r->st.sql.db));
        sqlite3_finalize(r->st.sql.q);
        r->st.sql.q = NULL;
        return true;
    }
    sqlite3_stmt *q = r->st.sql.q;
    const void *data = sqlite3_column_blob(q, COL_DATA);
    const int nb = sqlite3_column_bytes(q, COL_DATA);
    const double ts = sqlite3_column_double(q, COL_TS);
    const sqlite3_int64 id = sqlite3_column_int64(q, COL_ID), dlc = sqlite3_column_int64(q, COL_DLC);
    rec->kind = TOW_REC_BAD;
    /* a NULL ts reads as 0.0: only then is its type asked */
    if ((ts == 0.0 && sqlite3_column_type(q, COL_TS) == SQLITE_NULL) || !isfinite(ts) || ts < 0.0 || ts > 1.8e10) {
        snprintf(r->why, sizeof r->why, "ts is not seconds since 1970");
        return true;
    }
    rec->t_us = (uint64_t)llround(ts * 1e6);
    if ((sqlite3_column_int(q, COL_EXT) | sqlite3_column_int(q, COL_RTR) | sqlite3_column_int(q, COL_ERR)) != 0) {
        rec->kind = TOW_REC_OTHER; /* 29-bit, remote or error frame */
        return true;
    }
    if (id < 0 || id > 0x7FF) {
        snprintf(r->why, sizeof r->why, "arbitration_id %lld is not an 11-bit identifier", (long long)id);
    } else if (dlc < 0 || dlc > 8 || nb != (int)dlc) {
        snprintf(r->why, sizeof r->why, "dlc %lld with %d data bytes", (long long)dlc, nb);
    } else {
        tow_rec_frame(rec, (uint32_t)id, (uint8_t)dlc, data);
    }
    return true;
}

static void sql_close(tow_logrd_t *r)
{
    if (r->st.sql.q != NULL) sqlite3_finalize(r->st.sql.q);
    if (r->st.sql.db != NULL) sqlite3_close(r->st.sql.db);
    r->st.sql.q = NULL;
    r->st.sql.db = NULL;
}

const tow_log_format_t tow_fmt_sqlite = {"sqlite", "python-can SQLite", "row", sql_probe, sql_next, sql_close};
