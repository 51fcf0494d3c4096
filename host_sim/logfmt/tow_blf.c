/* tow_blf.c - Vector's binary log (BLF: CANoe, CANalyzer, Vector loggers,
 * python-can's BLFWriter) as a log format (tow_logrd.h).
 *
 * The layout read (little-endian; sizes in bytes):
 *   file header: "LOGG", u32 header size (144), ..., at 40 the start time
 *     as a SYSTEMTIME (u16 year, month, weekday, day, hour, minute,
 *     second, milliseconds; taken as UTC); objects after header size.
 *   object: "LOBJ", u16 header size, u16 header version (1 or 2), u32
 *     object size (header included), u32 type; at 16 u32 flags (1: time
 *     in 10 us units, 2: in ns), at 24 u64 time since the start; the body
 *     after header size. The next object follows after object size plus
 *     object size % 4 bytes of padding (inside a container python-can and
 *     Vector pad alike; the reader looks for "LOBJ" up to 7 bytes on, as
 *     python-can's does).
 *   LOG_CONTAINER (10): at 16 u16 compression (0 none, 2 zlib), at 24 u32
 *     the unpacked size; the data from 32: objects, the last of which
 *     may run on into the next container.
 *   CAN_MESSAGE (1) and CAN_MESSAGE2 (86): body u16 channel, u8 flags
 *     (0x01 Tx, 0x80 remote), u8 DLC, u32 id (bit 31: 29-bit), 8 data bytes.
 *   Every other type (CAN FD, error frames, markers, statistics ...) is
 *   counted and skipped: CAN ones as frames not ours (TOW_REC_OTHER), the
 *   rest in r->skipped.
 * A record's pos is the byte offset of its object in the file, or, inside
 * a container, of the container.
 */
#include <string.h>
#include <time.h>

#include "tow_logrd.h"

enum { T_CAN_MESSAGE = 1, T_LOG_CONTAINER = 10, T_CAN_ERROR_EXT = 73, T_CAN_MESSAGE2 = 86,
       T_CAN_FD_MESSAGE = 100, T_CAN_FD_MESSAGE_64 = 101 };
#define BASE_HDR 16u
#define FILE_HDR_MIN 72u

static uint16_t u16(const uint8_t *p)
{
    return (uint16_t)(p[0] | p[1] << 8);
}
static uint32_t u32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}
static uint64_t u64(const uint8_t *p)
{
    return (uint64_t)u32(p) | (uint64_t)u32(p + 4) << 32;
}

static bool blf_probe(const char *head, size_t n)
{
    return n >= 4 && memcmp(head, "LOGG", 4) == 0;
}

static void bad(tow_logrd_t *r, tow_rec_t *rec, bool fatal, const char *why)
{
    rec->kind = TOW_REC_BAD;
    rec->fatal = fatal;
    snprintf(r->why, sizeof r->why, "%s", why);
}

/* SYSTEMTIME to microseconds since 1970 (UTC); 0 when not a date */
static uint64_t systemtime_us(const uint8_t *p)
{
    struct tm tm;
    memset(&tm, 0, sizeof tm);
    if (u16(p) < 1980 || u16(p) > 2200 || u16(p + 2) < 1 || u16(p + 2) > 12 || u16(p + 6) < 1 || u16(p + 6) > 31 ||
        u16(p + 8) > 23 || u16(p + 10) > 59 || u16(p + 12) > 60 || u16(p + 14) > 999)
        return 0;
    tm.tm_year = u16(p) - 1900;
    tm.tm_mon = u16(p + 2) - 1;
    tm.tm_mday = u16(p + 6);
    tm.tm_hour = u16(p + 8);
    tm.tm_min = u16(p + 10);
    tm.tm_sec = u16(p + 12);
    const time_t t = timegm(&tm);
    return t < 0 ? 0 : (uint64_t)t * 1000000u + (uint64_t)u16(p + 14) * 1000u;
}

