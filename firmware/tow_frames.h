/* tow_frames.h - CANaerospace v1.7 encode/decode of the docs/interface.md frames.
 *
 * Every frame: 11-bit id, DLC 8: [0] node-ID, [1] data type, [2] service
 * code (normal operation data: 0 = value OK), [3] message code (+1 per
 * message of that id, wraps 255 -> 0), [4..7] value, big-endian.
 * Pure: no OS, no clock; the caller passes frames in and out.
 */
#ifndef TOW_FRAMES_H
#define TOW_FRAMES_H

#include "tow_advisor.h"
#include "tow_port.h"

/* A classic CAN frame as the core sees it (the HAL converts). */
typedef struct {
    uint32_t id;     /* 11-bit identifier */
    uint8_t dlc;     /* 0..8 */
    uint8_t data[8];
} tow_can_frame_t;

/* CANaerospace data types used here */
#define TOW_CA_FLOAT 2u
#define TOW_CA_ULONG 4u

/* CAN identifiers TOW_ID_<NAME> of the inputs and outputs (tow_signals.h),
 * and TOW_OUT_<NAME>, each output frame's place in an advisory set. */
enum {
#define TOW_X_ID(name, id, ...) TOW_ID_##name = id,
    TOW_INPUT_LIST(TOW_X_ID) TOW_OUTPUT_LIST(TOW_X_ID)
#undef TOW_X_ID
};
enum {
#define TOW_X_OUT(name, ...) TOW_OUT_##name,
    TOW_OUTPUT_LIST(TOW_X_OUT)
#undef TOW_X_OUT
    TOW_OUT_FRAMES
};

/* Decoder results, one per reason a frame is not used. */
typedef enum {
    TOW_RX_OK = 0,        /* value handed to the advisor */
    TOW_RX_UNKNOWN_ID,    /* not an input id: ignored, counted */
    TOW_RX_BAD_DLC,       /* DLC != 8 */
    TOW_RX_BAD_TYPE,      /* data type != FLOAT */
    TOW_RX_BAD_SERVICE,   /* service code != 0: the sender says the value is not OK */
    TOW_RX_REPEAT,        /* message code equal to the last one: duplicate, dropped */
    TOW_RX_NOT_FINITE,    /* NaN or Inf */
    TOW_RX_RANGE,         /* the advisor refused the value (out of range) */
    TOW_RX_FOREIGN,       /* from a node other than the one the input is bound to: ignored */
    TOW_RX_CONFLICT,      /* unbound input, two nodes sending it within stale_ms: the input fails */
    TOW_RX_COUNT
} tow_rx_t;

/* Foreign (input, node) pairs remembered with their frame counts. */
#define TOW_RX_FOREIGN_MAX 8

/* One unbound input's source (docs/interface.md, Sources): the first node heard is
 * taken; another node within stale_ms of it is a conflict, which lasts
 * until one of them has been alone for stale_ms. */
typedef struct {
    uint16_t node;      /* the source's node-ID (0 .. 255) */
    bool seen;          /* a source has been taken */
    bool other_seen;    /* another node has been heard since */
    uint32_t t_ms;      /* the source's latest frame */
    uint32_t other_t_ms; /* the other node's latest frame */
} tow_rx_src_t;

/* Per-input sequence state, sources and counters. */
typedef struct {
    uint8_t last_code[TOW_IN_COUNT];
    bool seen[TOW_IN_COUNT];
    uint32_t count[TOW_RX_COUNT]; /* frames by result */
    uint32_t gaps;                /* message codes skipped (frames lost upstream) */
    tow_rx_src_t src[TOW_IN_COUNT];
    /* foreign frames by (input, node), in the order first heard (a daemon
     * logs each new one once: entries n_logged .. n_foreign - 1 are new) */
    struct {
        uint8_t which;  /* tow_input_t */
        uint16_t node;  /* 256: a frame too short to carry one */
        bool conflict;  /* heard as a second source (unbound), not against a binding */
        uint32_t count;
    } foreign[TOW_RX_FOREIGN_MAX];
    uint32_t n_foreign;
    uint32_t foreign_unlisted; /* frames of pairs beyond TOW_RX_FOREIGN_MAX */
} tow_rx_state_t;

