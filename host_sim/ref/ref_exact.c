/* ref_exact.c - double-precision exact path (see ref_exact.h). */
#include "ref_exact.h"

#include <math.h>

typedef long double ld;

/* Small differences of hyperbolic functions, free of cancellation:
 *   d0 = beta sinh beta - 2 (cosh beta - 1)   = sum 2n/(2n+2)! beta^(2n+2)
 *   e1 = beta cosh beta - sinh beta           = sum 2n/(2n+1)! beta^(2n+1)
 *   e2 = beta sinh beta - (cosh beta - 1)     = sum (2n-1)/(2n)! beta^(2n)
 * Series below beta = 1 (terms fall by beta^2/(2n)^2), direct above. */
static void hyp_diffs(ld beta, ld *d0, ld *e1, ld *e2)
{
    if (beta < 1.0L) {
        ld b2 = beta * beta;
        ld fact = 2.0L;       /* (2n)! for n = 1 */
        ld pw = b2;           /* beta^(2n) */
        ld s0 = 0, s1 = 0, s2 = 0;
        for (int n = 1; n <= 30; ++n) {
            ld t2 = (ld)(2 * n - 1) / fact * pw;
            ld t1 = (ld)(2 * n) / (fact * (ld)(2 * n + 1)) * pw * beta;
            ld t0 = (ld)(2 * n) / (fact * (ld)(2 * n + 1) * (ld)(2 * n + 2)) * pw * b2;
            s0 += t0;
            s1 += t1;
            s2 += t2;
            if (t2 < 1e-24L * s2) break;
            fact *= (ld)(2 * n + 1) * (ld)(2 * n + 2);
            pw *= b2;
        }
        *d0 = s0;
        *e1 = s1;
        *e2 = s2;
    } else {
        ld sh = sinhl(beta), ch1 = 2.0L * sinhl(beta / 2) * sinhl(beta / 2);
        *d0 = beta * sh - 2.0L * ch1;
        *e1 = beta * (ch1 + 1.0L) - sh;
        *e2 = beta * sh - ch1;
    }
}

double ref_beta_of_sigma(double phi_rad, double sigma)
{
    ld t = tanl((ld)phi_rad);
    return (double)(asinhl((ld)sigma + t) - asinhl(t));
}

double ref_sigma_of_beta(double phi_rad, double beta)
{
    ld s = sinl((ld)phi_rad), co = cosl((ld)phi_rad);
    ld ch1 = 2.0L * sinhl((ld)beta / 2) * sinhl((ld)beta / 2);
    return (double)((sinhl((ld)beta) + ch1 * s) / co);
}

int ref_wire_from_beta(double phi_rad, double beta, ref_wire_t *w)
{
    if (!(phi_rad >= 0.0 && phi_rad < 1.5 && beta > 0.0 && beta < 50.0)) return -1;
    ld s = sinl((ld)phi_rad), co = cosl((ld)phi_rad);
    ld b = (ld)beta;
    ld sh = sinhl(b), ch1 = 2.0L * sinhl(b / 2) * sinhl(b / 2);
    ld d0, e1, e2;
    hyp_diffs(b, &d0, &e1, &e2);
    ld e = e1 + s * e2; /* (1 + a cos phi) beta - sigma cos phi */
    ld a1 = (s * (ch1 + sh * s) + co * co * e) / (d0 * co);
    ld b1 = (ch1 + sh * s - s * e) / d0;
    ld a2 = (sh * s + ch1 * co * co) / d0;
    ld b2 = co * (sh - ch1 * s) / d0;
    ld P = (ch1 + 1.0L + s * sh) / d0;
    ld ab = a2 * b1;
    ld h = (b2 - a1) / 2, r = sqrtl(h * h + ab);
    ld B = (a1 + b2) / 2 + r;
    ld p, q;
    if (h >= 0) {
        p = r + h;
        q = ab / p;
    } else {
        q = r - h;
        p = ab / q;
    }
    w->phi_rad = phi_rad;
    w->beta = beta;
    w->sigma = (double)((sh + ch1 * s) / co);
    w->alpha = (double)((sh * s + ch1) / co);
    w->a1 = (double)a1;
    w->b1 = (double)b1;
    w->a2 = (double)a2;
    w->b2 = (double)b2;
    w->S = (double)(a1 + b2);
    w->P = (double)P;
    w->B = (double)B;
    w->A = (double)(P / B);
    w->p = (double)p;
    w->q = (double)q;
    return 0;
}

