/* tow_search.c - the lower limits in sigma (see tow_search.h): the
 * certificates from the table's top, the scan of four columns at a time
 * (lanes), the crossings inside a cell. The criteria themselves come from
 * tow_criteria.h only.
 */
#include "tow_search.h"

#include "tow_cubic.h"
#include "tow_math.h"

/* ---- tuned constants, each with the reason for its value ----
 * (the measurements behind them: docs/measurements.md) */

/* Samples of a crossing cell around the cubic's least point xmin (in
 * cells): a band can be thinner than a tenth of a cell, touch zero at the
 * least point only, or sit at a column, where the cubic puts its least
 * value on the cell's end; so two just below, one at, one above. Kept
 * TOW_DIP_EDGE inside the cell, at least TOW_DIP_GAP apart. Two thin
 * bands found by the random-body search (README, Known limits) set them. */
#define TOW_DIP_OFFSETS {-0.05f, -0.02f, 0.0f, 0.03f}
#define TOW_DIP_EDGE 0.01f
#define TOW_DIP_GAP 0.003f
/* Samples around the cubic's root in crossing_direct (cells): the root of
 * d5n's cubic is off by about 0.004 cell (interpolation error 1.2e-4 over
 * a slope near 0.03 per cell), so +-0.002 and +-0.006 bracket it. */
#define TOW_ROOT_OFFSETS {-0.006f, -0.002f, 0.002f, 0.006f}
/* crossing_direct's log margin is used only where RHS(51) stays within
 * this factor over the stencil: with 4 the (51) limit is within 3.5e-4 of
 * the exact path on 6,000 random bodies; 8 and 16 let errors of 0.18 %
 * and 0.5 % through, no test at all 11 %. */
#define TOW_LOG_SPAN 4.0f
/* the highest root of a cubic: at most TOW_ROOT_STEPS Newton or bisection
 * steps (12 bisections leave 1 / 4096 of the piece), stopping below
 * TOW_ROOT_TOL of a cell (Newton leaves about its square) */
#define TOW_ROOT_STEPS 12
#define TOW_ROOT_TOL 1.0e-4f
/* The certificate chain's columns, from the top of the table down: each
 * range from one column to the next is certified at once. Below 25 a
 * longer range fails (its box spans too much), so they are two to four
 * cells; a longer chain costs more than the blocks it saves. */
#define TOW_CERT_COLS {TOW_TBL_COL_HI, 25, 21, 18}
/* the Kharitonov box's ends widened by this fraction: float rounding plus
 * the interpolation's 3e-5 in a1, b2 and P */
#define TOW_CERT_WIDEN 2.0e-4f
/* certify51: B at the range's lower column padded by the interpolation's
 * 5e-5 (twice), and t's largest value padded for the interpolation
 * between the points where tests/unit/test_table.c checks t's shape */
#define TOW_CERT51_B_PAD 1.0e-4f
#define TOW_CERT51_T_PAD 1.0e-3f

