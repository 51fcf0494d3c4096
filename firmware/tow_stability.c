/* tow_stability.c - (51), (52), Routh-Hurwitz, limits, periods. */
#include "tow_stability.h"

#include "tow_math.h"

float tow_rhs51_bt(float B, float t, const tow_body_nd_t *b)
{
    float r = NAN;
    if (b != NULL && b->k_d > 0.0f && t < 2.0f) {
        r = B * (1.0f + tow_w51(b) * t / (2.0f - t));
    }
    return r;
}

float tow_rhs51(const tow_wire_t *w, const tow_body_nd_t *b)
{
    float r = NAN;
    if (w != NULL && b != NULL && b->k_d > 0.0f) {
        r = w->B * (1.0f + w->p * (b->z_w - b->k_d) / ((w->p + 2.0f * w->q) * b->k_d));
    }
    return r;
}

float tow_rhs52(const tow_wire_t *w, const tow_body_nd_t *b)
{
    float r = NAN;
    if (w != NULL && b != NULL && b->k_d > 0.0f) r = w->b2 * b->z_w / b->k_d;
    return r;
}

/* det (39) = X Y Z - k lambda X - a2 b1 Z with X = l^2 + x_u l + a1,
 * Y = l^2 + z_w l + b2, Z = l^2 + m_q l + mu, k = mu (z_w - k_D), and
 * a1 b2 - a2 b1 = P. Collected by wire coefficient, the coefficients are
 *   c5 = x_u + z_w + m_q
 *   c4 = a1 + b2 + K4,                    K4 = x_u z_w + (x_u + z_w) m_q + mu
 *   c3 = a1 (z_w + m_q) + b2 (x_u + m_q) + K3,  K3 = x_u z_w m_q + (x_u + z_w) mu - k
 *   c2 = P + a1 (z_w m_q + mu) + b2 (x_u m_q + mu) + K2,  K2 = x_u z_w mu - k x_u
 *   c1 = P m_q + a1 (z_w mu - k) + b2 x_u mu
 *   c0 = P mu
 * so the body part is computed once per scan (sextic_pre) and each column
 * costs 17 flops. */
typedef struct {
    float c5, k4, a3, b3, k3, a2, b2, k2, mq, a1c, b1c, mu;
} sextic_pre_t;

static void sextic_pre(const tow_body_nd_t *b, sextic_pre_t *s)
{
    const float xu = 2.0f * b->k_d, zw = b->z_w, mq = b->m_q, mu = b->mu_mw;
    const float k = mu * (zw - b->k_d);
    s->c5 = xu + zw + mq;
    s->k4 = xu * zw + (xu + zw) * mq + mu;
    s->a3 = zw + mq;
    s->b3 = xu + mq;
    s->k3 = xu * zw * mq + (xu + zw) * mu - k;
    s->a2 = zw * mq + mu;
    s->b2 = xu * mq + mu;
    s->k2 = xu * zw * mu - k * xu;
    s->mq = mq;
    s->a1c = zw * mu - k;
    s->b1c = xu * mu;
    s->mu = mu;
}

/* c0 .. c4 at one wire, into every stride-th float of c: strided so that
 * the scan's lanes (stride TOW_BLK) and one polynomial (stride 1) share
 * the formulas */
static inline void sextic_c04(const sextic_pre_t *s, float a1, float b2, float P, float *c,
                              ptrdiff_t stride)
{
    c[4 * stride] = a1 + b2 + s->k4;
    c[3 * stride] = a1 * s->a3 + b2 * s->b3 + s->k3;
    c[2 * stride] = P + a1 * s->a2 + b2 * s->b2 + s->k2;
    c[stride] = P * s->mq + a1 * s->a1c + b2 * s->b1c;
    c[0] = P * s->mu;
}

static void sextic_coeffs(const sextic_pre_t *s, float a1, float b2, float P, float c[7])
{
    c[6] = 1.0f;
    c[5] = s->c5;
    sextic_c04(s, a1, b2, P, c, 1);
}

void tow_sextic39(float a1, float b2, float P, const tow_body_nd_t *b, float c[7])
{
    sextic_pre_t s;
    sextic_pre(b, &s);
    sextic_coeffs(&s, a1, b2, P, c);
}

void tow_quartic61(float gamma, const tow_body_nd_t *b, float c[5])
{
    c[4] = 1.0f;
    c[3] = b->z_w + b->m_q;
    c[2] = gamma + b->mu_mw + b->z_w * b->m_q;
    c[1] = gamma * b->m_q + b->mu_mw * b->k_d;
    c[0] = gamma * b->mu_mw;
}

