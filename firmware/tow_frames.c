/* tow_frames.c - CANaerospace frames (see tow_frames.h). */
#include "tow_frames.h"

void tow_rx_init(tow_rx_state_t *rx)
{
    if (rx != NULL) {
        for (int32_t i = 0; i < TOW_IN_COUNT; ++i) {
            rx->last_code[i] = 0u;
            rx->seen[i] = false;
        }
        for (int32_t i = 0; i < TOW_RX_COUNT; ++i) rx->count[i] = 0u;
        rx->gaps = 0u;
        for (int32_t i = 0; i < TOW_IN_COUNT; ++i) {
            rx->src[i].node = 0u;
            rx->src[i].seen = rx->src[i].other_seen = false;
            rx->src[i].t_ms = rx->src[i].other_t_ms = 0u;
        }
        for (int32_t i = 0; i < TOW_RX_FOREIGN_MAX; ++i) {
            rx->foreign[i].which = 0u;
            rx->foreign[i].node = 0u;
            rx->foreign[i].conflict = false;
            rx->foreign[i].count = 0u;
        }
        rx->n_foreign = rx->foreign_unlisted = 0u;
    }
}

bool tow_frame_input(uint32_t id, tow_input_t *which)
{
    bool ok = true;
    switch (id) {
#define TOW_X_IN(name, id_, ...)                                                                  \
    case id_: *which = TOW_IN_##name; break;
        TOW_INPUT_LIST(TOW_X_IN)
#undef TOW_X_IN
    default: ok = false; break;
    }
    return ok;
}

static uint32_t be32(const uint8_t *p)
{
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | (uint32_t)p[3];
}

static void put_be32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

float tow_decode_float(const tow_can_frame_t *f)
{
    tow_f32_bits_t b;
    b.u = be32(&f->data[4]);
    return b.f;
}

uint32_t tow_decode_ulong(const tow_can_frame_t *f)
{
    return be32(&f->data[4]);
}

tow_rx_t tow_rx_decode(const tow_can_frame_t *f, tow_rx_dec_t *d)
{
    tow_rx_t r = TOW_RX_UNKNOWN_ID;
    if (d != NULL) {
        d->which = TOW_IN_TAS;
        d->node = (f != NULL && f->dlc >= 1u) ? f->data[0] : 256u;
        d->code = 0u;
        d->value = 0.0f;
        if (f == NULL || !tow_frame_input(f->id, &d->which)) {
            r = TOW_RX_UNKNOWN_ID;
        } else if (f->dlc != 8u) {
            r = TOW_RX_BAD_DLC;
        } else if (f->data[1] != TOW_CA_FLOAT) {
            r = TOW_RX_BAD_TYPE;
        } else if (f->data[2] != 0u) {
            r = TOW_RX_BAD_SERVICE;
        } else {
            r = TOW_RX_OK;
            d->code = f->data[3];
            d->value = tow_decode_float(f);
        }
        d->r = r;
    }
    return r;
}

/* count a foreign frame by (input, node) */
static void note_foreign(tow_rx_state_t *rx, tow_input_t which, uint16_t node, bool conflict)
{
    uint32_t k;
    for (k = 0u; k < rx->n_foreign; ++k) {
        if (rx->foreign[k].which == (uint8_t)which && rx->foreign[k].node == node) break;
    }
    if (k < rx->n_foreign) {
        rx->foreign[k].count++;
    } else if (k < TOW_RX_FOREIGN_MAX) {
        rx->foreign[k].which = (uint8_t)which;
        rx->foreign[k].node = node;
        rx->foreign[k].conflict = conflict;
        rx->foreign[k].count = 1u;
        rx->n_foreign = k + 1u;
    } else {
        rx->foreign_unlisted++;
    }
}

/* the source check of tow_rx_apply: TOW_RX_OK for the input's source */
static tow_rx_t source(tow_rx_state_t *rx, tow_adv_t *a, const tow_rx_dec_t *d, uint32_t t_ms)
{
    const tow_input_t w = d->which;
    const float bound = a->cfg.node_in[w];
    const uint32_t stale = (uint32_t)a->cfg.stale_ms;
    tow_rx_src_t *s = &rx->src[w];
    tow_rx_t r = TOW_RX_OK;
    if (bound > 0.0f) {
        if ((float)d->node != bound) r = TOW_RX_FOREIGN;
    } else if (!s->seen || (d->node != s->node && (uint32_t)(t_ms - s->t_ms) > stale)) {
        /* the first source, or the taken one silent for stale_ms: this node
         * has been alone that long, and is the source from now on */
        if (s->seen) rx->seen[w] = false; /* its own message codes */
        s->seen = true;
        s->other_seen = false;
        s->node = d->node;
        s->t_ms = t_ms;
    } else if (d->node == s->node) {
        s->t_ms = t_ms;
        if (s->other_seen && (uint32_t)(t_ms - s->other_t_ms) <= stale) r = TOW_RX_CONFLICT;
    } else {
        s->other_seen = true;
        s->other_t_ms = t_ms;
        r = TOW_RX_CONFLICT;
    }
    if (r != TOW_RX_OK) {
        if (d->node != s->node || bound > 0.0f) note_foreign(rx, w, d->node, r == TOW_RX_CONFLICT);
        (void)tow_adv_foreign(a, w, r == TOW_RX_CONFLICT, t_ms);
    }
    return r;
}

