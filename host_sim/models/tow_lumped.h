/* tow_lumped.h - a first-principles lumped-mass model of wire and body
 * (host only, double; docs/lumped.md).
 *
 * Built from the physics, not from the paper's algebra: nothing here uses
 * a1, b1, a2, b2, (8) or (39) except as a starting guess for the steady
 * shape (tow_lm_steady) and as the names of the modes (tow_lm_modes).
 *
 * The model (two dimensions, in the aircraft's frame, which moves steadily
 * at V: X forward, Y up, the towing point A at the origin, the air moving
 * past at (-V, 0)):
 *   - the wire is N straight elastic segments of unstretched length s/N
 *     between nodes 0 (A, fixed) .. N (the body's c.g.); tension
 *     EA (L / l0 - 1), EA = ea_over_t x T_body (large: nearly inextensible);
 *   - on each segment the normal drag of the vector sine-squared law,
 *     k_R d rho |u_n| u_n per metre of its length, u_n the component normal
 *     to the segment of the air's velocity relative to the segment (k_R =
 *     cd_normal / 2); half of it acts at each end node. Quasi-static drag
 *     takes the segment at rest (the paper's assumption); full drag uses the
 *     mean velocity of its two nodes;
 *   - node masses and weights from mass_per_m (each node the mass of half of
 *     each segment it joins; 0 is the light wire);
 *   - the body rigid at node N, with pitch theta: X = -1/2 rho S C_D u^2,
 *     Z = -1/2 rho S C_Zw u w, M = 1/2 rho S L (C_ma u w + C_mq L u q) in
 *     body axes (u, w the body's velocity through the air in its own axes,
 *     q = theta'), so that its derivatives are the configuration's; weight m g.
 *
 * What "quasi-static" means for the wire's own motion: its drag is the
 * steady flow's (the segment taken at rest in the air: the paper's "effects
 * of the velocity of displacement ignored"). A light wire has no inertia
 * either, so its nodes are algebraic and are eliminated exactly (a Schur
 * complement of the stiffness): 3 degrees of freedom, 6 eigenvalues, the
 * counterpart of sextic (39). A heavy wire has its weight and its inertia
 * together (the paper, docs/design.md: weight without mass is no physical wire): every node
 * keeps its coordinates and its mass, the same generalized eigenproblem as
 * full drag (below) with the drag still the steady flow's. Nothing then
 * damps the wire's own transverse modes: they are neutral, up to the
 * circulation of the steady drag, and the quasi-static model says nothing
 * true of them (the wire's velocity is what would damp them). So each mode
 * is split by where its kinetic energy lies: a mode whose body part (the
 * body's mass and pitch inertia, the wire's mass at its node excluded) is
 * at least body_share of the whole is the body's and is judged; the rest
 * are the wire's, reported apart (tow_lm_growth_of). Full drag keeps every
 * node: its mass (if any) and the drag of its velocity, a generalized
 * eigenvalue problem (LAPACK dggev) whose infinite eigenvalues (massless
 * nodes along the wire, where no drag acts) are dropped; its wire modes are
 * damped by their drag and judged with the body's.
 *
 * The wire's weight and its inertia can be taken apart, as a labelled
 * diagnostic only (wire field: what each does to the limit; the two are of
 * the same order and of opposite sign, docs/measurements.md).
 *
 * Linearisation by complex step (no difference error); steady state by
 * Newton with LAPACK's banded solver. Cost O(N) for quasi-static drag,
 * O(N^3) for full drag (a dense QZ). Not for flight code: malloc, double.
 * Eigenvalues are given in the paper's time unit tau = t / sqrt(m / R).
 */
#ifndef TOW_LUMPED_H
#define TOW_LUMPED_H

#include <complex.h>
#include <stdbool.h>

#include "tow_config.h"

#define TOW_LM_SEGMENTS_MIN 4
#define TOW_LM_SEGMENTS_MAX 1000
/* EA / T at the body when the model's ea_over_t is 0: quasi-static drag
 * is solved inextensible (EA infinite: the wire's stiffness comes from the
 * march of tow_lm_steady, which needs no EA); full drag keeps every node's
 * coordinates and needs a finite EA: 1e8 (strain 1e-8). */
#define TOW_LM_EA_OVER_T_FULL 1.0e8
/* The same for a heavy wire with quasi-static drag: 1e7. Its limit
 * converges as 1 / EA (1e4 .. 1e7: ten times closer each decade, 1e-6 of
 * the limit at 1e7), and at 1e8 the axial waves' rounding moves it by
 * 2e-5 (the example body, docs/measurements.md). */
