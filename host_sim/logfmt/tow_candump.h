/* tow_candump.h - the candump log (`candump -l` writes it, canplayer
 * reads it): the frame grammar, written once here and shared by the
 * replay's reader, the writers (towsim, towreplay --candump-out) and the
 * tests.
 *
 * line  := "(" SECONDS "." USEC ")" SPACE+ IFACE SPACE+ FRAME SPACE*
 * FRAME := ID "#" DATA | ID "#R" [DLC] | ID "##" FLAGS FDDATA
 * ID: 3 hex digits (11-bit, at most 7FF) or 8 (29-bit); DATA: 0-8 hex
 * byte pairs, '.' separators allowed; USEC: 6 digits. "ID#R" (remote),
 * 29-bit ids and "ID##F..." (CAN FD) are valid lines but not frames of
 * ours (TOW_CD_OTHER).
 */
#ifndef TOW_CANDUMP_H
#define TOW_CANDUMP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "tow_frames.h"

typedef enum {
    TOW_CD_FRAME = 0, /* a classic 11-bit data frame in *f */
    TOW_CD_OTHER = 1, /* well-formed but not ours: 29-bit, RTR, FD, error frame */
    TOW_CD_BAD = -1   /* malformed: why[] says what */
} tow_cd_t;

/* tow_candump_parse: one line (with or without '\n'): the frame and its
 * time stamp in microseconds, or TOW_CD_BAD with why[] saying what is
 * wrong. */
tow_cd_t tow_candump_parse(const char *line, uint64_t *t_us, tow_can_frame_t *f, char *why,
                           size_t whylen);

/* tow_candump_write: one line "(SECONDS.USEC) IFACE ID#DATA" */
void tow_candump_write(FILE *out, uint64_t t_us, const char *iface, const tow_can_frame_t *f);

#endif