/* Stability of a sextic (c6 = 1 > 0) with two continuous measures.
 * Routh rows, unrolled:
 *   r20 = c4 - c3 / c5        r21 = c2 - c1 / c5
 *   r30 = c3 - c5 r21 / r20   r31 = c1 - c5 c0 / r20
 *   r40 = r21 - r20 r31 / r30
 * Hurwitz determinants in forms without a division by a vanishing entry:
 *   D3 = c3 D2 - c5 (c5 c2 - c1),  D2 = c5 c4 - c3      (= c5 r20 r30)
 *   D5 = D3 (r40 r31 - r30 c0)                           (= D3 r40 r50)
 * Lienard-Chipart: with every c > 0, stable iff D3 > 0 and D5 > 0, the
 * same verdict as the Routh array's first column. d3n = D3 / (c5 c4 c3)
 * and d5n = D5 / (c5 c4 c3 c2 c1) are smooth in sigma (polynomials of the
 * coefficients over positive scales), unlike r50 alone, which has a pole
 * where r40 vanishes: the scan interpolates them to see a band of
 * instability that lies wholly between two table columns. d3n is -1 when
 * some coefficient is not positive; d5n is -1 also when D2 or D3 is not
 * positive or D5 is not finite, so stable iff d5n > 0.
 * Without branches (every division is done, a bad one only feeds a lane that
 * the masks then discard), so the lane loop vectorises; one sextic runs
 * the same code once. */
static inline void routh6_core(float c0, float c1, float c2, float c3, float c4, float c5,
                               float *d3n_out, float *d5n_out)
{
    const bool cpos =
        (c0 > 0.0f) & (c1 > 0.0f) & (c2 > 0.0f) & (c3 > 0.0f) & (c4 > 0.0f) & (c5 > 0.0f);
    const float d2 = c5 * c4 - c3;
    const float d3 = c3 * d2 - c5 * (c5 * c2 - c1);
    const float r20 = d2 / c5;
    const float r21 = c2 - c1 / c5;
    const float r30 = d3 / d2;
    const float r31 = c1 - c5 * c0 / r20;
    const float r40 = r21 - r20 * r31 / r30;
    const float d5 = d3 * (r40 * r31 - r30 * c0);
    const float s3 = c5 * c4 * c3;
    const float d5n = d5 / (s3 * c2 * c1);
    const bool ok5 = cpos & (d2 > 0.0f) & (d3 > 0.0f) & tow_finite(d5n);
    *d3n_out = cpos ? d3 / s3 : -1.0f;
    *d5n_out = ok5 ? d5n : -1.0f;
}

static inline void routh6_lanes(float (*restrict c)[TOW_BLK], float c5, float *restrict d3n_out,
                         float *restrict d5n_out)
{
    int32_t k;
    for (k = 0; k < TOW_BLK; ++k) {
        routh6_core(c[0][k], c[1][k], c[2][k], c[3][k], c[4][k], c5, &d3n_out[k], &d5n_out[k]);
    }
}

/* one sextic with c6 > 0 */
static bool routh6(const float *c)
{
    float d3n, d5n;
    const float k = 1.0f / c[6];
    routh6_core(c[0] * k, c[1] * k, c[2] * k, c[3] * k, c[4] * k, c[5] * k, &d3n, &d5n);
    return (c[6] > 0.0f) && (d5n > 0.0f);
}

/* quartic: r20 = c2 - c4 c1 / c3, r30 = c1 - c3 c0 / r20 */
static bool routh4(const float *c)
{
    bool ok = false;
    if (c[0] > 0.0f && c[1] > 0.0f && c[2] > 0.0f && c[3] > 0.0f && c[4] > 0.0f) {
        const float r20 = c[2] - c[4] * c[1] / c[3];
        if (r20 > 0.0f) {
            const float r30 = c[1] - c[3] * c[0] / r20;
            ok = (r30 > 0.0f) && tow_finite(r30);
        }
    }
    return ok;
}

bool tow_routh_stable(const float *c, int32_t n)
{
    bool ok = false;
    if (c != NULL && n == 6) {
        ok = routh6(c);
    } else if (c != NULL && n == 4) {
        ok = routh4(c);
    }
    return ok;
}

bool tow_long_stable(const tow_wire_t *w, const tow_body_nd_t *b)
{
    bool st = false;
    if (w != NULL && b != NULL) {
        float c[7];
        tow_sextic39(w->a1, w->b2, w->P, b, c);
        st = tow_routh_stable(c, 6);
    }
    return st;
}

bool tow_lat_stable(float beta, const tow_body_nd_t *b)
{
    bool st = false;
    if (b != NULL && beta > 0.0f && tow_finite(beta)) {
        float c[5];
        tow_quartic61(1.0f / beta, b, c);
        st = tow_routh_stable(c, 4);
    }
    return st;
}

/* ---- the scan: four sigma positions (lanes) at a time ---- */

/* what the scan keeps of four columns or interpolated points */
typedef struct {
    float f51[TOW_BLK]; /* (51) margin fraction 1 - need RHS(51) / mu m_w, >= 0 holds */
    float d3n[TOW_BLK]; /* sextic measures (routh6_lanes), stable iff d5n > 0 */
    float d5n[TOW_BLK];
} meas4_t;

