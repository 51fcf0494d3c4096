/* tow_scn.h - towsim's scenario file (a planned or simulated flight),
 * read by towsim (logs from it) and towplan (--sortie: the plan over the
 * chart). One reader, so both programs accept exactly the same files.
 *
 * One "key values..." per line, '#' comments, times in s:
 *   duration_s T            length of the flight
 *   frame_rate_hz F         every input is sent at F Hz (default 10)
 *   start_epoch_s E         candump time stamps start at E (default 1700000000)
 *   iface NAME              interface name in the candump log (default can0)
 *   node_id N               CANaerospace node-ID of the senders (default 10)
 *   tas_mps t v t v ...     piecewise-linear profiles (held before the first
 *   cable_m t v ...          and after the last point); these two required
 *   altitude_m t v ...      pressure altitude (ISA p, T), within the ISA
 *                            troposphere (tow_isa.h); default 0
 *   terrain_m t v ...       terrain height; radio height = altitude - terrain
 *   no_air_data             do not send static pressure and temperature
 *   no_radio_height         do not send radio height
 *   fault frozen_length T1 T2   counter holds its value from T1 to T2
 *   fault tas_dropout T1 T2     no airspeed frames from T1 to T2
 *   fault length_jump T DELTA   counter reads DELTA more from T on
 *   fault cable_parted T F      from T the tension reads F x W (no body on the wire)
 *   fault snag T F              from T the tension reads F x the model's
 *   fault icing T1 T2 F         the body's drag coefficient grows to F x cd from
 *                               T1 to T2 (linearly), and stays: the tension with it
 *   tension_noise A HZ SEED     the tension times 1 + A n(t): n a sum of three sines
 *                               near HZ with phases from SEED, |n| <= 1 (turbulence)
 */
#ifndef TOW_SCN_H
#define TOW_SCN_H

#define TOW_SCN_MAXPTS 256

typedef struct {
    int n;
    double t[TOW_SCN_MAXPTS], v[TOW_SCN_MAXPTS];
} tow_scn_profile_t;

typedef struct {
    double duration, rate, epoch;
    char iface[16];
    int node;
    tow_scn_profile_t tas, cable, alt, terrain;
    int no_air, no_radio;
    double frz1, frz2, drop1, drop2, jump_t, jump_d; /* -1: fault absent */
    double part_t, part_f, snag_t, snag_f, ice_t1, ice_t2, ice_f;
    double noise_a, noise_hz, noise_ph[3];
} tow_scn_t;

/* tow_scn_read: the scenario at file into *s. Returns 0, or -1 after
 * "PROG: FILE:LINE: what" on stderr (LINE 0 for a missing key). */
int tow_scn_read(const char *prog, const char *file, tow_scn_t *s);

/* tow_scn_at: profile p at time t (linear between points, held outside);
 * dflt when the profile is empty. */
double tow_scn_at(const tow_scn_profile_t *p, double t, double dflt);

#endif
