#!/usr/bin/python3
"""fly_reel_check.py LOG TRUTH FROM_M TO_M:T0_S:T1_S [...] - a towsim --fly
reel in still air (tests/host/test_fly.sh): segment 1 reels from FROM_M
through the legs given (each to TO_M between T0_S and T1_S) and holds;
segment 2 is the steady flight at the last TO_M. Checks the length
frames (1800: FROM_M before the first leg, each leg's TO_M between it and
the next, never moving away from the leg's end within it), the payout
rate (1802: each leg's constant rate in its middle, (TO_M - its start) /
(T1_S - T0_S - 1.5) with its raised-cosine ends), the tension at the
winch at the end of the hold against the steady flight's (1801, the last
20 s of each: the reel ends in the steady state at TO_M, within 1e-3),
and the truth's modes along the reel: its first point the segment's
steady modes, its last the steady flight's, to 1e-9."""
import json
import sys

sys.path.insert(0, "tests/vm")
import check_vcan as cv  # noqa: E402 (the candump parser and the frames' float)

log, truth = sys.argv[1], sys.argv[2]
l0 = float(sys.argv[3])
legs = [tuple(float(x) for x in a.split(":")) for a in sys.argv[4:]]
doc = json.load(open(truth))
s1, s2 = doc["segments"][0], doc["segments"][1]
fr = {}
for t, i, d, _ in cv.parse(log):
    fr.setdefault(i, []).append((t, cv.f32(d)))
errs = []
a = s1["t0_s"]
cable = [(t - a, v) for t, v in fr[1800] if t <= s1["t1_s"]]
start, after = l0, 0.0
for to_m, t0, t1 in legs + [(None, s1["t1_s"] - a, None)]:
    if any(abs(v - start) > 1e-4 for t, v in cable if after < t < t0):
        errs.append("the length is not %g between %g and %g s" % (start, after, t0))
    if to_m is None:
        break
    within = [v for t, v in cable if t0 <= t <= t1]
    if any(abs(to_m - c) > abs(to_m - b) + 1e-4 for b, c in zip(within, within[1:])):
        errs.append("the length moves away from %g in its leg" % to_m)
    rate = (to_m - start) / (t1 - t0 - 1.5)
    mid = [v for t, v in fr[1802] if a + t0 + 2 < t < a + t1 - 2]
    if not mid or any(abs(v / rate - 1) > 1e-6 for v in mid):
        errs.append("the payout rate in the leg to %g m is not %.6g m/s" % (to_m, rate))
    start, after = to_m, t1
def tail(s):
    v = [x for t, x in fr[1801] if s["t1_s"] - 20 < t <= s["t1_s"]]
    return sum(v) / len(v)
ten1, ten2 = tail(s1), tail(s2)
if abs(ten1 / ten2 - 1) > 1e-3:
    errs.append("tension after the reel %.4f N, the steady flight's %.4f N" % (ten1, ten2))
def worst(ma, mb):
    da = {m["name"]: m for m in ma}
    return max(max(abs(m["f_hz"] / da[m["name"]]["f_hz"] - 1), abs(m["zeta"] / da[m["name"]]["zeta"] - 1))
               if m["name"] in da else 1.0 for m in mb)
w = max(worst(s1["modes"], s1["reel"][0]["modes"]), worst(s2["modes"], s1["reel"][-1]["modes"]))
if len(s1["reel"]) != 41 or w > 1e-9:
    errs.append("the reel's truth: %d points, its ends off the steady modes by %.3g" % (len(s1["reel"]), w))
if errs:
    sys.exit("FAIL: " + "; ".join(errs))
print("reel %g m to %g m in %d legs: lengths and rates as asked, tension after it %.4f N against the steady flight's %.4f N "
      "(%.1e), the truth's ends the steady modes within %.1e" % (l0, start, len(legs), ten1, ten2, abs(ten1 / ten2 - 1), w))
