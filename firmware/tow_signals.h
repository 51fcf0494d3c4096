/* tow_signals.h - the one list of each set of facts about the product's
 * signals: the inputs (CAN id, CSV column, DBC name, unit, plausible range,
 * stale flag), the status flags, the commands, and the advisory's output
 * frames. Everything else is derived from these X-macro lists: the enums
 * (tow_advisor.h), the decoder's id table and the encoder (tow_frames.c),
 * the advisor's range and freshness checks (tow_advisor.c), towadvd's
 * receive filter, the CSV reader's columns (host_sim/logfmt/tow_csvlog.c), towsim's
 * frames, the target self-test's inputs and the DBC (host_sim/programs/towdbc.c,
 * `make dbc`).
 *
 * Adding an input is one line of TOW_INPUT_LIST (and its use in the
 * advisor); adding an output frame one line of TOW_OUTPUT_LIST.
 * Pure preprocessor text: no code, no system headers.
 */
#ifndef TOW_SIGNALS_H
#define TOW_SIGNALS_H

/* ---- inputs ----
 * X(NAME, can_id, csv_column, dbc_message, dbc_signal, sender, unit,
 *   lo, hi, scale, lo_open, stale_flag, required, dbc_min, dbc_max, cycle_ms)
 * Plausible range: lo * S <= v <= hi * S (lo * S < v when lo_open), S the
 * configuration value named by scale (TOW_SCALE_ONE: 1). A value outside
 * is refused (TOW_ERR_RANGE). stale_flag: the flag set while the input is
 * missing or older than stale_ms (0: none of its own). required: the
 * advisory is INVALID without it. dbc_min / dbc_max: the display range the
 * DBC declares (not a check). cycle_ms: the period the example logs send
 * it at (the DBC's GenMsgCycleTime). The list's order is the enum's.
 * The body IMU's four (1803-1806: body z acceleration positive down with
 * gravity, pitch rate nose up, y acceleration positive starboard, yaw rate
 * nose right; ranges the full scale of a 16 g, 2000 deg/s MEMS unit) are
 * never required and set no stale flag: the advisory does not read them;
 * towid and the damping watch do. */
#define TOW_INPUT_LIST(X)                                                                          \
    X(TAS, 316u, "tas_mps", "TRUE_AIRSPEED", "tas", "AIRDATA", "m/s", 0.0f, 1.0f,                  \
      TOW_SCALE_TAS_MAX, 1, TOW_F_STALE_TAS, 1, 0, 200, 200)                                       \
    X(P_STATIC, 326u, "p_static_hpa", "STATIC_PRESSURE", "p_static", "AIRDATA", "hPa", 50.0f,      \
      1200.0f, TOW_SCALE_ONE, 0, TOW_F_STALE_AIR, 0, 50, 1200, 200)                                \
    X(SAT, 324u, "sat_k", "STATIC_AIR_TEMPERATURE", "sat", "AIRDATA", "K", 150.0f, 350.0f,         \
      TOW_SCALE_ONE, 0, TOW_F_STALE_AIR, 0, 150, 350, 200)                                         \
    X(RADIO_HEIGHT, 1070u, "radio_height_m", "RADIO_HEIGHT", "radio_height", "RADALT", "m",        \
      -20.0f, 20000.0f, TOW_SCALE_ONE, 0, TOW_F_NO_RADIO, 0, -20, 20000, 200)                      \
    X(CABLE, 1800u, "cable_m", "CABLE_PAID_OUT", "cable_length", "WINCH", "m", 0.0f, 1.1f,         \
      TOW_SCALE_DRUM, 0, TOW_F_STALE_CABLE, 1, 0, 10000, 200)                                      \
    X(TENSION, 1801u, "tension_n", "CABLE_TENSION", "cable_tension", "WINCH", "N", -0.1f, 10.0f,   \
      TOW_SCALE_WORKING_LOAD, 0, TOW_F_STALE_TENSION, 0, -1000, 100000, 200)                       \
    X(PAYOUT_RATE, 1802u, "payout_rate_mps", "WINCH_PAYOUT_RATE", "payout_rate", "WINCH", "m/s",   \
      -20.0f, 20.0f, TOW_SCALE_ONE, 0, 0u, 0, -20, 20, 200)                                        \
    X(BODY_AZ, 1803u, "body_az_mps2", "BODY_NORMAL_ACCEL", "body_az", "BODY_IMU", "m/s2", -160.0f, \
      160.0f, TOW_SCALE_ONE, 0, 0u, 0, -160, 160, 20)                                              \
    X(BODY_Q, 1804u, "body_q_radps", "BODY_PITCH_RATE", "body_q", "BODY_IMU", "rad/s", -35.0f,     \
      35.0f, TOW_SCALE_ONE, 0, 0u, 0, -35, 35, 20)                                                 \
    X(BODY_AY, 1805u, "body_ay_mps2", "BODY_LATERAL_ACCEL", "body_ay", "BODY_IMU", "m/s2", -160.0f,\
      160.0f, TOW_SCALE_ONE, 0, 0u, 0, -160, 160, 20)                                              \
    X(BODY_R, 1806u, "body_r_radps", "BODY_YAW_RATE", "body_r", "BODY_IMU", "rad/s", -35.0f,       \
      35.0f, TOW_SCALE_ONE, 0, 0u, 0, -35, 35, 20)