/* the Routh measures of four sextics (lanes) at once */
static inline void routh6_lanes(float (*restrict c)[TOW_BLK], float c5, float *restrict d3n_out,
                         float *restrict d5n_out)
{
    int32_t k;
    for (k = 0; k < TOW_BLK; ++k) {
        tow_routh6_core(c[0][k], c[1][k], c[2][k], c[3][k], c[4][k], c5, &d3n_out[k], &d5n_out[k]);
    }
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
    tow_sextic_pre_t sp;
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

/* ---- table of contents ---- */
static void eval4(scan_t *restrict sc, bool want51, bool wantex);
static void eval_at(scan_t *restrict sc, const float *restrict x, tow_crit_t cr);
static const float *meas_of(const meas4_t *m, tow_crit_t cr);
static int32_t top_failing(const float *v, tow_crit_t cr);
static void refine(scan_t *sc, tow_crit_t cr, int32_t steps, float *lo, float *hi, float *flo, float *fhi);
static float sigma_at(int32_t col, float x);
static float crossing(scan_t *sc, int32_t j, tow_crit_t cr, float xmin, bool col_fails, float v_lo, float v_hi);
static float crossing_direct(scan_t *sc, int32_t j, tow_crit_t cr, int32_t i);
static bool certify51(const scan_t *sc, const float *elo, float tlo, float thi);
static bool certify_ex(scan_t *sc, const float *elo, const float *ehi);
static void certify_chain(scan_t *sc, int32_t *lim51, int32_t *limex);
static int32_t look(float v, tow_crit_t cr, float lb, float lb2);
static bool decide(scan_t *sc, int32_t j, int32_t i, tow_crit_t cr, bool dip, bool dip5, float *lim);

/* a block of four columns the scan asks for: always inside the table by
 * the scan's own bounds (were it not, the block would be NaN, which every
 * criterion reads as failing) */
static inline void load_block(const tow_phi_w_t *pw, int32_t col0, float g[TOW_TBL_NQ][TOW_BLK])
{
    const tow_status_t st = tow_table_block(pw, col0, g);
    TOW_ASSERT(st == TOW_OK);
}

/* sc->m from sc->g for the criteria asked for (a measure not asked for is
 * set to 1). (51) is measured as the margin fraction 1 - need B F / mu m_w,
 * F = 1 + w51 t / (2 - t); crossing_direct turns it into the log margin
 * where it needs a root. */
static void eval4(scan_t *restrict sc, bool want51, bool wantex)
{
    const tow_sextic_pre_t *s = &sc->sp;
    /* A1, B2, P for the sextic, B for (51): one run of exponentials */
    const int32_t q0 = wantex ? TOW_Q_A1 : TOW_Q_B, q1 = want51 ? TOW_Q_B : TOW_Q_P;
    int32_t k;
    tow_exp_lanes(&sc->g[q0][0], q1 - q0 + 1);
    for (k = 0; k < TOW_BLK; ++k) sc->m.f51[k] = sc->m.d3n[k] = sc->m.d5n[k] = 1.0f;
    if (want51) {
        for (k = 0; k < TOW_BLK; ++k) {
            const float t = sc->g[TOW_Q_T][k];
            sc->m.f51[k] = 1.0f - sc->k51 * (sc->g[TOW_Q_B][k] * tow_f51(sc->w51, t));
        }
    }
    if (wantex) {
        for (k = 0; k < TOW_BLK; ++k) {
            tow_sextic_c04(s, sc->g[TOW_Q_A1][k], sc->g[TOW_Q_B2][k], sc->g[TOW_Q_P][k], &sc->c[0][k],
                       TOW_BLK);
        }
        routh6_lanes(sc->c, s->c5, sc->m.d3n, sc->m.d5n);
    }
}

/* one criterion's measures at four positions x (0..3) of the stencil
 * sc->g4: the weights of all four first, then each quantity the
 * criterion needs (the sextic A1 .. P, (51) B and T) packed across them */
static void eval_at(scan_t *restrict sc, const float *restrict x, tow_crit_t cr)
{
    float w[4][TOW_BLK];
    const int32_t q0 = cr == TOW_CRIT_EXACT ? TOW_Q_A1 : TOW_Q_B, q1 = cr == TOW_CRIT_EXACT ? TOW_Q_P : TOW_Q_T;
    int32_t q, k;
    for (k = 0; k < TOW_BLK; ++k) tow_lagrange4_inline(x[k], &w[0][k], TOW_BLK);
    for (q = q0; q <= q1; ++q) {
        const float g0 = sc->g4[q][0], g1 = sc->g4[q][1], g2 = sc->g4[q][2], g3 = sc->g4[q][3];
        for (k = 0; k < TOW_BLK; ++k) {
            sc->g[q][k] = w[0][k] * g0 + w[1][k] * g1 + w[2][k] * g2 + w[3][k] * g3;
        }
    }
    eval4(sc, cr == TOW_CRIT_51, cr == TOW_CRIT_EXACT);
}

static const float *meas_of(const meas4_t *m, tow_crit_t cr)
{
    return cr == TOW_CRIT_EXACT ? m->d5n : m->f51;
}

/* index of the highest of four ascending samples that fails, -1 if none */
static int32_t top_failing(const float *v, tow_crit_t cr)
{
    int32_t k, top = -1;
    for (k = 0; k < TOW_BLK; ++k) {
        if (tow_crit_fails(v[k], cr)) top = k;
    }
    return top;
}

/* One criterion crosses in [*lo, *hi] of the stencil: it fails at *lo
 * (value *flo) and holds at *hi (*fhi). Each step samples four interior
 * points at once and keeps the interval from the highest failing sample
 * to the next point above it: a fifth of the interval, and always the
 * highest crossing the samples show. */
static void refine(scan_t *sc, tow_crit_t cr, int32_t steps, float *lo, float *hi, float *flo,
                   float *fhi)
{
    int32_t n, k;
    for (n = 0; n < steps; ++n) {
        const float h = (*hi - *lo) * 0.2f, l = *lo, u = *hi, fu = *fhi;
        float x[TOW_BLK];
        const float *v;
        for (k = 0; k < TOW_BLK; ++k) x[k] = l + h * (float)(k + 1);
        eval_at(sc, x, cr);
        v = meas_of(&sc->m, cr);
        *hi = x[0];
        *fhi = v[0];
        for (k = 0; k < TOW_BLK; ++k) {
            if (tow_crit_fails(v[k], cr)) { /* ascending: the highest failing sample wins */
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

/* One criterion in the cell [j, j + 1]: column j + 1 holds (value v_hi);
 * column j fails (col_fails, value v_lo) or the cubic through the
 * stencil's measures dips below the threshold at xmin (else xmin < 0).
 * The first step samples four points (around xmin, or evenly when there
 * is no dip); the highest failing one and the point above bracket the
 * crossing, or [1, first sample] if only column j fails; then refine. Returns sigma of the
 * crossing (the sextic's guarded stable end, (51)'s chord root), or NaN
 * when nothing fails (a dip that is not a crossing). */
TOW_NOINLINE static float crossing(scan_t *sc, int32_t j, tow_crit_t cr, float xmin, bool col_fails,
                                   float v_lo, float v_hi)
{
    static const float even[TOW_BLK] = {1.2f, 1.4f, 1.6f, 1.8f}; /* the cell in fifths */
    static const float near[TOW_BLK] = TOW_DIP_OFFSETS;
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
            x[k] = (xk > 1.0f + TOW_DIP_EDGE) ? ((xk < 2.0f - TOW_DIP_EDGE) ? xk : 2.0f - TOW_DIP_EDGE)
                                              : 1.0f + TOW_DIP_EDGE;
            if (k > 0 && !(x[k] > x[k - 1])) x[k] = x[k - 1] + TOW_DIP_GAP; /* stays below 2 */
        }
    } else {
        for (k = 0; k < TOW_BLK; ++k) x[k] = even[k];
    }
    load_block(sc->pw, j - 1, sc->g4);
    eval_at(sc, x, cr);
    v = meas_of(&sc->m, cr);
    top = top_failing(v, cr);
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
    } else {
        /* none of the above */
    }
    if (top >= 0 || col_fails) {
        /* steps for the bracket's width: each takes a fifth; the sextic's
         * answer ends within DU / 500 of the crossing, (51)'s bracket within
         * DU / 100 before its chord */
        const float w = hi - lo;
        const int32_t n = (w > 0.25f) ? 1 : ((w > 0.05f) ? 0 : -1);
        refine(sc, cr, (cr == TOW_CRIT_EXACT ? TOW_SECT_EXACT : TOW_SECT_51) + n, &lo, &hi, &flo,
               &fhi);
        if (cr == TOW_CRIT_EXACT) {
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
TOW_NOINLINE static float crossing_direct(scan_t *sc, int32_t j, tow_crit_t cr, int32_t i)
{
    static const float off[TOW_BLK] = TOW_ROOT_OFFSETS;
    cubic_t p;
    float dip = INFINITY, r = NAN, t;
    bool span_ok = true;
    if (cr == TOW_CRIT_EXACT) {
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
    if (cr == TOW_CRIT_EXACT && t > 0.0f) {
        cubic_t p3;
        float v3;
        cubic_of(&sc->wd3n[i - 1], &p3);
        (void)cubic_min(&p3, t, &v3); /* D3 must not come near zero above it either */
        if (v3 < dip) dip = v3;
    }
    if (t > 0.0f && !(dip < TOW_DIP)) {
        if (cr == TOW_CRIT_51) {
            r = sigma_at(j, 1.0f + t);
        } else {
            float x[TOW_BLK];
            int32_t k, top;
            for (k = 0; k < TOW_BLK; ++k) {
                const float xk = 1.0f + t + off[k];
                x[k] = (xk > 1.0f) ? ((xk < 2.0f) ? xk : 2.0f) : 1.0f;
            }
            load_block(sc->pw, j - 1, sc->g4);
            eval_at(sc, x, TOW_CRIT_EXACT);
            top = top_failing(sc->m.d5n, TOW_CRIT_EXACT);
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
 * strictly with sigma at every phi (tests/unit/test_table.c checks the
 * interpolated table on a dense grid).
 * (51), certify51: RHS = B F(t) with B at most its value at the lower
 * column and F bounded over the range as below.
 * The sextic, certify_ex: every coefficient is a constant plus positive
 * multiples of a1, b2, P (for a body with positive k_D, z_w, m_q, mu m_w;
 * certify_chain checks that), so over the range each c_i lies between its
 * values at the two ends (widened by TOW_CERT_WIDEN). By Kharitonov's theorem every sextic in that box
 * is Hurwitz stable iff four vertex sextics are: one four-lane Routh
 * test. Each returns whether its criterion holds over the range. */
static bool certify51(const scan_t *sc, const float *elo, float tlo, float thi)
{
    /* t along sigma falls or falls and then rises (no inner maximum:
     * tests/unit/test_table.c), so its largest value is at an end (plus
     * TOW_CERT51_T_PAD); tow_f51_max bounds F from there */
    const float tm = ((tlo > thi) ? tlo : thi) + TOW_CERT51_T_PAD;
    return 1.0f - sc->k51 * (elo[TOW_Q_B] * (1.0f + TOW_CERT51_B_PAD)) * tow_f51_max(sc->w51, tm) >= 0.0f;
}

TOW_NOINLINE static bool certify_ex(scan_t *sc, const float *elo, const float *ehi)
{
    const tow_sextic_pre_t *s = &sc->sp;
    /* the box's ends c0 .. c4 in sc->g, hi in column 0 and lo in column 1,
     * the Routh measures in sc->m (the stack is tight; both are free here) */
    float (*b)[TOW_BLK] = sc->g;
    const float *d5n = sc->m.d5n;
    int32_t i;
    bool pos = true;
    tow_sextic_c04(s, elo[TOW_Q_A1], elo[TOW_Q_B2], elo[TOW_Q_P], &b[0][0], TOW_BLK); /* the largest */
    tow_sextic_c04(s, ehi[TOW_Q_A1], ehi[TOW_Q_B2], ehi[TOW_Q_P], &b[0][1], TOW_BLK);
    for (i = 0; i < 5; ++i) {
        b[i][0] *= 1.0f + TOW_CERT_WIDEN;
        b[i][1] *= 1.0f - TOW_CERT_WIDEN;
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
static const int32_t cert_cols[] = TOW_CERT_COLS;
#define TOW_CERT_N ((int32_t)(sizeof cert_cols / sizeof cert_cols[0]))

/* For each criterion, the lowest column lim from which up to the
 * envelope's top the chain certifies it; TOW_TBL_COL_HI + 1 when none
 * does. The scan then decides only the cells below lim. The chain goes
 * on while the sextic's certificates hold (they are what saves the
 * scan's work); (51)'s follows it while it holds too. */
TOW_NOINLINE static void certify_chain(scan_t *sc, int32_t *lim51, int32_t *limex)
{
    const tow_sextic_pre_t *s = &sc->sp;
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
static int32_t look(float v, tow_crit_t cr, float lb, float lb2)
{
    return (tow_crit_fails(v, cr) ? 1 : 0) | ((lb < TOW_DIP) ? 1 : 0) | ((lb2 < TOW_DIP) ? 1 : 0);
}

/* Decide cell [j, j + 1] and column j for one open criterion; i is column
 * j's index in the window, dip (dip3, dip5 for the sextic) whether the
 * cell's cubics may dip. Returns true when its limit is found (written to
 * *lim). */
static bool decide(scan_t *sc, int32_t j, int32_t i, tow_crit_t cr, bool dip, bool dip5, float *lim)
{
    const float *v = cr == TOW_CRIT_EXACT ? sc->wd5n : sc->wf51;
    const bool col_fails = tow_crit_fails(v[i], cr);
    TOW_ASSERT(i >= 1 && i <= TOW_BLK); /* column j's place in the window: v[i - 1 .. i + 2] */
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
            const float r = crossing_direct(sc, j, cr, i);
            if (r == r) {
                *lim = r;
                found = true;
            }
        }
        if (!found && (dip || dip5)) {
            /* the cubic may dip inside the cell: where is its least value? */
            float vmin = INFINITY, v5 = INFINITY, x5 = 1.5f;
            xmin = cubic_argmin(cr == TOW_CRIT_EXACT ? &sc->wd3n[i - 1] : &sc->wf51[i - 1], &vmin);
            if (cr == TOW_CRIT_EXACT) x5 = cubic_argmin(&sc->wd5n[i - 1], &v5);
            if (v5 < vmin) {
                vmin = v5;
                xmin = x5;
            }
            if (!(vmin < TOW_DIP)) xmin = -1.0f;
        }
        if (!found && (col_fails || xmin > 0.0f)) {
            const float r = crossing(sc, j, cr, xmin, col_fails, v[i], v[i + 1]);
            if (r == r) {
                *lim = r;
                found = true;
            }
        }
    }
    return found;
}

/* The scan (the contract of tow_long_limits) with sc's body part and (51)
 * constants set. Its one caller inlines it: no frame of its own on the
 * deepest stack path (make firmware checks the budget). */
static inline void scan_run(scan_t *sc, const tow_phi_w_t *pw, tow_long_limits_t *out)
{
    int32_t blk, k, lim51, limex;
    sc->pw = pw;
    /* The top of the table certified at once where it can be: the
     * scan decides the cells below lim51, limex */
    certify_chain(sc, &lim51, &limex);
    for (k = 0; k < 2 * TOW_BLK; ++k) sc->wf51[k] = sc->wd3n[k] = sc->wd5n[k] = 1.0f;
    /* Top down, a block of four columns at a time. With block blk in
     * the window's lower half, the stencils of the cells [j, j + 1],
     * j = 4 blk + 1 .. 4 blk + 4, are complete: decide them from the
     * top, each cell's inside with its lower column. The first
     * failure met is the last crossing. The scan starts at the block
     * that holds column lim + 1, the top of the highest stencil; a
     * criterion is evaluated in the blocks from there down. */
    blk = (((lim51 > limex) ? lim51 : limex) + 1) / TOW_BLK;
    if (blk > TOW_TBL_NU / TOW_BLK - 1) blk = TOW_TBL_NU / TOW_BLK - 1;
    for (; blk >= 0 && !(sc->done51 && sc->doneex); --blk) {
        float lb51[TOW_BLK], lb3[TOW_BLK], lb5[TOW_BLK];
        int32_t any = 0;
        load_block(pw, blk * TOW_BLK, sc->g);
        eval4(sc, !sc->done51 && TOW_BLK * blk <= lim51 + 1,
              !sc->doneex && TOW_BLK * blk <= limex + 1);
        for (k = 0; k < TOW_BLK; ++k) {
            sc->wf51[k + TOW_BLK] = sc->wf51[k];
            sc->wd3n[k + TOW_BLK] = sc->wd3n[k];
            sc->wd5n[k + TOW_BLK] = sc->wd5n[k];
            sc->wf51[k] = sc->m.f51[k];
            sc->wd3n[k] = sc->m.d3n[k];
            sc->wd5n[k] = sc->m.d5n[k];
        }
        cubic_lower_bounds(sc->wf51, lb51);
        cubic_lower_bounds(sc->wd3n, lb3);
        cubic_lower_bounds(sc->wd5n, lb5);
        /* most cells need nothing: both ends hold and no dip (one
         * branch-free pass over the block's four cells first; NaN
         * fails). The loop below asks look() again for the cells it
         * decides: cheaper than keeping this pass's answers as bits,
         * which stops the pass vectorising (docs/measurements.md). */
        for (k = 0; k < TOW_BLK; ++k) {
            any |= look(sc->wf51[k + 1], TOW_CRIT_51, lb51[k], lb51[k]) |
                   look(sc->wd5n[k + 1], TOW_CRIT_EXACT, lb3[k], lb5[k]);
        }
        for (k = TOW_BLK - 1; k >= 0 && any != 0 && !(sc->done51 && sc->doneex); --k) {
            const int32_t j = blk * TOW_BLK + 1 + k;
            if (j >= TOW_TBL_COL_LO && j <= TOW_TBL_COL_HI) {
                if (!sc->done51 && j < lim51 && look(sc->wf51[k + 1], TOW_CRIT_51, lb51[k], lb51[k])) {
                    sc->done51 = decide(sc, j, k + 1, TOW_CRIT_51, lb51[k] < TOW_DIP, false, &out->sigma51);
                }
                if (!sc->doneex && j < limex && look(sc->wd5n[k + 1], TOW_CRIT_EXACT, lb3[k], lb5[k])) {
                    sc->doneex = decide(sc, j, k + 1, TOW_CRIT_EXACT, lb3[k] < TOW_DIP, lb5[k] < TOW_DIP,
                                       &out->sigma_exact);
                }
            }
        }
    }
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
        tow_sextic_pre(b, &sc.sp);
        sc.k51 = (1.0f + margin) / b->mu_mw;
        sc.w51 = tow_w51(b);
        sc.done51 = sc.doneex = false;
        scan_run(&sc, &pw, out);
    }
    return st;
}
