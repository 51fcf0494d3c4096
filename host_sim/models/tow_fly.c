/* tow_fly.c - flights of the lumped-mass model (see tow_fly.h). */
#include "tow_fly.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define G0 9.80665

/* ---- contents ---- */
typedef struct dryden_run dryden_run_t;
static void jordan_cov(double a, double h, double s, double q[3]);
static void dryden_init(dryden_run_t *r, const tow_dryden_t *d, double tas_mps, double h_s);
static void dryden_next(dryden_run_t *r, tow_fly_normal_fn normal, void *rng, double *u, double *w);
static double pulse_rate(const tow_fly_seg_t *seg, double t_s);

/* ---- Dryden turbulence ---- */

int tow_dryden_at(double altitude_m, double w20_mps, tow_dryden_t *o)
{
    memset(o, 0, sizeof *o);
    const double h = altitude_m / TOW_FLY_FT_M; /* ft */
    if (!(h >= 10.0 && isfinite(h)) || !(w20_mps >= 0 && isfinite(w20_mps))) return -1;
    const double sw = 0.1 * w20_mps;
    if (h < 1000.0) {
        const double k = 0.177 + 0.000823 * h;
        o->l_w_m = h * TOW_FLY_FT_M;
        o->l_u_m = h / pow(k, 1.2) * TOW_FLY_FT_M;
        o->sigma_w_mps = sw;
        o->sigma_u_mps = sw / pow(k, 0.4);
    } else {
        const double l = h >= 2000.0 ? 1750.0 : 1000.0 + 750.0 * (h - 1000.0) / 1000.0;
        o->l_u_m = o->l_w_m = l * TOW_FLY_FT_M;
        o->sigma_u_mps = o->sigma_w_mps = sw;
    }
    return 0;
}

/* the covariance (q11, q12, q22) of x' = [-a 1; 0 -a] x + [0; 1] xi (xi
 * white, E xi xi = s delta) gathered over h (INFINITY: the stationary one):
 * s int_0^h e^(-2 a t) [t^2 t; t 1] dt */
static void jordan_cov(double a, double h, double s, double q[3])
{
    const double b = 2 * a, e = isinf(h) ? 0.0 : exp(-b * h), bh = isinf(h) ? 0.0 : b * h;
    q[0] = s * (2 - e * (2 + 2 * bh + bh * bh)) / (b * b * b);
    q[1] = s * (1 - e * (1 + bh)) / (b * b);
    q[2] = s * (1 - e) / b;
}

/* the filters' states and their exact steps */
struct dryden_run {
    double eu, su;       /* u: x' = -x / T_u: e^(-h / T_u), sigma_u sqrt(1 - e^2) */
    double ew, hw, lw[3]; /* w: e^(-a h), h, the step covariance's Cholesky factor */
    double kw1, kw2;     /* w = kw1 x1 + kw2 x2 */
    double u, x1, x2;
    double sigma_u, l0[3]; /* the stationary Cholesky factor, for the start */
    int started;
};

static void chol2(const double q[3], double l[3])
{
    l[0] = sqrt(q[0]);
    l[1] = l[0] > 0 ? q[1] / l[0] : 0.0;
    l[2] = sqrt(fmax(q[2] - l[1] * l[1], 0.0));
}

static void dryden_init(dryden_run_t *r, const tow_dryden_t *d, double tas_mps, double h_s)
{
    memset(r, 0, sizeof *r);
    const double tu = d->l_u_m / tas_mps, a = tas_mps / d->l_w_m;
    r->eu = exp(-h_s / tu);
    r->su = d->sigma_u_mps * sqrt(1 - r->eu * r->eu);
    r->sigma_u = d->sigma_u_mps;
    r->ew = exp(-a * h_s), r->hw = h_s;
    double q[3];
    jordan_cov(a, h_s, M_PI, q); /* intensity pi: the one-sided spectrum integrates to sigma^2 */
    chol2(q, r->lw);
    jordan_cov(a, INFINITY, M_PI, q);
    chol2(q, r->l0);
    const double k = d->sigma_w_mps * sqrt(d->l_w_m / (M_PI * tas_mps)) * a * a;
    r->kw1 = k * (1 - sqrt(3.0)), r->kw2 = k * sqrt(3.0) / a;
}

