/* tow_search.h - the lower limits in sigma at one phi: the table's sigma
 * columns scanned four at a time for the last crossing of each
 * longitudinal criterion (tow_criteria.h) into stability.
 *
 * A limit in sigma is NaN when the criterion holds over the whole envelope
 * (no limit inside the table) and +INFINITY when it fails at the
 * envelope's top (no stable length in the table).
 */
#ifndef TOW_SEARCH_H
#define TOW_SEARCH_H

#include "tow_criteria.h"

/* Refinement inside the crossing cell, bounded step counts (at most
 * TOW_SECT_EXACT + 1 and TOW_SECT_51 + 1). A cell is DU wide in ln(sigma).
 * The first step samples four points of the cell (around the cubic's
 * least point when the measures dip), which leaves a bracket; each further
 * step samples four points at once (one packed evaluation on the host)
 * and keeps a fifth: one step fewer when the first bracket is at most a
 * quarter cell, two fewer at most a twentieth, one more when wider.
 * (51): then the chord's root in the last bracket (within DU / 100: the
 * margin is linear there to float precision; tests check 1e-3 against
 * the exact path). Exact: the bracket's stable end, within DU / 500 =
 * 3.8e-4 relative in sigma, then the guard. */
#define TOW_SECT_51 2
#define TOW_SECT_EXACT 3
/* A band of instability can lie wholly between two columns (narrower
 * than their spacing: docs/measurements.md, "Why the search's constants").
 * The scan interpolates continuous measures through four columns and tests
 * a cell's inside when their cubic dips below this value: the (51) margin
 * fraction, and the normalised Hurwitz determinants D3, D5 of the sextic,
 * whose cubic interpolation errors lie well below it (the same page). */
#define TOW_DIP 1.0e-3f
/* The scan first certifies what it can from the envelope's top (300)
 * down: sigma from column 25 (30) up at once, then columns 21-25 and
 * 18-21 (TOW_CERT_COLS in tow_search.c), each range by Kharitonov's theorem
 * on the box of the sextic's coefficients and a bound for (51), until one
 * fails; it then scans only the cells below the lowest certified column.
 * Why these columns: docs/measurements.md ("The certificate chain"). */
/* The exact lower limit is the stable end of its bracket times (1 + guard):
 * the guard covers the table's interpolation error (well under 1e-4 in the
 * coefficients, tow_table.h: 1e-5 relative) so the limit never falls below
 * the true one. */
#define TOW_EXACT_GUARD 1.0e-3f

/* Longitudinal lower limits at one phi (sigma; see the NaN / INF rule). */
typedef struct {
    float sigma51;    /* least sigma above which (51) with margin holds */
    float sigma_exact; /* last crossing into stability of the sextic (39), guarded */
} tow_long_limits_t;

/* tow_long_limits
 * Scans the table's sigma columns from the top down (the last crossing, so
 * the short-wire island of the sextic is never taken for a payout), after
 * certifying the top of the table where it can (the chain of ranges above),
 * looking also inside each cell for a band narrower than the column
 * spacing (see TOW_DIP), then refines inside the crossing cell. margin >= 0
 * applies to (51) only. A band narrower than the dip test resolves (well under 1 %
 * of sigma, where the measures barely cross zero) can still be missed: the
 * advisor therefore also requires the present length itself to pass the
 * exact test before it says HOLD.
 * Returns TOW_OK; TOW_ERR_ARG (NULL / non-finite; mu m_w <= 0 or k_D <= 0,
 * which no valid configuration gives); TOW_ERR_PHI outside the envelope
 * (out all NaN). Bounded: at most three certificates (four columns, one
 * four-lane Routh test each), at most TOW_TBL_NU / TOW_BLK block evaluations of four
 * columns, and per criterion one crossing: a four-point sample and at most
 * TOW_SECT_EXACT + 1 (TOW_SECT_51 + 1) four-point steps; every loop has a
 * fixed bound. */
TOW_CHECKRETURN tow_status_t tow_long_limits(float phi_rad, const tow_body_nd_t *b, float margin,
                             tow_long_limits_t *out);

#endif
