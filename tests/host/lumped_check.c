/* lumped_check.c - the lumped-mass model of wire and body (host_sim/
 * tow_lumped.h) against the paper, and what it says beyond it (issue 19).
 *
 *   lumped_check [--full]
 *
 * Quick (make test): the checks marked CHECK, each of which fails the run
 * (exit 1) when it does not hold. --full: more bodies, finer tables, the
 * heavy-wire sweep and the full-drag comparison for docs/measurements.md.
 *
 * The oracle of the proof is the exact path (host_sim/ref/ref_exact.c,
 * ref_advise.c): sextic (39) with Glauert's closed-form wire coefficients,
 * its limit by a dense scan and bisection. The lumped model never sees
 * those coefficients.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "example_config.h"
#include "ref_advise.h"
#include "ref_exact.h"
#include "tow_ini.h"
#include "tow_lumped.h"

static int failures;

#define CHECK(cond, ...)                                                                                               \
    do {                                                                                                               \
        if (!(cond)) {                                                                                                 \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                                                               \
            printf(__VA_ARGS__);                                                                                       \
            printf("\n");                                                                                              \
            ++failures;                                                                                                \
        }                                                                                                              \
    } while (0)

static double urand(unsigned *s, double lo, double hi)
{
    *s = *s * 1664525u + 1013904223u;
    return lo + (hi - lo) * ((*s >> 8) & 0xFFFFFF) / 16777216.0;
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---- the oracle: the last crossing of (39) or (44) in sigma ---- */

static bool stable_poly(double phi, double sigma, const ref_body_t *b, int use44)
{
    ref_wire_t w;
    double c[7];
    if (ref_wire_from_sigma(phi, sigma, &w) != 0) return false;
    if (use44)
        ref_sextic44(&w, b, c);
    else
        ref_sextic39(&w, b, c);
    return ref_hurwitz_stable(c, 6);
}

/* s_min in m by (39) or (44): 3000 points of ln sigma from 300 down, bisected */
static double poly_limit(const tow_config_t *cfg, double v, double rho, int use44)
{
    ref_chain_t ch;
    if (ref_chain(cfg, 1.0, v, rho, &ch) != 0) return NAN;
    const double u0 = log(0.3), u1 = log(300.0);
    if (!stable_poly(ch.phi_rad, 300.0, &ch.body, use44)) return INFINITY;
    for (int i = 2999; i >= 0; --i) {
        double ua = u0 + (u1 - u0) * i / 3000;
        if (!stable_poly(ch.phi_rad, exp(ua), &ch.body, use44)) {
            double lo = ua, hi = u0 + (u1 - u0) * (i + 1) / 3000;
            for (int k = 0; k < 80; ++k) {
                double mid = 0.5 * (lo + hi);
                if (stable_poly(ch.phi_rad, exp(mid), &ch.body, use44))
                    hi = mid;
                else
                    lo = mid;
            }
            return exp(hi) * ch.c_m;
        }
    }
    return NAN;
}

/* ---- helpers ---- */

static double lm_limit(const tow_config_t *cfg, double v, double rho, int n, tow_lm_drag_t drag, double wire_mass,
                       double ea)
{
    tow_lm_t m;
    double s;
    tow_lm_from_config(cfg, v, rho, n, drag, &m);
    m.wire_mass_per_m_kg = wire_mass;
    if (ea > 0) m.ea_over_t = ea;
    if (tow_lm_limit(&m, 60, &s) != 0) return -1.0;
    return s;
}

/* the limit of cfg's body with a wire of w kg/m whose mass does what
 * `wire` says, at body share `share` (0: the default) */
static double heavy_limit(const tow_config_t *cfg, double v, int n, double w, tow_lm_wire_t wire, double share)
{
    tow_lm_t m;
    double s;
    tow_lm_from_config(cfg, v, 1.225, n, TOW_LM_QUASI_STATIC, &m);
    m.wire_mass_per_m_kg = w;
    m.wire = wire;
    m.body_share = share;
    int rc = tow_lm_limit(&m, 60, &s);
    return rc == 0 ? s : (rc == 1 ? NAN : -1.0);
}