/* the next sample (the first: a draw of the stationary state) */
static void dryden_next(dryden_run_t *r, tow_fly_normal_fn normal, void *rng, double *u, double *w)
{
    const double n0 = normal(rng), n1 = normal(rng), n2 = normal(rng);
    if (!r->started) {
        r->u = r->sigma_u * n0;
        r->x1 = r->l0[0] * n1;
        r->x2 = r->l0[1] * n1 + r->l0[2] * n2;
        r->started = 1;
    } else {
        r->u = r->eu * r->u + r->su * n0;
        const double x1 = r->ew * (r->x1 + r->hw * r->x2), x2 = r->ew * r->x2;
        r->x1 = x1 + r->lw[0] * n1;
        r->x2 = x2 + r->lw[1] * n1 + r->lw[2] * n2;
    }
    *u = r->u;
    *w = r->kw1 * r->x1 + r->kw2 * r->x2;
}

int tow_dryden_series(const tow_dryden_t *d, double tas_mps, double h_s, size_t n, tow_fly_normal_fn normal,
                      void *rng, double *u, double *w)
{
    if (!(tas_mps > 0) || !(h_s > 0) || !(d->l_u_m > 0) || !(d->l_w_m > 0)) return -1;
    dryden_run_t r;
    dryden_init(&r, d, tas_mps, h_s);
    for (size_t k = 0; k < n; ++k) dryden_next(&r, normal, rng, &u[k], &w[k]);
    return 0;
}

/* ---- a segment ---- */

double tow_fly_multisine(double rms_mps, double t_s)
{
    const int n = TOW_FLY_MS_LINE_HI - TOW_FLY_MS_LINE_LO + 1;
    const double a = rms_mps * sqrt(2.0 / n), w = 2 * M_PI / TOW_FLY_MS_PERIOD_S;
    double r = 0.0;
    for (int j = 1; j <= n; ++j)
        r += cos(w * (TOW_FLY_MS_LINE_LO + j - 1) * t_s - M_PI * j * (j - 1) / n);
    const double fade = t_s >= TOW_FLY_MS_PERIOD_S ? 1.0 : 0.5 * (1 - cos(M_PI * t_s / TOW_FLY_MS_PERIOD_S));
    return t_s > 0 ? a * r * fade : 0.0;
}

/* the payout rate at t_s: the multisine's, or each pulse's, which rises
 * and falls as a raised cosine over its first and last
 * TOW_FLY_PULSE_RAMP_S (a winch's finite acceleration; a step would kink
 * the wire's massless nodes) */
static double pulse_rate(const tow_fly_seg_t *seg, double t_s)
{
    if (seg->multisine_mps > 0) return tow_fly_multisine(seg->multisine_mps, t_s);
    for (int j = 0; j < seg->pulses; ++j) {
        const double t0 = 60.0 + 120.0 * j, u = t_s - t0, r = TOW_FLY_PULSE_RAMP_S;
        if (u < 0 || u >= TOW_FLY_PULSE_S) continue;
        const double e = fmin(u, TOW_FLY_PULSE_S - u), shape = e >= r ? 1.0 : 0.5 * (1 - cos(M_PI * e / r));
        const double v = seg->pulse_mps > 0 ? seg->pulse_mps : TOW_FLY_PULSE_MPS;
        return (j % 2 ? -v : v) * shape;
    }
    return 0.0;
}

/* a leg's fraction done at t_s (0 .. 1) and its rate (m/s) for a change
 * of delta_m: the rate a raised cosine up over the first r s, constant,
 * and down over the last */
static double leg_at(const tow_fly_leg_t *leg, double delta_m, double t_s, double *rate_mps)
{
    *rate_mps = 0.0;
    const double d = leg->to_s - leg->from_s, r = fmin(TOW_FLY_PULSE_RAMP_S, 0.5 * d);
    const double u = t_s - leg->from_s, full = delta_m / (d - r);
    if (u <= 0) return 0.0;
    if (u >= d) return 1.0;
    const double e = fmin(u, d - u); /* from the nearer end */
    const double shape = e >= r ? 1.0 : 0.5 * (1 - cos(M_PI * e / r));
    const double area = e >= r ? 0.5 * r + (e - r) : 0.5 * (e - r / M_PI * sin(M_PI * e / r)); /* of shape, 0 .. e */
    *rate_mps = full * shape;
    const double f = area / (d - r);
    return u <= 0.5 * d ? f : 1.0 - f;
}

