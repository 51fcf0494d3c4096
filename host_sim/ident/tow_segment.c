/* tow_segment.c - steady stretches (tow_segment.h). */
#include "tow_segment.h"

#include <math.h>

typedef struct {
    double lo, hi, sum;
} span_t;

static int span_fits(span_t *s, double v, double band)
{
    const double lo = v < s->lo ? v : s->lo, hi = v > s->hi ? v : s->hi;
    const double mean = 0.5 * (lo + hi);
    if (!(hi - lo <= band * fabs(mean))) return 0;
    s->lo = lo, s->hi = hi, s->sum += v;
    return 1;
}

int tow_segments(const double *cable_m, const double *tas_mps, const double *rho_kgm3, const unsigned char *ok,
                 size_t n, double t0_s, double dt_s, const tow_segment_opt_t *o, tow_segment_t *out, int cap)
{
    int count = 0;
    size_t i = 0;
    while (i < n && count < cap) {
        if (!ok[i] || isnan(cable_m[i]) || isnan(tas_mps[i]) || isnan(rho_kgm3[i])) {
            ++i;
            continue;
        }
        span_t c = {cable_m[i], cable_m[i], 0}, v = {tas_mps[i], tas_mps[i], 0}, r = {rho_kgm3[i], rho_kgm3[i], 0};
        size_t j = i;
        while (j < n && ok[j] && !isnan(cable_m[j]) && !isnan(tas_mps[j]) && !isnan(rho_kgm3[j])) {
            span_t c2 = c, v2 = v, r2 = r;
            if (!span_fits(&c2, cable_m[j], o->band_cable) || !span_fits(&v2, tas_mps[j], o->band_tas) ||
                !span_fits(&r2, rho_kgm3[j], o->band_rho))
                break;
            c = c2, v = v2, r = r2;
            ++j;
        }
        const double len = (double)(j - i) * dt_s;
        if (len >= o->min_s) {
            tow_segment_t *s = &out[count++];
            s->t0_s = t0_s + (double)i * dt_s, s->t1_s = t0_s + (double)j * dt_s;
            s->cable_m = c.sum / (double)(j - i), s->tas_mps = v.sum / (double)(j - i);
            s->rho_kgm3 = r.sum / (double)(j - i);
        }
        i = j > i ? j : i + 1;
    }
    return count;
}