/* limits at n/4, n/2, n and their extrapolation */
static double lm_limit_rich(const tow_config_t *cfg, double v, double rho, int n, double out[3])
{
    for (int k = 0; k < 3; ++k) out[k] = lm_limit(cfg, v, rho, n >> (2 - k), TOW_LM_QUASI_STATIC, 0.0, 0);
    return tow_lm_richardson(out[0], out[1], out[2]);
}

/* the 6 eigenvalues, each the closest to a (39) root; max relative error */
static double eig_err(const tow_lm_t *m, double s, const double complex r39[6], double complex out[6])
{
    double complex lam[8];
    int n = 0;
    if (tow_lm_eig(m, s, lam, NULL, 8, &n) != 0 || n != 6) return INFINITY;
    double worst = 0;
    int used[8] = {0};
    for (int j = 0; j < 6; ++j) {
        int bi = -1;
        double bd = INFINITY;
        for (int i = 0; i < n; ++i)
            if (!used[i] && cabs(lam[i] - r39[j]) < bd) bd = cabs(lam[i] - r39[j]), bi = i;
        if (bi < 0) return INFINITY;
        used[bi] = 1;
        out[j] = lam[bi];
        worst = fmax(worst, bd / cabs(r39[j]));
    }
    return worst;
}

static void random_body(unsigned *seed, tow_config_t *c, double *v)
{
    example_config(c);
    c->cd = (float)urand(seed, 0.12, 0.8);
    c->czw = (float)urand(seed, 1.5, 6.0);
    c->cma = (float)urand(seed, -1.5, -0.15);
    c->cmq = (float)urand(seed, -1.5, -0.2);
    c->pitch_inertia_kgm2 = (float)urand(seed, 0.8, 4.0);
    c->mass_kg = (float)urand(seed, 8.0, 60.0);
    *v = urand(seed, 30, 100);
}

/* body b of a list: the example body at 50 m/s first, then random ones */
static void pick_body(int b, unsigned *seed, tow_config_t *c, double *v)
{
    if (b == 0) {
        example_config(c);
        *v = 50.0;
    } else {
        random_body(seed, c, v);
    }
}

/* ---- 1. the proof: eigenvalues converge to (39)'s roots ---- */

static void proof_eigenvalues(void)
{
    tow_config_t cfg;
    example_config(&cfg);
    const double v = 50.0, rho = 1.225;
    const double sig[] = {0.5, 1.0, 1.67, 5.0, 30.0};
    printf("\n1. Quasi-static drag, light wire: eigenvalues against the roots of (39), the example body at %g m/s\n", v);
    printf("   max |lambda_N - root| / |root| over the six, and the observed order log2(e_N/2 / e_N)\n");
    printf("   %7s", "sigma");
    const int nmax = 320;
    for (int n = 10; n <= nmax; n *= 2) printf(" %10s%-4d", "N=", n);
    printf(" %12s\n", "Richardson");
    ref_chain_t ch;
    (void)ref_chain(&cfg, 1.0, v, rho, &ch);
    for (size_t k = 0; k < sizeof sig / sizeof sig[0]; ++k) {
        double s = sig[k] * ch.c_m, e_prev = NAN;
        tow_lm_t m;
        tow_lm_from_config(&cfg, v, rho, 10, TOW_LM_QUASI_STATIC, &m);
        m.wire_mass_per_m_kg = 0.0;
        double complex r39[6], lam[3][6];
        const char *nm[6];
        CHECK(tow_lm_sextic_roots(&m, s, r39, nm) == 0, "roots of (39)");
        printf("   %7.3g", sig[k]);
        for (int n = 10; n <= nmax; n *= 2) {
            m.segments = n;
            double complex l6[6];
            double e = eig_err(&m, s, r39, l6);
            printf("  %8.2e", e);
            if (!isnan(e_prev)) printf(" %3.1f", log2(e_prev / e));
            else printf("    ");
            if (!isnan(e_prev) && n >= 80) /* N 10-40 at sigma 30: not yet asymptotic */
                CHECK(e_prev / e > 3.5 && e_prev / e < 4.6, "order 2 at sigma %g, N %d: ratio %g", sig[k], n,
                      e_prev / e);
            e_prev = e;
            for (int j = 0; j < 6; ++j) { /* keep N/4, N/2, N = nmax for Richardson */
                if (n == nmax / 4) lam[0][j] = l6[j];
                if (n == nmax / 2) lam[1][j] = l6[j];
                if (n == nmax) lam[2][j] = l6[j];
            }
        }
        double er = 0;
        for (int j = 0; j < 6; ++j) {
            double complex x = tow_lm_richardson(creal(lam[0][j]), creal(lam[1][j]), creal(lam[2][j])) +
                               I * tow_lm_richardson(cimag(lam[0][j]), cimag(lam[1][j]), cimag(lam[2][j]));
            er = fmax(er, cabs(x - r39[j]) / cabs(r39[j]));
        }
        printf("  %10.2e\n", er);
        CHECK(er < 1e-6, "Richardson eigenvalues at sigma %g: %g", sig[k], er);
    }
}

