#!/bin/sh
# towsim --fly: the lumped model flown in time. In still air without
# pulses the flight's linearisation at the mean of its states agrees with
# towsim --lumped --cable S (the same model options) to 1e-6, for the
# paper's quasi-static light wire and for full drag with a light and a
# heavy wire; the truth's steady modes are towsim --lumped's to 1e-7 (its
# printed digits). Under moderate Dryden turbulence with payout pulses a
# full-drag flight with the heavy wire runs, its log carries the IMU at
# 50 Hz and towid reads it. A slow reel in still air ends in the steady
# state at its new length, in two legs (tests/host/fly_reel_check.py).
# Then bad input.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
SIM="$B/bin/towsim"
CFG=examples/sortie.ini
fail() { echo "FAIL: $*"; exit 1; }

for d in "quasi-static" "full --wire-mass-per-m-0" "full"; do
    # shellcheck disable=SC2086
    $SIM --fly --config $CFG --drag $(echo "$d" | sed 's/-0$/ 0/') --turbulence none --candump "$t/still.log" \
        --truth "$t/still.json" 150:50:120 300:70:120 || fail "still flight ($d)"
    python3 tests/host/fly_lin_check.py "$SIM" "$t/still.json" mean_state_modes 1e-6 > "$t/lin" \
        || { cat "$t/lin"; fail "mean-state linearisation ($d) beyond 1e-6"; }
    python3 tests/host/fly_lin_check.py "$SIM" "$t/still.json" modes 1e-7 > "$t/lin2" \
        || { cat "$t/lin2"; fail "steady modes ($d) are not towsim --lumped's"; }
    echo "$d: $(tail -1 "$t/lin")"
done

$SIM --fly --config $CFG --drag full --seed 7 --candump "$t/turb.log" --truth "$t/turb.json" \
    200:50:120:1 100:70:120:1 || fail "turbulent flight"
n=$(grep -c ' can0 70B#' "$t/turb.log")
[ "$n" -eq 12000 ] || fail "1803 frames: $n, not 2 x 120 s x 50 Hz"
"$B/bin/towid" --config $CFG --json "$t/turb.id.json" "$t/turb.log" > /dev/null 2> "$t/id.err" \
    || { cat "$t/id.err"; fail "towid on the flight"; }
grep -q "2 steady segments\|[0-9] steady segments" "$t/id.err" || fail "towid found no steady segment"
python3 tests/host/fly_lin_check.py "$SIM" "$t/turb.json" modes 1e-7 > /dev/null || fail "turbulent truth"

# a slow reel in still air, in two legs: 150 m to 120 m between 100 and 200 s, to 100 m between 220 and 300 s,
# held 100 s, beside the steady flight at 100 m
$SIM --fly --config $CFG --turbulence none --candump "$t/reel.log" --truth "$t/reel.json" \
    150:50:400:0:120:100:200:100:220:300 100:50:120 || fail "reel flight"
python3 tests/host/fly_reel_check.py "$t/reel.log" "$t/reel.json" 150 120:100:200 100:220:300 || exit 1
# --pulse-mps: one pulse at 2 m/s pays out 2.5 s of it (5 m), and the truth says the rate
$SIM --fly --config $CFG --turbulence none --pulse-mps 2 --candump "$t/p.log" --truth "$t/p.json" 150:50:100:1 \
    || fail "a flight with --pulse-mps 2"
python3 - "$t/p.log" "$t/p.json" <<'PY' || fail "--pulse-mps 2"
import json, sys
sys.path.insert(0, "tests/vm")
import check_vcan as cv
ev = cv.parse(sys.argv[1])
v, r = [cv.f32(d) for _, i, d, _ in ev if i == 0x708], [cv.f32(d) for _, i, d, _ in ev if i == 0x70A]
assert abs(v[-1] - 155.0) < 1e-3 and abs(max(r) - 2.0) < 1e-6, (v[-1], max(r))
assert json.load(open(sys.argv[2]))["pulse_mps"] == 2
PY
# --multisine-mps: the payout frames are Schroeder's multisine as written apart here (period 50 s,
# harmonics 2-15, phases -pi j (j - 1) / 14, faded in over the first period), its RMS the option's once
# faded in, and the length its integral (it returns to where it started, each period)
$SIM --fly --config $CFG --turbulence none --multisine-mps 0.5 --candump "$t/ms.log" --truth "$t/ms.json" 200:50:160 \
    || fail "a flight with --multisine-mps 0.5"
