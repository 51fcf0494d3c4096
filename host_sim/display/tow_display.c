/* tow_display.c - the display's state and JSON (see tow_display.h). */
#include "tow_display.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const flag_names[32] = {
#define TOW_X_FLAG(name, bit, dbc, meaning) [bit] = dbc,
    TOW_FLAG_LIST(TOW_X_FLAG)
#undef TOW_X_FLAG
};

const tow_dset_t tow_dset_none = {0, 0, 0, 0, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};

void tow_display_init(tow_display_t *d)
{
    memset(d, 0, sizeof *d);
    for (int i = 0; i < TOW_IN_COUNT; ++i) d->in[i] = NAN;
}

static void set_output(tow_dset_t *s, int32_t k, const tow_can_frame_t *f)
{
    const float v = tow_decode_float(f);
    switch (k) {
    case TOW_OUT_S_MIN: s->s_min_m = v; break;
    case TOW_OUT_S_MAX: s->s_max_m = v; break;
    case TOW_OUT_MARGIN: s->margin = v; break;
    case TOW_OUT_STATUS:
        s->command = tow_decode_ulong(f) & 0xFFu;
        s->flags = tow_decode_ulong(f) >> 8;
        break;
    case TOW_OUT_V_MIN: s->v_min_mps = v; break;
    case TOW_OUT_P_B: s->p_b_s = v; break;
    case TOW_OUT_P_A: s->p_a_s = v; break;
    case TOW_OUT_ZETA_B: s->zeta_bowing = v; break;
    case TOW_OUT_ZETA_B_LO: s->zeta_bowing_lo = v; break;
    case TOW_OUT_F_B: s->f_bowing_hz = v; break;
    default: break;
    }
}

bool tow_display_frame(tow_display_t *d, const tow_can_frame_t *f, uint64_t t_us)
{
    static const uint32_t out_ids[TOW_OUT_FRAMES] = {
#define TOW_X_OUT(name, id, ...) id,
        TOW_OUTPUT_LIST(TOW_X_OUT)
#undef TOW_X_OUT
    };
    tow_rx_dec_t dec;
    bool done = false;
    if (tow_rx_decode(f, &dec) == TOW_RX_OK) {
        d->in[dec.which] = dec.value;
    } else if (f->dlc == 8u) {
        int32_t k = 0;
        while (k < TOW_OUT_FRAMES && out_ids[k] != f->id) ++k;
        if (k < TOW_OUT_FRAMES) {
            if (k == 0) {
                if (d->cur_n > 0) d->incomplete++;
                d->cur_n = 0;
                d->cur.code = f->data[3];
            }
            if (k == d->cur_n && f->data[3] == d->cur.code) {
                set_output(&d->cur, k, f);
                if (++d->cur_n == TOW_OUT_FRAMES) {
                    d->cur.t_us = t_us;
                    d->cur.cable_m = d->in[TOW_IN_CABLE];
                    d->cur.tas_mps = d->in[TOW_IN_TAS];
                    d->cur.tension_n = d->in[TOW_IN_TENSION];
                    d->cur.radio_height_m = d->in[TOW_IN_RADIO_HEIGHT];
                    d->last = d->cur;
                    d->sets++;
                    d->hist[d->head] = d->cur;
                    d->head = (d->head + 1) % TOW_DISP_HIST;
                    if (d->count < TOW_DISP_HIST) d->count++;
                    d->cur_n = 0;
                    done = true;
                }
            } else if (d->cur_n > 0) {
                d->incomplete++;
                d->cur_n = 0;
            }
        }
    }
    return done;
}

const char *tow_display_state(const tow_display_t *d, uint64_t now_us, uint32_t stale_ms)
{
    const char *st = "nodata";
    if (d->sets > 0) st = (now_us - d->last.t_us <= (uint64_t)stale_ms * 1000u) ? "live" : "stale";
    return st;
}

/* appends to buf at *n; false once it does not fit */
static bool put(char *buf, size_t len, size_t *n, const char *fmt, ...)
{
    va_list ap;
    int k;
    if (*n >= len) return false;
    va_start(ap, fmt);
    k = vsnprintf(buf + *n, len - *n, fmt, ap);
    va_end(ap);
    if (k < 0 || (size_t)k >= len - *n) {
        *n = len;
        return false;
    }
    *n += (size_t)k;
    return true;
}