/* ---- 2. the proof: the limit converges to s_min_exact, not to (44) ---- */

static void proof_limit(int full, unsigned seed)
{
    tow_config_t cfg;
    example_config(&cfg);
    printf("\n2. Quasi-static drag, light wire: the lower limit against the exact path's s_min (39) and (44)\n");
    {
        const double v = 50.0, rho = 1.225;
        double s39 = poly_limit(&cfg, v, rho, 0), s44 = poly_limit(&cfg, v, rho, 1);
        ref_advice_t a;
        CHECK(ref_advise(&cfg, 100.0, v, rho, &a) == 0, "ref_advise");
        CHECK(fabs(s39 / a.s_min_exact_m - 1) < 1e-9, "the oracle's own limit %.12g against ref_advise %.12g", s39,
              a.s_min_exact_m);
        printf("   example body, %g m/s: s_min_exact (39) %.9f m, by (44) %.9f m (%+.3f %%)\n", v, s39, s44,
               100 * (s44 / s39 - 1));
        printf("   %5s %16s %12s\n", "N", "s_min_m", "rel. error");
        double prev = NAN;
        double sN[6];
        int k = 0;
        for (int n = 10; n <= 320; n *= 2, ++k) {
            double t0 = now_s();
            sN[k] = lm_limit(&cfg, v, rho, n, TOW_LM_QUASI_STATIC, 0.0, 0);
            double dt = now_s() - t0;
            printf("   %5d %16.9f %12.3e  order %4.2f  (%.1f ms)\n", n, sN[k], sN[k] / s39 - 1,
                   isnan(prev) ? 0.0 : log2((prev - s39) / (sN[k] - s39)), 1e3 * dt);
            prev = sN[k];
        }
        double r = tow_lm_richardson(sN[2], sN[3], sN[4]); /* 40, 80, 160 */
        double r2 = tow_lm_richardson(sN[1], sN[2], sN[3]); /* 20, 40, 80 */
        printf("   Richardson 40/80/160: %.9f (%.2e); 20/40/80: %.9f (%.2e)\n", r, r / s39 - 1, r2, r2 / s39 - 1);
        CHECK(fabs(r / s39 - 1) < 1e-6, "example body: extrapolated limit %.12g against %.12g", r, s39);
        CHECK(fabs(r - s39) * 100 < fabs(s44 - s39), "the limit tells (39) from (44): %.3g vs %.3g", fabs(r - s39),
              fabs(s44 - s39));
    }
    /* a body whose limit (39) sets, far above (51)'s (mu m_w 2.9: the
     * pendulum mode; sigma near 45): slower to converge, so to 640 segments */
    {
        tow_config_t c;
        example_config(&c);
        c.cd = 0.535541534f, c.czw = 4.46180058f, c.cma = -0.32550016f, c.cmq = -0.438542157f;
        c.pitch_inertia_kgm2 = 57.3050652f, c.mass_kg = 30.6704617f;
        const double v = 95.972;
        double s39 = poly_limit(&c, v, 1.225, 0), s44 = poly_limit(&c, v, 1.225, 1), l[5];
        ref_advice_t a;
        CHECK(ref_advise(&c, 100.0, v, 1.225, &a) == 0 && a.s_min_exact_m > 2 * a.s_min51_m, "(39) binds");
        printf("   a body (39) binds (mu m_w %.1f, V %g): s_min by (51) %.3f m, (39) %.9f m, (44) %.6f m\n",
               a.ch.body.mu_mw, v, a.s_min51_m, s39, s44);
        for (int k = 0, n = 40; n <= 640; n *= 2, ++k) {
            l[k] = lm_limit(&c, v, 1.225, n, TOW_LM_QUASI_STATIC, 0.0, 0);
            printf("     N %4d  %.9f  %+.3e\n", n, l[k], l[k] / s39 - 1);
        }
        double r = tow_lm_richardson(l[2], l[3], l[4]);
        printf("     Richardson 160/320/640: %.9f (%.2e)\n", r, r / s39 - 1);
        CHECK(fabs(r / s39 - 1) < 1e-6, "the (39)-bound body: extrapolated %.12g against %.12g", r, s39);
    }
    /* random bodies */
    const int nb = full ? 40 : 5;
    int done = 0, tried = 0;
    double worst = 0, worst44 = INFINITY;
    printf("   random bodies (seed %u): s_min by (39), by (44), the lumped limit extrapolated 20/40/80\n", seed);
    while (done < nb && tried < 50 * nb) {
        ++tried;
        tow_config_t c;
        double v;
        random_body(&seed, &c, &v);
        double s39 = poly_limit(&c, v, 1.225, 0);
        if (!isfinite(s39)) continue; /* no limit inside the envelope */
        double s44 = poly_limit(&c, v, 1.225, 1), sv[3];
        double r = lm_limit_rich(&c, v, 1.225, 80, sv);
        double e = fabs(r / s39 - 1), e44 = fabs(r / s44 - 1);
        if (full || done < 5)
            printf("   cd %.3f czw %.2f cma %.3f cmq %.3f B %.2f m %.1f V %.1f: (39) %.6f (44) %.6f lumped %.6f "
                   "(%.1e, from (44) %.1e)\n",
                   (double)c.cd, (double)c.czw, (double)c.cma, (double)c.cmq, (double)c.pitch_inertia_kgm2,
                   (double)c.mass_kg, v, s39, s44, r, e, e44);
        CHECK(e < 1e-6, "random body %d: extrapolated %.12g against (39) %.12g", done, r, s39);
        worst = fmax(worst, e);
        worst44 = fmin(worst44, e44);
        ++done;
    }
    CHECK(done == nb, "only %d of %d random bodies had a limit", done, nb);
    printf("   %d random bodies: the largest error against (39) %.2e; the smallest distance from (44) %.2e\n", done,
           worst, worst44);
}