/* ---- status flags (24 bits; frame 203 carries command | flags << 8) ----
 * X(NAME, bit, dbc_signal, meaning) */
#define TOW_FLAG_LIST(X)                                                                           \
    X(STALE_TAS, 0, "stale_tas", "airspeed missing or older than stale_ms")                       \
    X(STALE_CABLE, 1, "stale_cable", "cable length missing or stale")                             \
    X(STALE_AIR, 2, "stale_air", "static pressure or temperature missing or stale")               \
    X(ISA_RHO, 3, "isa_density", "density is the ISA default 1.225")                              \
    X(IMPLAUSIBLE, 4, "implausible_input", "an input was rejected within stale_ms")               \
    X(OUT_OF_ENVELOPE, 5, "out_of_envelope", "sigma or phi outside the tables")                   \
    X(TENSION_OVER, 6, "tension_over_load", "tension (computed or measured) above working load")  \
    X(DISAGREE, 7, "disagree_51_exact", "(51) and the exact tests disagree at the present length") \
    X(EXACT_UNSTABLE, 8, "exact_unstable", "present length unstable by (39) or (61)")             \
    X(NO_RADIO, 9, "no_radio_height", "radio height missing or stale: no ground limit")           \
    X(LIGHT_WIRE, 10, "light_wire_exceeded", "length beyond the light-wire validity limit")       \
    X(MIN_BY_EXACT, 11, "min_by_exact", "s_min set by the exact limit, not (51)")                 \
    X(MIN_BY_LATERAL, 12, "min_by_lateral", "s_min set by the lateral limit")                     \
    X(VMIN_NONE, 13, "vmin_none", "no airspeed in range makes the present length stable")         \
    X(STALE_TENSION, 14, "stale_tension", "measured tension missing or stale")                    \
    X(LENGTH_FROZEN, 15, "length_frozen", "length not moving while the winch pays out")           \
    X(LENGTH_JUMP, 16, "length_jump", "length changed faster than the winch can")                 \
    X(TENSION_LOW, 17, "tension_low",                                                              \
      "tension too low for a body on the wire (cable parted, body lost or load cell failed); "     \
      "command INVALID")                                                                           \
    X(TENSION_MODEL, 18, "tension_disagrees",                                                      \
      "tension disagrees with the model (a snag, icing, a wrong configuration); advisory goes on") \
    X(FOREIGN_SOURCE, 19, "foreign_source",                                                        \
      "a frame from a foreign node, or two nodes sending one input, within stale_ms")              \
    X(BIT_FAILED, 20, "bit_failed",                                                                \
      "built-in test failed: the wire table's or the configuration's checksum; command INVALID")  \
    X(MIN_BY_TOLERANCE, 21, "min_by_tolerance", "s_min set by the tolerance box, not the nominal body") \
    X(WATCH_ALARM, 22, "watch_alarm",                                                              \
      "the damping watch's bowing damping estimate below [watch] zeta_alarm in two windows in a "  \
      "row; the command is unchanged")

/* ---- commands ---- X(NAME, value); 0 is INVALID so a zeroed record never
 * reads as advice */
#define TOW_CMD_LIST(X)                                                                            \
    X(INVALID, 0)                                                                                  \
    X(PAY_OUT, 1)                                                                                  \
    X(HOLD, 2)                                                                                     \
    X(REEL_IN, 3)                                                                                  \
    X(NO_SAFE_RANGE, 4)

