#!/bin/sh
# The DBC describes every frame: an independent decoder (tests/dbc_decode.py,
# DBC rules only) reads the advisory sets towreplay encodes and the input
# frames towsim encodes, and gets the same values as their CSVs.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
"$B/bin/towsim" examples/sortie.scn --config examples/sortie.ini --candump "$t/in.log" --csv "$t/in.csv" || exit 1
"$B/bin/towreplay" --config examples/sortie.ini -o "$t/adv.csv" --candump-out "$t/sets.log" "$t/in.log" 2>/dev/null || exit 1
python3 tests/dbc_decode.py hal/towadvisor.dbc "$t/sets.log" > "$t/sets.txt" || exit 1
python3 tests/dbc_decode.py hal/towadvisor.dbc "$t/in.log" > "$t/in.txt" || exit 1
python3 - "$t" <<'PY'
import sys, csv, struct
t = sys.argv[1]
def f32(x):
    return struct.unpack(">f", struct.pack(">f", float(x)))[0]
def fmt(s):  # a CSV cell as the float32 it stands for, printed as the decoder prints
    return "nan" if s in ("", "nan") else "%.9g" % f32(s)
def dec7(s):  # a decoded value (exact float32 in %.9g) printed once with %.7g, as towreplay does
    return "nan" if s == "nan" else "%.7g" % f32(s)
def csv7(s):  # the advisory CSV's own text
    return "nan" if s == "" else s
# outputs: every set against the advisory CSV, row by row
rows = list(csv.DictReader(open(t + "/adv.csv")))
sets, cur = [], {}
for line in open(t + "/sets.txt"):
    p = line.split()
    kv = dict(x.split("=", 1) for x in p[2:])
    cur[p[1]] = kv
    if p[1] == "ADV_P_PENDULUM":
        sets.append(cur); cur = {}
assert len(sets) == len(rows), (len(sets), len(rows))
bad = 0
flagbits = ["stale_tas", "stale_cable", "stale_air", "isa_density", "implausible_input", "out_of_envelope",
            "tension_over_load", "disagree_51_exact", "exact_unstable", "no_radio_height", "light_wire_exceeded",
            "min_by_exact", "min_by_lateral", "vmin_none", "stale_tension", "length_frozen", "length_jump"]
for s, r in zip(sets, rows):
    st = s["ADV_STATUS"]
    got = [dec7(s["ADV_S_MIN"]["s_min"]), dec7(s["ADV_S_MAX"]["s_max"]), dec7(s["ADV_MARGIN"]["margin"]),
           st["command_text"], "0x%06x" % int(float(st["status_flags"])), dec7(s["ADV_V_MIN"]["v_min"]),
           dec7(s["ADV_P_BOWING"]["p_bowing"]), dec7(s["ADV_P_PENDULUM"]["p_pendulum"])]
    want = [csv7(r["s_min_m"]), csv7(r["s_max_m"]), csv7(r["margin"]), r["command"], r["flags"], csv7(r["v_min_mps"]),
            csv7(r["p_b_s"]), csv7(r["p_a_s"])]
    flags = int(float(st["status_flags"]))
    if got != want or any(int(float(st["flag_" + f])) != (flags >> k) & 1 for k, f in enumerate(flagbits)):
        bad += 1
        if bad < 4: print("set differs:", got, want)
# inputs: decoded against towsim's CSV
rows = list(csv.DictReader(open(t + "/in.csv")))
col = {"TRUE_AIRSPEED": ("tas", "tas_mps"), "CABLE_PAID_OUT": ("cable_length", "cable_m"),
       "STATIC_PRESSURE": ("p_static", "p_static_hpa"), "STATIC_AIR_TEMPERATURE": ("sat", "sat_k"),
       "RADIO_HEIGHT": ("radio_height", "radio_height_m"), "CABLE_TENSION": ("cable_tension", "tension_n"),
       "WINCH_PAYOUT_RATE": ("payout_rate", "payout_rate_mps")}
n = 0
k = -1
last_t = None
for line in open(t + "/in.txt"):
    p = line.split()
    if p[0] != last_t:
        k += 1; last_t = p[0]
    kv = dict(x.split("=", 1) for x in p[2:])
    sig, c = col[p[1]]
    if kv[sig] != fmt(rows[k][c]) or kv["data_type_text"] != "FLOAT":
        bad += 1
        if bad < 8: print("input differs:", p[1], kv[sig], rows[k][c])
    n += 1
print("%d advisory sets (%d frames) and %d input frames decoded by the DBC alone; %d differ"
      % (len(sets), 7 * len(sets), n, bad))
sys.exit(1 if bad else 0)
PY