/* ---- 3. convergence checks: EA to infinity, node mass to zero ---- */

static void convergence(int full)
{
    (void)full;
    tow_config_t cfg;
    example_config(&cfg);
    const double v = 50.0, rho = 1.225;
    printf("\n3. Convergence checks (example body, %g m/s, 40 segments)\n", v);
    double ref = lm_limit(&cfg, v, rho, 40, TOW_LM_QUASI_STATIC, 0.0, INFINITY);
    printf("   EA / T to infinity (quasi-static, light): limit - the inextensible wire's %.9f\n", ref);
    double prev = NAN;
    for (double ea = 1e3; ea <= 1e10; ea *= 10) {
        double s = lm_limit(&cfg, v, rho, 40, TOW_LM_QUASI_STATIC, 0.0, ea);
        printf("     EA/T %7.0e  s_min %.9f  difference %+.3e\n", ea, s, s - ref);
        if (!isnan(prev) && ea <= 1e7)
            CHECK(fabs(prev - ref) / fabs(s - ref) > 7, "1/EA convergence at EA/T %g", ea);
        prev = s;
    }
    double light = lm_limit(&cfg, v, rho, 40, TOW_LM_QUASI_STATIC, 0.0, 0);
    printf("   the wire's weight to zero (quasi-static, weight only: the march's heavy steady shape, no\n"
           "   inertia; section 4 has the physical wire's): limit - light-wire limit %.9f\n", light);
    prev = NAN;
    for (double w = 1e-1; w >= 1e-6; w /= 10) {
        double s = heavy_limit(&cfg, v, 40, w, TOW_LM_WIRE_WEIGHT_ONLY, 0);
        printf("     %8.0e kg/m  s_min %.9f  difference %+.3e\n", w, s, s - light);
        if (!isnan(prev) && w <= 1e-3) CHECK(fabs(prev - light) / fabs(s - light) > 7, "mass convergence at %g", w);
        prev = s;
    }
    printf("   the Schur complement against the whole pencil (massless nodes, EA / T 1e7), quasi-static:\n");
    for (int k = 0; k < 2; ++k) {
        tow_lm_t m;
        double s_schur, s_pencil;
        tow_lm_from_config(&cfg, v, rho, 40, TOW_LM_QUASI_STATIC, &m);
        m.wire_mass_per_m_kg = k ? (double)cfg.wire_mass_per_m_kg : 0.0;
        m.wire = TOW_LM_WIRE_WEIGHT_ONLY;
        m.ea_over_t = 1e7;
        CHECK(tow_lm_limit(&m, 60, &s_schur) == 0, "Schur limit");
        m.pencil = true;
        CHECK(tow_lm_limit(&m, 60, &s_pencil) == 0, "pencil limit");
        printf("     %s: Schur %.9f  pencil %.9f  (%+.1e)\n", k ? "weight only, 0.02 kg/m" : "light wire", s_schur,
               s_pencil, s_pencil / s_schur - 1);
        CHECK(fabs(s_pencil / s_schur - 1) < 1e-7, "the pencil's limit %.12g against the Schur complement's %.12g",
              s_pencil, s_schur);
    }
    printf("   node mass to zero (full drag): the body modes' distance from the light wire's, at s = 60 m\n");
    tow_lm_t m;
    tow_lm_from_config(&cfg, v, rho, 20, TOW_LM_FULL, &m);
    m.wire_mass_per_m_kg = 0;
    double complex r39[6], lt[8];
    const char *n39[6];
    CHECK(tow_lm_sextic_roots(&m, 60.0, r39, n39) == 0, "roots");
    static double complex lam[4096];
    static const char *nm[4096];
    int n = 0;
    CHECK(tow_lm_eig(&m, 60.0, lam, NULL, 4096, &n) == 0, "light full-drag eigenvalues");
    tow_lm_name_modes(&m, lam, NULL, n, r39, n39, nm);
    int nl = 0;
    for (int i = 0; i < n && nl < 6; ++i)
        if (strcmp(nm[i], "wire") != 0) lt[nl++] = lam[i];
    prev = NAN;
    for (double w = 1e-2; w >= 1e-6; w /= 10) {
        m.wire_mass_per_m_kg = w;
        CHECK(tow_lm_eig(&m, 60.0, lam, NULL, 4096, &n) == 0, "full-drag eigenvalues at %g", w);
        double d = 0;
        for (int j = 0; j < nl; ++j) {
            double bd = INFINITY;
            for (int i = 0; i < n; ++i) bd = fmin(bd, cabs(lam[i] - lt[j]));
            d = fmax(d, bd / cabs(lt[j]));
        }
        printf("     %8.0e kg/m  %d eigenvalues, body modes within %.3e\n", w, n, d);
        if (!isnan(prev) && w <= 1e-4 && w >= 1e-5) /* below: the floor of EA = 1e8 T, 1.4e-6 */
            CHECK(prev / d > 7, "node-mass convergence at %g", w);
        prev = d;
    }
}