python3 - "$t/ms.log" "$t/ms.json" <<'PY' || fail "--multisine-mps 0.5"
import json, math, sys
sys.path.insert(0, "tests/vm")
import check_vcan as cv
ev = cv.parse(sys.argv[1])
t0 = ev[0][0]
rate = [(t - t0, cv.f32(d)) for t, i, d, _ in ev if i == 0x70A]
cab = [(t - t0, cv.f32(d)) for t, i, d, _ in ev if i == 0x708]
def ms(t):
    n, a = 14, 0.5 * math.sqrt(2 / 14)
    r = sum(math.cos(2 * math.pi * (1 + j) * t / 50 - math.pi * j * (j - 1) / n) for j in range(1, n + 1))
    return a * r * (1 if t >= 50 else 0.5 * (1 - math.cos(math.pi * t / 50))) if t > 0 else 0.0
# the frames' time is the sample's plus the bus's jitter (towsim: up to a few ms): compared at the frame's
# nominal 5 Hz instant, the rate's slope bounds the difference
worst = max(abs(v - ms(round(t * 5) / 5)) for t, v in rate)
assert worst < 0.02, worst
full = [v for t, v in rate if 60 <= t < 110]
rms = math.sqrt(sum(v * v for v in full) / len(full))
assert abs(rms - 0.5) < 0.005, rms
near = lambda tt: min(cab, key=lambda x: abs(x[0] - tt))[1]
assert abs(near(150) - near(100)) < 0.01 and abs(max(v for t, v in cab if t > 50) - min(v for t, v in cab if t > 50)) \
    < 0.5 * 6.75 + 0.2, (near(100), near(150))
assert json.load(open(sys.argv[2]))["multisine_mps"] == 0.5
PY
# towid on it: the payout periodic, but 160 s holds two periods after the first: said, SSI-cov alone
"$B/bin/towid" --config $CFG --csv "$t/ms.csv" "$t/ms.log" 2> "$t/ms.err" || fail "towid on the multisine flight"
grep -q "segment 1: its payout is periodic (50.0 s), but no forced response: fewer whole periods of the excitation than 4" \
    "$t/ms.err" || { cat "$t/ms.err"; fail "towid: too few periods: message"; }
grep -q ",forced," "$t/ms.csv" || fail "towid: the segment's kind is not forced"
# full drag in still air, 310 s (five periods after the first): towid's forced response measures the
# pendulum and the bowing mode (measured 0.415 [0.255, 0.595] and 0.383 [0.363, 0.402], the truth 0.417
# and 0.370), their intervals holding the truth, and the verdict names full drag
$SIM --fly --config $CFG --drag full --wire-mass-per-m 0 --turbulence none --multisine-mps 0.5 --candump "$t/mf.log" \
    --truth "$t/mf.json" 200:50:310 || fail "a full-drag multisine flight"
"$B/bin/towid" --config $CFG --json "$t/mf.id.json" "$t/mf.log" > /dev/null 2>&1 || fail "towid on the full-drag multisine flight"
python3 - "$t/mf.json" "$t/mf.id.json" <<'PY' || fail "towid's forced response on a full-drag flight"
import json, sys
truth = {m["name"]: m["zeta"] for m in json.load(open(sys.argv[1]))["segments"][0]["modes"]}
idj = json.load(open(sys.argv[2]))
seg = idj["segments"][0]
assert seg["kind"] == "forced", seg["kind"]
got = {m["name"]: m for m in seg["modes"] if m["zeta_floor_cov"] is None}
for name in ("pendulum", "bowing"):
    m = got[name]
    assert m["zeta_lo"] <= truth[name] <= m["zeta_hi"], (name, m["zeta_lo"], m["zeta_hi"], truth[name])
assert idj["verdict"]["drag_law"] == "full", idj["verdict"]
PY
$SIM --fly --config $CFG --multisine-mps 0.5 --candump "$t/x.log" 200:50:100:2 2> "$t/e6"; [ $? -eq 2 ] \
    || fail "--multisine-mps with pulses: exit code"
