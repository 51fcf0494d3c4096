/* tow_lumped.c - the lumped-mass model of wire and body (see tow_lumped.h). */
#include "tow_lumped.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ref_advise.h"
#include "ref_exact.h"

typedef double complex cplx;

#define G0 9.80665
#define BAND 3            /* a node's forces reach its neighbours' coordinates */
#define NDIAG (2 * BAND + 1)
#define CSTEP 1e-20       /* complex step; no difference error, any small size */
#define LIMIT_BRACKET 0.22 /* ln 1.25: a finer level's limit sought first within 1.25 x the coarser one */
#define NEUTRAL 1e-7 /* full drag: |Re| below this x |lambda| is a neutral root (the
                      * axial waves of an elastic heavy wire, near 1e6 / tau, whose
                      * real parts are the QZ's rounding: about 1e-8 |lambda|) */

/* ---- contents ---- */
typedef struct lm_ctx lm_ctx_t;
static int ctx_open(const tow_lm_t *m, double cable_m, lm_ctx_t *c);
static void ctx_close(lm_ctx_t *c);
static void mesh(lm_ctx_t *c);
static void half_normal_drag(const lm_ctx_t *c, cplx ux, cplx uy, cplx tx, cplx ty, cplx len, cplx out[2]);
static void forces(const lm_ctx_t *c, const cplx *q, const cplx *v, cplx *f);
static void body_forces(const lm_ctx_t *c, cplx th, cplx vx, cplx vy, cplx thd, cplx fb[3]);
static void jac_band(const lm_ctx_t *c, const double *q, const double *v, int wrt_v, double *jb);
static int march(lm_ctx_t *c);
static int wire_stiffness(const lm_ctx_t *c, double kw[2][2]);
static int eig_quasi_static(lm_ctx_t *c, double complex *lam, int cap, int *count);
static int eig_pencil(lm_ctx_t *c, double complex *lam, double *share, int cap, int *count);
static double mode_share(const lm_ctx_t *c, const double *mass, double complex lam_s);

/* Working state for one length. q: x1, y1, .., xN, yN, theta (n = 2N + 1);
 * node k's coordinates at 2 (k - 1). */
struct lm_ctx {
    const tow_lm_t *m;
    int N, n;
    double s_m, ea_n, krdr; /* krdr = k_R d rho */
    double *l0_m;      /* N + 1: segment k's unstretched length at [k] */
    double *wn_kg;     /* N + 2: the wire's weight lumped at node k (half of each segment it joins), in kg */
    double *wi_kg;     /* N + 2: the wire's mass in the dynamics at node k (0: no inertia) */
    double *pull_n;    /* 2 (N + 1): P_k = T_k t_k of the steady state at [2k], [2k + 1] */
    double half_rho_s; /* 1/2 rho S_ref */
    tow_lm_scale_t sc;
    double *q;         /* n: the steady state */
    double *jb;        /* n x NDIAG: a Jacobian's bands, jb[j * NDIAG + (r - j + BAND)] */
    double *jv;        /* same, with respect to the velocities */
    const double *gust; /* NULL: still air; else 2 (N + 1): the air's gust velocity (m/s, x and y)
                         * at segment k's mid point [2 (k - 1)], at the body [2 N] (a flight) */
};

/* ---- set-up ---- */

void tow_lm_from_config(const tow_config_t *cfg, double tas_mps, double rho_kgm3, int segments,
                        tow_lm_drag_t drag, tow_lm_t *o)
{
    memset(o, 0, sizeof *o);
    o->cfg = *cfg;
    o->wire_mass_per_m_kg = (double)cfg->wire_mass_per_m_kg;
    o->tas_mps = tas_mps;
    o->rho_kgm3 = rho_kgm3;
    o->ea_over_t = 0.0;
    o->segments = segments;
    o->drag = drag;
    o->wire = TOW_LM_WIRE_BOTH;
    o->body_share = 0.0;
    o->pencil = false;
}

bool tow_lm_wire_inertia(const tow_lm_t *m) { return m->wire_mass_per_m_kg > 0 && m->wire != TOW_LM_WIRE_WEIGHT_ONLY; }

bool tow_lm_wire_weight(const tow_lm_t *m) { return m->wire_mass_per_m_kg > 0 && m->wire != TOW_LM_WIRE_INERTIA_ONLY; }

double tow_lm_body_share(const tow_lm_t *m) { return m->body_share > 0 ? m->body_share : TOW_LM_BODY_SHARE; }

/* the Schur complement serves: no node but the body's has a mass or a
 * velocity in its forces */
static bool schur(const tow_lm_t *m)
{
    return m->drag == TOW_LM_QUASI_STATIC && !tow_lm_wire_inertia(m) && !m->pencil;
}

int tow_lm_check(const tow_lm_t *m)
{
    if (!m || m->segments < TOW_LM_SEGMENTS_MIN || m->segments > TOW_LM_SEGMENTS_MAX) return -1;
    if (!(m->wire_mass_per_m_kg >= 0 && isfinite(m->wire_mass_per_m_kg))) return -1;
    if (!(m->tas_mps > 0 && isfinite(m->tas_mps) && m->rho_kgm3 > 0 && isfinite(m->rho_kgm3))) return -1;
    if (m->drag != TOW_LM_QUASI_STATIC && m->drag != TOW_LM_FULL) return -1;
    if (m->wire != TOW_LM_WIRE_BOTH && m->wire != TOW_LM_WIRE_WEIGHT_ONLY && m->wire != TOW_LM_WIRE_INERTIA_ONLY)
        return -1;
    if (!(m->body_share >= 0 && m->body_share <= 1)) return -1;
    if (!(m->ea_over_t >= 0) || (!schur(m) && isinf(m->ea_over_t))) return -1;
    return tow_config_validate(&m->cfg) == TOW_CFG_OK ? 0 : -1;
}

double tow_lm_ea_over_t(const tow_lm_t *m)
{
    if (m->ea_over_t > 0) return m->ea_over_t;
    if (schur(m)) return INFINITY;
    return m->drag == TOW_LM_FULL ? TOW_LM_EA_OVER_T_FULL : TOW_LM_EA_OVER_T_HEAVY;
}

void tow_lm_scale(const tow_lm_t *m, tow_lm_scale_t *o)
{
    ref_chain_t ch;
    (void)ref_chain(&m->cfg, 1.0, m->tas_mps, m->rho_kgm3, &ch); /* V, rho > 0: tow_lm_check */
    o->r_npm = (double)m->cfg.wire_cd_normal * (double)m->cfg.wire_diameter_m * 0.5 * m->rho_kgm3 *
               m->tas_mps * m->tas_mps;
    o->tension_n = ch.tension_n;
    o->c_m = ch.c_m;
    o->phi_rad = ch.phi_rad;
    o->tau0_s = sqrt((double)m->cfg.mass_kg / o->r_npm);
}

static int ctx_open(const tow_lm_t *m, double cable_m, lm_ctx_t *c)
{
    memset(c, 0, sizeof *c);
    if (tow_lm_check(m) != 0 || !(cable_m > 0 && isfinite(cable_m))) return -1;
    c->m = m;
    c->N = m->segments;
    c->n = 2 * c->N + 1;
    c->s_m = cable_m;
    tow_lm_scale(m, &c->sc);
    c->ea_n = tow_lm_ea_over_t(m) * c->sc.tension_n; /* INFINITY: inextensible */
    c->krdr = 0.5 * (double)m->cfg.wire_cd_normal * (double)m->cfg.wire_diameter_m * m->rho_kgm3;
    c->half_rho_s = 0.5 * m->rho_kgm3 * (double)m->cfg.ref_area_m2;
    c->q = calloc((size_t)c->n, sizeof *c->q);
    c->jb = calloc((size_t)c->n * NDIAG, sizeof *c->jb);
    c->jv = calloc((size_t)c->n * NDIAG, sizeof *c->jv);
    c->l0_m = calloc((size_t)c->N + 1, sizeof *c->l0_m);
    c->wn_kg = calloc((size_t)c->N + 2, sizeof *c->wn_kg);
    c->wi_kg = calloc((size_t)c->N + 2, sizeof *c->wi_kg);
    c->pull_n = calloc(2 * ((size_t)c->N + 1), sizeof *c->pull_n);
    if (!c->q || !c->jb || !c->jv || !c->l0_m || !c->wn_kg || !c->wi_kg || !c->pull_n) {
        ctx_close(c);
        return -1;
    }
    mesh(c);
    return 0;
}

/* Segment ends at equal turning of the light wire's steady shape, whose
 * curvature is cos^2(psi) / c (psi from the vertical): short segments near
 * the body where the wire bends, long ones near the aircraft where it is
 * nearly straight, so that a fixed N serves from sigma 0.3 to 300. A
 * choice of mesh only; the forces do not use the shape. */
