/* tow_verdict.c - the chi-square per model and the verdict (tow_verdict.h). */
#include "tow_verdict.h"

#include <math.h>
#include <stdbool.h>

double tow_vd_distance(const tow_vd_obs_t *o, double pred)
{
    const double half = pred >= o->zeta ? o->zeta_hi - o->zeta : o->zeta - o->zeta_lo;
    return half > 0 ? (pred - o->zeta) / (half / 1.645) : NAN;
}

double tow_vd_chi2_99(int k)
{
    const double z = 2.3263478740408408, a = 2.0 / (9.0 * k); /* the normal's 99 % point */
    const double c = 1 - a + z * sqrt(a);
    return k * c * c * c;
}

void tow_vd_decide(const tow_vd_obs_t *obs, int n, const char *const keys[TOW_VD_MODELS],
                   const int family[TOW_VD_MODELS], tow_vd_t *v)
{
    for (int m = 0; m < TOW_VD_MODELS; ++m) v->chi2[m] = 0, v->dof[m] = 0, v->chi2_compared[m] = 0;
    v->compared = 0;
    for (int i = 0; i < n; ++i) {
        double d[TOW_VD_MODELS];
        bool every = true;
        for (int m = 0; m < TOW_VD_MODELS; ++m) {
            if (!keys[m]) continue;
            d[m] = tow_vd_distance(&obs[i], obs[i].pred[m]);
            if (!isfinite(d[m])) {
                every = false;
                continue;
            }
            v->chi2[m] += d[m] * d[m];
            ++v->dof[m];
        }
        for (int m = 0; every && m < TOW_VD_MODELS; ++m)
            if (keys[m]) v->chi2_compared[m] += d[m] * d[m];
        v->compared += every;
    }
    v->best = -1;
    for (int m = 0; m < TOW_VD_MODELS; ++m) {
        v->limit99[m] = v->dof[m] > 0 ? tow_vd_chi2_99(v->dof[m]) : NAN;
        if (keys[m] && v->compared > 0 && (v->best < 0 || v->chi2_compared[m] < v->chi2_compared[v->best])) v->best = m;
    }
    if (v->best < 0) {
        v->verdict = "not enough data";
        return;
    }
    if (v->chi2[v->best] > v->limit99[v->best]) {
        /* another of its family that fits its own modes and the compared ones (its own alone: a
         * paper whose lateral modes fit would pass with a poor plane of symmetry), the best such */
        const double limit_compared = tow_vd_chi2_99(v->compared);
        int alt = -1;
        for (int m = 0; m < TOW_VD_MODELS; ++m)
            if (keys[m] && m != v->best && family[m] == family[v->best] && v->chi2[m] <= v->limit99[m] &&
                v->chi2_compared[m] <= limit_compared && (alt < 0 || v->chi2_compared[m] < v->chi2_compared[alt]))
                alt = m;
        if (alt < 0) {
            v->verdict = "neither";
            return;
        }
        v->best = alt;
    }
    for (int m = 0; m < TOW_VD_MODELS; ++m) {
        if (!keys[m] || family[m] == family[v->best]) continue;
        if (v->chi2_compared[m] - v->chi2_compared[v->best] < TOW_VD_SEPARATE) {
            v->verdict = "not enough data";
            return;
        }
    }
    v->verdict = keys[v->best];
}