/* the cable's length at t_s along seg's reel (cable_m without one) and
 * the reel's rate (m/s) */
static double reel_at(const tow_fly_seg_t *seg, double t_s, double *rate_mps)
{
    double start = seg->cable_m, len = start; /* where the leg now reeled began; the length */
    *rate_mps = 0.0;
    for (int k = 0; k < seg->n_reel; ++k) {
        const tow_fly_leg_t *leg = &seg->reel[k];
        double r;
        len += leg_at(leg, leg->to_m - start, t_s, &r) * (leg->to_m - start);
        *rate_mps += r;
        start = leg->to_m;
    }
    return len;
}

bool tow_fly_reel_ok(const tow_fly_seg_t *seg)
{
    if (seg->n_reel < 0 || seg->n_reel > TOW_FLY_REEL_LEGS) return false;
    double after_s = 0.0;
    for (int k = 0; k < seg->n_reel; ++k) {
        const tow_fly_leg_t *leg = &seg->reel[k];
        if (!(leg->to_m > 0 && isfinite(leg->to_m) && leg->from_s >= after_s && leg->to_s > leg->from_s &&
              leg->to_s <= seg->duration_s))
            return false;
        after_s = leg->to_s;
    }
    return true;
}

/* the flight's gust history at the towing point: a ring of the last n
 * samples, newest at head */
typedef struct {
    double *u, *w;
    int n, head;
} ring_t;

/* the gust delay_steps steps behind the towing point's newest sample
 * (delay_steps in [0, n - 2]), linear between samples */
static void ring_at(const ring_t *r, double delay_steps, double *u, double *w)
{
    const int k = (int)floor(delay_steps);
    const double f = delay_steps - k;
    const int i0 = ((r->head - k) % r->n + r->n) % r->n, i1 = (i0 - 1 + r->n) % r->n;
    *u = (1 - f) * r->u[i0] + f * r->u[i1];
    *w = (1 - f) * r->w[i0] + f * r->w[i1];
}

static void ring_push(ring_t *r, dryden_run_t *d, tow_fly_normal_fn normal, void *rng)
{
    r->head = (r->head + 1) % r->n;
    dryden_next(d, normal, rng, &r->u[r->head], &r->w[r->head]);
}

// ---- across the plane ----

/* the lateral system (tow_md_lateral) and its state e, e', p, p' (tau units) */
typedef struct {
    tow_md_lateral_t L;
    double q[4], cable_m;
    dryden_run_t gust;
} lateral_t;

/* (61)'s equations with the gust g (tau units) */
static void lateral_rhs(const tow_md_lateral_t *L, const double q[4], double g, double dq[4])
{
    dq[0] = q[1];
    dq[1] = -L->z_w * (q[1] - g) - L->gamma * q[0] - (L->z_w - L->k_d) * q[2];
    dq[2] = q[3];
    dq[3] = -L->m_q * q[3] - L->mu_mw * q[2] - L->mu_mw * (q[1] - g);
}

/* one step of h_s (RK4, the gust held over it) at the cable's length
 * cable_m (the coefficients again when it moved by 0.1 %); ay and r into
 * s. 0, or -1 (no steady shape at that length) */
static int lateral_step(lateral_t *x, const tow_lm_t *fm, double cable_m, double gust_mps, double h_s,
                        tow_fly_sample_t *s)
{
    if (fabs(cable_m - x->cable_m) > 1e-3 * x->cable_m) {
        if (tow_md_lateral(fm, cable_m, &x->L) != 0) return -1;
        x->cable_m = cable_m;
    }
    const double dt = h_s / x->L.tau0_s, g = gust_mps * x->L.tau0_s / x->L.l_m;
    double k[4][4], t[4];
    lateral_rhs(&x->L, x->q, g, k[0]);
    for (int st = 1; st < 4; ++st) {
        for (int j = 0; j < 4; ++j) t[j] = x->q[j] + (st == 3 ? 1.0 : 0.5) * dt * k[st - 1][j];
        lateral_rhs(&x->L, t, g, k[st]);
    }
    for (int j = 0; j < 4; ++j) x->q[j] += dt / 6 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
    double dq[4];
    lateral_rhs(&x->L, x->q, g, dq);
    s->ay_mps2 = dq[1] * x->L.l_m / (x->L.tau0_s * x->L.tau0_s);
    s->r_radps = -x->q[3] / (x->L.mu * x->L.tau0_s); /* psi = -p / mu */
    return 0;
}

