/* tow_isa.h - the ICAO standard atmosphere's troposphere (ICAO Doc 7488,
 * 3rd edition), host side (double).
 *
 * Sea level 288.15 K and 1013.25 hPa, lapse rate 6.5 K/km, g0 9.80665
 * m/s^2, R 287.05287 J/(kg K); valid from TOW_ISA_H_MIN_M to
 * TOW_ISA_H_MAX_M (the tropopause). The geopotential altitude is taken as
 * the altitude (the difference is 0.2 % at 11 km, well inside the spread
 * of a real day's atmosphere).
 */
#ifndef TOW_ISA_H
#define TOW_ISA_H

#define TOW_ISA_H_MIN_M (-500.0)
#define TOW_ISA_H_MAX_M 11000.0
#define TOW_ISA_R_AIR 287.05287 /* J/(kg K), Doc 7488 */

/* tow_isa: static pressure (hPa) and temperature (K) at altitude h_m.
 * Returns 0, or -1 (outputs NaN) outside [TOW_ISA_H_MIN_M, TOW_ISA_H_MAX_M]
 * or for NaN. Pure, O(1). */
int tow_isa(double h_m, double *p_hpa, double *t_k);

#endif
