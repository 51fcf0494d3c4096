#!/usr/bin/python3
"""fly_reel_check.py LOG TRUTH FROM_M TO_M T0_S T1_S - a towsim --fly reel in
still air (tests/host/test_fly.sh): segment 1 reels FROM_M to TO_M between
T0_S and T1_S and holds; segment 2 is the steady flight at TO_M. Checks
the length frames (1800: FROM_M before the reel, TO_M after, never rising
between), the payout rate (1802: the reel's constant rate in its middle,
(TO_M - FROM_M) / (T1_S - T0_S - 1.5) with its raised-cosine ends), the
tension at the winch at the end of the hold against the steady flight's
(1801, the last 20 s of each: the reel ends in the steady state at TO_M,
within 1e-3), and the truth's modes along the reel: its first point the
segment's steady modes, its last the steady flight's, to 1e-9."""
import json
import sys

sys.path.insert(0, "tests/vm")
import check_vcan as cv  # noqa: E402 (the candump parser and the frames' float)

log, truth = sys.argv[1], sys.argv[2]
l0, l1, t0, t1 = (float(a) for a in sys.argv[3:7])
doc = json.load(open(truth))
s1, s2 = doc["segments"][0], doc["segments"][1]
fr = {}
for t, i, d, _ in cv.parse(log):
    fr.setdefault(i, []).append((t, cv.f32(d)))
errs = []
a = s1["t0_s"]
cable = [(t - a, v) for t, v in fr[1800] if t <= s1["t1_s"]]
if any(abs(v - l0) > 1e-4 for t, v in cable if t < t0) or any(abs(v - l1) > 1e-4 for t, v in cable if t > t1):
    errs.append("the length is not %g before the reel and %g after it" % (l0, l1))
if any(c[1] > b[1] + 1e-4 for b, c in zip(cable, cable[1:])):
    errs.append("the length rises during a reel in")
rate = (l1 - l0) / (t1 - t0 - 1.5)
mid = [v for t, v in fr[1802] if a + t0 + 2 < t < a + t1 - 2]
if not mid or any(abs(v / rate - 1) > 1e-6 for v in mid):
    errs.append("the payout rate in the reel's middle is not %.6g m/s" % rate)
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
print("reel %g m to %g m: lengths and rate as asked, tension after it %.4f N against the steady flight's %.4f N "
      "(%.1e), the truth's ends the steady modes within %.1e" % (l0, l1, ten1, ten2, abs(ten1 / ten2 - 1), w))
