#!/bin/sh
# The tension monitor (the paper, docs/design.md, flags 17 and 18), on towsim logs of the
# examples/ scenarios replayed through the daemon's schedule:
#  - parted cable at 60 s: flag 17 and INVALID from within tension_low_ms
#    (1 s) plus one period (0.1 s), never before, to the end of the log;
#  - snag at 60 s (1.6 x tension): flag 18 within tension_persist_ms (5 s)
#    plus one period, never before, and the advisory goes on;
#  - icing (cd + 40 %): no monitor flag (1.5 % tension change), and with a
#    1 N load cell cd_implied shows the iced C_D;
#  - an hour of +-15 % turbulence noise at three seeds: no flag 17 or 18;
#  - no tension frames at all (towsim without --config): monitor off.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
sim() { "$B/bin/towsim" "$1" --config examples/sortie.ini --candump "$2" || exit 1; }
rep() { "$B/bin/towreplay" --config "$1" -o "$3" "$2" 2>/dev/null || exit 1; }
sim examples/parted.scn "$t/parted.log"; rep examples/sortie.ini "$t/parted.log" "$t/parted.csv"
sim examples/snag.scn "$t/snag.log"; rep examples/sortie.ini "$t/snag.log" "$t/snag.csv"
sim examples/icing.scn "$t/icing.log"; rep examples/loadcell.ini "$t/icing.log" "$t/icing.csv"
for seed in 1 2 3; do
    sed "s/^tension_noise .*/tension_noise 0.15 2 $seed/" examples/turbulence.scn > "$t/turb$seed.scn"
    sim "$t/turb$seed.scn" "$t/turb$seed.log"; rep examples/sortie.ini "$t/turb$seed.log" "$t/turb$seed.csv"
done
"$B/bin/towsim" examples/parted.scn --candump "$t/nolc.log" || exit 1 # no --config: no tension frames
rep examples/sortie.ini "$t/nolc.log" "$t/nolc.csv"
/usr/bin/python3 - "$t" <<'PY'
import csv, sys
t = sys.argv[1]
F17, F18, F14 = 1 << 17, 1 << 18, 1 << 14
def rows(name):
    return [(float(r["t_s"]), r["command"], int(r["flags"], 16), r) for r in csv.DictReader(open(t + "/" + name))]
bad = []
# parted at 60 s, tension_low_ms 1000, rate 10 Hz
p = rows("parted.csv")
first = next(ts for ts, c, f, _ in p if f & F17)
if not (61.0 <= first <= 61.1): bad.append("parted: flag 17 first at %.3f s, want 61.0-61.1" % first)
if any(f & F17 for ts, c, f, _ in p if ts < 61.0): bad.append("parted: flag 17 before 61.0 s")
if not all(c == "INVALID" and f & F17 for ts, c, f, _ in p if ts >= first): bad.append("parted: not INVALID to the end")
if not any(c == "HOLD" for ts, c, f, _ in p if 50 <= ts < 60): bad.append("parted: no HOLD before the parting")
# snag at 60 s, tension_persist_ms 5000
s = rows("snag.csv")
first18 = next(ts for ts, c, f, _ in s if f & F18)
if not (65.0 <= first18 <= 65.1): bad.append("snag: flag 18 first at %.3f s, want 65.0-65.1" % first18)
if any(f & F17 for ts, c, f, _ in s): bad.append("snag: flag 17")
if any(c == "INVALID" for ts, c, f, _ in s if ts >= 60): bad.append("snag: the advisory stopped")
# icing: no monitor flag; cd_implied 0.34 before, 1.4 x 0.34 after
i = rows("icing.csv")
if any(f & (F17 | F18) for ts, c, f, _ in i): bad.append("icing: a monitor flag")
cd = {ts: r["cd_implied"] for ts, c, f, r in i}
if abs(float(cd[50.0]) / 0.34 - 1) > 0.01 or abs(float(cd[150.0]) / (0.34 * 1.4) - 1) > 0.01:
    bad.append("icing: cd_implied %s at 50 s, %s at 150 s (want 0.34, 0.476)" % (cd[50.0], cd[150.0]))
# turbulence: no monitor flag in an hour, three seeds
n = 0
for seed in (1, 2, 3):
    tr = rows("turb%d.csv" % seed)
    n += len(tr)
    trips = [ts for ts, c, f, _ in tr if f & (F17 | F18)]
    if trips: bad.append("turbulence seed %d: monitor flag at %.1f s" % (seed, trips[0]))
    if sum(c == "HOLD" for ts, c, f, _ in tr) < 0.9 * len(tr): bad.append("turbulence seed %d: not HOLD" % seed)
# the noise is really there: the logged tension swings about +-15 % around its median
import struct
ten = [struct.unpack(">f", bytes.fromhex(l.split("#")[1].strip()[8:16]))[0]
       for l in open(t + "/turb1.log") if " 709#" in l]
med = sorted(ten)[len(ten) // 2]
swing = (max(ten) / med - 1, 1 - min(ten) / med)
if not (0.13 < swing[0] <= 0.155 and 0.13 < swing[1] <= 0.155): bad.append("turbulence: tension swing %s" % (swing,))
# no load cell: flag 14 only, never 17 or 18, and the advisory goes on
nl = rows("nolc.csv")
if any(f & (F17 | F18) for ts, c, f, _ in nl) or not all(f & F14 for ts, c, f, _ in nl):
    bad.append("no load cell: monitor not off")
if not any(c == "HOLD" for ts, c, f, _ in nl if ts > 61): bad.append("no load cell: no HOLD after 60 s")
for b in bad: print(b)
print("parted: flag 17 and INVALID from %.1f s (part at 60.0, tension_low_ms 1 s); snag: flag 18 from %.1f s "
      "(5 s persistence); icing: cd_implied %s -> %s, no flag; turbulence (tension +%.1f/-%.1f %%): %d evaluations "
      "at 3 seeds, no flag; no load cell: monitor off" % (first, first18, cd[50.0], cd[150.0], 100 * swing[0],
                                                          100 * swing[1], n))
sys.exit(1 if bad else 0)
PY
