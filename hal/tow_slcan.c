/* tow_slcan.c - the SLCAN adapter's side (tow_slcan.h has the grammar). */
#include "tow_slcan.h"

#include <stddef.h>

#define CR '\r'
#define LF '\n'
#define BEL '\a'

/* contents */
static int hexval(char c);
static char hexdig(uint32_t v);
static int parse_hex(const char *p, int n, uint32_t *v);
static void reply_n(tow_slcan_t *s, const char *text, uint8_t n);
static void reply_err(tow_slcan_t *s);
static void reply_hex(tow_slcan_t *s, char head, uint32_t v, int digits);
static void reply_ok(tow_slcan_t *s);
static tow_slcan_event_t judge_frame(tow_slcan_t *s);
static tow_slcan_event_t judge_command(tow_slcan_t *s);
static tow_slcan_event_t judge(tow_slcan_t *s);

static const uint32_t rates_bps[9] = {10000u, 20000u, 50000u, 100000u, 125000u, 250000u, 500000u, 800000u,
                                      1000000u};

// ---- helpers ----

static int hexval(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

static char hexdig(uint32_t v) { return "0123456789ABCDEF"[v & 0xFu]; }

/* n hex digits at p into *v; 0, or -1 at a digit that is not hex */
static int parse_hex(const char *p, int n, uint32_t *v)
{
    uint32_t x = 0;
    for (int i = 0; i < n; ++i) {
        const int d = hexval(p[i]);
        if (d < 0) return -1;
        x = (x << 4) | (uint32_t)d;
    }
    *v = x;
    return 0;
}

/* the reply: n bytes of text and CR (REPLY: a literal's) */
static void reply_n(tow_slcan_t *s, const char *text, uint8_t n)
{
    for (uint8_t i = 0; i < n; ++i) s->reply[i] = text[i];
    s->reply[n] = CR;
    s->reply_len = (uint8_t)(n + 1u);
}
#define REPLY(s, lit) reply_n((s), (lit), (uint8_t)(sizeof(lit) - 1u))

/* BEL alone: the error */
static void reply_err(tow_slcan_t *s)
{
    s->reply[0] = BEL;
    s->reply_len = 1;
}

/* CR alone: done */
static void reply_ok(tow_slcan_t *s)
{
    s->reply[0] = CR;
    s->reply_len = 1;
}

/* head, v as digits hex digits, CR */
static void reply_hex(tow_slcan_t *s, char head, uint32_t v, int digits)
{
    uint8_t n = 0;
    s->reply[n++] = head;
    for (int i = digits - 1; i >= 0; --i) s->reply[n++] = hexdig(v >> (4 * i));
    s->reply[n++] = CR;
    s->reply_len = n;
}

// ---- the lines ----

/* a t, T, r or R line (s->line[0] one of them) */
static tow_slcan_event_t judge_frame(tow_slcan_t *s)
{
    const char k = s->line[0];
    const int ext = k == 'T' || k == 'R', rtr = k == 'r' || k == 'R', idn = ext ? 8 : 3;
    uint32_t id, dlc;
    if (s->len < 1 + idn + 1 || parse_hex(&s->line[1], idn, &id) != 0 || id > (ext ? 0x1FFFFFFFu : 0x7FFu) ||
        parse_hex(&s->line[1 + idn], 1, &dlc) != 0 || dlc > 8u ||
        s->len != 1 + idn + 1 + (rtr ? 0 : 2 * (int)dlc)) {
        reply_err(s);
        return TOW_SLCAN_MALFORMED;
    }
    tow_slcan_frame_t f;
    f.id = id, f.dlc = (uint8_t)dlc;
    f.flags = (uint8_t)((ext ? TOW_SLCAN_EXT : 0u) | (rtr ? TOW_SLCAN_RTR : 0u));
    for (int i = 0; i < 8; ++i) f.data[i] = 0;
    for (int i = 0; !rtr && i < (int)dlc; ++i) {
        uint32_t b;
        if (parse_hex(&s->line[2 + idn + 2 * i], 2, &b) != 0) {
            reply_err(s);
            return TOW_SLCAN_MALFORMED;
        }
        f.data[i] = (uint8_t)b;
    }
    if (!s->open || s->listen_only) { /* well formed, but no bus to send it on */
        reply_err(s);
        return TOW_SLCAN_REFUSED;
    }
    s->frame = f;
    if (ext)
        REPLY(s, "Z");
    else
        REPLY(s, "z");
    return TOW_SLCAN_FRAME;
}

/* every other line */
static tow_slcan_event_t judge_command(tow_slcan_t *s)
{
    const char k = s->line[0];
    if (s->len == 1 && (k == 'O' || k == 'L' || k == 'C' || k == 'V' || k == 'N' || k == 'F')) {
        if (k == 'V') {
            REPLY(s, "V0101");
            return TOW_SLCAN_QUERY;
        }
        if (k == 'N') {
            REPLY(s, "NTOW1");
            return TOW_SLCAN_QUERY;
        }
        if (k == 'F') {
            reply_hex(s, 'F', s->status_flags, 2);
            return TOW_SLCAN_QUERY;
        }
        if ((k == 'C') != (s->open != 0)) { /* O or L while open, C while closed */
            reply_err(s);
            return TOW_SLCAN_REFUSED;
        }
        s->open = k != 'C';
        s->listen_only = k == 'L';
        reply_ok(s);
        return k == 'C' ? TOW_SLCAN_CLOSE : TOW_SLCAN_OPEN;
    }
    if (s->len == 2 && (k == 'S' || k == 'Z') && s->line[1] >= '0' && s->line[1] <= (k == 'S' ? '8' : '1')) {
        if (s->open || (k == 'Z' && s->line[1] == '1')) { /* set up while closed; no time stamps */
            reply_err(s);
            return TOW_SLCAN_REFUSED;
        }
        reply_ok(s);
        if (k == 'Z') return TOW_SLCAN_QUERY;
        s->bitrate_bps = rates_bps[s->line[1] - '0'];
        return TOW_SLCAN_BITRATE;
    }
    reply_err(s);
    return TOW_SLCAN_MALFORMED;
}

static tow_slcan_event_t judge(tow_slcan_t *s)
{
    const char k = s->line[0];
    return (k == 't' || k == 'T' || k == 'r' || k == 'R') ? judge_frame(s) : judge_command(s);
}

// ---- the interface ----

void tow_slcan_init(tow_slcan_t *s)
{
    uint8_t *p = (uint8_t *)s;
    for (size_t i = 0; i < sizeof *s; ++i) p[i] = 0;
}

tow_slcan_event_t tow_slcan_take(tow_slcan_t *s, uint8_t byte)
{
    const char c = (char)byte;
    s->reply_len = 0;
    if (c != CR) {
        if (c == LF && s->len == 0 && !s->overflow) return TOW_SLCAN_NONE;
        if (s->len < TOW_SLCAN_LINE_MAX)
            s->line[s->len++] = c;
        else
            s->overflow = 1;
        return TOW_SLCAN_NONE;
    }
    ++s->stats.lines;
    tow_slcan_event_t e;
    if (s->overflow) {
        reply_err(s);
        e = TOW_SLCAN_OVERFLOW;
    } else if (s->len == 0) {
        reply_err(s); /* an empty line: no command */
        e = TOW_SLCAN_MALFORMED;
    } else {
        for (uint8_t i = 0; i < s->len; ++i) /* a control byte inside: no line of the grammar */
            if (s->line[i] < 0x20 || s->line[i] > 0x7E) s->line[0] = '\x7F';
        e = judge(s);
    }
    s->len = 0, s->overflow = 0;
    if (e == TOW_SLCAN_FRAME) ++s->stats.frames;
    if (e == TOW_SLCAN_REFUSED) ++s->stats.refused;
    if (e == TOW_SLCAN_MALFORMED) ++s->stats.malformed;
    if (e == TOW_SLCAN_OVERFLOW) ++s->stats.overflows;
    return e;
}

int tow_slcan_encode(const tow_slcan_frame_t *f, char out[TOW_SLCAN_OUT_MAX])
{
    const int ext = (f->flags & TOW_SLCAN_EXT) != 0, rtr = (f->flags & TOW_SLCAN_RTR) != 0, idn = ext ? 8 : 3;
    if ((f->flags & ~(TOW_SLCAN_EXT | TOW_SLCAN_RTR)) != 0 || f->dlc > 8 || f->id > (ext ? 0x1FFFFFFFu : 0x7FFu))
        return 0;
    int n = 0;
    out[n++] = rtr ? (ext ? 'R' : 'r') : (ext ? 'T' : 't');
    for (int i = idn - 1; i >= 0; --i) out[n++] = hexdig(f->id >> (4 * i));
    out[n++] = (char)('0' + f->dlc);
    for (int i = 0; !rtr && i < f->dlc; ++i) {
        out[n++] = hexdig((uint32_t)f->data[i] >> 4);
        out[n++] = hexdig(f->data[i]);
    }
    out[n++] = CR;
    return n;
}

uint32_t tow_slcan_bitrate(int n) { return n >= 0 && n <= 8 ? rates_bps[n] : 0u; }