/* ---- 4. heavy wire (quasi-static drag): weight, inertia, both ---- */

static void print_shift(double s, double light)
{
    if (isinf(s))
        printf(" %9s", "inf");
    else if (isnan(s))
        printf(" %9s", "none");
    else
        printf(" %+8.2f%%", 100 * (s / light - 1));
}

/* One body's table: at each wire mass (given as the wire's weight at the
 * light-wire limit over the body's, f), the limit's shift with the weight
 * only, the inertia only, both, and the two first ones' sum. Returns the
 * example body's shifts at the config's own wire in out[3] (may be NULL). */
static void heavy_table(const char *what, const tow_config_t *c, double v, int nseg, const double *fr, int nf,
                        double light, double out[3])
{
    ref_chain_t ch;
    (void)ref_chain(c, 1.0, v, 1.225, &ch);
    printf("   %s (mu m_w %.1f, V %.0f m/s, %d segments): light-wire s_min %.3f m (sigma %.2f)\n", what, ch.body.mu_mw, v,
           nseg, light, light / ch.c_m);
    printf("     %9s %7s %10s %10s %10s %10s\n", "kg/m", "ratio", "weight", "inertia", "both", "w + i");
    for (int k = 0; k < nf; ++k) {
        const double w = fr[k] > 0 ? fr[k] * (double)c->mass_kg / light : (double)c->wire_mass_per_m_kg;
        double sw = heavy_limit(c, v, nseg, w, TOW_LM_WIRE_WEIGHT_ONLY, 0);
        double si = heavy_limit(c, v, nseg, w, TOW_LM_WIRE_INERTIA_ONLY, 0);
        double sb = heavy_limit(c, v, nseg, w, TOW_LM_WIRE_BOTH, 0);
        CHECK(sw != -1.0 && si != -1.0 && sb != -1.0, "%s: the heavy-wire limits at %g kg/m", what, w);
        printf("     %9.5f %7.4f", w, w * light / (double)c->mass_kg);
        print_shift(sw, light);
        print_shift(si, light);
        print_shift(sb, light);
        if (isfinite(sw) && isfinite(si))
            printf(" %+8.2f%%", 100 * (sw / light + si / light - 2));
        printf("%s\n", fr[k] > 0 ? "" : "  (the config's wire)");
        if (out && fr[k] <= 0) {
            out[0] = sw / light - 1;
            out[1] = si / light - 1;
            out[2] = sb / light - 1;
        }
    }
}

