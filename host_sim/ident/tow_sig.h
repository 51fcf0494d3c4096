/* tow_sig.h - from a log's timed samples to the uniform record SSI reads:
 * resampling onto a uniform grid, detrending, a zero-phase low-pass and
 * decimation. Host code: double, caller's buffers, no allocation except
 * where noted. */
#ifndef TOW_SIG_H
#define TOW_SIG_H

#include <stddef.h>

/* tow_sig_resample: samples (t_s[k], v[k]), k < n, t_s increasing, onto the
 * grid t0_s + j dt_s, j < m, by linear interpolation between the two
 * samples around each grid time. A grid time between two samples more
 * than gap_s apart (unless it falls on one), or before the first or after
 * the last, gets NaN (the caller cuts the record there: a gap is never
 * bridged by a line).
 * Returns how many grid points are NaN. */
size_t tow_sig_resample(const double *t_s, const double *v, size_t n, double t0_s, double dt_s,
                        double gap_s, double *out, size_t m);

/* tow_sig_detrend: subtract the least-squares line from x[k * stride], k < n */
void tow_sig_detrend(double *x, size_t n, size_t stride);

/* tow_sig_lowpass: fourth-order Butterworth (two bilinear biquads) at
 * fc_hz for samples every dt_s, run forwards then backwards (zero phase,
 * eighth-order magnitude), in place on x[k * stride], k < n;
 * fc_hz < 0.5 / dt_s. Returns -1 (x untouched) when fc_hz is out of range
 * or the scratch (n doubles) cannot be had. */
int tow_sig_lowpass(double *x, size_t n, size_t stride, double dt_s, double fc_hz);

/* tow_sig_decimate: low-pass at 0.8 of the new Nyquist frequency, then
 * every factor-th sample: x (n x ch, row-major) becomes its first
 * n / factor rows, in place. Returns the new length, 0 on a bad argument. */
size_t tow_sig_decimate(double *x, size_t n, int ch, double dt_s, int factor);

/* tow_sig_sort: v[0 .. n-1] in increasing order (NaN not allowed) */
void tow_sig_sort(double *v, size_t n);
/* tow_sig_median: the median of v[0 .. n-1], which it sorts; NaN when n is 0 */
double tow_sig_median(double *v, size_t n);

#endif