static void mesh(lm_ctx_t *c)
{
    const int N = c->N;
    const double tp = tan(c->sc.phi_rad), sg = c->s_m / c->sc.c_m;
    const double p0 = c->sc.phi_rad, p1 = atan(tp + sg);
    double prev = 0.0; /* arc length from the body, in c */
    for (int k = N; k >= 1; --k) { /* segment k joins node k - 1 to k; k = N at the body */
        int j = N - k + 1;
        double at = (j == N) ? sg : tan(p0 + (p1 - p0) * j / N) - tp;
        c->l0_m[k] = (at - prev) * c->sc.c_m;
        prev = at;
    }
    const double w = tow_lm_wire_weight(c->m) ? c->m->wire_mass_per_m_kg : 0.0;
    const double mi = tow_lm_wire_inertia(c->m) ? c->m->wire_mass_per_m_kg : 0.0;
    for (int k = 1; k <= N; ++k) {
        const double half = 0.5 * (c->l0_m[k] + (k < N ? c->l0_m[k + 1] : 0.0));
        c->wn_kg[k] = w * half;
        c->wi_kg[k] = mi * half;
    }
}

static void ctx_close(lm_ctx_t *c)
{
    free(c->q);
    free(c->jb);
    free(c->jv);
    free(c->l0_m);
    free(c->wn_kg);
    free(c->wi_kg);
    free(c->pull_n);
    c->q = c->jb = c->jv = c->l0_m = c->wn_kg = c->wi_kg = c->pull_n = NULL;
}

/* ---- forces ----
 * f: the generalized forces (N on each node's x and y, N m on theta) at
 * positions q and velocities v; complex so that one evaluation at q + i h e_j
 * gives a column of the Jacobian (the complex step). Only analytic
 * operations: csqrt of a sum of squares, never cabs. */
static void forces(const lm_ctx_t *c, const cplx *q, const cplx *v, cplx *f)
{
    const tow_lm_t *m = c->m;
    const int N = c->N, full = m->drag == TOW_LM_FULL;
    const double V = m->tas_mps;
    for (int i = 0; i < c->n; ++i) f[i] = 0;
    for (int i = 1; i <= N; ++i) { /* segment i joins node i - 1 (a) to node i (b) */
        const int a = 2 * (i - 2), b = 2 * (i - 1);
        cplx xa = (i > 1) ? q[a] : 0, ya = (i > 1) ? q[a + 1] : 0;
        cplx dx = q[b] - xa, dy = q[b + 1] - ya;
        cplx len = csqrt(dx * dx + dy * dy), tx = dx / len, ty = dy / len;
        cplx ten = c->ea_n * (len / c->l0_m[i] - 1.0);
        cplx ux = -V, uy = 0; /* the air relative to the segment */
        if (c->gust) ux += c->gust[2 * (size_t)(i - 1)], uy += c->gust[2 * (size_t)(i - 1) + 1];
        if (full) {
            cplx vax = (i > 1) ? v[a] : 0, vay = (i > 1) ? v[a + 1] : 0;
            ux -= 0.5 * (vax + v[b]);
            uy -= 0.5 * (vay + v[b + 1]);
        }
        cplx fd[2]; /* half to each end */
        half_normal_drag(c, ux, uy, tx, ty, len, fd);
        f[b] += -ten * tx + fd[0];
        f[b + 1] += -ten * ty + fd[1];
        if (i > 1) {
            f[a] += ten * tx + fd[0];
            f[a + 1] += ten * ty + fd[1];
        }
    }
    for (int i = 1; i <= N; ++i) f[2 * (i - 1) + 1] -= c->wn_kg[i] * G0;
    /* the body at node N, with pitch theta */
    const int bx = 2 * (N - 1), th = 2 * N;
    cplx fb[3];
    const double gx = c->gust ? c->gust[2 * (size_t)N] : 0.0, gy = c->gust ? c->gust[2 * (size_t)N + 1] : 0.0;
    body_forces(c, q[th], v[bx] - gx, v[bx + 1] - gy, v[th], fb); /* the body's velocity through the air */
    f[bx] += fb[0];
    f[bx + 1] += fb[1];
    f[th] += fb[2];
}

/* The drag law, written once: half the normal drag k_R d rho |u_n| u_n
 * len of a segment along (tx, ty) in the air (ux, uy) relative to it, into
 * out; u_n's component of the air normal to the segment. */
static void half_normal_drag(const lm_ctx_t *c, cplx ux, cplx uy, cplx tx, cplx ty, cplx len, cplx out[2])
{
    cplx ut = ux * tx + uy * ty, nx = ux - ut * tx, ny = uy - ut * ty;
    cplx k = c->krdr * csqrt(nx * nx + ny * ny) * len * 0.5;
    out[0] = k * nx;
    out[1] = k * ny;
}

/* The body's own forces (aerodynamic and its weight) on x, y, theta at
 * pitch th, velocity (vx, vy) relative to the aircraft's frame less the
 * gust at the body (still air: the velocity relative to the aircraft) and
 * pitch rate thd */
static void body_forces(const lm_ctx_t *c, cplx th, cplx vx, cplx vy, cplx thd, cplx fb[3])
{
    const tow_config_t *g = &c->m->cfg;
    cplx co = ccos(th), si = csin(th);
    cplx ax = c->m->tas_mps + vx; /* the body's velocity through the air */
    cplx u = ax * co + vy * si, w = ax * si - vy * co;
    cplx X = -c->half_rho_s * (double)g->cd * u * u;
    cplx Z = -c->half_rho_s * (double)g->czw * u * w;
    cplx M = c->half_rho_s * (double)g->ref_length_m *
             ((double)g->cma * u * w + (double)g->cmq * (double)g->ref_length_m * u * thd);
    fb[0] = X * co + Z * si;
    fb[1] = X * si - Z * co - (double)g->mass_kg * G0;
    fb[2] = M;
}

/* The Jacobian of f with respect to q (wrt_v 0) or v (1), in bands, by the
 * complex step on NDIAG colours of columns (columns NDIAG apart touch no
 * common row). */
static void jac_band(const lm_ctx_t *c, const double *q, const double *v, int wrt_v, double *jb)
{
    const int n = c->n;
    cplx *qq = calloc(3 * (size_t)n, sizeof *qq);
    if (!qq) return; /* jb keeps zeros; callers see no convergence */
    cplx *vv = qq + n, *ff = vv + n;
    memset(jb, 0, (size_t)n * NDIAG * sizeof *jb);
    for (int col = 0; col < NDIAG && col < n; ++col) {
        for (int j = 0; j < n; ++j) {
            qq[j] = q[j];
            vv[j] = v ? v[j] : 0.0;
        }
        for (int j = col; j < n; j += NDIAG) {
            if (wrt_v)
                vv[j] += CSTEP * I;
            else
                qq[j] += CSTEP * I;
        }
        forces(c, qq, vv, ff);
        for (int j = col; j < n; j += NDIAG)
            for (int r = j - BAND; r <= j + BAND; ++r)
                if (r >= 0 && r < n) jb[j * NDIAG + (r - j + BAND)] = cimag(ff[r]) / CSTEP;
    }
    free(qq);
}

static double band_at(const double *jb, int r, int j)
{
    int d = r - j;
    return (d < -BAND || d > BAND) ? 0.0 : jb[j * NDIAG + (d + BAND)];
}

/* ---- steady state ----
 * The flow is uniform, so the steady state does not depend on where the
 * wire is: march from the body up the wire. P_k = T_k t_k, the pull of
 * segment k on node k - 1, follows from node k's balance
 *     P_k = K_k + F_k(P_k) / 2,   K_N = (-D, -W_body - w/2),
 *     K_k = P_(k+1) + F_(k+1) / 2 - (0, w)  (k < N),
 * F_k the segment's drag at the direction of P_k and the length
 * l0 (1 + |P_k| / EA), w a node's wire weight; a 2 x 2 Newton (complex-step
 * Jacobian) for each. Then r_(k-1) = r_k - L_k t_k from the body up, and
 * the whole shape moved so that node 0 is the towing point. Exact for the
 * discrete model, O(N). */

/* the segment's drag (half of it: at one end) at pull p, quasi-static */
static void half_drag(const lm_ctx_t *c, double l0_m, const cplx p[2], cplx out[2], cplx *len)
{
    cplx ten = csqrt(p[0] * p[0] + p[1] * p[1]);
    *len = l0_m * (1.0 + ten / c->ea_n);
    half_normal_drag(c, -c->m->tas_mps, 0.0, p[0] / ten, p[1] / ten, *len, out);
}

/* the residual r = P - K - F(P)/2 at p and its norm; with jac, its 2 x 2
 * Jacobian by the complex step */