/* one object (not a container) of sz bytes at o into *rec */
static void object(tow_logrd_t *r, tow_rec_t *rec, const uint8_t *o, uint32_t sz)
{
    const uint32_t hsz = u16(o + 4), ver = u16(o + 6), type = u32(o + 12);
    if ((ver != 1 && ver != 2) || hsz < (ver == 1 ? 32u : 40u) || hsz > sz) {
        bad(r, rec, false, "object header neither version 1 nor 2, or larger than its object");
        return;
    }
    const uint32_t flags = u32(o + 16);
    const uint64_t t = u64(o + 24);
    rec->t_us = r->st.blf.start_us + (flags == 1u ? t * 10u : (t + 500u) / 1000u);
    if (type == T_CAN_MESSAGE || type == T_CAN_MESSAGE2) {
        const uint8_t *b = o + hsz;
        if (sz - hsz < 16u) {
            bad(r, rec, false, "CAN message shorter than its 16 bytes");
            return;
        }
        const uint32_t id = u32(b + 4);
        const uint8_t fl = b[2], dlc = b[3];
        rec->kind = TOW_REC_OTHER;
        if ((id & 0x80000000u) != 0u || (fl & 0x80u) != 0u) return; /* 29-bit or remote */
        if (id > 0x7FFu || dlc > 8u) {
            bad(r, rec, false, id > 0x7FFu ? "11-bit identifier above 7FF" : "classic CAN DLC above 8");
            return;
        }
        tow_rec_frame(rec, id, dlc, b + 8);
    } else if (type == T_CAN_ERROR_EXT || type == T_CAN_FD_MESSAGE || type == T_CAN_FD_MESSAGE_64) {
        rec->kind = TOW_REC_OTHER;
    } else {
        ++r->skipped; /* markers, statistics, other buses: no record */
    }
}

/* where "LOBJ" starts in p[0 .. avail), after up to 7 bytes of padding;
 * 8 when it is not there (or not all of it is in avail) */
static size_t find_lobj(const uint8_t *p, size_t avail)
{
    size_t k = 0;
    while (k < 8u && k + 4u <= avail && memcmp(p + k, "LOBJ", 4) != 0) ++k;
    return (k < 8u && k + 4u <= avail) ? k : 8u;
}

/* the next object inside the unpacked container; false when the rest of
 * ubuf is the start of an object continued in the next container */
static bool inner(tow_logrd_t *r, tow_rec_t *rec)
{
    tow_blf_state_t *s = &r->st.blf;
    const size_t avail = s->ulen - s->upos, k = find_lobj(s->ubuf + s->upos, avail);
    /* too short for a whole header (after the padding): an object that runs on into the next container */
    if (k + BASE_HDR > avail) return false;
    if (k == 8u) {
        bad(r, rec, false, "no 'LOBJ' where the next object of a container should start; the container's rest skipped");
        s->upos = s->ulen = 0;
        return true;
    }
    s->upos += (uint32_t)k;
    const uint8_t *o = s->ubuf + s->upos;
    const uint32_t sz = u32(o + 8);
    if (sz < BASE_HDR || sz > TOW_BLF_UBUF / 2u) {
        bad(r, rec, false, "object in a container with a size below 16 or above 256 KiB; the container's rest skipped");
        s->upos = s->ulen = 0;
        return true;
    }
    if (s->upos + sz > s->ulen) return false;
    object(r, rec, o, sz);
    s->upos += sz;
    return true;
}

/* a LOG_CONTAINER's data (n bytes at d) appended to what is left in ubuf */
static void container(tow_logrd_t *r, tow_rec_t *rec, const uint8_t *d, uint32_t n)
{
    tow_blf_state_t *s = &r->st.blf;
    const uint32_t method = u16(d), usz = u32(d + 8);
    const uint32_t left = s->ulen - s->upos;
    memmove(s->ubuf, s->ubuf + s->upos, left);
    s->ulen = left;
    s->upos = 0;
    if (usz > TOW_BLF_UBUF / 2u) {
        bad(r, rec, false, "container unpacks to more than 256 KiB; skipped");
        return;
    }
    if (method == 0u) {
        if (n - 16u != usz) {
            bad(r, rec, false, "uncompressed container whose data is not its stated size; skipped");
            return;
        }
        memcpy(s->ubuf + s->ulen, d + 16, usz);
    } else if (method == 2u) {
        if (!s->zinit) {
            if (inflateInit(&s->zs) != Z_OK) {
                bad(r, rec, true, "cannot start zlib");
                return;
            }
            s->zinit = true;
        } else if (inflateReset(&s->zs) != Z_OK) {
            bad(r, rec, true, "cannot restart zlib");
            return;
        }
        s->zs.next_in = d + 16;
        s->zs.avail_in = n - 16u;
        s->zs.next_out = s->ubuf + s->ulen;
        s->zs.avail_out = usz;
        const int rc = inflate(&s->zs, Z_FINISH);
        if (rc != Z_STREAM_END || s->zs.avail_out != 0u) {
            snprintf(r->why, sizeof r->why, "container's zlib data %s; skipped",
                     rc == Z_STREAM_END ? "unpacks to less than its stated size"
                     : s->zs.msg != NULL ? s->zs.msg : "is damaged or unpacks to more than its stated size");
            rec->kind = TOW_REC_BAD;
            s->ulen = 0; /* the object running on from before is lost too */
            return;
        }
    } else {
        bad(r, rec, false, "container compressed neither with zlib (2) nor not at all (0); skipped");
        return;
    }
    s->ulen += usz;
}

