/* ar2.h - the tests' record of one known mode: the AR(2) recursion
 *   x_k = 2 r cos(th) x_k-1 - r^2 x_k-2 + e_k,
 * whose poles r e^(+-i th) are exp(s dt), s = -zeta w +- i w sqrt(1 - zeta^2),
 * for a mode of w rad/s and damping zeta sampled every dt s, driven by the
 * caller's innovations e. r and th may move sample by sample (a damping
 * ramp, a frequency the gusts wander). Used by tests/unit/test_watch.c and
 * tests/host/watch_accuracy.c; tests/bench/bench_update.c keeps its own in
 * float, the signal whose cost the bench subtracts. */
#ifndef AR2_H
#define AR2_H

#include <math.h>

typedef struct {
    double x1, x2; /* the last two samples */
} ar2_t;

/* the poles' radius and angle of a mode of w_radps and zeta at dt_s */
static inline double ar2_radius(double w_radps, double zeta, double dt_s)
{
    return exp(-zeta * w_radps * dt_s);
}
static inline double ar2_angle(double w_radps, double zeta, double dt_s)
{
    return w_radps * sqrt(1.0 - zeta * zeta) * dt_s;
}

/* the next sample for the innovation e */
static inline double ar2_next(ar2_t *a, double r, double th, double e)
{
    const double x = 2.0 * r * cos(th) * a->x1 - r * r * a->x2 + e;
    a->x2 = a->x1, a->x1 = x;
    return x;
}

#endif