/* The scan's state and its one workspace. Every buffer of every
 * evaluation lives here, in tow_long_limits' frame, so the helpers below
 * have small frames (the stack budget is 1 KiB). */
typedef struct {
    sextic_pre_t sp;
    float k51; /* (1 + margin) / mu m_w */
    float w51; /* (z_w - k_D) / k_D, RHS(51) = B (1 + w51 t / (2 - t)) */
    const tow_phi_w_t *pw;
    bool done51, doneex; /* criteria whose crossing is found */
    /* measures of the columns 4 blk .. 4 blk + 7: the block being decided
     * and the one above it */
    float wf51[2 * TOW_BLK], wd3n[2 * TOW_BLK], wd5n[2 * TOW_BLK];
    float g4[TOW_TBL_NQ][TOW_BLK]; /* stencil (four columns) of the cell being refined */
    float g[TOW_TBL_NQ][TOW_BLK];  /* the five tabulated functions at four points (eval4
                                      turns A1, B2, P, B into their exponentials) */
    float c[5][TOW_BLK];           /* sextic coefficients c0 .. c4 (c5 is the body's) */
    meas4_t m;                     /* the measures there */
} scan_t;

static bool fails(float v, bool ex)
{
    /* (51) holds for a margin fraction >= 0, the sextic for d5n > 0; NaN fails */
    return ex ? !(v > 0.0f) : !(v >= 0.0f);
}

/* sc->m from sc->g for the criteria asked for (a measure not asked for is
 * set to 1). (51) is measured as the margin fraction 1 - need B F / mu m_w,
 * F = 1 + w51 t / (2 - t); crossing_direct turns it into the log margin
 * where it needs a root. */
static void eval4(scan_t *restrict sc, bool want51, bool wantex)
{
    const sextic_pre_t *s = &sc->sp;
    /* A1, B2, P for the sextic, B for (51): one run of exponentials */
    const int32_t q0 = wantex ? TOW_Q_A1 : TOW_Q_B, q1 = want51 ? TOW_Q_B : TOW_Q_P;
    int32_t k;
    tow_exp_lanes(&sc->g[q0][0], q1 - q0 + 1);
    for (k = 0; k < TOW_BLK; ++k) sc->m.f51[k] = sc->m.d3n[k] = sc->m.d5n[k] = 1.0f;
    if (want51) {
        for (k = 0; k < TOW_BLK; ++k) {
            const float t = sc->g[TOW_Q_T][k];
            sc->m.f51[k] = 1.0f - sc->k51 * (sc->g[TOW_Q_B][k] * (1.0f + sc->w51 * t / (2.0f - t)));
        }
    }
    if (wantex) {
        for (k = 0; k < TOW_BLK; ++k) {
            sextic_c04(s, sc->g[TOW_Q_A1][k], sc->g[TOW_Q_B2][k], sc->g[TOW_Q_P][k], &sc->c[0][k],
                       TOW_BLK);
        }
        routh6_lanes(sc->c, s->c5, sc->m.d3n, sc->m.d5n);
    }
}

/* one criterion's measures at four positions x (0..3) of the stencil
 * sc->g4: the weights of all four first, then each quantity the
 * criterion needs (the sextic A1 .. P, (51) B and T) packed across them */
static void eval_at(scan_t *restrict sc, const float *restrict x, bool ex)
{
    float w[4][TOW_BLK];
    const int32_t q0 = ex ? TOW_Q_A1 : TOW_Q_B, q1 = ex ? TOW_Q_P : TOW_Q_T;
    int32_t q, k;
    for (k = 0; k < TOW_BLK; ++k) tow_lagrange4_inline(x[k], &w[0][k], TOW_BLK);
    for (q = q0; q <= q1; ++q) {
        const float g0 = sc->g4[q][0], g1 = sc->g4[q][1], g2 = sc->g4[q][2], g3 = sc->g4[q][3];
        for (k = 0; k < TOW_BLK; ++k) {
            sc->g[q][k] = w[0][k] * g0 + w[1][k] * g1 + w[2][k] * g2 + w[3][k] * g3;
        }
    }
    eval4(sc, !ex, ex);
}

static const float *meas_of(const meas4_t *m, bool ex)
{
    return ex ? m->d5n : m->f51;
}

/* index of the highest of four ascending samples that fails, -1 if none */
static int32_t top_failing(const float *v, bool ex)
{
    int32_t k, top = -1;
    for (k = 0; k < TOW_BLK; ++k) {
        if (fails(v[k], ex)) top = k;
    }
    return top;
}

/* One criterion crosses in [*lo, *hi] of the stencil: it fails at *lo
 * (value *flo) and holds at *hi (*fhi). Each step samples four interior
 * points at once and keeps the interval from the highest failing sample
 * to the next point above it: a fifth of the interval, and always the
 * highest crossing the samples show. */
