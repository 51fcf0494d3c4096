/* tow_bit.h - the built-in test (flag 20, docs/interface.md): the wire table against
 * the CRC-32 towgen recorded with it, and the advisor's copy of the
 * configuration against the CRC taken when it was validated.
 *
 * At start the table is checked whole (tow_app_init) and the configuration's
 * CRC taken (tow_adv_init); afterwards tow_bit_step
 * checks them again a slice at a time (tow_app_tick: one slice per
 * scheduled set), so flash or RAM corruption is found within one pass:
 * 26,400 table bytes and the configuration in TOW_BIT_SLICE_BYTES slices,
 * 52 sets, 5.2 s at 10 Hz. A mismatch latches: flag 20 on every advisory
 * and the command INVALID until the next tow_adv_init.
 * Memory: the state lives in tow_adv_t; no heap.
 */
#ifndef TOW_BIT_H
#define TOW_BIT_H

#include "tow_advisor.h"

#define TOW_BIT_SLICE_BYTES 512u

/* the configuration's CRC-32 (tow_crc32 of the struct's bytes) */
uint32_t tow_bit_config_crc(const tow_config_t *cfg);

/* tow_bit_step: the next max_bytes of the continuous check (0: none); at
 * the end of a pass the two CRCs are compared, a->bit.failed latched on a
 * mismatch, a->bit.passes counted. Cost: about 12 instructions a byte
 * (6,000 for a 512-byte slice). NULL a: nothing. */
void tow_bit_step(tow_adv_t *a, uint32_t max_bytes);

#endif