tow_rx_t tow_rx_apply(tow_rx_state_t *rx, tow_adv_t *a, const tow_rx_dec_t *d, uint32_t t_ms)
{
    tow_rx_t r = TOW_RX_UNKNOWN_ID;
    if (rx != NULL && a != NULL && d != NULL && (unsigned)d->r < (unsigned)TOW_RX_REPEAT &&
        (unsigned)d->which < (unsigned)TOW_IN_COUNT) {
        const tow_input_t which = d->which;
        if (d->r == TOW_RX_UNKNOWN_ID) {
            r = TOW_RX_UNKNOWN_ID; /* not an input frame */
        } else if ((r = source(rx, a, d, t_ms)) != TOW_RX_OK) {
            /* not from the input's source (counted, flag 19), or the source
             * itself in a conflict: its message codes still run on */
            if (r == TOW_RX_CONFLICT && d->r == TOW_RX_OK && d->node == rx->src[which].node) {
                rx->seen[which] = true;
                rx->last_code[which] = d->code;
            }
        } else if ((r = d->r) != TOW_RX_OK) {
            /* refused by its own bytes (DLC, type, service code): the input
             * fails at once (docs/interface.md) */
            (void)tow_adv_fail_input(a, which, t_ms);
        } else if (rx->seen[which] && d->code == rx->last_code[which]) {
            r = TOW_RX_REPEAT;
        } else {
            if (rx->seen[which] && d->code != (uint8_t)(rx->last_code[which] + 1u)) {
                rx->gaps += (uint32_t)(uint8_t)(d->code - rx->last_code[which] - 1u);
            }
            rx->seen[which] = true;
            rx->last_code[which] = d->code;
            if (!tow_finite(d->value)) {
                r = TOW_RX_NOT_FINITE;
                (void)tow_adv_set_input(a, which, d->value, t_ms); /* the advisor counts and flags it */
            } else if (tow_adv_set_input(a, which, d->value, t_ms) != TOW_OK) {
                r = TOW_RX_RANGE;
            } else {
                /* none of the above */
            }
        }
    }
    TOW_ASSERT((unsigned)r < (unsigned)TOW_RX_COUNT);
    if (rx != NULL) rx->count[r]++;
    return r;
}

tow_rx_t tow_rx_frame(tow_rx_state_t *rx, tow_adv_t *a, const tow_can_frame_t *f, uint32_t t_ms)
{
    tow_rx_dec_t d;
    (void)tow_rx_decode(f, &d);
    return tow_rx_apply(rx, a, &d, t_ms);
}

void tow_encode_float(tow_can_frame_t *f, uint32_t id, uint8_t node, uint8_t code, float v)
{
    tow_f32_bits_t b;
    b.f = v;
    tow_encode_ulong(f, id, node, code, b.u);
    f->data[1] = TOW_CA_FLOAT;
}

void tow_encode_ulong(tow_can_frame_t *f, uint32_t id, uint8_t node, uint8_t code, uint32_t v)
{
    f->id = id;
    f->dlc = 8u;
    f->data[0] = node;
    f->data[1] = TOW_CA_ULONG;
    f->data[2] = 0u;
    f->data[3] = code;
    put_be32(&f->data[4], v);
}

void tow_encode_advisory(const tow_advisory_t *adv, uint8_t node, uint8_t code,
                         tow_can_frame_t out[TOW_OUT_FRAMES])
{
    const uint32_t status = (uint32_t)adv->command | ((adv->flags & 0xFFFFFFu) << 8);
#define TOW_ENC_FLOAT(k, id, field) tow_encode_float(&out[k], id, node, code, adv->field);
#define TOW_ENC_STATUS(k, id, field) tow_encode_ulong(&out[k], id, node, code, status);
#define TOW_X_OUT(name, id, kind, field, ...) TOW_ENC_##kind(TOW_OUT_##name, id, field)
    TOW_OUTPUT_LIST(TOW_X_OUT)
#undef TOW_X_OUT
#undef TOW_ENC_FLOAT
#undef TOW_ENC_STATUS
}