void tow_rx_init(tow_rx_state_t *rx);

/* tow_frame_input: input id -> advisor input; returns false for other ids. */
bool tow_frame_input(uint32_t id, tow_input_t *which);

/* A frame as far as it can be judged alone (no sequence state, no advisor):
 * tow_rx_frame is tow_rx_decode then tow_rx_apply. The replay decodes on
 * its reader thread and applies on the advisor's; the daemon does both in
 * one call. */
typedef struct {
    tow_rx_t r;        /* TOW_RX_OK (which, code, value set), TOW_RX_UNKNOWN_ID,
                          TOW_RX_BAD_DLC, TOW_RX_BAD_TYPE or TOW_RX_BAD_SERVICE
                          (which set for the last three) */
    tow_input_t which; /* the input the id carries */
    uint16_t node;     /* the sender's node-ID, byte 0 (256: DLC 0, none) */
    uint8_t code;      /* message code, byte 3 */
    float value;       /* bytes 4..7; may be NaN or Inf (tow_rx_apply judges) */
} tow_rx_dec_t;

/* tow_rx_decode: f into *d. f == NULL gives TOW_RX_UNKNOWN_ID; d must not
 * be NULL (then nothing is written). Pure, O(1). Returns d->r. */
tow_rx_t tow_rx_decode(const tow_can_frame_t *f, tow_rx_dec_t *d);

/* tow_rx_apply
 * A decoded frame's result against the sources and the sequence state.
 * Sources first (docs/interface.md; a's configuration binds inputs to nodes): a frame
 * from a node other than the bound one is TOW_RX_FOREIGN, ignored, flag 19
 * (tow_adv_foreign); unbound, a second node within stale_ms of the taken
 * one is TOW_RX_CONFLICT, and so is the taken one's while the other has
 * been heard within stale_ms: the input fails (INVALID) with flag 19, until
 * one node has been alone for stale_ms (if that is the new one, it becomes
 * the source). Both are counted per (input, node) in rx->foreign. Then, for
 * the source's frames: a good input frame's
 * value goes to a at t_ms (TOW_RX_OK, or TOW_RX_NOT_FINITE / TOW_RX_RANGE
 * when the advisor refuses it); a repeated message code is TOW_RX_REPEAT; a
 * gap in the code (lost frames) is counted in rx->gaps and the frame is
 * used. d->r other than TOW_RX_OK is passed through. Every result is
 * counted in rx->count. NULL rx, a or d, or d->r / d->which not one of
 * their values: TOW_RX_UNKNOWN_ID, nothing changed (rx counts it if it is
 * not NULL). O(1). */
tow_rx_t tow_rx_apply(tow_rx_state_t *rx, tow_adv_t *a, const tow_rx_dec_t *d, uint32_t t_ms);

/* tow_rx_frame: tow_rx_decode then tow_rx_apply (f == NULL: TOW_RX_UNKNOWN_ID). */
tow_rx_t tow_rx_frame(tow_rx_state_t *rx, tow_adv_t *a, const tow_can_frame_t *f, uint32_t t_ms);

/* tow_encode_float / tow_encode_ulong: one frame of the layout above. */
void tow_encode_float(tow_can_frame_t *f, uint32_t id, uint8_t node, uint8_t code, float v);
void tow_encode_ulong(tow_can_frame_t *f, uint32_t id, uint8_t node, uint8_t code, uint32_t v);

/* tow_decode_value: the value bytes as float / uint32 (no checks). */
float tow_decode_float(const tow_can_frame_t *f);
uint32_t tow_decode_ulong(const tow_can_frame_t *f);

/* tow_encode_advisory: the output frames of one evaluation, all with
 * message code `code`, in TOW_OUTPUT_LIST's order (ids 200..206). NaN values (a limit that does
 * not exist) are sent as NaN. */
void tow_encode_advisory(const tow_advisory_t *adv, uint8_t node, uint8_t code,
                         tow_can_frame_t out[TOW_OUT_FRAMES]);

#endif