int ref_wire_from_sigma(double phi_rad, double sigma, ref_wire_t *w)
{
    if (!(sigma > 0.0)) return -1;
    return ref_wire_from_beta(phi_rad, ref_beta_of_sigma(phi_rad, sigma), w);
}

double ref_rhs51(const ref_wire_t *w, const ref_body_t *b)
{
    return w->B * (1.0 + w->p * (b->z_w - b->k_d) / ((w->p + 2.0 * w->q) * b->k_d));
}

double ref_rhs52(const ref_wire_t *w, const ref_body_t *b)
{
    return w->b2 * b->z_w / b->k_d;
}

/* r = x * y for polynomials of degree nx, ny (constant first) */
static void pmul(const double *x, int nx, const double *y, int ny, double *r)
{
    for (int i = 0; i <= nx + ny; ++i) r[i] = 0.0;
    for (int i = 0; i <= nx; ++i)
        for (int j = 0; j <= ny; ++j) r[i + j] += x[i] * y[j];
}

void ref_sextic39(const ref_wire_t *w, const ref_body_t *b, double c[7])
{
    /* det of (39): X Y Z - mu m_w (z_w - k_D) lambda X - a2 b1 Z */
    double xu = 2.0 * b->k_d;
    double X[3] = {w->a1, xu, 1.0}, Y[3] = {w->b2, b->z_w, 1.0};
    double Z[3] = {b->mu_mw, b->m_q, 1.0};
    double XY[5];
    pmul(X, 2, Y, 2, XY);
    pmul(XY, 4, Z, 2, c);
    double k = b->mu_mw * (b->z_w - b->k_d);
    double ab = w->a2 * w->b1;
    for (int i = 0; i <= 2; ++i) {
        c[i + 1] -= k * X[i];
        c[i] -= ab * Z[i];
    }
}

void ref_sextic44(const ref_wire_t *w, const ref_body_t *b, double c[7])
{
    double xu = 2.0 * b->k_d, mu = b->mu_mw, mq = b->m_q;
    double g = w->a1 * b->z_w + w->b2 * xu;
    c[6] = 1.0;
    c[5] = xu + b->z_w + mq;
    c[4] = w->S + mq * (xu + b->z_w) + mu;
    c[3] = g + mq * w->S + mu * (xu + b->k_d);
    c[2] = w->P + mq * g + mu * w->S;
    c[1] = mq * w->P + mu * (w->a1 * b->k_d + w->b2 * xu);
    c[0] = mu * w->P;
}

void ref_quartic61(double gamma, const ref_body_t *b, double c[5])
{
    c[4] = 1.0;
    c[3] = b->z_w + b->m_q;
    c[2] = gamma + b->mu_mw + b->z_w * b->m_q;
    c[1] = gamma * b->m_q + b->mu_mw * b->k_d;
    c[0] = gamma * b->mu_mw;
}

bool ref_hurwitz_stable(const double *c, int n)
{
    double r[10][6] = {{0.0}};
    int cols = n / 2 + 1;
    if (n < 1 || n > 8) return false;
    for (int i = 0; i <= n; ++i)
        if (!(c[i] > 0.0)) return false;
    for (int j = 0; j < cols; ++j) {
        if (n - 2 * j >= 0) r[0][j] = c[n - 2 * j];
        if (n - 1 - 2 * j >= 0) r[1][j] = c[n - 1 - 2 * j];
    }
    for (int i = 2; i <= n; ++i) {
        if (!(r[i - 1][0] > 0.0)) return false;
        for (int j = 0; j < cols; ++j) {
            double up = (j + 1 < 6) ? r[i - 2][j + 1] : 0.0;
            double mid = (j + 1 < 6) ? r[i - 1][j + 1] : 0.0;
            r[i][j] = (r[i - 1][0] * up - r[i - 2][0] * mid) / r[i - 1][0];
        }
    }
    return r[n][0] > 0.0;
}