// ---- a segment's steps ----

/* the steps of one segment; 0 or -1 (a step the integrator cannot take:
 * its time and the tension before it in *truth) */
static int fly_steps(tow_lm_flight_t *F, const tow_fly_seg_t *seg, double h_s, const tow_dryden_t *d,
                     tow_fly_normal_fn normal, void *rng, void *rng_lat, tow_fly_sink_fn sink, void *ctx,
                     tow_fly_truth_t *truth)
{
    const int np = tow_lm_flight_points(F);
    double *x = calloc((size_t)np, sizeof *x), *g = calloc(2 * (size_t)np, sizeof *g);
    ring_t r = {0};
    dryden_run_t dr;
    lateral_t lat = {0};
    int rc = -1;
    if (!x || !g) goto out;
    tow_lm_flight_gust_x(F, x);
    const tow_lm_t *fm = tow_lm_flight_model(F);
    if (tow_md_lateral(fm, seg->cable_m, &lat.L) != 0) goto out;
    lat.cable_m = seg->cable_m;
    const int gust_lat = d && rng_lat;
    if (gust_lat) { /* v: H_w's form at sigma_u and L_u */
        const tow_dryden_t dv = {0.0, d->sigma_u_mps, d->l_u_m, d->l_u_m};
        dryden_init(&lat.gust, &dv, seg->tas_mps, h_s);
    }
    if (d) {
        dryden_init(&dr, d, seg->tas_mps, h_s);
        double longest = 1.0; /* of the lengths the reel passes, over the steady one */
        for (int k = 0; k < seg->n_reel; ++k) longest = fmax(longest, seg->reel[k].to_m / seg->cable_m);
        r.n = (int)ceil(-x[np - 1] * longest / seg->tas_mps / h_s) + 3;
        r.u = calloc((size_t)r.n, sizeof *r.u), r.w = calloc((size_t)r.n, sizeof *r.w);
        if (!r.u || !r.w) goto out;
        for (int k = 0; k < r.n; ++k) ring_push(&r, &dr, normal, rng); /* the field already past the wire */
    }
    const long steps = (long)llround(seg->duration_s / h_s);
    double dl0 = 0.0;
    tow_lm_body_t b;
    tow_lm_flight_body(F, &b);
    truth->steady_tension_n = truth->fail_tension_n = b.tension_top_n;
    for (long i = 1; i <= steps; ++i) {
        const double t = (double)i * h_s, rate = pulse_rate(seg, t - 0.5 * h_s);
        double reel_mps;
        const double len = reel_at(seg, t, &reel_mps);
        const double scale = seg->n_reel > 0 ? len / seg->cable_m : 1.0;
        dl0 += rate * h_s;
        /* faded in over the first TOW_FLY_FADE_S: the steady start has no gust, and a light
         * wire's massless nodes would have to jump to the first one */
        const double fade = t >= TOW_FLY_FADE_S ? 1.0 : 0.5 * (1 - cos(M_PI * t / TOW_FLY_FADE_S));
        double v_mps = 0.0, unused;
        if (gust_lat) dryden_next(&lat.gust, normal, rng_lat, &unused, &v_mps);
        if (d) {
            ring_push(&r, &dr, normal, rng);
            for (int k = 0; k < np; ++k) {
                double *gk = g + 2 * (size_t)k;
                ring_at(&r, -x[k] * scale / seg->tas_mps / h_s, &gk[0], &gk[1]); /* a reel moves the points */
                gk[0] *= fade, gk[1] *= fade;
            }
        }
        if (tow_lm_flight_step(F, d ? g : NULL, dl0, scale) != 0) {
            truth->fail_t_s = t;
            goto out;
        }
        tow_lm_flight_body(F, &b);
        truth->fail_tension_n = b.tension_top_n;
        tow_fly_sample_t s;
        s.t_s = t;
        /* the specific force's component along the body's z (down), negated: +g at rest */
        s.az_mps2 = (b.ay_mps2 + G0) * cos(b.theta_rad) - b.ax_mps2 * sin(b.theta_rad);
        s.q_radps = b.q_radps;
        s.tension_n = b.tension_top_n;
        s.cable_m = len + dl0;
        s.payout_mps = rate + reel_mps;
        if (lateral_step(&lat, fm, s.cable_m, fade * v_mps, h_s, &s) != 0) goto out;
        sink(ctx, &s);
    }
    rc = 0;
out:
    free(x), free(g), free(r.u), free(r.w);
    return rc;
}