static void heavy_wire(int full)
{
    printf("\n4. Heavy wire, quasi-static drag: the limit's shift from the light wire's with the wire's\n"
           "   weight only, its inertia only, and both (the physical wire); ratio: the wire's weight at the\n"
           "   light-wire limit over the body's. Weight-only and inertia-only are diagnostics.\n");
    tow_config_t cfg;
    example_config(&cfg); /* its wire: 0.02 kg/m */
    const double v = 50.0;
    const double fr[] = {0.01, 0.02, 0.05, 0.1, 0.0};
    const double light = heavy_limit(&cfg, v, 40, 0.0, TOW_LM_WIRE_BOTH, 0);
    double ex[3] = {NAN, NAN, NAN}, lo[3] = {NAN, NAN, NAN};
    heavy_table("example body", &cfg, v, 40, fr, 1, light, NULL); /* ratio 0.01 */
    {
        const double w = fr[0] * (double)cfg.mass_kg / light;
        for (int k = 0; k < 3; ++k) {
            static const tow_lm_wire_t kinds[3] = {TOW_LM_WIRE_WEIGHT_ONLY, TOW_LM_WIRE_INERTIA_ONLY, TOW_LM_WIRE_BOTH};
            lo[k] = heavy_limit(&cfg, v, 40, w, kinds[k], 0) / light - 1;
        }
    }
    /* to first order in the mass the two effects add (a check of either: the steady shape's march
     * carries the weight, the pencil's node masses the inertia); at the config's ratio 0.044 the
     * second order is a third of the whole */
    CHECK(fabs(lo[2] - (lo[0] + lo[1])) < 0.05 * (fabs(lo[0]) + fabs(lo[1])), "ratio 0.01: weight + inertia %+.5f, both %+.5f",
          lo[0] + lo[1], lo[2]);
    if (full) heavy_table("example body", &cfg, v, 40, fr + 1, 3, light, NULL);
    heavy_table("example body", &cfg, v, 40, fr + 4, 1, light, ex);
    /* the weight lengthens the limit, the inertia shortens it by more: the wire with both moves it shorter */
    CHECK(ex[0] > 0.01 && ex[1] < -0.01 && ex[2] < 0 && ex[2] > ex[1], "example body: weight %+.4f inertia %+.4f both %+.4f",
          ex[0], ex[1], ex[2]);

    printf("   mass to zero (both): the limit - the light wire's, example body, 40 segments\n");
    double prev = NAN;
    for (double w = 1e-2; w >= 1e-6; w /= 10) {
        double s = heavy_limit(&cfg, v, 40, w, TOW_LM_WIRE_BOTH, 0);
        printf("     %8.0e kg/m  s_min %.9f  difference %+.3e\n", w, s, s - light);
        /* linear in the mass down to the 1 / EA floor (EA / T 1e7: about 4e-5 m) */
        if (!isnan(prev) && w >= 1e-4) CHECK(fabs(prev - light) / fabs(s - light) > 7, "mass convergence at %g", w);
        prev = s;
    }
    CHECK(fabs(prev - light) < 1e-4 * light, "1e-6 kg/m: %.9f against the light wire's %.9f", prev, light);

    printf("   convergence in N (both, the config's wire), and the split of body and wire modes\n");
    double sn[4];
    for (int k = 0; k < (full ? 4 : 3); ++k) {
        sn[k] = heavy_limit(&cfg, v, 20 << k, (double)cfg.wire_mass_per_m_kg, TOW_LM_WIRE_BOTH, 0);
        printf("     N %4d  s_min %.6f", 20 << k, sn[k]);
        if (k >= 2) printf("  order %.2f", log2((sn[k - 2] - sn[k - 1]) / (sn[k - 1] - sn[k])));
        printf("\n");
    }
    const double rich = tow_lm_richardson(sn[0], sn[1], sn[2]);
    printf("     Richardson 20/40/80: %.6f (%+.2f%% from the light wire's)\n", rich, 100 * (rich / light - 1));
    CHECK(fabs(log2((sn[0] - sn[1]) / (sn[1] - sn[2])) - 2) < 0.3, "order 2 in N with a heavy wire");
    /* from 0.3 to 0.9 the split leaves the limit where it is, to the bit; at 0.2 a mixed mode (about a
     * quarter of its energy in the body, near 5 / tau) counts and is weakly unstable at 100-470 m */
    const double shares[] = {0.2, 0.3, 0.7, 0.9};
    for (size_t k = 0; k < sizeof shares / sizeof shares[0]; ++k) {
        double s = heavy_limit(&cfg, v, 40, (double)cfg.wire_mass_per_m_kg, TOW_LM_WIRE_BOTH, shares[k]);
        printf("     body share %.1f: s_min %.9f (%+.1e)\n", shares[k], s, s / sn[1] - 1);
        if (shares[k] >= 0.3) CHECK(s == sn[1], "example body: the split at %g moves the limit (%g vs %g)", shares[k], s, sn[1]);
    }

    /* the lateral demonstrator, whose (39) pendulum limit binds at 120 m/s */
    tow_config_t lat;
    char err[256];
    if (tow_ini_load("examples/lateral.ini", &lat, err, sizeof err) != 0) {
        CHECK(0, "examples/lateral.ini: %s", err);
        return;
    }
    const int nl = full ? 80 : 40;
    const double ll = heavy_limit(&lat, 120.0, nl, 0.0, TOW_LM_WIRE_BOTH, 0);
    const double frl[] = {0.002, 0.005, 0.01, 0.0};
    heavy_table("lateral demonstrator", &lat, 120.0, nl, frl + (full ? 0 : 3), full ? 4 : 1, ll, NULL);
    printf("     its own wire (0.02 kg/m), both, by the body share:");
    for (int k = 1; k <= 9; k += 2) {
        double s = heavy_limit(&lat, 120.0, nl, (double)lat.wire_mass_per_m_kg, TOW_LM_WIRE_BOTH, 0.1 * k);
        printf(" %.1f:", 0.1 * k);
        if (isinf(s)) printf("inf");
        else if (isnan(s)) printf("none");
        else printf("%.1f", s);
    }
    printf(" m\n");

    if (!full) return;
    unsigned seed = 77;
    int redraws = 0;
    for (int b = 1; b <= 6; ++b) {
        tow_config_t c;
        double vb;
        random_body(&seed, &c, &vb);
        double lb = heavy_limit(&c, vb, 40, 0.0, TOW_LM_WIRE_BOTH, 0);
        if (!isfinite(lb) || lb <= 0) { /* no limit in range: draw another (a bounded number of times) */
            CHECK(++redraws < 50, "the heavy-wire list's random bodies have no light-wire limit");
            if (redraws >= 50) return;
            --b;
            continue;
        }
        char what[32];
        snprintf(what, sizeof what, "random body %d", b);
        heavy_table(what, &c, vb, 40, fr, 4, lb, NULL);
    }
}