static void refine(scan_t *sc, bool ex, int32_t steps, float *lo, float *hi, float *flo,
                   float *fhi)
{
    int32_t n, k;
    for (n = 0; n < steps; ++n) {
        const float h = (*hi - *lo) * 0.2f, l = *lo, u = *hi, fu = *fhi;
        float x[TOW_BLK];
        const float *v;
        for (k = 0; k < TOW_BLK; ++k) x[k] = l + h * (float)(k + 1);
        eval_at(sc, x, ex);
        v = meas_of(&sc->m, ex);
        *hi = x[0];
        *fhi = v[0];
        for (k = 0; k < TOW_BLK; ++k) {
            if (fails(v[k], ex)) { /* ascending: the highest failing sample wins */
                *lo = x[k];
                *flo = v[k];
                *hi = (k + 1 < TOW_BLK) ? x[k + 1] : u;
                *fhi = (k + 1 < TOW_BLK) ? v[k + 1] : fu;
            }
        }
    }
}

/* sigma at stencil position x of the cell whose lower column is col */
static float sigma_at(int32_t col, float x)
{
    return tow_exp(TOW_TBL_U0 + ((float)(col - 1) + x) * TOW_TBL_DU);
}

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
        }
    }
    return r;
}

/* One criterion in the cell [j, j + 1]: column j + 1 holds (value v_hi);
 * column j fails (col_fails, value v_lo) or the cubic through the
 * stencil's measures dips below the threshold at xmin (else xmin < 0).
 * The first step samples four points (around xmin, or evenly when there
 * is no dip); the highest failing one and the point above bracket the
 * crossing, or [1, first sample] if only column j fails; then refine. Returns sigma of the
 * crossing (the sextic's guarded stable end, (51)'s chord root), or NaN
 * when nothing fails (a dip that is not a crossing). */
TOW_NOINLINE static float crossing(scan_t *sc, int32_t j, bool ex, float xmin, bool col_fails,
                                   float v_lo, float v_hi)
{
    static const float even[TOW_BLK] = {1.2f, 1.4f, 1.6f, 1.8f};
    static const float near[TOW_BLK] = {-0.05f, -0.02f, 0.0f, 0.03f};
    float x[TOW_BLK], lo = 1.0f, hi = 2.0f, flo = v_lo, fhi = v_hi, r = NAN;
    const float *v;
    int32_t k, top;
    if (xmin >= 1.0f && xmin <= 2.0f) {
        /* at and around the cubic's least point, inside the cell: a band
         * can be thinner than a tenth of a cell, touch zero at the least
         * point only, or sit at a column, where the cubic puts its least
         * value on the cell's end */
        for (k = 0; k < TOW_BLK; ++k) {
            const float xk = xmin + near[k];
            x[k] = (xk > 1.01f) ? ((xk < 1.99f) ? xk : 1.99f) : 1.01f;
            if (k > 0 && !(x[k] > x[k - 1])) x[k] = x[k - 1] + 0.003f; /* stays below 2 */
        }
    } else {
        for (k = 0; k < TOW_BLK; ++k) x[k] = even[k];
    }
    (void)tow_table_block(sc->pw, j - 1, sc->g4);
    eval_at(sc, x, ex);
    v = meas_of(&sc->m, ex);
    top = top_failing(v, ex);
    if (top >= 0) {
        lo = x[top];
        flo = v[top];
        if (top + 1 < TOW_BLK) {
            hi = x[top + 1];
            fhi = v[top + 1];
        }
    } else if (col_fails) {
        hi = x[0];
        fhi = v[0];
    }
    if (top >= 0 || col_fails) {
        /* steps for the bracket's width: each takes a fifth; the sextic's
         * answer ends within DU / 500 of the crossing, (51)'s bracket within
         * DU / 100 before its chord */
        const float w = hi - lo;
        const int32_t n = (w > 0.25f) ? 1 : ((w > 0.05f) ? 0 : -1);
        refine(sc, ex, (ex ? TOW_SECT_EXACT : TOW_SECT_51) + n, &lo, &hi, &flo, &fhi);
        if (ex) {
            r = sigma_at(j, hi) * (1.0f + TOW_EXACT_GUARD);
        } else {
            float xr = hi;
            if (flo < 0.0f && fhi >= 0.0f && tow_finite(flo) && tow_finite(fhi)) {
                xr = lo + (hi - lo) * (flo / (flo - fhi));
            }
            r = sigma_at(j, xr);
        }
    }
    return r;
}

/* crossing_direct's log margin: RHS over the stencil within this factor.
 * Measured on 6,000 random bodies against the exact path: with 4, the (51)
 * limit within 3.5e-4 for all of them; with 8, 22 off by up to 0.18 %;
 * with 16, 96 off by up to 0.5 %; without the test, 11 %. The sortie
 * mix's stencils stay within it (9,720 instructions either way). */