#define TOW_LM_EA_OVER_T_HEAVY 1.0e7
/* The body's part of a mode's kinetic energy from which the mode is the
 * body's, when the model's body_share is 0 (quasi-static drag, heavy wire) */
#define TOW_LM_BODY_SHARE 0.5

typedef enum { TOW_LM_QUASI_STATIC = 0, TOW_LM_FULL = 1 } tow_lm_drag_t;

/* What the wire's mass per metre does. BOTH is the physical wire; the other
 * two are diagnostics that take it apart (no physical wire has one alone). */
typedef enum {
    TOW_LM_WIRE_BOTH = 0,        /* weight on every node and its mass in the dynamics */
    TOW_LM_WIRE_WEIGHT_ONLY = 1, /* diagnostic: the weight shapes the steady wire, the nodes massless */
    TOW_LM_WIRE_INERTIA_ONLY = 2 /* diagnostic: node masses, no weight (the light wire's steady shape) */
} tow_lm_wire_t;

typedef struct {
    tow_config_t cfg;          /* the body and the wire (a copy) */
    double wire_mass_per_m_kg; /* >= 0; the config's, or an override */
    double tas_mps, rho_kgm3;  /* > 0 */
    double ea_over_t;          /* EA / T_body, > 0; INFINITY: inextensible (quasi-static drag
                                * and a wire without inertia only); 0: the default (tow_lm_ea_over_t) */
    int segments;              /* N, TOW_LM_SEGMENTS_MIN .. _MAX */
    tow_lm_drag_t drag;
    tow_lm_wire_t wire;        /* what the wire's mass does; BOTH (0) unless diagnosing */
    double body_share;         /* in (0, 1]: the body's share of a mode's kinetic energy from which
                                * it is the body's (quasi-static drag); 0: TOW_LM_BODY_SHARE */
    bool pencil;               /* a cross-check: quasi-static drag and no wire inertia solved as the
                                * whole pencil (massless nodes, their infinite roots dropped) instead
                                * of the Schur complement; the same roots to about 1 / EA */
} tow_lm_t;

/* The model of cfg at V, rho with N segments, the drag law, the config's
 * wire mass (weight and inertia), the default EA and body share. No checks
 * (tow_lm_check). */
void tow_lm_from_config(const tow_config_t *cfg, double tas_mps, double rho_kgm3, int segments,
                        tow_lm_drag_t drag, tow_lm_t *o);

/* The EA / T in force: ea_over_t, or its default: INFINITY where the
 * Schur complement serves (quasi-static drag, no wire inertia, no pencil),
 * TOW_LM_EA_OVER_T_FULL where every node keeps its coordinates. */
double tow_lm_ea_over_t(const tow_lm_t *m);

/* Whether the wire's nodes carry mass in the dynamics (mass per metre > 0
 * and the wire field not WEIGHT_ONLY), and whether they carry weight. */
bool tow_lm_wire_inertia(const tow_lm_t *m);
bool tow_lm_wire_weight(const tow_lm_t *m);

/* The body share in force: body_share, or TOW_LM_BODY_SHARE. */
double tow_lm_body_share(const tow_lm_t *m);

/* 0, or -1 when a field is out of its range (segments, a mass, V, EA
 * infinite where every node keeps its coordinates, the wire field, a body
 * share outside [0, 1], ...). */
int tow_lm_check(const tow_lm_t *m);

/* The light-wire quantities that scale the model: R = k_R d rho V^2 (N/m),
 * T = sqrt(W^2 + D^2) at the body (N), c = T / R (m), tau0 = sqrt(m / R) (s). */
typedef struct {
    double r_npm, tension_n, c_m, tau0_s, phi_rad;
} tow_lm_scale_t;
void tow_lm_scale(const tow_lm_t *m, tow_lm_scale_t *o);

/* The steady shape for cable length s (m): node positions xy[2k], xy[2k+1]
 * for k = 1..N (xy[0..1] the towing point, 0), by Newton from the light
 * wire's shape. xy has 2 (N + 1) doubles (NULL: not wanted). *tension_body_n:
 * the last segment's tension (may be NULL). 0, or -1 (no convergence). */
int tow_lm_steady(const tow_lm_t *m, double cable_m, double *xy, double *tension_body_n);

