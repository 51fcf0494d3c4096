/* tow_fly.h - flights of the lumped-mass model in time, for the logs that
 * validate towid (SPEC 11): Dryden turbulence convected along the wire,
 * the winch's payout pulses, the body's IMU and the tension at the winch.
 * Host code (double, allocates per segment); towsim --fly writes the frames.
 *
 * Turbulence: the Dryden forms of MIL-HDBK-1797 (and MIL-F-8785C), in the
 * plane of the model (longitudinal u and vertical w) and across it (v):
 *     H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u / V) s),
 *     H_w(s) = sigma_w sqrt(L_w / (pi V)) (1 + sqrt(3) (L_w / V) s) / (1 + (L_w / V) s)^2,
 *     H_v(s): H_w's form with sigma_v = sigma_u and L_v = L_u (8785C's
 *     low-altitude values; 1797 writes the same with 2 L_v = L_u),
 * whose one-sided spectra in rad/s integrate to sigma^2; each discretised
 * exactly (the filters' states step by their matrix exponential with the
 * noise covariance integrated in closed form) and started in their
 * stationary distribution. Scale and intensity by height h above ground
 * (feet in the handbook's formulas):
 *     below 1000 ft: L_w = h, L_u = h / (0.177 + 0.000823 h)^1.2,
 *                    sigma_w = 0.1 W20, sigma_u = sigma_w / (0.177 + 0.000823 h)^0.4;
 *     from 2000 ft:  L_u = L_w = 1750 ft, and sigma_u = sigma_w given by the
 *                    handbook's exceedance table, which is not held here:
 *                    0.1 W20 is kept (the low-altitude value at 1000 ft);
 *     between: L linear in h between the two, sigma 0.1 W20.
 * W20, the wind at 20 ft: light 15 kt, moderate 30 kt, severe 45 kt.
 * A frozen field: the gust the towing point meets at t reaches a point x
 * behind it (x < 0) at t - x / V. Each segment starts from its steady
 * state in still air and fades the field in over its first TOW_FLY_FADE_S.
 *
 * The lumped model is planar. Across the plane the flight is the paper's
 * lateral system (57) as (61) (tow_md_lateral: the quasi-static light
 * wire's sideways pendulum and the body's yawing, linear), driven by v at
 * the body alone (the wire's own sideways drag is not modelled), its
 * coefficients following the cable's length. It reads nothing of the
 * planar motion and the planar motion nothing of it: with its own draws,
 * the planar flight is the same with it or without it. */
#ifndef TOW_FLY_H
#define TOW_FLY_H

#include <stdbool.h>
#include <stddef.h>

#include "tow_lumped.h"
#include "tow_modes.h"

#define TOW_FLY_KT_MPS 0.514444
#define TOW_FLY_FADE_S 10.0
#define TOW_FLY_FT_M 0.3048

typedef struct {
    double sigma_u_mps, sigma_w_mps, l_u_m, l_w_m;
} tow_dryden_t;

/* The Dryden parameters at height altitude_m (> 0, m above ground) for the
 * wind at 20 ft w20_mps (>= 0; 0: still air). 0, or -1 on a bad argument. */
int tow_dryden_at(double altitude_m, double w20_mps, tow_dryden_t *o);

/* A draw of a unit normal (the caller's generator, seeded) */
typedef double (*tow_fly_normal_fn)(void *rng);

/* n samples, h_s apart, of the gusts at a point the air passes at
 * tas_mps (> 0), u and w (m/s) into u[] and w[], the first from the
 * stationary distribution; three draws of normal(rng) a sample. The
 * generator the flights use (tests/unit/test_fly.c holds it to the
 * Dryden variances and correlation functions). 0, or -1 on a bad argument. */
int tow_dryden_series(const tow_dryden_t *d, double tas_mps, double h_s, size_t n, tow_fly_normal_fn normal,
                      void *rng, double *u, double *w);

/* What one flown segment is: the cable's steady length and the airspeed,
 * its duration and its payout pulses (PULSE_S long at up to pulse_mps,
 * 0 for PULSE_MPS; paying out and reeling in by turns, the j-th from
 * 60 + 120 j s, as imu_log's pulses), the rate's rise and fall each a
 * raised cosine of PULSE_RAMP_S: 2.5 s at the top rate each (1.25 m at
 * PULSE_MPS). PULSE_MPS's ramps are slow enough for the body to follow a
 * payout (its peak deceleration, pi / 2 x 0.5 / 1.5 = 0.52 m/s^2, below
 * its drag over its mass at 50 m/s, 1.25 m/s^2 for examples/sortie.ini):
 * a faster payout can slacken the wire, which a light wire under
 * quasi-static drag cannot represent (no tension, no shape: Newton fails,
 * the flight stops with a message). */
#define TOW_FLY_PULSE_S 4.0
#define TOW_FLY_PULSE_MPS 0.5
#define TOW_FLY_PULSE_RAMP_S 1.5
/* A segment's multisine payout (multisine_mps > 0, in place of pulses and
 * a reel): a flight test's continuous excitation, so that a heavily
 * damped mode, whose free decay is over within its pulse, is measured in
 * its forced response (towid's tow_frf.h). The rate is Schroeder's
 * multisine (IEEE Trans. Inf. Theory 16, 1970: equal amplitudes, phases
 * -pi j (j - 1) / N for a low crest factor) of period TOW_FLY_MS_PERIOD_S
 * over its harmonics TOW_FLY_MS_LINE_LO .. TOW_FLY_MS_LINE_HI (0.04-0.3
 * Hz: the example body's pendulum and bowing modes from 100 to 700 m),
 * its RMS multisine_mps, faded in over its first period (a raised cosine)
 * so that the rate starts at 0. Per m/s of RMS the length moves 6.75 m
 * from its least to its most, the rate peaks at 1.94 m/s and its
 * acceleration at 2.75 m/s^2 (a light wire under quasi-static drag slackens
 * where that is above the body's drag over its mass: see PULSE_MPS). */