/* ---- output frames: one advisory set, one message code, in this order ----
 * X(NAME, can_id, kind, field, dbc_message, dbc_signal, unit, dbc_min, dbc_max, comment)
 * kind FLOAT: the tow_advisory_t member field as an IEEE single; kind
 * STATUS: the ULONG command | flags << 8 (the DBC splits it into the
 * command and one signal per TOW_FLAG_LIST entry). */
#define TOW_OUTPUT_LIST(X)                                                                         \
    X(S_MIN, 200u, FLOAT, s_min_m, "ADV_S_MIN", "s_min", "m", 0, 10000,                                  \
      "shortest safe payout; +Inf when none in the tables")                                        \
    X(S_MAX, 201u, FLOAT, s_max_m, "ADV_S_MAX", "s_max", "m", 0, 10000, "longest allowed payout")         \
    X(MARGIN, 202u, FLOAT, margin, "ADV_MARGIN", "margin", "", -1, 1000,                                  \
      "mu m_w / RHS(51) - 1 at the present length, before the configured margin; NaN when the "    \
      "length is outside the tables")                                                              \
    X(STATUS, 203u, STATUS, command, "ADV_STATUS", "command", "", 0, 4, "what the winch operator should do") \
    X(V_MIN, 204u, FLOAT, v_min_mps, "ADV_V_MIN", "v_min", "m/s", 0, 300,                                 \
      "lowest airspeed at which the present length is stable; NaN when none in range")             \
    X(P_B, 205u, FLOAT, p_b_s, "ADV_P_BOWING", "p_bowing", "s", 0, 100, "bowing period P_B")              \
    X(P_A, 206u, FLOAT, p_a_s, "ADV_P_PENDULUM", "p_pendulum", "s", 0, 1000, "pendulum period P_A") \
    X(ZETA_B, 207u, FLOAT, zeta_bowing, "ADV_ZETA_BOWING", "zeta_bowing", "", -1, 1,                  \
      "the damping watch's bowing damping ratio; NaN while there is no estimate")                  \
    X(ZETA_B_LO, 208u, FLOAT, zeta_bowing_lo, "ADV_ZETA_BOWING_LO", "zeta_bowing_lo", "", -1, 1,      \
      "the lower end of its 90 % interval; NaN while there is no estimate")                        \
    X(F_B, 209u, FLOAT, f_bowing_hz, "ADV_F_BOWING", "f_bowing", "Hz", 0, 10,                         \
      "the bowing mode's measured frequency; NaN while there is no estimate")

/* ---- the advisory CSV (docs/interface.md), after t_s: X(column, field, kind) ----
 * kind: G7 a float as %.7g (empty for NaN), CMD the command's name, FLAGS
 * 0x-hex, BOOL 0/1 */
#define TOW_CSV_LIST(X)                                                                            \
    X("cable_m", cable_m, G7)                                                                      \
    X("tas_mps", tas_mps, G7)                                                                      \
    X("rho_kgm3", rho_kgm3, G7)                                                                    \
    X("phi_deg", phi_deg, G7)                                                                      \
    X("c_m", c_m, G7)                                                                              \
    X("sigma", sigma, G7)                                                                          \
    X("s_min_m", s_min_m, G7)                                                                      \
    X("s_max_m", s_max_m, G7)                                                                      \
    X("margin", margin, G7)                                                                        \
    X("command", command, CMD)                                                                     \
    X("flags", flags, FLAGS)                                                                       \
    X("v_min_mps", v_min_mps, G7)                                                                  \
    X("p_b_s", p_b_s, G7)                                                                          \
    X("p_a_s", p_a_s, G7)                                                                          \
    X("exact_stable", exact_stable, BOOL)                                                          \
    X("s_min51_m", s_min51_m, G7)                                                                  \
    X("s_min_exact_m", s_min_exact_m, G7)                                                          \
    X("s_min_lateral_m", s_min_lateral_m, G7)                                                      \
    X("s_max_lateral_m", s_max_lateral_m, G7)                                                      \
    X("cd_implied", cd_implied, G7)                                                                \
    X("s_min_nominal_m", s_min_nominal_m, G7)                                                      \
    X("zeta_bowing", zeta_bowing, G7)                                                              \
    X("zeta_bowing_lo", zeta_bowing_lo, G7)                                                        \
    X("f_bowing_hz", f_bowing_hz, G7)

#endif
