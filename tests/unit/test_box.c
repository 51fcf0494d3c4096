/* test_box.c - the limits over the tolerance box (firmware/tow_box.h)
 * against the exact double path's dense sampling of the box: for random
 * bodies, boxes, margins and airspeeds, every point of the 3^5 grid (each
 * of C_D, C_Zw, C_ma, C_mq, B at -f, 0, +f) and random interior points is
 * a body of its own, its limits computed by ref_long_limits (dense scan,
 * bisection); the float advisor's limit over the box must never be below
 * their worst (beyond the float core's own accuracy for one body, 1e-3),
 * and how far above it is reported. At three lengths a case (150 m, and
 * just below and above the dense worst sextic limit) the box's test of
 * the present length must fail wherever a sample body's sextic does (HOLD
 * needs the length stable everywhere in the box). Also: tolerance 0 gives the nominal
 * advisory bit for bit; the box's flag 21 and s_min_nominal_m.
 * TOW_BOX_CASES, TOW_BOX_SEED: more cases offline. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "example_config.h"
#include "ref_advise.h"
#include "tow_advisor.h"
#include "tow_box.h"
#include "tow_table.h"

static tow_adv_t adv;

static double urand(unsigned *s, double lo, double hi)
{
    *s = *s * 1664525u + 1013904223u;
    return lo + (hi - lo) * ((*s >> 8) & 0xFFFFFF) / 16777216.0;
}

/* one update of a fresh advisor at tas and cable, and radio_m when it is
 * not NaN (without it: no radio height, no ground-clearance limit) */
static void advise_radio(const tow_config_t *c, float tas, float cable, float radio_m, tow_advisory_t *o)
{
    memset(o, 0, sizeof *o); /* padding too: records are compared as bytes */
    assert_int_equal(tow_adv_init(&adv, c, NULL), TOW_OK);
    tow_adv_set_input(&adv, TOW_IN_TAS, tas, 1000u);
    tow_adv_set_input(&adv, TOW_IN_CABLE, cable, 1000u);
    if (!isnan(radio_m)) tow_adv_set_input(&adv, TOW_IN_RADIO_HEIGHT, radio_m, 1000u);
    assert_int_equal(tow_adv_update(&adv, 1000u, o), TOW_OK);
}

static void advise(const tow_config_t *c, float tas, float cable, tow_advisory_t *o)
{
    advise_radio(c, tas, cable, NAN, o);
}

/* c with a sample's five coefficients f: C_D, C_Zw, C_ma, C_mq, B */
static tow_config_t sample_config(const tow_config_t *c, const double f[5])
{
    tow_config_t x = *c;
    x.cd = (float)f[0], x.czw = (float)f[1], x.cma = (float)f[2], x.cmq = (float)f[3];
    x.pitch_inertia_kgm2 = (float)f[4];
    return x;
}

/* where a sample f lies in c's box, in fractions of each tolerance (the
 * offset itself where a tolerance is 0) */
static void box_fractions(const tow_config_t *c, const double f[5], double u[5])
{
    const double base[5] = {c->cd, c->czw, c->cma, c->cmq, c->pitch_inertia_kgm2};
    const double tol[5] = {c->tol_cd, c->tol_czw, c->tol_cma, c->tol_cmq, c->tol_inertia};
    for (int k = 0; k < 5; ++k) u[k] = (f[k] / base[k] - 1.0) / ((tol[k] > 0) ? tol[k] : 1.0);
}

/* a limit in metres as a number to compare: NaN (none) is 0 */
static double as_len(double v)
{
    return (v == v) ? v : 0.0;
}