#define TOW_FLY_MS_PERIOD_S 50.0
#define TOW_FLY_MS_LINE_LO 2
#define TOW_FLY_MS_LINE_HI 15
/* A slow reel: n_reel legs (0: none), the k-th the cable from where the
 * one before left it (cable_m for the first) to reel[k].to_m between
 * reel[k].from_s and reel[k].to_s of the segment's time (0 <= from < to <=
 * duration_s, each leg starting at or after the one before ends), its rate
 * rising and falling as a pulse's (raised cosines of TOW_FLY_PULSE_RAMP_S,
 * or half the leg's time if that is shorter) and constant between, so a
 * winch stepping through legs stops for an instant between them; every
 * segment of the wire scaled by the length's ratio (tow_lm_flight_step),
 * so a light wire only. Legs make a reel whose true damping falls
 * linearly in time (tests/host/watch_detect.sh). */
#define TOW_FLY_REEL_LEGS 8
typedef struct {
    double to_m, from_s, to_s;
} tow_fly_leg_t;
typedef struct {
    double cable_m, tas_mps, duration_s;
    int pulses;
    double pulse_mps; /* the pulses' top rate, m/s; 0: TOW_FLY_PULSE_MPS */
    double multisine_mps; /* > 0: the multisine's RMS, m/s (no pulses, no reel) */
    int n_reel;
    tow_fly_leg_t reel[TOW_FLY_REEL_LEGS];
} tow_fly_seg_t;

/* The multisine payout's rate at t_s from the segment's start (m/s),
 * rms_mps its RMS once faded in; O(TOW_FLY_MS_LINE_HI). */
double tow_fly_multisine(double rms_mps, double t_s);

/* Whether seg's reel is as the contract above has it: none, or 1 ..
 * TOW_FLY_REEL_LEGS legs of finite to_m > 0, each within the segment and
 * starting at or after the one before ends. O(n_reel). */
bool tow_fly_reel_ok(const tow_fly_seg_t *seg);

/* One step's output: time from the segment's start, the IMU's true values
 * (1803 az in body axes positive down with gravity, +g at rest; 1804 q;
 * 1805 ay, the lateral system's sideways acceleration, positive starboard
 * (the paper's body does not roll: no gravity in it); 1806 r, its yaw
 * rate, nose right positive), the tension at the winch, the paid-out
 * length and its rate. */
typedef struct {
    double t_s, az_mps2, q_radps, ay_mps2, r_radps, tension_n, cable_m, payout_mps;
} tow_fly_sample_t;

typedef void (*tow_fly_sink_fn)(void *ctx, const tow_fly_sample_t *s);

/* One segment's true modes: the flown model (tow_lm_flight_model)
 * linearised (tow_lm_eig) at the steady state of the segment's length (a
 * reel's start), the body's oscillatory modes named as tow_modes.h names
 * them, and after them the lateral system's two (tow_md_lateral_modes); along a reel the same at the lengths it passes (n_reel, the
 * reel's own speed left out); beside them the same model linearised at
 * the mean of the states flown (tow_lm_flight_mean_eig: the steady
 * state's own in still air without pulses; under turbulence no
 * equilibrium, and with a wire this stiff the mean of the node positions
 * is not a shape the wire can hold, so that linearisation says little;
 * after a reel, nothing); and the integrator's counts. */
#define TOW_FLY_REEL_POINTS 41 /* evenly in time from the first leg's start to the last's end */
typedef struct {
    double t_s, cable_m; /* from the segment's start; the length there */
    int n;
    tow_md_pred_t mode[TOW_MD_MAX];
} tow_fly_reel_truth_t;
typedef struct {
    int n, n_mean;
    tow_md_pred_t mode[TOW_MD_MAX], mean[TOW_MD_MAX];
    long steps, newton, jacobians;
    /* a step the integrator could not take: its time from the segment's
     * start, the towing point's tension after the last step taken and in
     * the steady state (the same when the first fails); NaN when none
     * failed, the steady tension NaN when no step was tried */
    double fail_t_s, fail_tension_n, steady_tension_n;
    int n_reel; /* a reel's: the modes at TOW_FLY_REEL_POINTS lengths evenly in time over it */
    tow_fly_reel_truth_t reel[TOW_FLY_REEL_POINTS];
} tow_fly_truth_t;

/* Flies m (at seg's airspeed: m->tas_mps is replaced) through seg with step
 * h_s, turbulence d (NULL: still air) drawn from normal(rng) in the plane
 * and from normal(rng_lat) across it (NULL: no lateral gust, the lateral
 * motion at rest), calling sink once a step. 0; -1 when the model cannot
 * fly, the integrator fails (*truth then holds the counts so far, no
 * modes and the failure's time and tension) or the linearisation does. */
int tow_fly_segment(const tow_lm_t *m, const tow_fly_seg_t *seg, double h_s, const tow_dryden_t *d,
                    tow_fly_normal_fn normal, void *rng, void *rng_lat, tow_fly_sink_fn sink, void *ctx,
                    tow_fly_truth_t *truth);

#endif
