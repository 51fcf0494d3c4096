/* tow_cubic.h - the interpolating cubics of the limit search
 * (tow_search.c, its only user): through four measures at stencil
 * positions 0..3, over the centre cell [1, 2]. Static functions in a
 * header included by one file, so that they are inlined into the search
 * as if they stood in its file (the block loop vectorises
 * cubic_lower_bounds).
 */
#ifndef TOW_CUBIC_H
#define TOW_CUBIC_H

#include "tow_port.h"
#include "tow_table.h"


/* Lower bounds of the cubics through v[k .. k + 3] over their centre cells,
 * k = 0..3: with t = x - 1 the cubic is (1 - t) v1 + t v2 - t (1 - t) / 6
 * [(2 - t) d0 + (1 + t) d1] (d0, d1 the second differences), and
 * t (1 - t) / 6 * 3 max|d| <= max|d| / 8. */
static inline void cubic_lower_bounds(const float *restrict v, float *restrict lb)
{
    int32_t k;
    for (k = 0; k < TOW_BLK; ++k) {
        const float d0 = fabsf(v[k] - 2.0f * v[k + 1] + v[k + 2]);
        const float d1 = fabsf(v[k + 1] - 2.0f * v[k + 2] + v[k + 3]);
        const float lo = (v[k + 1] < v[k + 2]) ? v[k + 1] : v[k + 2];
        lb[k] = lo - 0.125f * ((d0 > d1) ? d0 : d1);
    }
}

/* The cubic through v[0..3] (stencil positions 0..3) in powers of
 * t = x - 1 over the centre cell, the same cubic as above:
 * p = v1 + (D - a / 6) t - (b - a) / 6 t^2 + b / 6 t^3, D = v2 - v1,
 * a = 2 d0 + d1, b = d1 - d0. */
typedef struct {
    float p0, p1, p2, p3;
    float tc[2]; /* roots of p' inside (0, 1), ascending */
    int32_t nc;
} cubic_t;

static float cubic_at(const cubic_t *p, float t)
{
    return p->p0 + t * (p->p1 + t * (p->p2 + t * p->p3));
}

static void cubic_of(const float v[4], cubic_t *p)
{
    const float d0 = v[0] - 2.0f * v[1] + v[2], d1 = v[1] - 2.0f * v[2] + v[3];
    const float a = 2.0f * d0 + d1, b = d1 - d0;
    float r[2];
    int32_t n = 0, i;
    p->p0 = v[1];
    p->p1 = (v[2] - v[1]) - a * (1.0f / 6.0f);
    p->p2 = -(b - a) * (1.0f / 6.0f);
    p->p3 = b * (1.0f / 6.0f);
    /* p' = p1 + 2 p2 t + 3 p3 t^2 */
    if (fabsf(p->p3) > 1.0e-30f) {
        const float disc = p->p2 * p->p2 - 3.0f * p->p3 * p->p1;
        if (disc >= 0.0f) {
            const float sq = sqrtf(disc), d = 3.0f * p->p3;
            r[0] = (-p->p2 - sq) / d;
            r[1] = (-p->p2 + sq) / d;
            if (r[1] < r[0]) {
                const float tmp = r[0];
                r[0] = r[1];
                r[1] = tmp;
            }
            n = 2;
        }
    } else if (fabsf(p->p2) > 1.0e-30f) {
        r[0] = -p->p1 / (2.0f * p->p2);
        n = 1;
    } else {
        /* none of the above */
    }
    p->nc = 0;
    for (i = 0; i < n; ++i) {
        if (r[i] > 0.0f && r[i] < 1.0f) p->tc[p->nc++] = r[i];
    }
}

/* The least value over [t0, 1] of the cubic (ends and critical points);
 * returns its position t, *vmin the value. */
static float cubic_min(const cubic_t *p, float t0, float *vmin)
{
    float best = cubic_at(p, t0), tb = t0;
    int32_t i;
    const float v1 = cubic_at(p, 1.0f);
    if (v1 < best) {
        best = v1;
        tb = 1.0f;
    }
    for (i = 0; i < p->nc; ++i) {
        if (p->tc[i] > t0) {
            const float pv = cubic_at(p, p->tc[i]);
            if (pv < best) {
                best = pv;
                tb = p->tc[i];
            }
        }
    }
    *vmin = best;
    return tb;
}

/* Position in [1, 2] of the least value of the cubic through v[0..3]
 * over the centre cell; *vmin gets the value. */
TOW_NOINLINE static float cubic_argmin(const float v[4], float *vmin)
{
    cubic_t p;
    cubic_of(v, &p);
    return 1.0f + cubic_min(&p, 0.0f, vmin);
}

#define TOW_ROOT_STEPS 12    /* bound: a bisection each would leave 1 / 4096 of the piece */
#define TOW_ROOT_TOL 1.0e-4f /* of a cell; Newton leaves about its square */

/* The highest root in (0, 1) of the cubic when p(1) >= 0: the pieces
 * between critical points are monotone, so from the top the first piece
 * that starts below zero holds it. On that piece, Newton from the chord
 * point, kept inside the bracket (a step that leaves it bisects), until a
 * step is below TOW_ROOT_TOL of a cell: quadratic convergence, three or
 * four steps. Returns t, or -1 when the cubic does not fail in the cell.
 * *dip_above: the least value at a critical point above the root
 * (INFINITY when there is none), to see a dip the cubic hides. */
static float cubic_top_root(const cubic_t *p, float *dip_above)
{
    float b[4], r = -1.0f;
    int32_t n = 0, i, k;
    b[n++] = 0.0f;
    for (i = 0; i < p->nc; ++i) b[n++] = p->tc[i];
    b[n++] = 1.0f;
    *dip_above = INFINITY;
    for (i = n - 1; i >= 1 && r < 0.0f; --i) {
        const float pl = cubic_at(p, b[i - 1]);
        if (pl < 0.0f) {
            const float ph = cubic_at(p, b[i]);
            float lo = b[i - 1], hi = b[i], x = lo + (hi - lo) * (pl / (pl - ph)), step = 1.0f;
            for (k = 0; k < TOW_ROOT_STEPS && fabsf(step) > TOW_ROOT_TOL; ++k) {
                const float f = cubic_at(p, x);
                const float d = p->p1 + x * (2.0f * p->p2 + x * (3.0f * p->p3));
                float xn;
                if (f < 0.0f) {
                    lo = x;
                } else {
                    hi = x;
                }
                xn = x - f / d;
                if (!(xn > lo && xn < hi)) xn = 0.5f * (lo + hi); /* also d = 0, NaN */
                step = xn - x;
                x = xn;
            }
            r = x;
        } else if (i > 1) {
            if (pl < *dip_above) *dip_above = pl; /* a critical point above the root */
        } else {
            /* none of the above */
        }
    }
    return r;
}

#endif