static double pull_residual(const lm_ctx_t *c, double l0_m, const double kk[2], const double p[2], cplx jac[2][2],
                            double r[2])
{
    for (int j = 0; j < 2; ++j) {
        cplx pc[2] = {p[0] + (j == 0 ? CSTEP * I : 0), p[1] + (j == 1 ? CSTEP * I : 0)}, f[2], len;
        half_drag(c, l0_m, pc, f, &len);
        for (int i = 0; i < 2; ++i) {
            cplx h = pc[i] - kk[i] - f[i];
            if (jac) jac[i][j] = cimag(h) / CSTEP;
            r[i] = creal(h);
        }
    }
    return hypot(r[0], r[1]);
}

/* P = K + F(P) / 2 by Newton from p (in: the start, out: the pull),
 * halving a step that does not lower the residual; 0, or -1 */
static int pull_newton(const lm_ctx_t *c, double l0_m, const double kk[2], double p[2])
{
    double r[2], rn = pull_residual(c, l0_m, kk, p, NULL, r);
    for (int it = 0; it < 200; ++it) {
        cplx jac[2][2];
        (void)pull_residual(c, l0_m, kk, p, jac, r);
        double a = creal(jac[0][0]), b = creal(jac[0][1]), cc = creal(jac[1][0]), d = creal(jac[1][1]);
        double det = a * d - b * cc;
        if (!(fabs(det) > 0)) return -1;
        double dx = -(d * r[0] - b * r[1]) / det, dy = -(-cc * r[0] + a * r[1]) / det, lam = 1.0, rt = rn;
        double pt[2] = {p[0], p[1]};
        for (int ls = 0; ls < 40; ++ls) {
            pt[0] = p[0] + lam * dx, pt[1] = p[1] + lam * dy;
            rt = pull_residual(c, l0_m, kk, pt, NULL, r);
            if (rt < rn) break;
            lam *= 0.5;
        }
        double step = lam * hypot(dx, dy), size = hypot(pt[0], pt[1]);
        if (!(rt < rn)) /* no lower residual along the step: converged to rounding, or stuck */
            return rn <= 1e-12 * size ? 0 : -1;
        p[0] = pt[0], p[1] = pt[1], rn = rt;
        if (step <= 1e-15 * size) return 0;
    }
    return -1;
}

/* the pull K + F/2 for a segment along direction th (radians), and how far
 * it is from pointing along th (the cross product) */
static double pull_along(const lm_ctx_t *c, double l0_m, const double kk[2], double th, double p[2])
{
    cplx pc[2] = {cos(th), sin(th)}, f[2], len;
    half_drag(c, l0_m, pc, f, &len); /* the direction sets the drag; EA's stretch is Newton's */
    p[0] = kk[0] + creal(f[0]), p[1] = kk[1] + creal(f[1]);
    return cos(th) * p[1] - sin(th) * p[0];
}

/* P = K + F(P) / 2 for the segment whose neighbour pulls along dir_prev:
 * Newton from that direction, then from K; if both fail (a long segment
 * whose drag can outweigh K many times: several directions balance), the
 * direction nearest dir_prev at which K + F/2 points along the segment,
 * bracketed on a 1440-step scan of the circle and bisected, then Newton. */
static int node_pull(const lm_ctx_t *c, double l0_m, const double kk[2], double dir_prev, double p[2])
{
    double q[2];
    (void)pull_along(c, l0_m, kk, dir_prev, q);
    p[0] = q[0], p[1] = q[1];
    if (pull_newton(c, l0_m, kk, p) == 0) return 0;
    p[0] = kk[0], p[1] = kk[1];
    if (pull_newton(c, l0_m, kk, p) == 0) return 0;
    const int n = 1440;
    double best = INFINITY, bt = 0;
    double t0 = dir_prev - M_PI, g0 = pull_along(c, l0_m, kk, t0, q);
    for (int i = 1; i <= n; ++i) {
        double t1 = dir_prev - M_PI + 2 * M_PI * i / n, g1 = pull_along(c, l0_m, kk, t1, q);
        if ((g0 < 0) != (g1 < 0)) {
            double a = t0, b = t1, ga = g0;
            for (int k = 0; k < 60; ++k) {
                double mid = 0.5 * (a + b), gm = pull_along(c, l0_m, kk, mid, q);
                if ((gm < 0) == (ga < 0))
                    a = mid, ga = gm;
                else
                    b = mid;
            }
            double th = 0.5 * (a + b);
            (void)pull_along(c, l0_m, kk, th, q);
            if (cos(th) * q[0] + sin(th) * q[1] > 0 && fabs(th - dir_prev) < best) best = fabs(th - dir_prev), bt = th;
        }
        t0 = t1, g0 = g1;
    }
    if (isinf(best)) return -1;
    (void)pull_along(c, l0_m, kk, bt, q);
    p[0] = q[0], p[1] = q[1];
    return pull_newton(c, l0_m, kk, p);
}

static int march(lm_ctx_t *c)
{
    const int N = c->N;
    const tow_config_t *g = &c->m->cfg;
    const double qs = 0.5 * c->m->rho_kgm3 * c->m->tas_mps * c->m->tas_mps;
    double kk[2] = {-(double)g->cd * qs * (double)g->ref_area_m2, -((double)g->mass_kg + c->wn_kg[N]) * G0};
    double x = 0, y = 0, dir = atan2(kk[1], kk[0]);
    for (int k = N; k >= 1; --k) {
        double p[2];
        if (node_pull(c, c->l0_m[k], kk, dir, p) != 0) return -1;
        dir = atan2(p[1], p[0]);
        c->pull_n[2 * (size_t)k] = p[0], c->pull_n[2 * (size_t)k + 1] = p[1];
        cplx pc[2] = {p[0], p[1]}, f[2], len;
        half_drag(c, c->l0_m[k], pc, f, &len);
        c->q[2 * (size_t)(k - 1)] = x, c->q[2 * (size_t)(k - 1) + 1] = y;
        double t = hypot(p[0], p[1]);
        x -= creal(len) * p[0] / t;
        y -= creal(len) * p[1] / t;
        kk[0] = p[0] + creal(f[0]);
        kk[1] = p[1] + creal(f[1]) - c->wn_kg[k - 1] * G0; /* wn_kg[0]: A's, unused */
    }
    for (int k = 1; k <= N; ++k) { /* node 0 is at (x, y): move it to A */
        c->q[2 * (size_t)(k - 1)] -= x;
        c->q[2 * (k - 1) + 1] -= y;
    }
    c->q[2 * (size_t)N] = 0.0; /* no moment at zero incidence */
    return 0;
}

int tow_lm_steady(const tow_lm_t *m, double cable_m, double *xy, double *tension_body_n)
{
    lm_ctx_t c;
    if (ctx_open(m, cable_m, &c) != 0) return -1;
    int rc = march(&c);
    if (rc == 0) {
        if (xy) {
            xy[0] = xy[1] = 0.0;
            memcpy(xy + 2, c.q, 2 * (size_t)c.N * sizeof *xy);
        }
        if (tension_body_n) *tension_body_n = hypot(c.pull_n[2 * (size_t)c.N], c.pull_n[2 * (size_t)c.N + 1]);
    }
    ctx_close(&c);
    return rc;
}

/* ---- eigenvalues ---- */

/* d(half drag)/dP and d(L t)/dP at the pull p of a segment of unstretched
 * length l0 (2 x 2 each, by the complex step) */
static void seg_jac(const lm_ctx_t *c, double l0_m, const double p[2], double jf[2][2], double jl[2][2])
{
    for (int j = 0; j < 2; ++j) {
        cplx pc[2] = {p[0] + (j == 0 ? CSTEP * I : 0), p[1] + (j == 1 ? CSTEP * I : 0)}, f[2], len;
        half_drag(c, l0_m, pc, f, &len);
        cplx ten = csqrt(pc[0] * pc[0] + pc[1] * pc[1]);
        for (int r = 0; r < 2; ++r) {
            jf[r][j] = cimag(f[r]) / CSTEP;
            jl[r][j] = cimag(len * pc[r] / ten) / CSTEP;
        }
    }
}

static void mul2(const double a[2][2], const double b[2][2], double o[2][2])
{
    double t[2][2];
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) t[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
    memcpy(o, t, sizeof t);
}

static int inv2(const double a[2][2], double o[2][2])
{
    double d = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    if (!(fabs(d) > 0)) return -1;
    double t[2][2] = {{a[1][1] / d, -a[0][1] / d}, {-a[1][0] / d, a[0][0] / d}};
    memcpy(o, t, sizeof t);
    return 0;
}

