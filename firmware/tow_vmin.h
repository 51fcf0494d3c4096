/* tow_vmin.h - V_min: the lowest airspeed at which the present length is
 * stable, density held, for the nominal body or one shape of the
 * tolerance box.
 */
#ifndef TOW_VMIN_H
#define TOW_VMIN_H

#include "tow_box.h"
#include "tow_chain.h"
#include "tow_config.h"

/* What V_min is found for. The shape's configuration (its C_D) and chain;
 * (51) judged with mu51 for each of n51 bodies (1: the nominal body, mu51
 * its mu m_w; 2: the box's w_lo and w_hi bodies with its smallest mu m_w),
 * the worse of them; the sextic for body51[0], or, box not NULL, for the
 * box's two z_w ends at shape k over mu m_w's interval (tow_box_long_stable). */
typedef struct {
    const tow_config_t *cfg;
    const tow_chain_t *ch;
    const tow_body_nd_t *body51[2];
    int32_t n51;
    float mu51;
    const tow_box_t *box;
    int32_t k;
    float lat_lo, lat_hi; /* the lateral band in beta (tow_lateral_band; the box's hull at
                             shape k): unstable inside; NaN, NaN: no band */
} tow_vmin_member_t;

/* V_min, the lowest airspeed at which the present length is stable ((51)
 * with margin, the exact sextic and the lateral band), density held.
 * sigma_req: the present phi's requirement in sigma, the largest of the
 * (51), exact and lateral lower limits (or the table's floor).
 * 1. v0: the airspeed at which s/c reaches the present phi's longitudinal
 *    requirement (closed form). The true answer differs only because the
 *    requirement in sigma moves with phi (about 1 % from 5 to 11 deg).
 * 2. The (51) margin g is smooth in V and its slope comes with the lookup:
 *    a Newton step from v0, and the answer is claimed at x = the step's
 *    root (1 + VMIN_GUARD).
 * 3. The full check at x (all three) also gives g(x): the claim stands
 *    if all hold and x lies within VMIN_ABOVE of g's root by the slope
 *    (the slope from the last Newton point is good to a few per cent over
 *    the step, ample for a distance of 0.1 %). Otherwise one more Newton
 *    step from x, up to VMIN_NEWTON in all.
 * 4. Failing that (the exact or the lateral limit binds: (51) holds at x
 *    and another test not; no convergence; the estimate left the table),
 *    bisect all three on [v0 / span, v0 span].
 * NaN when no airspeed in that bracket makes the length stable. */
float tow_vmin(const tow_vmin_member_t *m, float sigma_req);

#endif