#define TOW_LOG_SPAN 4.0f

/* The crossing in cell [j, j + 1] where column j fails, j + 1 holds and
 * the measures do not dip (i: column j's index in the window), straight
 * from the cubic through the four columns' measures. (51): its log margin
 * ln(mu m_w / (need RHS)) interpolates as well as the table where RHS
 * spans at most TOW_LOG_SPAN over the four columns, and that cubic's
 * highest root is the answer. The sextic: the root of d5n's cubic
 * is only an estimate (measured error 1.2e-4 over a slope near 0.03 per
 * cell: 0.004 cell), so four accurate samples around it must bracket the
 * crossing, and the answer is the bracket's stable end with the guard. NaN when the cubic
 * shows a dip above its root or the samples miss: crossing() then works
 * the cell out from scratch. */
TOW_NOINLINE static float crossing_direct(scan_t *sc, int32_t j, bool ex, int32_t i)
{
    static const float off[TOW_BLK] = {-0.006f, -0.002f, 0.002f, 0.006f};
    cubic_t p;
    float dip = INFINITY, r = NAN, t;
    bool span_ok = true;
    if (ex) {
        cubic_of(&sc->wd5n[i - 1], &p);
    } else {
        /* the log margin -ln(1 - f) = ln(mu m_w / (need RHS)) interpolates as
         * well as the table (ln B is tabulated), but only while RHS stays
         * well away from zero over the stencil: RHS = B (1 + w t / (2 - t))
         * passes zero for low-drag bodies (large w, t < 0), and within a cell
         * of that the logarithm is steep and the cubic through it lands far
         * from the crossing (measured: 11 % off). There, and for RHS <= 0
         * or NaN (the span test fails), crossing() samples the margin
         * itself (t = -1: no root taken here). */
        float m[TOW_BLK], lo = INFINITY, hi = 0.0f;
        int32_t k;
        for (k = 0; k < TOW_BLK; ++k) {
            m[k] = 1.0f - sc->wf51[i - 1 + k]; /* need RHS / mu m_w */
            lo = (m[k] < lo) ? m[k] : lo;
            hi = (m[k] > hi) ? m[k] : hi;
        }
        span_ok = (lo > 0.0f) && (hi <= TOW_LOG_SPAN * lo);
        if (span_ok) {
            tow_ln_lanes(m, 1);
            for (k = 0; k < TOW_BLK; ++k) m[k] = -m[k];
            cubic_of(m, &p);
        }
    }
    t = span_ok ? cubic_top_root(&p, &dip) : -1.0f;
    if (ex && t > 0.0f) {
        cubic_t p3;
        float v3;
        cubic_of(&sc->wd3n[i - 1], &p3);
        (void)cubic_min(&p3, t, &v3); /* D3 must not come near zero above it either */
        if (v3 < dip) dip = v3;
    }
    if (t > 0.0f && !(dip < TOW_DIP)) {
        if (!ex) {
            r = sigma_at(j, 1.0f + t);
        } else {
            float x[TOW_BLK];
            int32_t k, top;
            for (k = 0; k < TOW_BLK; ++k) {
                const float xk = 1.0f + t + off[k];
                x[k] = (xk > 1.0f) ? ((xk < 2.0f) ? xk : 2.0f) : 1.0f;
            }
            (void)tow_table_block(sc->pw, j - 1, sc->g4);
            eval_at(sc, x, true);
            top = top_failing(sc->m.d5n, true);
            if (top >= 0 && top + 1 < TOW_BLK) {
                r = sigma_at(j, x[top + 1]) * (1.0f + TOW_EXACT_GUARD);
            }
        }
    }
    return r;
}

/* Certificates for a range of sigma between two columns: no crossing and
 * no band at all there, without evaluating the columns between. elo,
 * ehi: a1, b2, P, B (TOW_Q_A1 .. TOW_Q_B, not their logarithms) at the
 * range's lower and upper column; tlo, thi: t there. a1, b2, P and B fall
 * strictly with sigma at every phi (tests/test_table.c checks the
 * interpolated table on a dense grid).
 * (51), certify51: RHS = B F(t) with B at most its value at the lower
 * column and F bounded over the range as below.
 * The sextic, certify_ex: every coefficient is a constant plus positive
 * multiples of a1, b2, P (for a body with positive k_D, z_w, m_q, mu m_w;
 * certify_chain checks that), so over the range each c_i lies between its
 * values at the two ends (widened by 2e-4 for rounding and the
 * interpolation's 3e-5). By Kharitonov's theorem every sextic in that box
 * is Hurwitz stable iff four vertex sextics are: one four-lane Routh
 * test. Each returns whether its criterion holds over the range. */