bool ref_long_stable(double phi_rad, double sigma, const ref_body_t *b)
{
    ref_wire_t w;
    double c[7];
    if (ref_wire_from_sigma(phi_rad, sigma, &w) != 0) return false;
    ref_sextic39(&w, b, c);
    return ref_hurwitz_stable(c, 6);
}

bool ref_lat_stable(double phi_rad, double sigma, const ref_body_t *b)
{
    double c[5];
    ref_quartic61(1.0 / ref_beta_of_sigma(phi_rad, sigma), b, c);
    return ref_hurwitz_stable(c, 4);
}

static int quad_roots(double a, double b, double c, double *lo, double *hi)
{
    double d = b * b - 4.0 * a * c;
    if (!(d >= 0.0) || a == 0.0) {
        *lo = *hi = NAN;
        return 0;
    }
    /* stable form: q = -(b + sign(b) sqrt d)/2 */
    double qq = -0.5 * (b + copysign(sqrt(d), b));
    double r1 = qq / a, r2 = c / qq;
    *lo = fmin(r1, r2);
    *hi = fmax(r1, r2);
    return 2;
}

void ref_table1(const ref_wire_t *w, const ref_body_t *b, double *pend, double *bow,
               double *pitch_lo, double *pitch_hi)
{
    double d = b->z_w - b->k_d;
    *pend = w->A * (1.0 + w->q * d / ((2.0 * w->p + w->q) * b->k_d));
    *bow = ref_rhs51(w, b);
    double a = d + b->m_q;
    (void)quad_roots(a, -(w->a1 * a + w->b2 * b->m_q), b->m_q * w->P, pitch_lo, pitch_hi);
}

int ref_table2(double gamma, const ref_body_t *b, double *mu_lo, double *mu_hi)
{
    double a = b->z_w + b->m_q, kd = b->k_d, zw = b->z_w, mq = b->m_q, g = gamma;
    double A1 = kd * (a - kd);
    double Bm = a * ((g + zw * mq) * kd + g * mq) - 2.0 * g * mq * kd - g * a * a;
    double C1 = g * mq * (g * zw + a * zw * mq);
    return quad_roots(A1, Bm, C1, mu_lo, mu_hi);
}

void ref_gamma63(const ref_body_t *b, double *g_lo, double *g_hi)
{
    double d = b->z_w - b->k_d;
    double f = b->k_d * b->z_w * b->m_q / (d * d);
    double r1 = sqrt(d + b->m_q), r2 = sqrt(b->m_q);
    *g_lo = f * (r1 - r2) * (r1 - r2);
    *g_hi = f * (r1 + r2) * (r1 + r2);
}

static bool mu_stable(const ref_wire_t *w, const ref_body_t *b0, bool use44, double mu)
{
    ref_body_t b = *b0;
    double c[7];
    b.mu_mw = mu;
    if (use44)
        ref_sextic44(w, &b, c);
    else
        ref_sextic39(w, &b, c);
    return ref_hurwitz_stable(c, 6);
}

int ref_unstable_mu_range(const ref_wire_t *w, const ref_body_t *b, bool use44,
                         double *r_lo, double *r_hi)
{
    const int n = 4000;
    const double lo = log(0.05), hi = log(1e5);
    int found = 0;
    bool prev = mu_stable(w, b, use44, exp(lo));
    double start = prev ? NAN : exp(lo);
    *r_lo = *r_hi = NAN;
    for (int i = 1; i <= n; ++i) {
        double mu1 = exp(lo + (hi - lo) * i / n);
        bool st = mu_stable(w, b, use44, mu1);
        if (st != prev) {
            double x0 = exp(lo + (hi - lo) * (i - 1) / n), x1 = mu1;
            for (int k = 0; k < 80; ++k) {
                double xm = 0.5 * (x0 + x1);
                if (mu_stable(w, b, use44, xm) == prev)
                    x0 = xm;
                else
                    x1 = xm;
            }
            double x = 0.5 * (x0 + x1);
            if (prev) {
                start = x;
            } else {
                if (found == 0) {
                    *r_lo = start;
                    *r_hi = x;
                }
                ++found;
            }
            prev = st;
        }
    }
    return found;
}