static bool num(char *buf, size_t len, size_t *n, const char *key, float v)
{
    return isfinite(v) ? put(buf, len, n, ",\"%s\":%.7g", key, (double)v) : put(buf, len, n, ",\"%s\":null", key);
}

int tow_display_json(const tow_display_t *d, const tow_dset_t *s, uint64_t now_us, uint32_t stale_ms,
                     char *buf, size_t len)
{
    size_t n = 0;
    bool ok = put(buf, len, &n, "{\"state\":\"%s\"", tow_display_state(d, now_us, stale_ms));
    if (d->sets == 0) {
        ok = ok && put(buf, len, &n, ",\"age_ms\":null,\"message_code\":null,\"command\":null,\"flags\":[],"
                                      "\"flags_hex\":null");
    } else {
        ok = ok && put(buf, len, &n, ",\"age_ms\":%llu,\"message_code\":%u,\"command\":\"%s\",\"flags\":[",
                       (unsigned long long)((now_us - s->t_us) / 1000u), (unsigned)s->code,
                       tow_cmd_name((tow_cmd_t)s->command));
        for (int b = 0, first = 1; b < 24 && ok; ++b) {
            if ((s->flags >> b) & 1u) {
                ok = put(buf, len, &n, "%s\"%s\"", first ? "" : ",", flag_names[b] ? flag_names[b] : "unknown");
                first = 0;
            }
        }
        ok = ok && put(buf, len, &n, "],\"flags_hex\":\"0x%06x\",\"t_frame_ms\":%llu", (unsigned)s->flags,
                       (unsigned long long)(s->t_us / 1000u));
    }
    const tow_dset_t *v = (d->sets > 0) ? s : &tow_dset_none;
    ok = ok && num(buf, len, &n, "s_min_m", v->s_min_m) && num(buf, len, &n, "s_max_m", v->s_max_m) &&
         num(buf, len, &n, "margin", v->margin) && num(buf, len, &n, "v_min_mps", v->v_min_mps) &&
         num(buf, len, &n, "p_b_s", v->p_b_s) && num(buf, len, &n, "p_a_s", v->p_a_s) &&
         num(buf, len, &n, "zeta_bowing", v->zeta_bowing) && num(buf, len, &n, "zeta_bowing_lo", v->zeta_bowing_lo) &&
         num(buf, len, &n, "f_bowing_hz", v->f_bowing_hz) &&
         num(buf, len, &n, "cable_m", v->cable_m) && num(buf, len, &n, "tas_mps", v->tas_mps) &&
         num(buf, len, &n, "tension_n", v->tension_n) && num(buf, len, &n, "radio_height_m", v->radio_height_m) &&
         put(buf, len, &n, "}");
    if (!ok && len > 0) buf[0] = '\0';
    return ok ? (int)n : -1;
}

int tow_display_history_json(const tow_display_t *d, uint64_t now_us, double seconds, char *buf,
                             size_t len)
{
    size_t n = 0;
    bool ok = put(buf, len, &n, "{\"sets\":["), first = true;
    for (size_t i = 0; i < d->count && ok; ++i) {
        const tow_dset_t *s = &d->hist[(d->head + TOW_DISP_HIST - d->count + i) % TOW_DISP_HIST];
        const double ago = (double)(now_us - s->t_us) / 1e6;
        if (ago > seconds) continue;
        ok = put(buf, len, &n, "%s[%.2f", first ? "" : ",", ago);
        const float vals[4] = {s->cable_m, s->s_min_m, s->s_max_m, s->tas_mps};
        for (int k = 0; k < 4 && ok; ++k) {
            ok = isfinite(vals[k]) ? put(buf, len, &n, ",%.5g", (double)vals[k]) : put(buf, len, &n, ",null");
        }
        ok = ok && put(buf, len, &n, ",\"%s\"]", tow_cmd_name((tow_cmd_t)s->command));
        first = false;
    }
    ok = ok && put(buf, len, &n, "]}");
    if (!ok && len > 0) buf[0] = '\0';
    return ok ? (int)n : -1;
}
