#!/bin/sh
# A refused reading fails its input at once (docs/interface.md): a log where the air
# data computer sends one airspeed of -60 m/s (and, later, one frame with
# service code 5) among good ones, replayed with stale_ms = 5000: INVALID
# with flags 0 and 4 from the evaluation after the bad frame until the
# next good airspeed frame, never HOLD on the last good value.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
sed 's/^stale_ms = .*/stale_ms = 5000/' examples/sortie.ini > "$t/c.ini"
printf 'duration_s 20\nframe_rate_hz 10\ntas_mps 0 60 20 60\ncable_m 0 150 20 150\naltitude_m 0 600\nterrain_m 0 100\n' > "$t/s.scn"
"$B/bin/towsim" "$t/s.scn" --config "$t/c.ini" --candump "$t/good.log" || exit 1
/usr/bin/python3 - "$t" <<'PY' || exit 1
import struct, sys
t = sys.argv[1]
out = []
for l in open(t + "/good.log"):
    ts = float(l.split(")")[0][1:])
    out.append(l)
    if " 13C#" in l and abs(ts - round(ts)) < 1e-6 and int(round(ts)) in (1700000010, 1700000015):
        # right after the good airspeed: one bad one with the same time stamp + 50 ms
        head = l.split("#")[1][:8]
        code = (int(head[6:8], 16) + 1) & 0xFF
        if int(round(ts)) == 1700000010:   # a value out of range
            body = head[:6] + "%02X" % code + struct.pack(">f", -60.0).hex().upper()
        else:                              # service code 5: the sender says the value is not OK
            body = head[:4] + "05" + "%02X" % code + struct.pack(">f", 60.0).hex().upper()
        out.append("(%.6f) can0 13C#%s\n" % (ts + 0.05, body))
open(t + "/bad.log", "w").writelines(out)
PY
"$B/bin/towreplay" --config "$t/c.ini" -o "$t/o.csv" "$t/bad.log" 2>/dev/null || exit 1
/usr/bin/python3 - "$t/o.csv" <<'PY'
import csv, sys
rows = [(float(r["t_s"]), r["command"], int(r["flags"], 16)) for r in csv.DictReader(open(sys.argv[1]))]
bad = []
for t_bad in (10.05, 15.05):
    after = [r for r in rows if t_bad <= r[0] < t_bad + 0.05 - 1e-9]  # until the next good airspeed frame, 50 ms on
    if not after or not all(c == "INVALID" and f & 1 and f & 0x10 for _, c, f in after):
        bad.append("after the refused reading at %.2f s: %s" % (t_bad, after[:3]))
    later = [r for r in rows if t_bad + 0.2 <= r[0] < t_bad + 1]
    if not later or not all(c == "HOLD" for _, c, f in later):
        bad.append("no HOLD again after the next good reading at %.2f s" % t_bad)
if not any(c == "HOLD" for t, c, f in rows if 5 < t < 10): bad.append("no HOLD before")
for b in bad: print(b)
print("refused readings (-60 m/s; service code 5) with stale_ms 5000: INVALID with flags 0 and 4 from the "
      "next evaluation until the next good airspeed, then HOLD again")
sys.exit(1 if bad else 0)
PY