/* the lateral system's modes at cable_m appended to mode[*n ..]; 0 or -1 */
static int lateral_truth(const tow_lm_t *fm, double cable_m, tow_md_pred_t mode[TOW_MD_MAX], int *n)
{
    tow_md_lateral_t L;
    return tow_md_lateral(fm, cable_m, &L) != 0 ? -1 : tow_md_lateral_modes(&L, mode, n);
}

/* the modes at TOW_FLY_REEL_POINTS lengths along seg's reel into truth; 0 or -1 */
static int reel_truth(const tow_lm_t *fm, const tow_fly_seg_t *seg, double complex *lam, double *share, int cap,
                      tow_fly_truth_t *truth)
{
    truth->n_mean = 0; /* the mean of a reel's states is no shape at all */
    const double t0_s = seg->reel[0].from_s, t1_s = seg->reel[seg->n_reel - 1].to_s;
    for (int j = 0; j < TOW_FLY_REEL_POINTS; ++j) {
        tow_fly_reel_truth_t *p = &truth->reel[j];
        double rate;
        p->t_s = t0_s + (t1_s - t0_s) * j / (TOW_FLY_REEL_POINTS - 1);
        p->cable_m = reel_at(seg, p->t_s, &rate);
        int cnt = 0;
        if (tow_lm_eig(fm, p->cable_m, lam, share, cap, &cnt) != 0 ||
            tow_md_name_roots(fm, p->cable_m, lam, share, cnt, p->mode, &p->n) != 0 ||
            lateral_truth(fm, p->cable_m, p->mode, &p->n) != 0)
            return -1;
        truth->n_reel = j + 1;
    }
    return 0;
}

int tow_fly_segment(const tow_lm_t *m, const tow_fly_seg_t *seg, double h_s, const tow_dryden_t *d,
                    tow_fly_normal_fn normal, void *rng, void *rng_lat, tow_fly_sink_fn sink, void *ctx,
                    tow_fly_truth_t *truth)
{
    memset(truth, 0, sizeof *truth);
    truth->fail_t_s = truth->fail_tension_n = truth->steady_tension_n = NAN;
    if (!(seg->duration_s > 0 && isfinite(seg->duration_s)) || seg->pulses < 0 || !(seg->pulse_mps >= 0)) return -1;
    if (!tow_fly_reel_ok(seg) || !(seg->multisine_mps >= 0 && seg->multisine_mps <= 5.0)) return -1;
    if (seg->multisine_mps > 0 && (seg->pulses > 0 || seg->n_reel > 0)) return -1;
    tow_lm_t mm = *m;
    mm.tas_mps = seg->tas_mps;
    tow_lm_flight_t *F = tow_lm_flight_open(&mm, seg->cable_m, h_s);
    if (!F) return -1;
    int rc = fly_steps(F, seg, h_s, d, normal, rng, rng_lat, sink, ctx, truth);
    tow_lm_flight_counts(F, &truth->steps, &truth->newton, &truth->jacobians);
    const int cap = 4 * mm.segments + 16;
    double complex *lam = malloc((size_t)cap * sizeof *lam);
    double *share = malloc((size_t)cap * sizeof *share);
    const tow_lm_t *fm = tow_lm_flight_model(F);
    int cnt = 0;
    if (rc == 0 && (!lam || !share || tow_lm_eig(fm, seg->cable_m, lam, share, cap, &cnt) != 0 ||
                    tow_md_name_roots(fm, seg->cable_m, lam, share, cnt, truth->mode, &truth->n) != 0 ||
                    lateral_truth(fm, seg->cable_m, truth->mode, &truth->n) != 0 ||
                    tow_lm_flight_mean_eig(F, lam, share, cap, &cnt) != 0 ||
                    tow_md_name_roots(fm, seg->cable_m, lam, share, cnt, truth->mean, &truth->n_mean) != 0))
        rc = -1;
    if (rc == 0 && seg->n_reel > 0) rc = reel_truth(fm, seg, lam, share, cap, truth);
    free(lam), free(share);
    tow_lm_flight_close(F);
    return rc;
}