/* ---- 5. full drag: what the wire's own motion adds ---- */

static void full_drag(int full)
{
    printf("\n5. Full drag (the wire's own velocity in its drag), light wire\n");
    tow_config_t cfg;
    example_config(&cfg);
    const double v = 50.0, rho = 1.225;
    ref_chain_t ch;
    (void)ref_chain(&cfg, 1.0, v, rho, &ch);
    printf("   the bowing root, example body (tau units): quasi-static (= (39)) and full, 40 segments\n");
    const double sig[] = {0.5, 1.0, 2.0, 5.0, 20.0};
    static double complex lam[4096];
    static const char *nm[4096];
    for (size_t k = 0; k < sizeof sig / sizeof sig[0]; ++k) {
        double s = sig[k] * ch.c_m;
        double complex bq = NAN, bf = NAN, r39[6];
        const char *n39[6];
        for (int d = 0; d < 2; ++d) {
            tow_lm_t m;
            int n = 0;
            tow_lm_from_config(&cfg, v, rho, 40, d ? TOW_LM_FULL : TOW_LM_QUASI_STATIC, &m);
            m.wire_mass_per_m_kg = 0;
            CHECK(tow_lm_sextic_roots(&m, s, r39, n39) == 0 && tow_lm_eig(&m, s, lam, NULL, 4096, &n) == 0, "eig");
            tow_lm_name_modes(&m, lam, NULL, n, r39, n39, nm);
            for (int i = 0; i < n; ++i)
                if (strcmp(nm[i], "bowing") == 0 && cimag(lam[i]) > 0) {
                    if (d)
                        bf = lam[i];
                    else
                        bq = lam[i];
                }
        }
        printf("     sigma %5.2f  quasi-static %+.5f %+.5fi   full %+.5f %+.5fi", sig[k], creal(bq), cimag(bq),
               creal(bf), cimag(bf));
        if (creal(bq) < 0 && creal(bf) < 0)
            printf("   damping x %.1f\n", creal(bf) / creal(bq));
        else
            printf("   %s -> %s\n", creal(bq) < 0 ? "stable" : "unstable", creal(bf) < 0 ? "stable" : "unstable");
        if (creal(bq) < 0 && !isnan(creal(bf)))
            CHECK(creal(bf) < creal(bq), "the wire's motion adds damping to bowing at sigma %g", sig[k]);
    }
    printf("   limits, m: the paper's (51) and (39), the lumped model quasi-static and full (40 segments)\n");
    const int nb = full ? 12 : 3;
    unsigned seed = 99;
    int redraws = 0;
    for (int b = 0; b < nb; ++b) {
        tow_config_t c;
        double vb;
        pick_body(b, &seed, &c, &vb);
        if (b % 2) c.pitch_inertia_kgm2 *= 15.0f; /* low mu m_w: (39) may bind */
        ref_advice_t a;
        if (ref_advise(&c, 100.0, vb, 1.225, &a) != 0 || !isfinite(a.s_min_exact_m)) {
            CHECK(++redraws < 50 && b > 0, "body %d of the full-drag list has no exact limit", b);
            if (redraws >= 50 || b == 0) return;
            --b;
            continue;
        }
        double q = lm_limit(&c, vb, 1.225, 40, TOW_LM_QUASI_STATIC, 0.0, 0);
        double t0 = now_s();
        double f = lm_limit(&c, vb, 1.225, 40, TOW_LM_FULL, 0.0, 0);
        double dt = now_s() - t0;
        printf("     mu m_w %6.1f V %5.1f: (51) %8.3f  (39) %8.3f  lumped q-s %8.3f  full ", a.ch.body.mu_mw, vb,
               a.s_min51_m, a.s_min_exact_m, q);
        if (isnan(f))
            printf("    none");
        else
            printf("%8.3f", f);
        printf("  (%s binds; full drag %.0f ms)\n", a.s_min_exact_m > a.s_min51_m ? "(39)" : "(51)", 1e3 * dt);
        if (full)
            printf("       (cd %.9g czw %.9g cma %.9g cmq %.9g B %.9g m %.9g)\n", (double)c.cd, (double)c.czw, (double)c.cma,
                   (double)c.cmq, (double)c.pitch_inertia_kgm2, (double)c.mass_kg);
        CHECK(isnan(f) || f <= q * (1 + 1e-9), "full drag never raises the limit here: %g vs %g", f, q);
    }
}

int main(int argc, char **argv)
{
    int full = argc > 1 && strcmp(argv[1], "--full") == 0;
    if (argc > 1 && !full) {
        fprintf(stderr, "Usage: lumped_check [--full]\n");
        return 2;
    }
    double t0 = now_s();
    proof_eigenvalues();
    proof_limit(full, 1919u);
    convergence(full);
    heavy_wire(full);
    full_drag(full);
    printf("\n%s: %d failed checks (%.1f s)\n", failures ? "FAIL" : "PASS", failures, now_s() - t0);
    return failures ? 1 : 0;
}