/* The finite eigenvalues at length s, in tau units, into lam[0..cap-1];
 * *count their number (6 for the Schur complement). share (NULL: not
 * wanted) gets, for each, the body's part of the mode's kinetic energy,
 * m (|x'|^2 + |y'|^2) + B |theta'|^2 of the body over the sum over every
 * coordinate with mass (1 for the Schur complement's six, where the wire
 * has no mass), from the mode's vector by inverse iteration on the
 * quadratic pencil (banded: O(N) a mode). 0, or -1 (no steady state, or
 * LAPACK failed). Cost: the Schur complement O(N); the pencil a dense QZ,
 * O(N^3), and the shares O(N^2). */
int tow_lm_eig(const tow_lm_t *m, double cable_m, double complex *lam, double *share, int cap, int *count);

/* The largest real part of the eigenvalues the model judges (tau units):
 * with full drag every root but the neutral ones (|Re| below 1e-7 |lambda|:
 * the undamped axial waves of an elastic heavy wire, |lambda| near 1e6,
 * whose computed real parts are rounding); with quasi-static drag the
 * body's modes (share at least tow_lm_body_share; share NULL: all). The
 * wire's modes (share below it, quasi-static drag only) go to *wire_growth
 * (may be NULL; -INFINITY when there are none). -INFINITY when no root is
 * judged; NAN on failure (tow_lm_growth). O(n). */
double tow_lm_growth_of(const tow_lm_t *m, const double complex *lam, const double *share, int n,
                        double *wire_growth);

/* tow_lm_growth_of at length s (tow_lm_eig with the shares it needs). */
double tow_lm_growth(const tow_lm_t *m, double cable_m);

/* A nonlinear time-domain run of the model with a wire that has inertia
 * (node masses make it an ODE; a light wire's would be a DAE), either drag
 * law: RK4 on
 * M q'' = f(q, q') from the steady state with the body raised by amp_m and
 * at rest, for tau_end in tau units (step 0.5 / the fastest axial
 * frequency, in *dt_tau), or until the body's displacement has grown 1000
 * times. *growth_tau: the slope of ln of the body's displacement (x, y,
 * L_ref theta) from its steady place over the second half, per unit tau,
 * to set beside tow_lm_growth (a small amp_m: the linear regime). 0, or -1
 * (no wire inertia, no steady state, a blow-up). Cost:
 * steps x 4 force evaluations; keep EA / T small (1e3) for a short run. */
int tow_lm_integrate(const tow_lm_t *m, double cable_m, double tau_end, double amp_m, double *growth_tau,
                     double *dt_tau);

/* The lower limit: the last crossing into stability as s grows over the
 * envelope sigma in [0.3, 300], as the advisory defines it; a heavy wire's
 * range ends at the advisory's own light-wire limit of s_max (the wire's
 * weight light_wire_fraction x the body's), or at sigma 300 if sooner. A scan of
 * scan_points from the top down, then a bracketed root of tow_lm_growth
 * to 1e-13 in ln s. *s_min_m = NAN: stable over the whole range; INFINITY:
 * unstable at its top. 0; 1 when the range is empty (a heavy wire beyond
 * the light-wire limit already at sigma 0.3; *s_min_m NAN); -1 on a
 * failure on the way (no steady shape, LAPACK). */
int tow_lm_limit(const tow_lm_t *m, int scan_points, double *s_min_m);

/* The limit at N/4, N/2 and N segments (N = m->segments; when N/4 is below
 * TOW_LM_SEGMENTS_MIN, at N/2 and N: lv[0] NAN) into lv, and into *s_min_m
 * their Richardson extrapolation when every level is finite, else the
 * finest level's value. The coarsest level scans the whole range as
 * tow_lm_limit does; a finer one, whose limit moves by O(N^-2), is sought
 * first within 1.25 times the coarser limit (8 scan points) and over the
 * whole range when no crossing lies there. Returns as tow_lm_limit. Cost:
 * the coarsest level's scan and about 20 eigenvalue solves at each finer. */
int tow_lm_limit_richardson(const tow_lm_t *m, int scan_points, double lv[3], double *s_min_m);

/* The first level tow_lm_limit_richardson solves at N segments: 0 (N/4,
 * N/2 and N), or 1 when N/4 is below TOW_LM_SEGMENTS_MIN (N/2 and N). */
int tow_lm_richardson_first(int segments);

/* Richardson extrapolation in N of values at N/4, N/2, N (error ~ N^-2
 * and N^-4): the value at infinity. v4 may be NAN (two levels). */
double tow_lm_richardson(double v_quarter, double v_half, double v_full);