/* The wire's 2 x 2 stiffness at the body, K_w = -d f_w / d r_N, with every
 * other node in equilibrium (the quasi-static wire: the steady shape for
 * the displaced body). The tangent of the march: a change dP of the pull
 * at the body moves each P_k by Pi_k dP, Pi_N = I,
 *     Pi_(k-1) = (I - JF_(k-1))^-1 (I + JF_k) Pi_k      (JF = d(F/2)/dP),
 * the body relative to A by dr_N = sum_k JL_k Pi_k dP (JL = d(L t)/dP),
 * and the wire's force on the body f_w = -P_N + F_N / 2 by (-I + JF_N) dP.
 * Exact for the discrete model; an inextensible wire needs no EA at all. */
static int wire_stiffness(const lm_ctx_t *c, double kw[2][2])
{
    const int N = c->N;
    double pi[2][2] = {{1, 0}, {0, 1}}, sum[2][2] = {{0, 0}, {0, 0}}, jf[2][2], jl[2][2], af[2][2];
    double jf_next[2][2];
    seg_jac(c, c->l0_m[N], &c->pull_n[2 * (size_t)N], jf, jl);
    af[0][0] = jf[0][0] - 1, af[0][1] = jf[0][1], af[1][0] = jf[1][0], af[1][1] = jf[1][1] - 1;
    for (int k = N; k >= 1; --k) {
        double t[2][2];
        mul2(jl, pi, t);
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) sum[i][j] += t[i][j];
        if (k == 1) break;
        seg_jac(c, c->l0_m[k - 1], &c->pull_n[2 * (size_t)(k - 1)], jf_next, jl);
        double ip[2][2] = {{1 + jf[0][0], jf[0][1]}, {jf[1][0], 1 + jf[1][1]}};
        double im[2][2] = {{1 - jf_next[0][0], -jf_next[0][1]}, {-jf_next[1][0], 1 - jf_next[1][1]}};
        if (inv2(im, im) != 0) return -1;
        mul2(ip, pi, pi);
        mul2(im, pi, pi);
        memcpy(jf, jf_next, sizeof jf);
    }
    /* dr_N = sum dP (r_N = r_0 + sum L_k t_k), df_w = af dP: K_w = -af sum^-1 */
    if (inv2(sum, sum) != 0) return -1;
    mul2(af, sum, kw);
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) kw[i][j] = -kw[i][j];
    return 0;
}

/* Quasi-static drag: the wire's nodes carry no inertia and no velocity
 * drag, so the body feels the wire only through K_w (wire_stiffness); with
 * the body's own derivatives (complex step of body_forces), the 6 x 6
 * first-order matrix of M q'' + C q' + K q = 0 in x, y, theta, to dgeev. */
static int eig_quasi_static(lm_ctx_t *c, double complex *lam, int cap, int *count)
{
    double kw[2][2], kb[3][3] = {{0}}, cb[3][3];
    if (wire_stiffness(c, kw) != 0) return -1;
    for (int j = 0; j < 4; ++j) { /* columns: theta, then vx, vy, theta' */
        cplx fb[3];
        body_forces(c, j == 0 ? CSTEP * I : 0, j == 1 ? CSTEP * I : 0, j == 2 ? CSTEP * I : 0,
                    j == 3 ? CSTEP * I : 0, fb);
        for (int r = 0; r < 3; ++r) {
            double d = -cimag(fb[r]) / CSTEP;
            if (j == 0)
                kb[r][2] = d;
            else
                cb[r][j - 1] = d;
        }
    }
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) kb[i][j] += kw[i][j];
    const double mass[3] = {(double)c->m->cfg.mass_kg, (double)c->m->cfg.mass_kg,
                            (double)c->m->cfg.pitch_inertia_kgm2};
    double a6[36] = {0}, wr[6], wi[6], vl[1], vr[1];
    for (int i = 0; i < 3; ++i) {
        a6[(3 + i) * 6 + i] = 1.0; /* column-major: row i, column 3 + i */
        for (int j = 0; j < 3; ++j) {
            a6[j * 6 + (3 + i)] = -kb[i][j] / mass[i];
            a6[(3 + j) * 6 + (3 + i)] = -cb[i][j] / mass[i];
        }
    }
    if (LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', 6, a6, 6, wr, wi, vl, 1, vr, 1) != 0) return -1;
    int k = 0;
    for (int i = 0; i < 6 && k < cap; ++i) lam[k++] = (wr[i] + wi[i] * I) * c->sc.tau0_s;
    *count = k;
    return 0;
}

/* The mass on each coordinate (n of them): the wire's lumped at each node,
 * the body's added at node N, its pitch inertia on theta. */
static void node_masses(const lm_ctx_t *c, double *mass)
{
    const int N = c->N;
    for (int k = 1; k <= N; ++k) mass[2 * (size_t)(k - 1)] = mass[2 * (size_t)(k - 1) + 1] = c->wi_kg[k];
    mass[2 * (size_t)(N - 1)] += (double)c->m->cfg.mass_kg;
    mass[2 * (size_t)(N - 1) + 1] += (double)c->m->cfg.mass_kg;
    mass[2 * (size_t)N] = (double)c->m->cfg.pitch_inertia_kgm2;
}

/* The pencil: every node keeps its coordinates (full drag, or a heavy wire
 * with quasi-static drag), with its mass (if any) and the drag of its
 * velocity (full drag; quasi-static drag has the body's only). State
 * z = [q; v of the coordinates with mass]; E z' = A z with, for each
 * coordinate with mass, q' = v, and for every coordinate
 * M v' + C_(massless) q' = -K q - C_(with mass) v. dggev; the infinite
 * eigenvalues (massless coordinates no drag acts on: along a light wire)
 * are dropped. share (may be NULL): each mode's body share (mode_share). */
static int eig_pencil(lm_ctx_t *c, double complex *lam, double *share, int cap, int *count)
{
    const int n = c->n;
    double *mass = calloc((size_t)n, sizeof *mass);
    int *vi = malloc((size_t)n * sizeof *vi); /* index of v_j in z, or -1 */
    if (!mass || !vi) {
        free(mass);
        free(vi);
        return -1;
    }
    node_masses(c, mass);
    int nm = 0;
    for (int j = 0; j < n; ++j) vi[j] = mass[j] > 0 ? n + nm++ : -1;
    const int ns = n + nm;
    double *E = calloc((size_t)ns * ns, sizeof *E), *A = calloc((size_t)ns * ns, sizeof *A);
    double *ar = malloc(3 * (size_t)ns * sizeof *ar);
    if (!E || !A || !ar) {
        free(mass), free(vi), free(E), free(A), free(ar);
        return -1;
    }
    double *ai = ar + ns, *be = ai + ns;
    jac_band(c, c->q, NULL, 0, c->jb);
    jac_band(c, c->q, NULL, 1, c->jv);
#define AT(Mx, r, col) Mx[(size_t)(col) * ns + (r)]
    int row = 0;
    for (int j = 0; j < n; ++j)
        if (vi[j] >= 0) { /* q_j' = v_j */
            AT(E, row, j) = 1.0;
            AT(A, row, vi[j]) = 1.0;
            ++row;
        }
    for (int i = 0; i < n; ++i, ++row) {
        if (vi[i] >= 0) AT(E, row, vi[i]) = mass[i];
        for (int k = i - BAND; k <= i + BAND; ++k) {
            if (k < 0 || k >= n) continue;
            double K = -band_at(c->jb, i, k), C = -band_at(c->jv, i, k);
            AT(A, row, k) = -K;
            if (vi[k] >= 0)
                AT(A, row, vi[k]) += -C;
            else
                AT(E, row, k) += C;
        }
    }
#undef AT
    double vl[1], vr[1];
    int rc = LAPACKE_dggev(LAPACK_COL_MAJOR, 'N', 'N', ns, A, ns, E, ns, ar, ai, be, vl, 1, vr, 1) == 0 ? 0 : -1;
    int k = 0;
    if (rc == 0) {
        /* a finite eigenvalue of this pencil is at most the fastest
         * physical rate: the stiffest segment over the lightest damping */
        for (int i = 0; i < ns && k < cap; ++i) {
            double mag = hypot(ar[i], ai[i]);
            if (!(fabs(be[i]) > 1e-9 * mag)) continue;
            const double complex ls = (ar[i] + ai[i] * I) / be[i]; /* 1/s */
            if (share) share[k] = mode_share(c, mass, ls);
            lam[k++] = ls * c->sc.tau0_s;
        }
    }
    *count = k;
    free(mass), free(vi), free(E), free(A), free(ar);
    return rc;
}

/* The body's share of the kinetic energy of the mode of eigenvalue lam_s
 * (1/s): its vector q from (lam^2 M - lam J_v - J_q) q = 0 by two steps of
 * inverse iteration at a shift of 1e-9 |lam| (a banded complex LU, O(N)),
 * then m (|q_x|^2 + |q_y|^2) + B |q_theta|^2 at the body over the sum of
 * mass_j |q_j|^2 (the velocities are lam q: |lam|^2 cancels). c->jb and
 * c->jv hold the Jacobians. NAN when the solve fails. */