static int cmp_d(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void report(const char *what, double *r, int n)
{
    if (n == 0) return;
    qsort(r, (size_t)n, sizeof r[0], cmp_d);
    printf("  %-22s %4d cases: box / dense worst  min %.4f  median %.4f  90%% %.4f  max %.4f\n", what, n, r[0],
           r[n / 2], r[(9 * n) / 10], r[n - 1]);
}

/* c's five tolerances, each 0 (one in five) or 2 % to f_max */
static void random_tolerances(unsigned *seed, tow_config_t *c, double f_max)
{
    float *tol[5] = {&c->tol_cd, &c->tol_czw, &c->tol_cma, &c->tol_cmq, &c->tol_inertia};
    for (int k = 0; k < 5; ++k) *tol[k] = (urand(seed, 0, 1) < 0.2) ? 0.0f : (float)urand(seed, 0.02, f_max);
}

/* A random body and box, test_box_vs_dense's ranges (lateral false), or
 * around examples/lateral.ini's light, low-drag body with weak pitch
 * stiffness, where the lateral band (62) sets s_min and the
 * length often has no V_min; each tolerance 0 (one in five) or 2-30 %. */
static void random_box(unsigned *seed, tow_config_t *c, int cs, bool lateral)
{
    example_config(c);
    if (lateral) {
        c->mass_kg = (float)urand(seed, 30, 60);
        c->ref_area_m2 = 0.098f, c->ref_length_m = 0.7f;
        c->cd = (float)urand(seed, 0.1, 0.2);
        c->czw = (float)urand(seed, 4, 7);
        c->cma = (float)urand(seed, -0.12, -0.04);
        c->cmq = (float)urand(seed, -0.06, -0.02);
        c->pitch_inertia_kgm2 = (float)urand(seed, 3, 8);
        c->drum_length_m = 1500.0f, c->light_wire_fraction = 0.5f, c->margin = 0.1f;
    } else {
        c->cd = (float)urand(seed, 0.12, 0.8);
        c->czw = (float)urand(seed, 1.5, 6.0);
        c->cma = (float)urand(seed, -1.5, -0.15);
        c->cmq = (float)urand(seed, -1.5, -0.2);
        c->pitch_inertia_kgm2 = (float)urand(seed, 0.8, 4.0);
        c->margin = (cs % 2) ? 0.1f : 0.0f;
    }
    random_tolerances(seed, c, 0.3);
}

/* point p of c's dense sample: p < 243 the 3^5 grid (each coefficient at
 * -f, 0, +f), above it a random interior point; f = C_D, C_Zw, C_ma, C_mq, B */
static void dense_sample(const tow_config_t *c, int p, unsigned *seed, double f[5])
{
    const double base[5] = {c->cd, c->czw, c->cma, c->cmq, c->pitch_inertia_kgm2};
    const double tol[5] = {c->tol_cd, c->tol_czw, c->tol_cma, c->tol_cmq, c->tol_inertia};
    for (int k = 0, g = p; k < 5; ++k, g /= 3) {
        const double u = (p < 243) ? (double)(g % 3 - 1) : urand(seed, -1, 1);
        f[k] = base[k] * (1.0 + u * tol[k]);
    }
}

/* corner q of shape k's box (bit 0: z_w high, bit 1: m_q, bit 2: mu m_w) */
static tow_body_nd_t box_corner(const tow_box_t *b, int k, int q)
{
    tow_body_nd_t y = b->lo[k];
    if (q & 1) y.z_w = b->hi[k].z_w;
    if (q & 2) y.m_q = b->hi[k].m_q;
    if (q & 4) y.mu_mw = b->hi[k].mu_mw;
    return y;
}

/* whether the box's own intervals (tow_box_make: z_w, m_q and mu m_w
 * each an interval at every shape, B's correlation between m_q and mu m_w
 * dropped) hold a body unstable at cable_m: the exact path on the (z_w,
 * mu m_w) rectangle at the smallest m_q (21 x 21) and the lateral quartic
 * at the eight corners, at each shape. Tells a refusal of HOLD that the
 * box's construction makes from one of its test's own making. */
static int box_intervals_unstable(const tow_config_t *c, float tas, float cable_m)
{
    static tow_box_t b;
    tow_chain_t nom;
    assert_int_equal(tow_chain_eval(c, cable_m, tas, 1.225f, &nom), TOW_OK);
    assert_int_equal(tow_box_make(c, &nom, &b), TOW_OK);
    for (int k = 0; k < b.n_test; ++k) {
        const tow_body_nd_t *lo = &b.lo[k], *hi = &b.hi[k];
        const double phi = b.ch[k].phi_rad, sig = b.ch[k].sigma;
        for (int i = 0; i <= 20; ++i) {
            for (int m = 0; m <= 20; ++m) {
                const ref_body_t rb = {lo->k_d, lo->z_w + (hi->z_w - lo->z_w) * i / 20.0, lo->m_q,
                                       lo->mu_mw + (hi->mu_mw - lo->mu_mw) * m / 20.0};
                if (!ref_long_stable(phi, sig, &rb)) return 1;
            }
        }
        for (int q = 0; q < 8; ++q) {
            const tow_body_nd_t y = box_corner(&b, k, q);
            const ref_body_t rb = {y.k_d, y.z_w, y.m_q, y.mu_mw};
            if (!ref_lat_stable(phi, sig, &rb)) return 1;
        }
    }
    return 0;
}

/* the number of cases from the environment variable name (dflt without
 * it) and the seed from TOW_BOX_SEED (4242 without it) */
static int env_cases(const char *name, int dflt, unsigned *seed)
{
    const char *ec = getenv(name), *es = getenv("TOW_BOX_SEED");
    *seed = es ? (unsigned)atoi(es) : 4242u;
    return ec ? atoi(ec) : dflt;
}

static void test_box_vs_dense(void **state)
{
    (void)state;
    unsigned seed;
    const int ncases = env_cases("TOW_BOX_CASES", 30, &seed);
    const unsigned seed0 = seed;
    static double r51[100000], rex[100000];
    static double rmin[100000];
    int n51 = 0, nex = 0, nmin = 0, done = 0, worse = 0, ex_below = 0, hold_checked = 0, hold_wrong = 0, hold_said = 0;
    int all_stable = 0, box_refused = 0, box_wide = 0;
    double ex_gap = 0.0;
    for (int cs = 0; cs < ncases; ++cs) {
        tow_config_t c;
        tow_advisory_t o;
        random_box(&seed, &c, cs, false);
        const float tas = (float)urand(&seed, 30, 100);
        advise(&c, tas, 150.0f, &o);
        if (o.command == TOW_CMD_INVALID) continue; /* phi beyond the table at some shape */
        /* the dense sample: the grid, then random points inside */
        double w51 = 0.0, wex = 0.0, wmin = 0.0, arg[5] = {0, 0, 0, 0, 0};
        static double fs[243 + 32][5]; /* the sample, kept for the present-length checks below */
        for (int p = 0; p < 243 + 32; ++p) {
            double *f = fs[p];
            dense_sample(&c, p, &seed, f);
            const tow_config_t x = sample_config(&c, f);
            ref_chain_t ch;
            double s51, sex;
            assert_int_equal(ref_chain(&x, 150.0, tas, 1.225, &ch), 0);
            ref_long_limits(ch.phi_rad, &ch.body, c.margin, 600, &s51, &sex);
            w51 = fmax(w51, as_len(s51 * ch.c_m));
            wmin = fmax(wmin, fmax(as_len(s51 * ch.c_m), as_len(sex * ch.c_m)));
            if (as_len(sex * ch.c_m) > wex) {
                wex = as_len(sex * ch.c_m);
                box_fractions(&c, f, arg);
            }
        }
        const double b51 = as_len(o.s_min51_m), bex = as_len(o.s_min_exact_m);
        const double bmin = fmax(b51, bex);
        /* (51) over the box is exact by construction, and s_min (the larger
         * of the two) must hold; the sextic's own limit over the box is
         * taken at two corner bodies, which is not always its worst: counted */
        if (b51 < w51 * (1.0 - 1e-3) || bmin < wmin * (1.0 - 1e-3)) {
            ++worse;
            print_error("case %d: box (51) %.6g, s_min %.6g below the dense worst %.6g, %.6g\n", cs, b51, bmin, w51,
                        wmin);
        }
        if (bex < wex * (1.0 - 1e-3)) {
            ++ex_below;
            ex_gap = fmax(ex_gap, 1.0 - bex / wex);
            printf("  case %d: the box's exact limit %.5g below the dense worst %.5g (at cd %+.2f czw %+.2f cma %+.2f "
                   "cmq %+.2f B %+.2f of their tolerances); (51) %.5g sets s_min above both\n",
                   cs, bex, wex, arg[0], arg[1], arg[2], arg[3], arg[4], b51);
        }
        /* HOLD needs the present length stable everywhere in the box: at
         * lengths just below and above the dense worst sextic limit (where
         * the worst body is unstable, then stable) and at 150 m, the box's
         * exact test must fail wherever a sample body's sextic does */
        const double lens[3] = {150.0, wex * (1.0 - 2e-3), wex * (1.0 + 2e-3)};
        for (int li = 0; li < 3; ++li) {
            if (!(lens[li] > 1.0)) continue;
            bool any_unstable = false;
            int pu = -1;
            for (int p = 0; p < 243 + 32 && !any_unstable; ++p) {
                const tow_config_t x = sample_config(&c, fs[p]);
                ref_chain_t ch;
                if (ref_chain(&x, lens[li], tas, 1.225, &ch) == 0 && ch.sigma >= 0.3 && ch.sigma <= 300.0) {
                    any_unstable = !ref_long_stable(ch.phi_rad, ch.sigma, &ch.body);
                    pu = p;
                }
            }
            if (!any_unstable) { /* every sample stable: is the box's test? (how conservative it is) */
                tow_advisory_t ol;
                advise(&c, tas, (float)lens[li], &ol);
                ++all_stable;
                box_refused += !ol.exact_stable;
                if (!ol.exact_stable) box_wide += box_intervals_unstable(&c, tas, (float)lens[li]);
            }
            if (any_unstable) {
                tow_advisory_t ol;
                advise(&c, tas, (float)lens[li], &ol);
                ++hold_checked;
                hold_said += ol.command == TOW_CMD_HOLD;
                if (ol.exact_stable) {
                    ++hold_wrong;
                    double u[5];
                    box_fractions(&c, fs[pu], u);
                    tow_config_t x = sample_config(&c, fs[pu]);
                    tow_advisory_t ox;
                    x.tol_cd = x.tol_czw = x.tol_cma = x.tol_cmq = x.tol_inertia = 0.0f;
                    advise(&x, tas, (float)lens[li], &ox);
                    print_error("case %d: a sample body's sextic fails at %.6g m (cd %+.2f czw %+.2f cma %+.2f cmq %+.2f "
                                "B %+.2f of their tolerances; dense worst limit %.6g m; that body alone in float: %s), "
                                "the box's exact test passes (s_min %.6g m, command %d; tolerances %.3f %.3f %.3f %.3f %.3f)\n",
                                cs, lens[li], u[0], u[1], u[2], u[3], u[4], wex, ox.exact_stable ? "stable" : "unstable",
                                (double)ol.s_min_m, (int)ol.command, (double)c.tol_cd, (double)c.tol_czw, (double)c.tol_cma, (double)c.tol_cmq,
                                (double)c.tol_inertia);
                }
            }
        }
        if (wmin > 0) rmin[nmin++] = bmin / wmin;
        if (isfinite(b51) && isfinite(w51) && w51 > 0) r51[n51++] = b51 / w51;
        if (isfinite(bex) && isfinite(wex) && wex > 0) rex[nex++] = bex / wex;
        /* the box's flag and the nominal column */
        tow_config_t nom = c;
        tow_advisory_t on;
        nom.tol_cd = nom.tol_czw = nom.tol_cma = nom.tol_cmq = nom.tol_inertia = 0.0f;
        advise(&nom, tas, 150.0f, &on);
        assert_true(o.s_min_nominal_m == on.s_min_m || (isnan(o.s_min_nominal_m) && isnan(on.s_min_m)));
        assert_true(((o.flags & TOW_F_MIN_BY_TOLERANCE) != 0u) == (o.s_min_m > on.s_min_m));
        assert_true(as_len(o.s_min_m) >= as_len(on.s_min_m));
        assert_true(!(o.s_max_m > on.s_max_m));
        ++done;
    }
    printf("  tolerance box against dense sampling (3^5 grid + 32 interior points each), seed %u:\n", seed0);
    report("(51) lower limit", r51, n51);
    report("exact lower limit", rex, nex);
    report("s_min (max of the two)", rmin, nmin);
    printf("  %d of %d cases evaluated; (51) or s_min below the dense worst: %d; the exact limit alone below it: %d "
           "(by up to %.1f %%)\n", done, ncases, worse, ex_below, 100.0 * ex_gap);
    printf("  present lengths where a sample body's sextic fails: %d; the box's exact test passed at %d of them, "
           "HOLD at %d\n", hold_checked, hold_wrong, hold_said);
    printf("  present lengths where every sample body's sextic holds: %d; the box's exact test failed at %d of them, "
           "%d where the box's own intervals (B's correlation dropped) hold an unstable body\n",
           all_stable, box_refused, box_wide);
    assert_int_equal(worse, 0);
    assert_int_equal(hold_wrong, 0);
    assert_int_equal(hold_said, 0);
    assert_true(hold_checked >= ncases / 2);
    assert_true(done >= ncases / 2);
}

/* The other limits over the box against the exact path's whole advisory
 * (ref_advise: s_min with the lateral limit and min_length, s_max, V_min
 * by a dense scan in airspeed) at every point of the dense sample, at a
 * random length and radio height: s_min never below the samples' largest, s_max never
 * above their smallest, V_min never below their highest, and none (NaN)
 * wherever a sample has none (the length stable at no airspeed in
 * tas_min..tas_max). Beyond the float core's accuracy for one body: 1e-3
 * for the lengths (test_box_vs_dense), 1e-4 for V_min (test_advisor).
 * Half the cases are around examples/lateral.ini's body, where the
 * lateral band sets s_min. s_max's part that moves with the body is the
 * ground-clearance limit (the sag depth beta c depends on C_D's shape),
 * which the reference adds from ref_sigma_of_beta. TOW_BOX_LIMIT_CASES:
 * more offline. */
static void test_box_limits_dense(void **state)
{
    (void)state;
    unsigned seed;
    const int ncases = env_cases("TOW_BOX_LIMIT_CASES", 4, &seed);
    const unsigned seed0 = seed;
    static double rmin[100000], rmax[100000], rv[100000];
    int nmin = 0, nmax = 0, nv = 0, done = 0, vnone = 0, vnone_box = 0, smin_lat = 0, smax_gnd = 0, bad = 0;
    for (int cs = 0; cs < ncases; ++cs) {
        tow_config_t c;
        tow_advisory_t o;
        random_box(&seed, &c, cs, (cs % 2) == 1);
        const float tas = (float)urand(&seed, 30, (cs % 2) ? 130 : 100);
        const float cable = (float)urand(&seed, 20, 400), radio_m = (float)urand(&seed, 80, 600);
        advise_radio(&c, tas, cable, radio_m, &o);
        if (o.command == TOW_CMD_INVALID) continue;
        double wmin = 0.0, wmax = INFINITY, wv = 0.0;
        bool none = false, lat_min = false, gnd_max = false;
        for (int p = 0; p < 243 + 32; ++p) {
            double f[5];
            dense_sample(&c, p, &seed, f);
            const tow_config_t x = sample_config(&c, f);
            ref_advice_t a;
            assert_int_equal(ref_advise(&x, cable, tas, 1.225, &a), 0);
            if (a.s_min_m > wmin) wmin = a.s_min_m, lat_min = a.s_min_m == a.s_min_lateral_m;
            /* the ground-clearance limit (ref_advise has none): depth beta c down to radio_m less the clearance */
            const double ground = ref_sigma_of_beta(a.ch.phi_rad, (radio_m - c.ground_clearance_m) / a.ch.c_m) * a.ch.c_m;
            if (ground < a.s_max_m) a.s_max_m = ground;
            if (a.s_max_m < wmax) wmax = a.s_max_m, gnd_max = a.s_max_m == ground;
            if (isnan(a.v_min_mps))
                none = true;
            else
                wv = fmax(wv, a.v_min_mps);
        }
        ++done;
        smin_lat += lat_min, smax_gnd += gnd_max;
        const bool below = !(o.s_min_m >= wmin * (1.0 - 1e-3)) && !(isinf(o.s_min_m) && isinf(wmin));
        const bool above = o.s_max_m > wmax * (1.0 + 1e-3);
        bool vbad;
        if (none) {
            ++vnone;
            vbad = !isnan(o.v_min_mps);
        } else {
            vnone_box += isnan(o.v_min_mps); /* none where the samples have one: the worst, allowed */
            vbad = o.v_min_mps < wv * (1.0 - 1e-4);
            if (!isnan(o.v_min_mps)) rv[nv++] = o.v_min_mps / wv;
        }
        if (below || above || vbad) {
            ++bad;
            print_error("case %d (%s, %.1f m/s, %.1f m): s_min %.6g against the dense worst %.6g, s_max %.6g against %.6g, "
                        "V_min %.6g against %.6g%s\n",
                        cs, (cs % 2) ? "lateral" : "wide", (double)tas, (double)cable, (double)o.s_min_m, wmin,
                        (double)o.s_max_m, wmax, (double)o.v_min_mps, none ? NAN : wv, none ? " (a sample has none)" : "");
        }
        if (isfinite(wmin) && wmin > 0) rmin[nmin++] = o.s_min_m / wmin;
        if (isfinite(wmax) && wmax > 0) rmax[nmax++] = o.s_max_m / wmax;
    }
    printf("  s_min, s_max and V_min over the box against the whole exact advisory (3^5 grid + 32 interior points "
           "each), seed %u:\n", seed0);
    report("s_min", rmin, nmin);
    report("s_max", rmax, nmax);
    report("V_min", rv, nv);
    printf("  %d of %d cases; the dense worst s_min is the lateral limit in %d, s_max the ground-clearance limit in %d; "
           "a sample has no V_min in %d (the box none in each); the box none where every sample has one: %d; out of "
           "bounds: %d\n",
           done, ncases, smin_lat, smax_gnd, vnone, vnone_box, bad);
    assert_int_equal(bad, 0);
    assert_true(done >= ncases / 2);
    assert_true(ncases < 4 || (smin_lat > 0 && smax_gnd > 0 && nv > 0 && vnone > 0)); /* every kind is tried */
}

/* Boxes around bodies whose sextic (39) limit sets s_min, above (51)'s
 * (weak pitch stiffness, mu m_w about 2-12: the pendulum mode; the kind of
 * body tests/host/lumped_check.c follows to 739 m). There the sextic's limit
 * over the box is s_min itself, so the two bodies it is taken at
 * (tow_box.h: mu m_w and m_q smallest, z_w at each end) must give the
 * dense worst: checked against the 3^5 grid and 32 interior points.
 * Tolerances 0 or 2-10 % (wider ones leave these bodies no stable length
 * in the table). TOW_BOX_BIND_CASES: more offline. */
static void test_box_exact_binds(void **state)
{
    (void)state;
    unsigned seed;
    const int ncases = env_cases("TOW_BOX_BIND_CASES", 10, &seed);
    const unsigned seed0 = seed;
    static double rex[100000];
    int nex = 0, done = 0, tries = 0, below = 0, binds = 0;
    while (done < ncases && tries < 1000 * ncases) {
        ++tries;
        tow_config_t c;
        example_config(&c);
        c.mass_kg = (float)urand(&seed, 8, 60);
        c.cd = (float)urand(&seed, 0.1, 0.8);
        c.czw = (float)urand(&seed, 1.5, 7);
        c.cma = (float)-urand(&seed, 0.05, 1.5);
        c.cmq = (float)-urand(&seed, 0.02, 1.5);
        c.pitch_inertia_kgm2 = (float)urand(&seed, 0.5, 60);
        c.drum_length_m = 3000.0f;
        const double tas = urand(&seed, 30, 110);
        ref_chain_t ch;
        double s51, sex;
        if (ref_chain(&c, 150.0, tas, 1.225, &ch) != 0) continue;
        ref_long_limits(ch.phi_rad, &ch.body, c.margin, 600, &s51, &sex);
        if (!(as_len(sex) > 1.05 * as_len(s51)) || !(sex * ch.c_m < 1500.0)) continue;
        random_tolerances(&seed, &c, 0.1);
        tow_advisory_t o;
        advise(&c, (float)tas, 150.0f, &o);
        if (o.command == TOW_CMD_INVALID) continue;
        double wex = 0.0, wmin = 0.0;
        bool ok = true;
        for (int p = 0; p < 243 + 32 && ok; ++p) {
            double f[5];
            dense_sample(&c, p, &seed, f);
            const tow_config_t x = sample_config(&c, f);
            ok = ref_chain(&x, 150.0, tas, 1.225, &ch) == 0;
            if (ok) {
                ref_long_limits(ch.phi_rad, &ch.body, c.margin, 600, &s51, &sex);
                wex = fmax(wex, as_len(sex * ch.c_m));
                wmin = fmax(wmin, fmax(as_len(s51 * ch.c_m), wex));
            }
        }
        if (!ok || isinf(wex)) continue; /* a sample with no stable length in the table */
        ++done;
        const double bex = as_len(o.s_min_exact_m), bmin = fmax(as_len(o.s_min51_m), bex);
        binds += wex >= wmin;
        if (bex < wex * (1.0 - 1e-3) || bmin < wmin * (1.0 - 1e-3)) {
            ++below;
            print_error("body %d (%.1f m/s): the box's exact limit %.6g, s_min %.6g; the dense worst %.6g, %.6g\n", done,
                        tas, bex, bmin, wex, wmin);
        }
        if (wex > 0) rex[nex++] = bex / wex;
    }
    printf("  bodies whose sextic limit sets s_min, boxes of 2-10 %%, seed %u:\n", seed0);
    report("exact lower limit", rex, nex);
    printf("  %d boxes (%d bodies tried); the sextic limit is the dense worst s_min in %d; the box's below it: %d\n", done,
           tries, binds, below);
    assert_int_equal(below, 0);
    assert_int_equal(done, ncases);
    assert_true(binds >= ncases / 2);
}

/* tolerance 0 is today's advisory bit for bit: the record of a config
 * without [tolerance] and of one with explicit zeros are the same bits */
static void test_zero_tolerance(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    const float speeds[] = {30, 40, 60, 90};
    for (size_t i = 0; i < 4; ++i) {
        tow_advisory_t a, b;
        advise(&c, speeds[i], 150.0f, &a);
        assert_false(adv.box_on);
        tow_config_t z = c;
        z.tol_cd = z.tol_czw = z.tol_cma = z.tol_cmq = z.tol_inertia = 0.0f;
        advise(&z, speeds[i], 150.0f, &b);
        assert_memory_equal(&a, &b, sizeof a);
        assert_false(a.flags & TOW_F_MIN_BY_TOLERANCE);
        assert_true(a.s_min_nominal_m == a.s_min_m);
    }
}

/* a box makes HOLD stricter, never looser: along a sweep of lengths the
 * box never says HOLD where the nominal body does not, and its V_min is
 * never below the nominal one */
static void test_box_stricter(void **state)
{
    (void)state;
    tow_config_t c, t;
    example_config(&c);
    t = c;
    t.tol_cd = t.tol_czw = t.tol_cma = t.tol_cmq = t.tol_inertia = 0.15f;
    int holds_nom = 0, holds_box = 0;
    for (float s = 20.0f; s <= 400.0f; s += 5.0f) {
        tow_advisory_t a, b;
        advise(&c, 50.0f, s, &a);
        advise(&t, 50.0f, s, &b);
        holds_nom += a.command == TOW_CMD_HOLD;
        holds_box += b.command == TOW_CMD_HOLD;
        assert_false(b.command == TOW_CMD_HOLD && a.command != TOW_CMD_HOLD);
        if (isfinite(b.v_min_mps) && isfinite(a.v_min_mps)) assert_true(b.v_min_mps >= a.v_min_mps);
        if (isfinite(a.v_min_mps) == 0) assert_false(isfinite(b.v_min_mps));
    }
    assert_true(holds_box > 0 && holds_box < holds_nom);
}

/* an inner mu m_w: a box (seed 777's case 7 of test_box_vs_dense) whose
 * sextic at some lengths is unstable for a body with C_ma inside its
 * tolerance while both of the box's bodies at the smallest mu m_w (what
 * the present-length test judged before it took mu m_w's whole interval)
 * are stable; there the box's exact test must fail */
static void test_box_inner_mu(void **state)
{
    (void)state;
    tow_config_t c;
    example_config(&c);
    c.cd = 0.774f, c.czw = 3.908f, c.cma = -0.436f, c.cmq = -0.610f, c.pitch_inertia_kgm2 = 3.136f;
    c.tol_cd = 0.0f, c.tol_czw = 0.0f, c.tol_cma = 0.184f, c.tol_cmq = 0.137f, c.tol_inertia = 0.067f;
    c.margin = 0.1f;
    const float tas = 98.5f;
    int inner = 0;
    for (float s = 20.0f; s <= 45.0f; s += 0.25f) {
        tow_advisory_t o;
        advise(&c, tas, s, &o);
        static tow_box_t b;
        tow_chain_t nom;
        assert_int_equal(tow_chain_eval(&c, s, tas, 1.225f, &nom), TOW_OK);
        assert_int_equal(tow_box_make(&c, &nom, &b), TOW_OK);
        tow_wire_t w;
        assert_int_equal(tow_table_lookup(b.ch[0].phi_rad, b.ch[0].sigma, &w), TOW_OK);
        const bool corners = tow_long_stable(&w, &b.worst[0][0]) && tow_long_stable(&w, &b.worst[0][1]);
        bool any = false; /* the 3^3 grid of C_ma, C_mq, B (the others have no tolerance) */
        for (int p = 0; p < 27 && !any; ++p) {
            tow_config_t x = c;
            ref_chain_t ch;
            x.cma = c.cma * (1.0f + (float)(p % 3 - 1) * c.tol_cma);
            x.cmq = c.cmq * (1.0f + (float)(p / 3 % 3 - 1) * c.tol_cmq);
            x.pitch_inertia_kgm2 = c.pitch_inertia_kgm2 * (1.0f + (float)(p / 9 - 1) * c.tol_inertia);
            assert_int_equal(ref_chain(&x, s, tas, 1.225, &ch), 0);
            any = !ref_long_stable(ch.phi_rad, ch.sigma, &ch.body);
        }
        if (any) assert_false(o.exact_stable);
        inner += any && corners;
    }
    printf("  inner mu m_w: %d lengths where a grid body is unstable and both smallest-mu bodies stable; the box's test "
           "failed at each\n", inner);
    assert_true(inner > 0);
}

/* The rectangle of z_w and mu m_w (m_q fixed) at one wire: a synthetic
 * one (wire and body values found by a random search of the sextic's
 * coefficient formulas; no box of a physical body made from the SPEC's
 * ranges showed this, in 56,615 lengths near the sextic's limit) with an
 * unstable island inside that reaches the mu_hi edge at inner z_w, while
 * both mu m_w edges (the z_w ends) are stable at every sample. The box's
 * test must fail there (its z_w edges), and pass on the part of the
 * rectangle below the island, which dense sampling finds stable. */
static bool rect_dense_stable(const tow_wire_t *w, tow_body_nd_t b, float z_lo, float z_hi, float mu_lo, float mu_hi,
                              bool ends_only)
{
    bool ok = true;
    for (int i = 0; i <= 60 && ok; ++i) {
        if (ends_only && i != 0 && i != 60) continue;
        for (int m = 0; m <= 60 && ok; ++m) {
            b.z_w = z_lo + (z_hi - z_lo) * (float)i / 60.0f;
            b.mu_mw = mu_lo + (mu_hi - mu_lo) * (float)m / 60.0f;
            ok = tow_long_stable(w, &b);
        }
    }
    return ok;
}

static void make_rect(tow_box_t *b, const tow_body_nd_t *lo, float z_hi, float mu_hi)
{
    memset(b, 0, sizeof *b);
    b->n = b->n_test = 1;
    b->lo[0] = b->hi[0] = *lo;
    b->hi[0].z_w = z_hi;
    b->hi[0].mu_mw = mu_hi;
    b->worst[0][0] = b->worst[0][1] = *lo;
    b->worst[0][1].z_w = z_hi;
    tow_sextic_pre(&b->worst[0][0], &b->pre[0][0]);
    tow_sextic_pre(&b->worst[0][1], &b->pre[0][1]);
}

static void test_box_zw_edge(void **state)
{
    (void)state;
    static tow_box_t b;
    tow_wire_t w;
    memset(&w, 0, sizeof w);
    w.a1 = 9.506f, w.b2 = 4.283f, w.P = 1.014f;
    const tow_body_nd_t lo = {.k_d = 0.243f, .z_w = 1.577f, .m_q = 1.066f, .mu_mw = 20.01f};
    const float z_hi = 27.75f, mu_hi = 68.86f, z_below = 8.5f;
    /* the island: both z_w ends stable over mu m_w, an inner z_w not */
    assert_true(rect_dense_stable(&w, lo, lo.z_w, z_hi, lo.mu_mw, mu_hi, true));
    assert_false(rect_dense_stable(&w, lo, lo.z_w, z_hi, lo.mu_mw, mu_hi, false));
    tow_body_nd_t at = lo;
    at.z_w = 15.0f, at.mu_mw = mu_hi; /* on the mu_hi edge */
    assert_false(tow_long_stable(&w, &at));
    make_rect(&b, &lo, z_hi, mu_hi);
    assert_false(tow_box_long_stable(&b, 0, &w));
    /* below the island the whole rectangle is stable, and so is the box */
    assert_true(rect_dense_stable(&w, lo, lo.z_w, z_below, lo.mu_mw, mu_hi, false));
    make_rect(&b, &lo, z_below, mu_hi);
    assert_true(tow_box_long_stable(&b, 0, &w));
}

/* a random synthetic wire (a1, b2, P) and body (the rectangle's low
 * corner), over the wide ranges of the search that found
 * test_box_zw_edge's rectangle; drawn in this order */
static void random_wire_body(unsigned *seed, tow_wire_t *w, tow_body_nd_t *lo)
{
    memset(w, 0, sizeof *w);
    w->a1 = (float)exp(urand(seed, -3, 5));
    w->b2 = (float)exp(urand(seed, -3, 5));
    w->P = (float)exp(urand(seed, -3, 6));
    lo->k_d = (float)exp(urand(seed, -4, 1));
    lo->z_w = (float)exp(urand(seed, -3, 2));
    lo->m_q = (float)exp(urand(seed, -3, 2));
    lo->mu_mw = (float)exp(urand(seed, -2, 6));
}

/* The rectangle's test against dense sampling on random synthetic
 * rectangles (wire a1, b2, P and the body's values drawn over wide ranges,
 * as the search that found test_box_zw_edge's): wherever the test says
 * stable, every point of a 25 x 25 grid of the rectangle is (the sextic
 * itself, tow_long_stable). Where it refuses a rectangle the grid finds
 * stable, counted: under 1 %. The rectangles unstable inside with both z_w
 * ends stable are the ones its z_w edges are for. */
static void test_box_rect_random(void **state)
{
    (void)state;
    static tow_box_t b;
    unsigned seed = 7u;
    int said = 0, refused_stable = 0, grid_stable = 0, inner_only = 0;
    for (int it = 0; it < 40000; ++it) {
        tow_wire_t w;
        tow_body_nd_t lo;
        random_wire_body(&seed, &w, &lo);
        const float z_hi = lo.z_w * (float)exp(urand(&seed, 0.05, 3)), mu_hi = lo.mu_mw * (float)exp(urand(&seed, 0.05, 2));
        make_rect(&b, &lo, z_hi, mu_hi);
        const bool r = tow_box_long_stable(&b, 0, &w);
        bool grid = true, ends = true;
        for (int i = 0; i <= 24; ++i) {
            for (int m = 0; m <= 24; ++m) {
                tow_body_nd_t x = lo;
                x.z_w = lo.z_w + (z_hi - lo.z_w) * (float)i / 24.0f;
                x.mu_mw = lo.mu_mw + (mu_hi - lo.mu_mw) * (float)m / 24.0f;
                const bool st = tow_long_stable(&w, &x);
                grid = grid && st;
                if (i == 0 || i == 24) ends = ends && st;
            }
        }
        if (r) {
            assert_true(grid);
            ++said;
        }
        grid_stable += grid;
        refused_stable += grid && !r;
        inner_only += ends && !grid;
    }
    printf("  rectangle test on 40,000 random rectangles: %d stable on the 25 x 25 grid, %d said stable (never where "
           "the grid is not), %d refused; %d unstable inside with both z_w ends stable\n",
           grid_stable, said, refused_stable, inner_only);
    assert_true(inner_only > 0 && said > 1000);
    assert_true(100 * refused_stable < grid_stable); /* 42 of 16,039 when written */
}

/* the polynomial of degree d with Bernstein coefficients b at t (double,
 * de Casteljau) */
static double bern_poly(const double *b, int d, double t)
{
    double p[6];
    memcpy(p, b, sizeof p);
    for (int i = 1; i <= d; ++i) {
        for (int j = 0; j <= d - i; ++j) p[j] = (1.0 - t) * p[j] + t * p[j + 1];
    }
    return p[0];
}

/* One edge on its own: a rectangle of zero width in mu m_w (a z_w edge)
 * or in z_w (a mu m_w edge), both ends stable, on random synthetic wires
 * and bodies; 199 inner points of the sextic (tow_long_stable) as the
 * truth. Where an inner point is unstable the test must refuse: the
 * segments that dip between the edge's samples, where a sample scaled
 * wrongly (not Delta5 itself) would be believed. Refusals of segments
 * stable at every point: under 1 %. */
static void test_box_segments(void **state)
{
    (void)state;
    static tow_box_t b;
    unsigned seed = 5u;
    int dips = 0, wrong = 0, stable = 0, refused = 0;
    for (int it = 0; it < 300000; ++it) {
        tow_wire_t w;
        tow_body_nd_t lo;
        random_wire_body(&seed, &w, &lo);
        const bool zdir = (it & 1) != 0;
        const float z_hi = zdir ? lo.z_w * (float)exp(urand(&seed, 0.05, 3)) : lo.z_w;
        const float mu_hi = zdir ? lo.mu_mw : lo.mu_mw * (float)exp(urand(&seed, 0.05, 2));
        tow_body_nd_t hi = lo;
        hi.z_w = z_hi, hi.mu_mw = mu_hi;
        if (!tow_long_stable(&w, &lo) || !tow_long_stable(&w, &hi)) continue;
        bool inner_bad = false;
        for (int i = 1; i < 200 && !inner_bad; ++i) {
            tow_body_nd_t x = lo;
            x.z_w = lo.z_w + (z_hi - lo.z_w) * (float)i / 200.0f;
            x.mu_mw = lo.mu_mw + (mu_hi - lo.mu_mw) * (float)i / 200.0f;
            inner_bad = !tow_long_stable(&w, &x);
        }
        make_rect(&b, &lo, z_hi, mu_hi);
        const bool r = tow_box_long_stable(&b, 0, &w);
        if (inner_bad) {
            ++dips;
            wrong += r;
        } else {
            ++stable;
            refused += !r;
        }
    }
    printf("  single edges with both ends stable: %d dip inside (the test refused every one), %d stable at every "
           "point (%d refused)\n", dips, stable, refused);
    assert_int_equal(wrong, 0);
    assert_true(dips > 500);
    assert_true(100 * refused < stable); /* 231 of 140,300 when written */
}

/* tow_box_make's intervals are the header's (z_w with C_Zw, m_q with
 * C_mq / B, mu m_w with C_ma / B, at each shape's own body), and the band
 * over the box, computed in lanes, is the hull of tow_lateral_band's at
 * the eight corners, to the bit, and the present length's lateral test
 * the corners' tow_lat_stable: random configurations and lengths */
static void test_box_intervals_band(void **state)
{
    (void)state;
    unsigned seed = 31u;
    static tow_box_t b;
    int bands = 0, lat_unstable = 0;
    for (int it = 0; it < 300; ++it) {
        tow_config_t c;
        example_config(&c);
        c.cd = (float)urand(&seed, 0.12, 0.8), c.czw = (float)urand(&seed, 1.5, 6.0);
        c.cma = (float)urand(&seed, -1.5, -0.15), c.cmq = (float)urand(&seed, -1.5, -0.2);
        c.pitch_inertia_kgm2 = (float)urand(&seed, 0.8, 4.0);
        c.tol_cd = (float)urand(&seed, 0.0, 0.3), c.tol_czw = (float)urand(&seed, 0.0, 0.3);
        c.tol_cma = (float)urand(&seed, 0.0, 0.3), c.tol_cmq = (float)urand(&seed, 0.0, 0.3);
        c.tol_inertia = (float)urand(&seed, 0.0, 0.3);
        tow_chain_t nom;
        if (tow_chain_eval(&c, (float)urand(&seed, 20, 400), (float)urand(&seed, 30, 100), 1.225f, &nom) != TOW_OK) continue;
        if (tow_box_make(&c, &nom, &b) != TOW_OK) continue;
        for (int k = 0; k < b.n_test; ++k) {
            const tow_body_nd_t *x = &b.ch[k].body;
            const double bl = 1.0 - c.tol_inertia, bh = 1.0 + c.tol_inertia;
            assert_float_equal(b.lo[k].z_w, x->z_w * (1.0 - c.tol_czw), 1e-6 * x->z_w);
            assert_float_equal(b.hi[k].z_w, x->z_w * (1.0 + c.tol_czw), 1e-6 * x->z_w);
            assert_float_equal(b.lo[k].m_q, x->m_q * (1.0 - c.tol_cmq) / bh, 1e-6 * x->m_q);
            assert_float_equal(b.hi[k].m_q, x->m_q * (1.0 + c.tol_cmq) / bl, 1e-6 * x->m_q);
            assert_float_equal(b.lo[k].mu_mw, x->mu_mw * (1.0 - c.tol_cma) / bh, 1e-6 * x->mu_mw);
            assert_float_equal(b.hi[k].mu_mw, x->mu_mw * (1.0 + c.tol_cma) / bl, 1e-6 * x->mu_mw);
            assert_true(b.lo[k].k_d == x->k_d && b.hi[k].k_d == x->k_d);
        }
        for (int k = 0; k < b.n; ++k) {
            float lo, hi, hlo = NAN, hhi = NAN;
            assert_int_equal(tow_box_lateral_band(&b, k, &lo, &hi), TOW_OK);
            for (int q = 0; q < 8; ++q) {
                const tow_body_nd_t y = box_corner(&b, k, q);
                float l1, h1;
                assert_int_equal(tow_lateral_band(&y, &l1, &h1), TOW_OK);
                if (l1 == l1) {
                    hlo = (hlo == hlo && hlo < l1) ? hlo : l1;
                    hhi = (hhi == hhi && hhi > h1) ? hhi : h1;
                }
            }
            assert_true(memcmp(&lo, &hlo, sizeof lo) == 0 && memcmp(&hi, &hhi, sizeof hi) == 0);
            bands += lo == lo;
        }
        for (int k = 0; k < b.n_test; ++k) { /* the corners' quartic in lanes: each corner's verdict */
            for (int r = 0; r < 20; ++r) {
                const float beta = (float)exp(urand(&seed, -4, 3));
                bool all = true;
                for (int q = 0; q < 8; ++q) {
                    const tow_body_nd_t y = box_corner(&b, k, q);
                    all = all && tow_lat_stable(beta, &y);
                }
                assert_true(tow_box_lat_stable(&b, k, beta) == all);
                lat_unstable += !all;
            }
        }
    }
    printf("  box intervals and lateral band: 300 random boxes, %d bands (the hull of the corners' to the bit); "
           "the corners' quartic at random beta: %d unstable somewhere, each as the corners say\n", bands, lat_unstable);
    assert_true(bands > 20 && lat_unstable > 100);
}

/* tow_box_bern, the matrix from samples to Bernstein coefficients, is
 * the inverse of the Bernstein basis at the samples: its rows times the
 * basis give the identity's, in every column (each edge's) */
static void test_bern_matrix(void **state)
{
    (void)state;
    for (int e = 0; e < 4; ++e) {
        const int d = (e < 2) ? 4 : 5;
        double basis[6][6] = {{0}}; /* basis[n][k]: B_k at t = n / d */
        for (int n = 0; n <= d; ++n) {
            for (int k = 0; k <= d; ++k) {
                double c = 1.0;
                for (int i = 0; i < k; ++i) c = c * (double)(d - i) / (double)(i + 1);
                basis[n][k] = c * pow((double)n / d, k) * pow(1.0 - (double)n / d, d - k);
            }
        }
        for (int j = 1; j <= 4; ++j) {
            for (int k = 0; k <= d; ++k) {
                double sum = 0.0;
                for (int n = 0; n <= d; ++n) sum += (double)tow_box_bern[j - 1][n][e] * basis[n][k];
                assert_true(fabs(sum - ((j == k && j < d) ? 1.0 : 0.0)) < 1e-6);
            }
            if (d == 4) assert_true(tow_box_bern[j - 1][5][e] == 0.0f); /* no sixth sample */
        }
    }
}

/* tow_box_bern_positive against the polynomial's least value on a grid
 * of 2,001 points (double): random polynomials of degree 4 and 5 with
 * positive ends. It must never say positive where the polynomial reaches
 * 0, and must prove every one that stays above 2 % of its largest sample
 * (the halving's job: the whole interval's coefficients leave some of
 * those unproven). Bad arguments are refused. */
static void test_bern_positive(void **state)
{
    (void)state;
    unsigned seed = 99u;
    int proven = 0, clear = 0, missed = 0, reaches0 = 0, whole_only = 0;
    for (int it = 0; it < 10000; ++it) {
        const int d = 4 + (it & 1);
        double b[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        float v[6];
        double vmax = 0.0, pmin = INFINITY;
        for (int j = 0; j <= d; ++j) b[j] = urand(&seed, -0.6, 1.0);
        b[0] = urand(&seed, 0.01, 1.0);
        b[d] = urand(&seed, 0.01, 1.0);
        for (int i = 0; i <= d; ++i) {
            v[i] = (float)bern_poly(b, d, (double)i / d);
            vmax = fmax(vmax, v[i]);
        }
        for (int g = 0; g <= 2000; ++g) pmin = fmin(pmin, bern_poly(b, d, g / 2000.0));
        bool all_b = true; /* the whole interval's coefficients alone */
        for (int j = 1; j < d; ++j) all_b = all_b && b[j] > 1e-4 * vmax;
        const bool r = tow_box_bern_positive(v, d, 1e-4f * (float)vmax);
        if (r) {
            assert_true(pmin > 0.0);
            ++proven;
        }
        reaches0 += pmin <= 0.0;
        if (pmin > 0.02 * vmax) {
            ++clear;
            missed += !r;
            whole_only += all_b;
        }
    }
    printf("  Bernstein test on 10,000 random polynomials: %d reach 0 (none said positive), %d stay above 2 %% of their "
           "largest sample: %d proven (%d by the whole interval's coefficients alone)\n",
           reaches0, clear, clear - missed, whole_only);
    assert_int_equal(missed, 0);
    assert_true(reaches0 > 1000 && clear > 1000 && whole_only < clear);
    const float ok5[6] = {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    float bad[6] = {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    assert_true(tow_box_bern_positive(ok5, 5, 0.0f) && tow_box_bern_positive(ok5, 4, 0.0f));
    assert_false(tow_box_bern_positive(NULL, 4, 0.0f));
    assert_false(tow_box_bern_positive(ok5, 3, 0.0f));
    assert_false(tow_box_bern_positive(ok5, 6, 0.0f));
    assert_false(tow_box_bern_positive(ok5, 4, NAN));
    assert_false(tow_box_bern_positive(ok5, 4, -1.0f)); /* would not prove positivity */
    bad[0] = 0.0f;
    assert_false(tow_box_bern_positive(bad, 4, 0.0f));
    bad[0] = 1.0f, bad[5] = NAN;
    assert_false(tow_box_bern_positive(bad, 5, 0.0f));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_box_vs_dense),
        cmocka_unit_test(test_box_limits_dense),
        cmocka_unit_test(test_box_exact_binds),
        cmocka_unit_test(test_zero_tolerance),
        cmocka_unit_test(test_box_stricter),
        cmocka_unit_test(test_box_inner_mu),
        cmocka_unit_test(test_box_zw_edge),
        cmocka_unit_test(test_box_segments),
        cmocka_unit_test(test_box_intervals_band),
        cmocka_unit_test(test_bern_matrix),
        cmocka_unit_test(test_bern_positive),
        cmocka_unit_test(test_box_rect_random),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