static bool certify51(const scan_t *sc, const float *elo, float tlo, float thi)
{
    /* F = 1 + w t / (2 - t) rises with t for w >= 0, and t along sigma
     * falls or falls and then rises (no inner maximum: tests/test_table.c),
     * so its largest value is at an end (plus 1e-3 for the interpolation
     * between the test's points); for w < 0 the bound at t = -1 */
    const float w = sc->w51;
    const float tm = ((tlo > thi) ? tlo : thi) + 1.0e-3f;
    const float fmax =
        (w >= 0.0f) ? 1.0f + w * ((tm < 1.0f) ? tm / (2.0f - tm) : 1.0f) : 1.0f - w / 3.0f;
    return 1.0f - sc->k51 * (elo[TOW_Q_B] * (1.0f + 1.0e-4f)) * fmax >= 0.0f;
}

TOW_NOINLINE static bool certify_ex(scan_t *sc, const float *elo, const float *ehi)
{
    const sextic_pre_t *s = &sc->sp;
    /* the box's ends c0 .. c4 in sc->g, hi in column 0 and lo in column 1,
     * the Routh measures in sc->m (the stack is tight; both are free here) */
    float (*b)[TOW_BLK] = sc->g;
    const float *d5n = sc->m.d5n;
    int32_t i;
    bool pos = true;
    sextic_c04(s, elo[TOW_Q_A1], elo[TOW_Q_B2], elo[TOW_Q_P], &b[0][0], TOW_BLK); /* the largest */
    sextic_c04(s, ehi[TOW_Q_A1], ehi[TOW_Q_B2], ehi[TOW_Q_P], &b[0][1], TOW_BLK);
    for (i = 0; i < 5; ++i) {
        b[i][0] *= 1.0f + 2.0e-4f;
        b[i][1] *= 1.0f - 2.0e-4f;
        pos = pos & (b[i][1] > 0.0f) & (b[i][0] >= b[i][1]);
    }
    /* the four Kharitonov vertices as lanes: c0 .. c4 at the ends
     * lo lo hi hi lo, hi hi lo lo hi, hi lo lo hi hi, lo hi hi lo lo */
    sc->c[0][0] = sc->c[0][3] = b[0][1];
    sc->c[0][1] = sc->c[0][2] = b[0][0];
    sc->c[1][0] = sc->c[1][2] = b[1][1];
    sc->c[1][1] = sc->c[1][3] = b[1][0];
    sc->c[2][0] = sc->c[2][3] = b[2][0];
    sc->c[2][1] = sc->c[2][2] = b[2][1];
    sc->c[3][0] = sc->c[3][2] = b[3][0];
    sc->c[3][1] = sc->c[3][3] = b[3][1];
    sc->c[4][0] = sc->c[4][3] = b[4][1];
    sc->c[4][1] = sc->c[4][2] = b[4][0];
    routh6_lanes(sc->c, s->c5, sc->m.d3n, sc->m.d5n);
    return pos & (d5n[0] > 0.0f) & (d5n[1] > 0.0f) & (d5n[2] > 0.0f) & (d5n[3] > 0.0f);
}

/* The chain of certified ranges, from the top of the table down: each
 * range runs from one column of the list to the one before it. Long
 * ranges fail (their box spans too much), so below 25 they are of two to
 * four cells. The scan starts at the block that holds column lim + 1
 * (the stencil of the highest cell it decides). */
static const int32_t cert_cols[] = {TOW_TBL_COL_HI, 25, 21, 18};
#define TOW_CERT_N ((int32_t)(sizeof cert_cols / sizeof cert_cols[0]))

/* For each criterion, the lowest column lim from which up to the
 * envelope's top the chain certifies it; TOW_TBL_COL_HI + 1 when none
 * does. The scan then decides only the cells below lim. The chain goes
 * on while the sextic's certificates hold (they are what saves the
 * scan's work); (51)'s follows it while it holds too. */
TOW_NOINLINE static void certify_chain(scan_t *sc, int32_t *lim51, int32_t *limex)
{
    const sextic_pre_t *s = &sc->sp;
    /* a1, b2, P, B at the chain's columns, four each (one run of
     * exponentials; each column's fifth value, t, is kept aside before
     * the next column lands on it) */
    float e[TOW_BLK * TOW_CERT_N + 1], t[TOW_CERT_N];
    /* the body's part of the sextic's coefficients must be positive */
    bool c51 = true, cex = (s->a3 > 0.0f) && (s->b3 > 0.0f) && (s->a2 > 0.0f) &&
                          (s->b2 > 0.0f) && (s->mq > 0.0f) && (s->a1c > 0.0f) &&
                          (s->b1c > 0.0f) && (s->mu > 0.0f);
    int32_t n;
    for (n = 0; n < TOW_CERT_N; ++n) {
        float *en = &e[(ptrdiff_t)n * TOW_BLK];
        (void)tow_table_column(sc->pw, cert_cols[n], en);
        t[n] = en[TOW_Q_T];
    }
    tow_exp_lanes(e, TOW_CERT_N);
    *lim51 = *limex = TOW_TBL_COL_HI + 1;
    for (n = 1; n < TOW_CERT_N && (cex || (c51 && n == 1)); ++n) {
        const float *elo = &e[(ptrdiff_t)n * TOW_BLK], *ehi = elo - TOW_BLK;
        c51 = c51 && certify51(sc, elo, t[n], t[n - 1]);
        cex = cex && certify_ex(sc, elo, ehi);
        if (c51) *lim51 = cert_cols[n];
        if (cex) *limex = cert_cols[n];
    }
}