static double mode_share(const lm_ctx_t *c, const double *mass, double complex lam_s)
{
    const int n = c->n, N = c->N, ld = 3 * BAND + 1;
    double complex *ab = malloc((size_t)n * ld * sizeof *ab), *x = malloc((size_t)n * sizeof *x);
    lapack_int *ipiv = malloc((size_t)n * sizeof *ipiv);
    double sh = NAN;
    if (!ab || !x || !ipiv) goto out;
    const double mag = cabs(lam_s) > 0 ? cabs(lam_s) : 1.0;
    const double complex mu = lam_s + 1e-9 * mag * (0.6 + 0.8 * I);
    for (int j = 0; j < n; ++j) x[j] = 1.0 + 0.1 * j / n;
    for (int it = 0; it < 2; ++it) {
        memset(ab, 0, (size_t)n * ld * sizeof *ab);
        for (int j = 0; j < n; ++j)
            for (int r = j - BAND; r <= j + BAND; ++r) {
                if (r < 0 || r >= n) continue;
                double complex q = -band_at(c->jb, r, j) - mu * band_at(c->jv, r, j);
                if (r == j) q += mu * mu * mass[j];
                ab[(size_t)j * ld + (2 * BAND + r - j)] = q;
            }
        if (LAPACKE_zgbsv(LAPACK_COL_MAJOR, n, BAND, BAND, 1, ab, ld, ipiv, x, n) != 0) goto out;
        double nx = 0;
        for (int j = 0; j < n; ++j) nx = fmax(nx, cabs(x[j]));
        if (!(nx > 0 && isfinite(nx))) goto out;
        for (int j = 0; j < n; ++j) x[j] /= nx;
    }
    double tot = 0;
    for (int j = 0; j < n; ++j) tot += mass[j] * creal(x[j] * conj(x[j]));
    const size_t bx = 2 * (size_t)(N - 1), th = 2 * (size_t)N;
    const double body = (double)c->m->cfg.mass_kg * creal(x[bx] * conj(x[bx]) + x[bx + 1] * conj(x[bx + 1])) +
                        (double)c->m->cfg.pitch_inertia_kgm2 * creal(x[th] * conj(x[th]));
    sh = tot > 0 ? body / tot : 1.0;
out:
    free(ab), free(x), free(ipiv);
    return sh;
}

int tow_lm_eig(const tow_lm_t *m, double cable_m, double complex *lam, double *share, int cap, int *count)
{
    lm_ctx_t c;
    *count = 0;
    if (ctx_open(m, cable_m, &c) != 0) return -1;
    int rc = march(&c);
    if (rc == 0) {
        if (schur(m)) {
            rc = eig_quasi_static(&c, lam, cap, count);
            if (share)
                for (int i = 0; i < *count; ++i) share[i] = 1.0; /* the wire has no mass: the body has it all */
        } else {
            rc = eig_pencil(&c, lam, share, cap, count);
        }
    }
    ctx_close(&c);
    return rc;
}

double tow_lm_growth_of(const tow_lm_t *m, const double complex *lam, const double *share, int n,
                        double *wire_growth)
{
    const double split = tow_lm_body_share(m);
    double g = -INFINITY, gw = -INFINITY;
    for (int i = 0; i < n; ++i) {
        double re = creal(lam[i]);
        if (m->drag == TOW_LM_FULL) {
            if (fabs(re) <= NEUTRAL * cabs(lam[i])) continue;
            if (share && share[i] < split) gw = fmax(gw, re); /* reported, and judged: drag damps it */
            g = fmax(g, re);
        } else if (share && !(share[i] >= split)) {
            if (fabs(re) > NEUTRAL * cabs(lam[i])) gw = fmax(gw, re); /* the axial waves' rounding left out */
        } else {
            g = fmax(g, re);
        }
    }
    if (wire_growth) *wire_growth = gw;
    return g;
}

double tow_lm_growth(const tow_lm_t *m, double cable_m)
{
    int cap = 2 * (2 * m->segments + 1) + 8, n = 0;
    double complex *lam = malloc((size_t)cap * sizeof *lam);
    const bool split = m->drag == TOW_LM_QUASI_STATIC && tow_lm_wire_inertia(m);
    double *share = split ? malloc((size_t)cap * sizeof *share) : NULL;
    double g = NAN;
    if (lam && (share || !split) && tow_lm_eig(m, cable_m, lam, share, cap, &n) == 0) {
        g = tow_lm_growth_of(m, lam, share, n, NULL);
        for (int i = 0; share && i < n; ++i)
            if (isnan(share[i])) g = NAN; /* a mode that cannot be told: no verdict */
    }
    free(lam);
    free(share);
    return g;
}

/* ---- time domain ---- */

/* q'' = M^-1 f(q, q') as a first-order system: d = (v, a) of z = (q, v) */
static void rhs(const lm_ctx_t *c, const double *mass, const double *z, cplx *qq, cplx *ff, double *d)
{
    const int n = c->n;
    for (int j = 0; j < n; ++j) qq[j] = z[j], qq[n + j] = z[n + j];
    forces(c, qq, qq + n, ff);
    for (int j = 0; j < n; ++j) {
        d[j] = z[n + j];
        d[n + j] = creal(ff[j]) / mass[j];
    }
}