grep -q "has pulses or a reel, which --multisine-mps replaces" "$t/e6" || fail "--multisine-mps with pulses: message"
for v in 0 1.5; do
    $SIM --fly --config $CFG --candump "$t/x.log" --multisine-mps $v 200:50:10 2> "$t/e7"; [ $? -eq 2 ] \
        || fail "--multisine-mps $v: exit code"
    grep -q "multisine-mps: '$v' is not a number in" "$t/e7" || fail "--multisine-mps $v: message"
done

# a flight whose light wire goes slack (53 s in): said, exit 1, neither output written (an older file
# at the path stays as it was, no .part left)
echo old > "$t/slack.log"
$SIM --fly --config $CFG --drag quasi-static --wire-mass-per-m 0 --seed 4 --multisine-mps 1 --turbulence severe \
    --candump "$t/slack.log" --truth "$t/slack.json" 400:70:60:0 2> "$t/e8"; [ $? -eq 1 ] || fail "a slack wire: exit code"
grep -q "segment 400:70:60:0: the integrator cannot follow the flight 53.28 s into it (the towing point's tension 7.6 N, \
steady 202.2 N): the wire went slack" "$t/e8" || fail "a slack wire: message"
[ "$(cat "$t/slack.log")" = old ] && [ ! -e "$t/slack.json" ] && [ -z "$(find "$t" -name '*.part')" ] \
    || fail "a slack wire: an output written"
$SIM --fly --config $CFG --candump "$t/nodir/x.log" 200:50:10 2> "$t/e9"; [ $? -eq 1 ] || fail "no such directory: exit code"
grep -q "cannot write $t/nodir/x.log: No such file or directory" "$t/e9" || fail "no such directory: message"

# bad input: a bad segment or reel, a heavy wire under quasi-static drag or with a reel, no output
for seg in 200:50 200:50:10:2.5 200:50:10:3:4 200:50:10: 200:5O:10 0:50:10 200:50:10:0:150:5 200:50:10:0:150:8:5 \
    200:50:10:0:150:0:20 200:50:10:0:0:0:5 200:50:10:0:150:0:5:1 200:50:10:0:150:0:5:120:4:8 \
    200:50:100:0$(seq -s '' 1 9 | sed 's/./:150:&0:&5/g'); do
    $SIM --fly --config $CFG --candump "$t/x.log" "$seg" 2> "$t/e1"; [ $? -eq 2 ] || fail "bad segment $seg: exit code"
    grep -q "segment '$seg' is not CABLE:TAS:SECONDS" "$t/e1" || fail "bad segment $seg: message"
done
$SIM --fly --config $CFG --candump "$t/x.log" --wire-mass-per-m 0.02 200:50:10 2> "$t/e2"; [ $? -eq 2 ] \
    || fail "quasi-static heavy: exit code"
grep -q "light wire only" "$t/e2" || fail "quasi-static heavy: message"
$SIM --fly --config $CFG --candump "$t/x.log" --drag full 200:50:10:0:150:0:5 2> "$t/e2"; [ $? -eq 2 ] \
    || fail "a reel on a heavy wire: exit code"
grep -q "a reel flies a light wire only" "$t/e2" || fail "a reel on a heavy wire: message"
$SIM --fly --config $CFG --candump "$t/x.log" 2> /dev/null; [ $? -eq 2 ] || fail "no segment: exit code"
$SIM --fly --config $CFG 200:50:10 2> "$t/e3"; [ $? -eq 2 ] || fail "no --candump: exit code"
for v in 0 6 1x; do
    $SIM --fly --config $CFG --candump "$t/x.log" --pulse-mps $v 200:50:10 2> "$t/e5"; [ $? -eq 2 ] \
        || fail "--pulse-mps $v: exit code"
    grep -q "pulse-mps: '$v' is not a number in" "$t/e5" || fail "--pulse-mps $v: message"
done
$SIM --fly --config $CFG --candump "$t/x.log" --turbulence gale 200:50:10 2> "$t/e4"; [ $? -eq 2 ] \
    || fail "bad turbulence: exit code"
grep -q "'gale' is not none, light, moderate or severe" "$t/e4" || fail "bad turbulence: message"
echo "towsim --fly: linearisation, turbulent flight and bad input checked"