/* 1 when cell [j, j + 1] needs deciding for one criterion: its column j
 * (value v) fails, or a lower bound of its cubics (lb, lb2) comes near zero */
static int32_t look(float v, bool ex, float lb, float lb2)
{
    return (fails(v, ex) ? 1 : 0) | ((lb < TOW_DIP) ? 1 : 0) | ((lb2 < TOW_DIP) ? 1 : 0);
}

/* Decide cell [j, j + 1] and column j for one open criterion; i is column
 * j's index in the window, dip (dip3, dip5 for the sextic) whether the
 * cell's cubics may dip. Returns true when its limit is found (written to
 * *lim). */
static bool decide(scan_t *sc, int32_t j, int32_t i, bool ex, bool dip, bool dip5, float *lim)
{
    const float *v = ex ? sc->wd5n : sc->wf51;
    const bool col_fails = fails(v[i], ex);
    bool found = false;
    if (j == TOW_TBL_COL_HI) {
        if (col_fails) {
            *lim = INFINITY; /* failing at the envelope's top: no stable length in the table */
            found = true;
        }
    } else {
        float xmin = -1.0f; /* where the cell's cubics dip, when they do */
        if (col_fails) {
            /* the usual crossing: column j fails (crossing_direct refuses a dip above it) */
            const float r = crossing_direct(sc, j, ex, i);
            if (r == r) {
                *lim = r;
                found = true;
            }
        }
        if (!found && (dip || dip5)) {
            /* the cubic may dip inside the cell: where is its least value? */
            float vmin = INFINITY, v5 = INFINITY, x5 = 1.5f;
            xmin = cubic_argmin(ex ? &sc->wd3n[i - 1] : &sc->wf51[i - 1], &vmin);
            if (ex) x5 = cubic_argmin(&sc->wd5n[i - 1], &v5);
            if (v5 < vmin) {
                vmin = v5;
                xmin = x5;
            }
            if (!(vmin < TOW_DIP)) xmin = -1.0f;
        }
        if (!found && (col_fails || xmin > 0.0f)) {
            const float r = crossing(sc, j, ex, xmin, col_fails, v[i], v[i + 1]);
            if (r == r) {
                *lim = r;
                found = true;
            }
        }
    }
    return found;
}