int tow_lm_integrate(const tow_lm_t *m, double cable_m, double tau_end, double amp_m, double *growth_tau,
                     double *dt_tau)
{
    lm_ctx_t c;
    *growth_tau = NAN;
    if (!tow_lm_wire_inertia(m) || !(tau_end > 0) || !(amp_m > 0)) return -1;
    if (ctx_open(m, cable_m, &c) != 0) return -1;
    int rc = march(&c);
    const int n = c.n, N = c.N;
    double *mass = calloc((size_t)n, sizeof *mass), *z = calloc(2 * (size_t)n, sizeof *z);
    double *k = calloc(8 * (size_t)n, sizeof *k), *q0 = calloc((size_t)n, sizeof *q0);
    cplx *qq = calloc(3 * (size_t)n, sizeof *qq);
    if (!mass || !z || !k || !q0 || !qq) rc = -1;
    if (rc == 0) {
        double l_min = INFINITY, m_min = INFINITY;
        for (int j = 1; j <= N; ++j) {
            l_min = fmin(l_min, c.l0_m[j]);
            m_min = fmin(m_min, c.wi_kg[j]);
        }
        node_masses(&c, mass);
        /* the fastest mode: a node between two axial springs EA / l */
        const double w_max = 2.0 * sqrt(c.ea_n / l_min / m_min);
        const double dt = 0.5 / w_max, t_end = tau_end * c.sc.tau0_s;
        const long steps = (long)ceil(t_end / dt);
        memcpy(q0, c.q, (size_t)n * sizeof *q0);
        memcpy(z, c.q, (size_t)n * sizeof *z);
        z[2 * (size_t)(N - 1) + 1] += amp_m; /* the body displaced upward, at rest */
        /* ln of the distance from the steady state, sampled; fitted over
         * the second half of the run, which ends at tau_end or when the
         * distance has grown 1000 times (still linear: amp_m small) */
        const long cap = steps / 8 + 2;
        double *lx = calloc((size_t)cap, sizeof *lx), *ly = calloc((size_t)cap, sizeof *ly);
        long ns = 0;
        double n0 = -1.0;
        if (!lx || !ly) rc = -1;
        const size_t n2 = 2 * (size_t)n;
        double *k1 = k, *k2 = k + n2, *k3 = k + 2 * n2, *k4 = k + 3 * n2;
        double *zt = calloc(2 * (size_t)n, sizeof *zt);
        if (!zt) rc = -1;
        for (long i = 0; i < steps && rc == 0; ++i) {
            rhs(&c, mass, z, qq, qq + n2, k1);
            for (int j = 0; j < 2 * n; ++j) zt[j] = z[j] + 0.5 * dt * k1[j];
            rhs(&c, mass, zt, qq, qq + n2, k2);
            for (int j = 0; j < 2 * n; ++j) zt[j] = z[j] + 0.5 * dt * k2[j];
            rhs(&c, mass, zt, qq, qq + n2, k3);
            for (int j = 0; j < 2 * n; ++j) zt[j] = z[j] + dt * k3[j];
            rhs(&c, mass, zt, qq, qq + n2, k4);
            for (int j = 0; j < 2 * n; ++j) z[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            /* the body's displacement: x, y and L_ref theta (the wire's own
             * fast waves, which the kink of the start excites, left out) */
            const size_t bx = 2 * (size_t)(N - 1);
            const double ex = z[bx] - q0[bx], ey = z[bx + 1] - q0[bx + 1];
            const double et = (double)m->cfg.ref_length_m * (z[2 * (size_t)N] - q0[2 * (size_t)N]);
            const double nrm = ex * ex + ey * ey + et * et;
            if (!isfinite(nrm)) rc = -1;
            if (n0 < 0) n0 = nrm;
            if (i % 8 == 0 && ns < cap) lx[ns] = (double)i * dt / c.sc.tau0_s, ly[ns++] = 0.5 * log(nrm);
            if (nrm > 1e6 * n0) break; /* grown 1000 times */
        }
        free(zt);
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        long cnt = 0;
        for (long i = ns / 2; i < ns; ++i, ++cnt) sx += lx[i], sy += ly[i], sxx += lx[i] * lx[i], sxy += lx[i] * ly[i];
        if (rc == 0 && cnt > 2) *growth_tau = ((double)cnt * sxy - sx * sy) / ((double)cnt * sxx - sx * sx);
        free(lx), free(ly);
        if (dt_tau) *dt_tau = dt / c.sc.tau0_s;
    }
    free(mass), free(z), free(k), free(q0), free(qq);
    ctx_close(&c);
    return rc;
}

/* ---- the limit ---- */

/* The last crossing into stability as ln s falls from u_hi to u_lo, on
 * scan_points, then Illinois on the growth to 1e-13 in ln s: into *s_min_m
 * (NAN: stable at every point; INFINITY: unstable at u_hi). 0, or -1. */
static int limit_scan(const tow_lm_t *m, double u_lo, double u_hi, int scan_points, double *s_min_m)
{
    *s_min_m = NAN;
    double g_prev = tow_lm_growth(m, exp(u_hi));
    if (isnan(g_prev)) return -1;
    if (g_prev > 0) {
        *s_min_m = INFINITY;
        return 0;
    }
    double u_prev = u_hi;
    for (int i = 1; i <= scan_points; ++i) {
        double u = u_hi + (u_lo - u_hi) * i / scan_points, g = tow_lm_growth(m, exp(u));
        if (isnan(g)) return -1;
        if (g > 0) { /* unstable at u, stable at u_prev: Illinois on g(u) */
            double a = u, ga = g, b = u_prev, gb = g_prev;
            int side = 0;
            for (int it = 0; it < 200 && fabs(b - a) > 1e-13; ++it) {
                double x = (a * gb - b * ga) / (gb - ga);
                if (!(x > fmin(a, b) && x < fmax(a, b))) x = 0.5 * (a + b);
                double gx = tow_lm_growth(m, exp(x));
                if (isnan(gx)) return -1;
                if (gx > 0) {
                    a = x, ga = gx;
                    if (side == -1) gb *= 0.5;
                    side = -1;
                } else {
                    b = x, gb = gx;
                    if (side == 1) ga *= 0.5;
                    side = 1;
                }
            }
            *s_min_m = exp(b); /* the stable side */
            return 0;
        }
        u_prev = u, g_prev = g;
    }
    return 0;
}

/* the range of ln s the limit is sought in; 1 when it is empty */
static int limit_range(const tow_lm_t *m, double *u_lo, double *u_hi)
{
    tow_lm_scale_t sc;
    tow_lm_scale(m, &sc);
    double top = 300.0 * sc.c_m; /* a heavy wire: up to the advisory's light-wire limit of s_max */
    if (m->wire_mass_per_m_kg > 0)
        top = fmin(top, (double)m->cfg.light_wire_fraction * (double)m->cfg.mass_kg / m->wire_mass_per_m_kg);
    *u_hi = log(top), *u_lo = log(0.3 * sc.c_m);
    return *u_hi > *u_lo ? 0 : 1; /* 1: the wire is beyond that limit from sigma 0.3 on */
}

int tow_lm_limit(const tow_lm_t *m, int scan_points, double *s_min_m)
{
    double u_lo, u_hi;
    *s_min_m = NAN;
    if (tow_lm_check(m) != 0 || scan_points < 2) return -1;
    if (limit_range(m, &u_lo, &u_hi) != 0) return 1;
    return limit_scan(m, u_lo, u_hi, scan_points, s_min_m);
}

int tow_lm_limit_richardson(const tow_lm_t *m, int scan_points, double lv[3], double *s_min_m)
{
    tow_lm_t k = *m;
    double u_lo, u_hi;
    lv[0] = lv[1] = lv[2] = *s_min_m = NAN;
    if (tow_lm_check(m) != 0 || scan_points < 2) return -1;
    if (limit_range(m, &u_lo, &u_hi) != 0) return 1;
    const int first = tow_lm_richardson_first(m->segments);
    for (int l = first; l < 3; ++l) {
        k.segments = m->segments >> (2 - l);
        int rc = -1;
        if (l > first && isfinite(lv[l - 1])) { /* near the coarser limit first */
            const double c = log(lv[l - 1]), lo = fmax(u_lo, c - LIMIT_BRACKET), hi = fmin(u_hi, c + LIMIT_BRACKET);
            rc = limit_scan(&k, lo, hi, 8, &lv[l]);
            if (rc == 0 && !(isfinite(lv[l]) && lv[l] < exp(hi))) rc = 1; /* no crossing inside: the whole range */
        }
        if (rc != 0) rc = limit_scan(&k, u_lo, u_hi, scan_points, &lv[l]);
        if (rc != 0) return rc;
    }
    *s_min_m = lv[2];
    if (isfinite(lv[1]) && isfinite(lv[2]) && (first == 1 || isfinite(lv[0])))
        *s_min_m = tow_lm_richardson(lv[0], lv[1], lv[2]);
    return 0;
}

int tow_lm_richardson_first(int segments) { return segments / 4 >= TOW_LM_SEGMENTS_MIN ? 0 : 1; }

double tow_lm_richardson(double v4, double v2, double v1)
{
    double r1 = v1 + (v1 - v2) / 3.0; /* N^-2 */
    if (isnan(v4)) return r1;
    double r2 = v2 + (v2 - v4) / 3.0;
    return r1 + (r1 - r2) / 15.0; /* N^-4 */
}

/* ---- modes ---- */

int tow_lm_sextic_roots(const tow_lm_t *m, double cable_m, double complex roots[6], const char *names[6])
{
    ref_chain_t ch;
    ref_wire_t w;
    double c7[7];
    if (ref_chain(&m->cfg, cable_m, m->tas_mps, m->rho_kgm3, &ch) != 0 ||
        ref_wire_from_sigma(ch.phi_rad, ch.sigma, &w) != 0)
        return -1;
    ref_sextic39(&w, &ch.body, c7);
    double a6[36] = {0}, wr[6], wi[6], vl[1], vr[1];
    for (int i = 0; i < 6; ++i) a6[i * 6 + 0] = -c7[5 - i] / c7[6]; /* first row */
    for (int i = 1; i < 6; ++i) a6[(i - 1) * 6 + i] = 1.0;
    if (LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', 6, a6, 6, wr, wi, vl, 1, vr, 1) != 0) return -1;
    static const char *const nm[3] = {"pendulum", "bowing", "pitching"};
    const double om[3] = {sqrt(w.A), sqrt(w.B), sqrt(ch.body.mu_mw)};
    int up[6] = {0}, nu = 0;
    for (int i = 0; i < 6; ++i) {
        roots[i] = wr[i] + wi[i] * I;
        names[i] = "real";
        if (wi[i] > 0 && nu < 3) up[nu++] = i;
    }
    /* the assignment of names to the upper roots with the least sum of
     * |Im - omega| (at most 3! orders) */
    static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    double best = INFINITY;
    int bp = 0;
    for (int p = 0; p < 6; ++p) {
        double s = 0;
        for (int k = 0; k < nu; ++k) s += fabs(wi[up[k]] - om[perm[p][k]]);
        if (s < best) best = s, bp = p;
    }
    for (int k = 0; k < nu; ++k) {
        names[up[k]] = nm[perm[bp][k]];
        for (int j = 0; j < 6; ++j) /* its conjugate */
            if (j != up[k] && wr[j] == wr[up[k]] && wi[j] == -wi[up[k]]) names[j] = names[up[k]];
    }
    return 0;
}

void tow_lm_name_modes(const tow_lm_t *m, const double complex *lam, const double *share, int n,
                       const double complex ref39[6], const char *const ref_names[6], const char **name)
{
    const double split = tow_lm_body_share(m);
    int taken[6] = {0};
    for (int i = 0; i < n; ++i) name[i] = "wire";
    if (share) /* the body's modes that no root of (39) names (a heavy wire's mixed modes) */
        for (int i = 0; i < n; ++i)
            if (share[i] >= split) name[i] = "body";
    /* greedy: the closest (eigenvalue, root) pair first, each used once;
     * only upper-half or real roots, conjugates named after */
    for (int round = 0; round < 6; ++round) {
        double best = INFINITY;
        int bi = -1, bj = -1;
        for (int j = 0; j < 6; ++j) {
            if (taken[j] || cimag(ref39[j]) < 0) continue;
            for (int i = 0; i < n; ++i) {
                if (strcmp(name[i], share ? "body" : "wire") != 0 || cimag(lam[i]) < 0) continue;
                if ((cimag(ref39[j]) == 0) != (fabs(cimag(lam[i])) <= 1e-12 * cabs(lam[i]))) continue;
                double d = cabs(lam[i] - ref39[j]);
                if (d < best) best = d, bi = i, bj = j;
            }
        }
        if (bi < 0) break;
        taken[bj] = 1;
        name[bi] = ref_names[bj];
        for (int i = 0; i < n; ++i)
            if (i != bi && cimag(lam[bi]) != 0 && strcmp(name[i], share ? "body" : "wire") == 0 &&
                cabs(lam[i] - conj(lam[bi])) <= 1e-9 * cabs(lam[bi]))
                name[i] = ref_names[bj];
    }
}

/* ---- flight: the model in time under gusts ----
 * HHT-alpha (Hilber, Hughes and Taylor 1977) on M q'' = f(q, q', gust):
 *     M a1 = (1 + alpha) f(q1, v1) - alpha f(q0, v0),
 *     q1 = q0 + h v0 + h^2 ((1/2 - beta) a0 + beta a1),
 *     v1 = v0 + h ((1 - gamma) a0 + gamma a1),
 * gamma = 1/2 - alpha, beta = (1 - alpha)^2 / 4: second order, unconditionally
 * stable, damping the wire's fast axial waves and the massless nodes'
 * algebraic motion while the body's slow modes keep their damping (the
 * numerical damping ratio is O((w h)^3)). q1 by Newton on the residual with
 * the banded Jacobian M / (beta h^2) - (1 + alpha)(K + gamma / (beta h) C)
 * (complex step; LAPACK dgbtrf, dgbtrs), refreshed while Newton is slow. */

#define HHT_ALPHA (-0.05)
#define FLY_NEWTON_MAX 40
#define FLY_TOL_M 1e-10 /* Newton's last correction, m (rad on theta) */
#define FLY_HALVINGS 6  /* a step Newton cannot take is taken in halves, down to h / 64 */

struct tow_lm_flight {
    tow_lm_t m; /* a copy; c.m points to it */
    lm_ctx_t c;
    double h_s, h_now, h_last; /* the flight's step; the one being taken (a part of it when
                                * halved); the last one taken (q_prev to q) */
    double *mass, *q, *v, *a, *f0, *qn, *vn, *an, *f1, *r, *qsum, *gust, *ab, *q_steady, *q_prev, *step;
    double *g_start, *g_end; /* a step's gusts at its start and end (2 (N + 1) each, in the save block) */
    double *save;  /* the state (q, v, a, f0, q_prev) at a part's start (5 n) */
    cplx *cc; /* 3 n: q, v, f for a force evaluation */
    lapack_int *ipiv;
    double l0sum_m; /* the first segment's unstretched length summed over the steps */
    double *l0_base, scale; /* the segments' unstretched lengths at the start (N + 1); the reel's factor on them */
    long nsum, newton, jacobians;
};

/* f(q, v) at the current gusts into out (real) */
static void fly_forces(tow_lm_flight_t *F, const double *q, const double *v, double *out)
{
    const int n = F->c.n;
    for (int j = 0; j < n; ++j) F->cc[j] = q[j], F->cc[n + j] = v[j];
    forces(&F->c, F->cc, F->cc + n, F->cc + 2 * (size_t)n);
    for (int j = 0; j < n; ++j) out[j] = creal(F->cc[2 * n + j]);
}

void tow_lm_flight_close(tow_lm_flight_t *F)
{
    if (!F) return;
    ctx_close(&F->c);
    free(F->mass), free(F->cc), free(F->ipiv), free(F->ab), free(F->save), free(F->l0_base);
    free(F);
}

tow_lm_flight_t *tow_lm_flight_open(const tow_lm_t *m, double cable_m, double h_s)
{
    if (m->drag == TOW_LM_QUASI_STATIC && tow_lm_wire_inertia(m)) return NULL; /* undamped wire modes */
    if (!(h_s > 0 && h_s <= 0.1)) return NULL;
    tow_lm_flight_t *F = calloc(1, sizeof *F);
    if (!F) return NULL;
    F->m = *m;
    if (m->drag == TOW_LM_QUASI_STATIC) F->m.pencil = true; /* every node keeps its coordinates */
    if (ctx_open(&F->m, cable_m, &F->c) != 0 || march(&F->c) != 0) {
        tow_lm_flight_close(F);
        return NULL;
    }
    const int n = F->c.n, N = F->c.N;
    F->mass = calloc(14 * (size_t)n + 2 * ((size_t)N + 1), sizeof *F->mass);
    F->cc = calloc(3 * (size_t)n, sizeof *F->cc);
    F->ipiv = calloc((size_t)n, sizeof *F->ipiv);
    F->ab = calloc((size_t)n * (3 * BAND + 1), sizeof *F->ab);
    F->save = calloc(5 * (size_t)n + 4 * ((size_t)N + 1), sizeof *F->save);
    F->l0_base = calloc((size_t)N + 1, sizeof *F->l0_base);
    if (!F->mass || !F->cc || !F->ipiv || !F->ab || !F->save || !F->l0_base) {
        tow_lm_flight_close(F);
        return NULL;
    }
    double *p = F->mass + n;
    double **arr[] = {&F->q, &F->v, &F->a, &F->f0, &F->qn, &F->vn, &F->an, &F->f1, &F->r, &F->qsum, &F->q_steady, &F->q_prev};
    for (size_t k = 0; k < sizeof arr / sizeof arr[0]; ++k, p += n) *arr[k] = p;
    F->gust = p, F->step = p + 2 * ((size_t)N + 1);
    F->g_start = F->save + 5 * (size_t)n, F->g_end = F->g_start + 2 * ((size_t)N + 1);
    node_masses(&F->c, F->mass);
    memcpy(F->q, F->c.q, (size_t)n * sizeof *F->q);
    memcpy(F->q_steady, F->c.q, (size_t)n * sizeof *F->q);
    memcpy(F->q_prev, F->c.q, (size_t)n * sizeof *F->q);
    F->h_s = F->h_now = F->h_last = h_s;
    memcpy(F->l0_base, F->c.l0_m, ((size_t)N + 1) * sizeof *F->l0_base);
    F->scale = 1.0;
    F->c.gust = F->gust;
    fly_forces(F, F->q, F->v, F->f0); /* the steady state's: 0 up to its rounding */
    return F;
}

/* the Newton matrix at (qn, vn) into F->ab, factored; 0 or -1 */
static int fly_jacobian(tow_lm_flight_t *F)
{
    const int n = F->c.n, ld = 3 * BAND + 1;
    const double al = HHT_ALPHA, be = 0.25 * (1 - al) * (1 - al), ga = 0.5 - al, h = F->h_now;
    jac_band(&F->c, F->qn, F->vn, 0, F->c.jb);
    jac_band(&F->c, F->qn, F->vn, 1, F->c.jv);
    memset(F->ab, 0, (size_t)n * ld * sizeof *F->ab);
    for (int j = 0; j < n; ++j)
        for (int r = j - BAND; r <= j + BAND; ++r) {
            if (r < 0 || r >= n) continue;
            double J = -(1 + al) * (band_at(F->c.jb, r, j) + ga / (be * h) * band_at(F->c.jv, r, j));
            if (r == j) J += F->mass[j] / (be * h * h);
            F->ab[(size_t)j * ld + (2 * BAND + r - j)] = J;
        }
    ++F->jacobians;
    return LAPACKE_dgbtrf(LAPACK_COL_MAJOR, n, n, BAND, BAND, F->ab, ld, F->ipiv) == 0 ? 0 : -1;
}

/* the HHT residual at trial positions qt (its an, vn and f1 with it) into
 * F->r, negated; its largest magnitude */
static double fly_residual(tow_lm_flight_t *F, const double *qt)
{
    const int n = F->c.n;
    const double al = HHT_ALPHA, be = 0.25 * (1 - al) * (1 - al), ga = 0.5 - al, h = F->h_now;
    double big = 0;
    for (int j = 0; j < n; ++j) {
        F->an[j] = (qt[j] - F->q[j] - h * F->v[j] - h * h * (0.5 - be) * F->a[j]) / (be * h * h);
        F->vn[j] = F->v[j] + h * ((1 - ga) * F->a[j] + ga * F->an[j]);
    }
    fly_forces(F, qt, F->vn, F->f1);
    for (int j = 0; j < n; ++j) {
        F->r[j] = -(F->mass[j] * F->an[j] - (1 + al) * F->f1[j] + al * F->f0[j]);
        big = fmax(big, fabs(F->r[j]));
    }
    return isfinite(big) ? big : INFINITY;
}

/* Newton's correction from qn (F->r its residual, r_big the largest),
 * halved until the residual falls (at most 20 times: Armijo's rule on the
 * largest component); qn moved, F->r the new residual. The correction's
 * largest component taken, or -1 when none lowers the residual. */
static double fly_correct(tow_lm_flight_t *F, double *r_big)
{
    const int n = F->c.n;
    double *step = F->step;
    memcpy(step, F->r, (size_t)n * sizeof *step);
    if (LAPACKE_dgbtrs(LAPACK_COL_MAJOR, 'N', n, BAND, BAND, 1, F->ab, 3 * BAND + 1, F->ipiv, step, n) != 0)
        return -1;
    double d = 0;
    for (int j = 0; j < n; ++j) d = fmax(d, fabs(step[j]));
    if (!isfinite(d)) return -1;
    for (int bt = 0; bt < 20; ++bt) {
        const double lam = ldexp(1.0, -bt);
        for (int j = 0; j < n; ++j) F->qn[j] += bt ? -lam * step[j] : step[j]; /* from qn + 2 lam step */
        const double rb = fly_residual(F, F->qn);
        if (rb <= (1 - 1e-4 * lam) * *r_big || d * lam <= FLY_TOL_M) {
            *r_big = rb;
            return d * lam;
        }
    }
    return -1;
}

/* one HHT step of F->h_now with the gusts and the first segment's length
 * in force: 0, or -1 (Newton failed; the state is then not the step's start) */
static int fly_try(tow_lm_flight_t *F)
{
    const int n = F->c.n;
    const double h = F->h_now;
    /* the predictor: a massless coordinate's velocity and acceleration are
     * no state (only the recursion's, which rings), so its guess is the
     * line through its last two positions */
    const double ext = h / F->h_last;
    for (int j = 0; j < n; ++j)
        F->qn[j] = F->mass[j] > 0 ? F->q[j] + h * F->v[j] + 0.5 * h * h * F->a[j]
                                  : F->q[j] + ext * (F->q[j] - F->q_prev[j]);
    double r_big = fly_residual(F, F->qn), d_prev = INFINITY, d_prev2 = INFINITY;
    for (int it = 0; it < FLY_NEWTON_MAX; ++it) {
        int fresh = it == 0 || !(d_prev < 0.1 * d_prev2); /* a new matrix per step, and when Newton is slow */
        if (fresh && fly_jacobian(F) != 0) return -1;
        double d = fly_correct(F, &r_big);
        if (!(d >= 0) && !fresh) { /* no descent along an old matrix's direction: a new one */
            if (fly_jacobian(F) != 0) return -1;
            d = fly_correct(F, &r_big);
        }
        ++F->newton;
        if (!(d >= 0)) return -1;
        if (d <= FLY_TOL_M) { /* F->an, F->vn, F->f1 are qn's (fly_residual) */
            memcpy(F->f0, F->f1, (size_t)n * sizeof *F->f0);
            memcpy(F->q_prev, F->q, (size_t)n * sizeof *F->q);
            F->h_last = h;
            memcpy(F->q, F->qn, (size_t)n * sizeof *F->q);
            memcpy(F->v, F->vn, (size_t)n * sizeof *F->v);
            memcpy(F->a, F->an, (size_t)n * sizeof *F->a);
            return 0;
        }
        d_prev2 = d_prev, d_prev = d;
    }
    return -1;
}

/* the step of h_s from the gusts g0 and the length l0a to g1 and l0b, in
 * parts: each part tried whole, and one Newton cannot take halved (the
 * gusts and the length linear across the step), down to h_s / 2^FLY_HALVINGS;
 * after a part taken, the next may be twice as long. 0 or -1. */
static int fly_advance(tow_lm_flight_t *F, const double *g0, const double *g1, double l0a, double l0b, double sa,
                       double sb)
{
    const int n = F->c.n, ng = 2 * (F->c.N + 1);
    const double h = F->h_s, frac_min = ldexp(1.0, -FLY_HALVINGS);
    double *keep[5] = {F->q, F->v, F->a, F->f0, F->q_prev};
    double p = 0.0, frac = 1.0;
    int rc = 0;
    while (p < 1.0 && rc == 0) {
        if (frac > 1.0 - p) frac = 1.0 - p;
        const double pe = p + frac;
        for (int j = 0; j < ng; ++j) F->gust[j] = g0[j] + pe * (g1[j] - g0[j]);
        F->c.l0_m[1] = l0a + pe * (l0b - l0a);
        for (int k = 2; k <= F->c.N; ++k) F->c.l0_m[k] = F->l0_base[k] * (sa + pe * (sb - sa));
        F->h_now = frac * h;
        for (int k = 0; k < 5; ++k) memcpy(F->save + (size_t)k * n, keep[k], (size_t)n * sizeof *F->save);
        const double h_last = F->h_last;
        if (fly_try(F) == 0) {
            p = pe;
            if (frac < 1.0) frac *= 2.0;
            continue;
        }
        for (int k = 0; k < 5; ++k) memcpy(keep[k], F->save + (size_t)k * n, (size_t)n * sizeof *F->save);
        F->h_last = h_last;
        if (frac <= frac_min) rc = -1;
        frac *= 0.5;
    }
    F->h_now = h;
    return rc;
}

int tow_lm_flight_step(tow_lm_flight_t *F, const double *gust_mps, double dl0_m, double scale)
{
    const int n = F->c.n, ng = 2 * (F->c.N + 1);
    if (!(scale > 0 && isfinite(scale)) || (scale != F->scale && tow_lm_wire_inertia(&F->m))) return -1;
    memcpy(F->g_start, F->gust, (size_t)ng * sizeof *F->gust); /* the last step's end */
    for (int j = 0; j < ng; ++j) F->g_end[j] = gust_mps ? gust_mps[j] : 0.0;
    if (fly_advance(F, F->g_start, F->g_end, F->c.l0_m[1], F->l0_base[1] * scale + dl0_m, F->scale, scale) != 0)
        return -1;
    F->scale = scale;
    for (int j = 0; j < n; ++j) F->qsum[j] += F->q[j];
    F->l0sum_m += F->c.l0_m[1];
    ++F->nsum;
    return 0;
}

void tow_lm_flight_body(const tow_lm_flight_t *F, tow_lm_body_t *b)
{
    const int N = F->c.N;
    const size_t bx = 2 * (size_t)(N - 1), th = 2 * (size_t)N;
    b->x_m = F->q[bx], b->y_m = F->q[bx + 1], b->theta_rad = F->q[th];
    b->vx_mps = F->v[bx], b->vy_mps = F->v[bx + 1], b->q_radps = F->v[th];
    b->ax_mps2 = F->a[bx], b->ay_mps2 = F->a[bx + 1], b->qdot_radps2 = F->a[th];
    const double dx = F->q[0], dy = F->q[1], len = hypot(dx, dy);
    b->tension_top_n = F->c.ea_n * (len / F->c.l0_m[1] - 1.0);
}

int tow_lm_flight_points(const tow_lm_flight_t *F) { return F->c.N + 1; }

void tow_lm_flight_gust_x(const tow_lm_flight_t *F, double *x_m)
{
    const int N = F->c.N;
    for (int k = 1; k <= N; ++k)
        x_m[k - 1] = 0.5 * ((k > 1 ? F->q_steady[2 * (size_t)(k - 2)] : 0.0) + F->q_steady[2 * (size_t)(k - 1)]);
    x_m[N] = F->q_steady[2 * (size_t)(N - 1)];
}

void tow_lm_flight_counts(const tow_lm_flight_t *F, long *steps, long *newton, long *jacobians)
{
    *steps = F->nsum, *newton = F->newton, *jacobians = F->jacobians;
}

int tow_lm_flight_mean_eig(tow_lm_flight_t *F, double complex *lam, double *share, int cap, int *count)
{
    const int n = F->c.n;
    *count = 0;
    if (F->nsum < 1) return -1;
    for (int j = 0; j < n; ++j) F->c.q[j] = F->qsum[j] / (double)F->nsum;
    const double *g = F->c.gust;
    const double l0 = F->c.l0_m[1];
    F->c.gust = NULL, F->c.l0_m[1] = F->l0sum_m / (double)F->nsum; /* the mean gust is 0; the mean payout */
    int rc = eig_pencil(&F->c, lam, share, cap, count);
    F->c.gust = g, F->c.l0_m[1] = l0;
    return rc;
}

const tow_lm_t *tow_lm_flight_model(const tow_lm_flight_t *F) { return &F->m; }
