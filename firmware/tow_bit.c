/* tow_bit.c - the built-in test's continuous pass (see tow_bit.h). */
#include "tow_bit.h"

#include "tow_table.h"

uint32_t tow_bit_config_crc(const tow_config_t *cfg)
{
    return tow_crc32(0u, cfg, sizeof *cfg);
}

void tow_bit_step(tow_adv_t *a, uint32_t max_bytes)
{
    if (a != NULL && max_bytes > 0u) {
        const uint32_t nt = (uint32_t)sizeof tow_wire_tbl, nc = (uint32_t)sizeof a->cfg;
        tow_bit_state_t *b = &a->bit;
        uint32_t left = max_bytes;
        /* the table's bytes, then the configuration's, then compare */
        if (b->pos < nt) {
            const uint32_t k = (nt - b->pos < left) ? nt - b->pos : left;
            b->crc = tow_crc32(b->crc, &((const uint8_t *)tow_wire_tbl)[b->pos], k);
            b->pos += k;
            left -= k;
            if (b->pos == nt) {
                if (b->crc != tow_wire_tbl_crc32) b->failed = true;
                b->crc = 0u;
            }
        }
        if (b->pos >= nt && left > 0u) {
            const uint32_t done = b->pos - nt, k = (nc - done < left) ? nc - done : left;
            b->crc = tow_crc32(b->crc, &((const uint8_t *)&a->cfg)[done], k);
            b->pos += k;
            if (b->pos == nt + nc) {
                if (b->crc != b->cfg_crc) b->failed = true;
                b->crc = 0u;
                b->pos = 0u;
                b->passes++;
            }
        }
    }
}
