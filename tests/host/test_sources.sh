#!/bin/sh
# Who may speak for an input (issue 15, docs/interface.md, Sources): a rogue node
# 0x0B sends 30 m/s airspeed, with its own message codes, beside the air
# data computer's (node 10) 60 m/s from 60 s to 90 s.
#  - no [can] binding: the second node is a conflict: INVALID with flags 0
#    and 19 from its first frame until node 10 has been alone for stale_ms;
#  - node_tas = 10: the rogue is ignored: HOLD throughout at 60 m/s's
#    s_min (33 m, never the 129 m of 30 m/s), flag 19 while it is heard.
# (302 frames of the conflict: the rogue's 150 and node 10's 152 while it is
# heard.) Before this check the rogue moved s_min to 129 m and the command to
# PAY_OUT with no flag.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cat > "$t/s.scn" <<'EOF'
duration_s 120
frame_rate_hz 5
start_epoch_s 1765620000
tas_mps 0 60
cable_m 0 60
altitude_m 0 500
EOF
"$B/bin/towsim" "$t/s.scn" --config examples/sortie.ini --candump "$t/clean.log" || fail towsim
# the rogue's frames, 0.1 s after each of node 10's, merged in time order
python3 - "$t/clean.log" "$t/rogue.log" <<'PY' || fail "making the rogue log"
import struct, sys
lines = open(sys.argv[1]).read().splitlines()
out, code = [], 0
for l in lines:
    out.append(l)
    ts, iface, fr = l.split()
    t = float(ts.strip("()"))
    if fr.startswith("13C#") and 60.0 <= t - 1765620000 < 90.0:
        data = bytes([0x0B, 2, 0, code & 255]) + struct.pack(">f", 30.0)
        code += 1
        out.append("(%.6f) %s 13C#%s" % (t + 0.1, iface, data.hex().upper()))
out.sort(key=lambda l: float(l.split()[0].strip("()")))
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
sed 's/^rate_hz = .*/rate_hz = 5/' examples/sortie.ini > "$t/free.ini"
{ cat "$t/free.ini"; printf '[can]\nnode_tas = 10\n'; } > "$t/bound.ini"
"$B/bin/towreplay" --config "$t/free.ini" -o "$t/free.csv" "$t/rogue.log" 2> "$t/free.sum" || fail replay
"$B/bin/towreplay" --config "$t/bound.ini" -o "$t/bound.csv" "$t/rogue.log" 2> "$t/bound.sum" || fail replay
# CSV: 1 t_s, 8 s_min_m, 11 command, 12 flags
summ() { # file -> "command flags from .. to" runs
    awk -F, 'NR > 1 && $1 >= 1 { k = $11 " " $12; if (k != cur) { if (cur != "") print cur, a, p; cur = k; a = $1 } p = $1 }
             END { print cur, a, p }' "$1"
}
summ "$t/free.csv" > "$t/free.runs"
summ "$t/bound.csv" > "$t/bound.runs"
echo "unbound:"; sed 's/^/  /' "$t/free.runs"
echo "node_tas = 10:"; sed 's/^/  /' "$t/bound.runs"
# unbound: HOLD; INVALID with flags 0 and 19 from the rogue's first frame
# until node 10 has been alone for stale_ms (500 ms); HOLD with flag 19 for
# the rest of stale_ms after the last frame of the conflict; HOLD
awk 'NR == 1 && !($1 == "HOLD" && $2 == "0x000000") { exit 1 }
     NR == 2 && !($1 == "INVALID" && $2 == "0x080001" && $3 >= 60.0 && $3 <= 60.4 && $4 >= 90.2 && $4 <= 90.6) { exit 1 }
     NR == 3 && !($1 == "HOLD" && $2 == "0x080000" && $4 <= 91.2) { exit 1 }
     NR == 4 && !($1 == "HOLD" && $2 == "0x000000" && $4 >= 119.9) { exit 1 }
     END { if (NR != 4) exit 1 }' "$t/free.runs" || fail "unbound: the conflict's runs"
# bound: HOLD throughout; flag 19 while the rogue is heard and stale_ms on
awk 'NR == 1 && !($1 == "HOLD" && $2 == "0x000000") { exit 1 }
     NR == 2 && !($1 == "HOLD" && $2 == "0x080000" && $3 >= 60.0 && $3 <= 60.4 && $4 >= 90.2 && $4 <= 90.6) { exit 1 }
     NR == 3 && !($1 == "HOLD" && $2 == "0x000000" && $4 >= 119.9) { exit 1 }
     END { if (NR != 3) exit 1 }' "$t/bound.runs" || fail "bound: the runs"
# bound: s_min at every evaluation is the rogue-free replay's (34.7 m at
# 60 m/s and 500 m; 30 m/s would give about 135 m)
"$B/bin/towreplay" --config "$t/bound.ini" -o "$t/clean.csv" "$t/clean.log" 2>/dev/null || fail replay
cut -d, -f1,8,11 "$t/clean.csv" > "$t/a"; cut -d, -f1,8,11 "$t/bound.csv" > "$t/b"
cmp -s "$t/a" "$t/b" || { diff "$t/a" "$t/b" | head; fail "bound: s_min or command differ from the rogue-free replay"; }
lo=$(awk -F, 'NR > 1 && $8 != "" {print $8}' "$t/bound.csv" | sort -g | head -1)
hi=$(awk -F, 'NR > 1 && $8 != "" {print $8}' "$t/bound.csv" | sort -g | tail -1)
grep -q "foreign node 0, two sources 302" "$t/free.sum" || fail "unbound counters: $(grep frames: "$t/free.sum")"
grep -q "foreign node 11 sent tas_mps (id 316): 150 frames, a second source" "$t/free.sum" || fail "unbound summary"
grep -q "foreign node 150, two sources 0" "$t/bound.sum" || fail "bound counters: $(grep frames: "$t/bound.sum")"
grep -q "foreign node 11 sent tas_mps (id 316): 150 frames, ignored" "$t/bound.sum" || fail "bound summary"
echo "rogue node 11: unbound INVALID with flag 19 while two nodes speak; bound HOLD at s_min $lo .. $hi m, flag 19, 150 frames counted"