/* the file header: false (with a fatal record) when this is no BLF */
static bool file_header(tow_logrd_t *r, tow_rec_t *rec)
{
    size_t got;
    const uint8_t *h = tow_lines_take(&r->lines, FILE_HDR_MIN, &got);
    rec->pos = 0;
    r->st.blf.have_header = true;
    if (got < FILE_HDR_MIN || memcmp(h, "LOGG", 4) != 0 || u32(h + 4) < FILE_HDR_MIN || u32(h + 4) > 65536u) {
        bad(r, rec, true, got < FILE_HDR_MIN ? "file shorter than a BLF header" : "not a BLF file header ('LOGG', size 72 to 65536)");
        return false;
    }
    r->st.blf.start_us = systemtime_us(h + 40);
    const uint32_t rest = u32(h + 4) - FILE_HDR_MIN;
    if (tow_lines_skip(&r->lines, rest) != rest) {
        bad(r, rec, true, "file ends inside its header");
        return false;
    }
    return true;
}

static bool blf_next(tow_logrd_t *r, tow_rec_t *rec)
{
    tow_blf_state_t *s = &r->st.blf;
    size_t got, k;
    rec->kind = TOW_REC_NONE;
    rec->fatal = false;
    if (!s->have_header) {
        (void)file_header(r, rec);
        return true;
    }
    rec->pos = s->cont_pos;
    if (s->ulen > s->upos && inner(r, rec)) return true;
    /* the next object of the file, up to 7 bytes of padding on */
    const uint8_t *o = (const uint8_t *)tow_lines_peek(&r->lines, BASE_HDR + 7u, &got);
    k = find_lobj(o, got);
    if (k != 8u) (void)tow_lines_take(&r->lines, k, &got);
    const long long at = r->lines.offset;
    o = (const uint8_t *)tow_lines_peek(&r->lines, BASE_HDR, &got);
    if (got == 0) {
        if (s->ulen > s->upos) {
            s->ulen = s->upos = 0;
            bad(r, rec, false, "file ends inside an object that the last container began");
            return true;
        }
        return false;
    }
    rec->pos = at;
    if (got < BASE_HDR || memcmp(o, "LOBJ", 4) != 0) {
        bad(r, rec, true, got < BASE_HDR ? "file ends inside an object header" : "no 'LOBJ' where the next object should start");
        return true;
    }
    const uint32_t sz = u32(o + 8), type = u32(o + 12);
    if (sz < BASE_HDR + (type == T_LOG_CONTAINER ? 16u : 0u) || sz > TOW_LINES_TAKE_MAX) {
        snprintf(r->why, sizeof r->why, "object of %u bytes (type %u): below its header or above %u bytes", sz, type,
                 TOW_LINES_TAKE_MAX);
        rec->kind = TOW_REC_BAD;
        rec->fatal = true; /* where the next object starts is not known */
        return true;
    }
    o = (const uint8_t *)tow_lines_peek(&r->lines, sz, &got);
    if (got < sz) { /* a truncated file: what came before stands */
        snprintf(r->why, sizeof r->why, "object of %u bytes (type %u) runs past the end of the file (%zu bytes left)",
                 sz, type, got);
        rec->kind = TOW_REC_BAD;
        (void)tow_lines_take(&r->lines, got, &got);
        return true;
    }
    if (type == T_LOG_CONTAINER) {
        s->cont_pos = at;
        container(r, rec, o + BASE_HDR, sz - BASE_HDR);
    } else {
        object(r, rec, o, sz); /* an object outside any container (older loggers) */
    }
    (void)tow_lines_take(&r->lines, sz, &got);
    (void)tow_lines_skip(&r->lines, sz % 4u);
    return true;
}

static void blf_close(tow_logrd_t *r)
{
    if (r->st.blf.zinit) (void)inflateEnd(&r->st.blf.zs);
    r->st.blf.zinit = false;
}

const tow_log_format_t tow_fmt_blf = {"blf", "Vector BLF", "byte", blf_probe, blf_next, blf_close};
