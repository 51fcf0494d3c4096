/* tow_segment.h - steady stretches of a flight: where cable length,
 * airspeed and density each stay within a band and the identification's
 * channels have no gap, for at least a minimum duration.
 * Host code; caller's buffers. */
#ifndef TOW_SEGMENT_H
#define TOW_SEGMENT_H

#include <stddef.h>

typedef struct {
    double t0_s, t1_s;                  /* from the conditions' grid */
    double cable_m, tas_mps, rho_kgm3;  /* their means over the stretch */
} tow_segment_t;

typedef struct {
    double band_cable; /* each quantity's max - min within this fraction of its mean (0.02) */
    double band_tas;   /* (0.03) */
    double band_rho;   /* (0.02) */
    double min_s;      /* at least this long (120 s) */
} tow_segment_opt_t;

/* tow_segments: the conditions on a uniform grid t0_s + k dt_s, k < n
 * (NaN: unknown there), ok[k] nonzero where every channel has data; the
 * stretches, greedy from the earliest, into out[0 .. cap-1]. A stretch
 * ends where a quantity leaves its band, a condition is NaN or ok is 0.
 * Returns how many (at most cap). */
int tow_segments(const double *cable_m, const double *tas_mps, const double *rho_kgm3, const unsigned char *ok,
                 size_t n, double t0_s, double dt_s, const tow_segment_opt_t *o, tow_segment_t *out, int cap);

#endif