/* Mode names of an eigenvalue list: for each the name "pendulum",
 * "bowing", "pitching" (the three oscillations, matched to the roots of
 * sextic (39) at the same s: ref39 and ref_names from tow_lm_sextic_roots),
 * "wire" (modes (39) does not have), "real" (a non-oscillatory root of
 * (39)). With share (NULL: every mode may match), a mode whose share is
 * below tow_lm_body_share(m) is the wire's whatever its frequency, and one
 * at or above it that no root names is "body" (a mixed mode of a heavy
 * wire). name[i] points to a static string. */
void tow_lm_name_modes(const tow_lm_t *m, const double complex *lam, const double *share, int n,
                       const double complex ref39[6], const char *const ref_names[6], const char **name);

/* The roots of sextic (39) at s for the model's body and light wire (LAPACK
 * on the companion matrix), each named: the oscillatory pairs matched to
 * the undamped frequencies sqrt(A), sqrt(B), sqrt(mu m_w) of (45), "real"
 * for a real root. 0, or -1. */
int tow_lm_sextic_roots(const tow_lm_t *m, double cable_m, double complex roots[6], const char *names[6]);

/* ---- flight: the nonlinear model in time, under gusts (towsim --fly) ----
 * The model's own forces integrated by HHT-alpha (implicit, second order,
 * step h_s; Newton with the banded complex-step Jacobian each step) from
 * the steady state at cable_m, at rest. Every node keeps its coordinates:
 * quasi-static drag flies a light wire only (a heavy wire's own modes are
 * undamped under it, and turbulence would pump them) as the pencil does
 * (EA finite: tow_lm_ea_over_t); full drag a light or a heavy wire. */
typedef struct tow_lm_flight tow_lm_flight_t;

/* The body's state in the aircraft's frame (X forward, Y up, m), its
 * pitch, their rates and accelerations; the tension at the towing point. */
typedef struct {
    double x_m, y_m, theta_rad, vx_mps, vy_mps, q_radps, ax_mps2, ay_mps2, qdot_radps2, tension_top_n;
} tow_lm_body_t;

/* A flight of m at cable_m, step h_s in (0, 0.1]; NULL when the model
 * cannot fly (quasi-static drag with wire inertia, tow_lm_check, no steady
 * state, no memory). Owns a copy of m. */
tow_lm_flight_t *tow_lm_flight_open(const tow_lm_t *m, double cable_m, double h_s);
void tow_lm_flight_close(tow_lm_flight_t *F); /* NULL: nothing */

/* Points where the gusts act: tow_lm_flight_points (N + 1): segment k's
 * mid point at [k - 1] (k = 1 .. N), the body at [N]; their x (m, <= 0,
 * behind the towing point) in the steady state into x_m (a frozen field
 * convected past them: the gust at x arrives x / V after the towing point's). */
int tow_lm_flight_points(const tow_lm_flight_t *F);
void tow_lm_flight_gust_x(const tow_lm_flight_t *F, double *x_m);

/* One step of h_s: the gusts at the step's end in gust_mps (2 points:
 * [2 k] forward, [2 k + 1] up, m/s; NULL: still air), every segment's
 * unstretched length scale (> 0; 1: the steady one) times its steady one
 * and the first's (at the towing point: the winch) dl0_m more, each
 * moving linearly over the step from the last step's. scale is a slow
 * reel: the wire shortened or lengthened along its whole length, which a
 * light wire (no node masses to carry) represents exactly in this model,
 * and a heavy one would not (its node masses stay): scale other than the
 * last step's on a wire with inertia is refused. 0; -1 on a bad or
 * refused scale, or when Newton did not converge in 40 corrections or the
 * state is not finite (the flight is over). */
int tow_lm_flight_step(tow_lm_flight_t *F, const double *gust_mps, double dl0_m, double scale);

void tow_lm_flight_body(const tow_lm_flight_t *F, tow_lm_body_t *b);

/* steps taken, Newton corrections, Jacobians factored */
void tow_lm_flight_counts(const tow_lm_flight_t *F, long *steps, long *newton, long *jacobians);

/* The eigenvalues (tau units) and body shares of the model linearised at
 * the mean of the states stepped so far (still air, the first segment at
 * its mean unstretched length over the steps), as
 * tow_lm_eig gives them at the steady state; -1 before the first step or
 * on LAPACK's failure. */
int tow_lm_flight_mean_eig(tow_lm_flight_t *F, double complex *lam, double *share, int cap, int *count);

/* the model the flight flies (the pencil set for quasi-static drag) */
const tow_lm_t *tow_lm_flight_model(const tow_lm_flight_t *F);

#endif