tow_status_t tow_long_limits(float phi_rad, const tow_body_nd_t *b, float margin,
                             tow_long_limits_t *out)
{
    tow_status_t st = TOW_OK;
    tow_phi_w_t pw;
    if (out == NULL || b == NULL || !tow_finite(margin) || !tow_finite(b->k_d) ||
        !tow_finite(b->z_w) || !tow_finite(b->m_q) || !tow_finite(b->mu_mw) ||
        !(b->mu_mw > 0.0f) || !(b->k_d > 0.0f)) {
        st = TOW_ERR_ARG;
    } else {
        st = tow_table_phi_weights(phi_rad, &pw);
    }
    if (out != NULL) out->sigma51 = out->sigma_exact = NAN;
    if (st == TOW_OK) {
        scan_t sc;
        int32_t blk, k, lim51, limex;
        sextic_pre(b, &sc.sp);
        sc.k51 = (1.0f + margin) / b->mu_mw;
        sc.w51 = tow_w51(b);
        sc.pw = &pw;
        sc.done51 = sc.doneex = false;
        /* The top of the table certified at once where it can be: the
         * scan decides the cells below lim51, limex */
        certify_chain(&sc, &lim51, &limex);
        for (k = 0; k < 2 * TOW_BLK; ++k) sc.wf51[k] = sc.wd3n[k] = sc.wd5n[k] = 1.0f;
        /* Top down, a block of four columns at a time. With block blk in
         * the window's lower half, the stencils of the cells [j, j + 1],
         * j = 4 blk + 1 .. 4 blk + 4, are complete: decide them from the
         * top, each cell's inside with its lower column. The first
         * failure met is the last crossing. The scan starts at the block
         * that holds column lim + 1, the top of the highest stencil; a
         * criterion is evaluated in the blocks from there down. */
        blk = (((lim51 > limex) ? lim51 : limex) + 1) / TOW_BLK;
        if (blk > TOW_TBL_NU / TOW_BLK - 1) blk = TOW_TBL_NU / TOW_BLK - 1;
        for (; blk >= 0 && !(sc.done51 && sc.doneex); --blk) {
            float lb51[TOW_BLK], lb3[TOW_BLK], lb5[TOW_BLK];
            int32_t any = 0;
            (void)tow_table_block(&pw, blk * TOW_BLK, sc.g);
            eval4(&sc, !sc.done51 && TOW_BLK * blk <= lim51 + 1,
                  !sc.doneex && TOW_BLK * blk <= limex + 1);
            for (k = 0; k < TOW_BLK; ++k) {
                sc.wf51[k + TOW_BLK] = sc.wf51[k];
                sc.wd3n[k + TOW_BLK] = sc.wd3n[k];
                sc.wd5n[k + TOW_BLK] = sc.wd5n[k];
                sc.wf51[k] = sc.m.f51[k];
                sc.wd3n[k] = sc.m.d3n[k];
                sc.wd5n[k] = sc.m.d5n[k];
            }
            cubic_lower_bounds(sc.wf51, lb51);
            cubic_lower_bounds(sc.wd3n, lb3);
            cubic_lower_bounds(sc.wd5n, lb5);
            /* most cells need nothing: both ends hold and no dip (one
             * branch-free pass over the block's four cells first; NaN
             * fails). The loop below asks look() again for the cells it
             * decides: keeping this pass's answers as bits cost more
             * (10,104 instead of 9,748 instructions an update, measured). */
            for (k = 0; k < TOW_BLK; ++k) {
                any |= look(sc.wf51[k + 1], false, lb51[k], lb51[k]) |
                       look(sc.wd5n[k + 1], true, lb3[k], lb5[k]);
            }
            for (k = TOW_BLK - 1; k >= 0 && any != 0 && !(sc.done51 && sc.doneex); --k) {
                const int32_t j = blk * TOW_BLK + 1 + k;
                if (j >= TOW_TBL_COL_LO && j <= TOW_TBL_COL_HI) {
                    if (!sc.done51 && j < lim51 && look(sc.wf51[k + 1], false, lb51[k], lb51[k])) {
                        sc.done51 = decide(&sc, j, k + 1, false, lb51[k] < TOW_DIP, false, &out->sigma51);
                    }
                    if (!sc.doneex && j < limex && look(sc.wd5n[k + 1], true, lb3[k], lb5[k])) {
                        sc.doneex = decide(&sc, j, k + 1, true, lb3[k] < TOW_DIP, lb5[k] < TOW_DIP,
                                           &out->sigma_exact);
                    }
                }
            }
        }
    }
    return st;
}

tow_status_t tow_lateral_band(const tow_body_nd_t *b, float *beta_lo, float *beta_hi)
{
    tow_status_t st = TOW_OK;
    if (b == NULL || beta_lo == NULL || beta_hi == NULL || !tow_finite(b->k_d) ||
        !tow_finite(b->z_w) || !tow_finite(b->m_q) || !tow_finite(b->mu_mw)) {
        st = TOW_ERR_ARG;
    } else {
        /* (62) as A g^2 + Bc g + C with a = z_w + m_q, mu = mu m_w */
        const float a = b->z_w + b->m_q, mu = b->mu_mw, kd = b->k_d, zw = b->z_w, mq = b->m_q;
        const float qa = mq * zw;
        const float qb = a * ((mu + zw * mq) * mq + mu * kd) - 2.0f * mq * mu * kd - mu * a * a;
        const float qc = a * (mu + zw * mq) * mu * kd - mu * mu * kd * kd;
        const float disc = qb * qb - 4.0f * qa * qc;
        *beta_lo = *beta_hi = NAN;
        if (qa > 0.0f && disc > 0.0f) {
            /* stable root formula: no cancellation between -qb and sqrt(disc) */
            const float sq = sqrtf(disc);
            const float qq = -0.5f * (qb + ((qb < 0.0f) ? -sq : sq));
            const float r1 = qq / qa, r2 = qc / qq;
            const float g1 = (r1 < r2) ? r1 : r2, g2 = (r1 < r2) ? r2 : r1;
            if (g2 > 0.0f) {
                *beta_lo = 1.0f / g2;
                *beta_hi = (g1 > 0.0f) ? 1.0f / g1 : INFINITY;
            }
        }
    }
    return st;
}

void tow_periods(const tow_wire_t *w, float cos_phi, float c_m, tow_periods_t *out)
{
    if (out != NULL) {
        out->p_l_s = out->p_a_s = out->p_b_s = NAN;
        if (w != NULL && cos_phi > 0.0f && c_m > 0.0f && w->A > 0.0f && w->B > 0.0f &&
            w->beta > 0.0f) {
            const float k = 2.0f * TOW_PI_F * sqrtf(c_m / TOW_G_MPS2);
            out->p_l_s = k * sqrtf(w->beta);
            out->p_a_s = k * sqrtf(cos_phi / w->A);
            out->p_b_s = k * sqrtf(cos_phi / w->B);
        }
    }
}
