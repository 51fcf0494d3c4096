#!/usr/bin/env python3
"""towplan against the replay and the exact path (tests/host/test_plan.sh).

  plan_check.py log   TABLE VMIN RATE_HZ CABLE OUT.csv
      a CSV flight log for towreplay: one row per point of both tables, at
      the table's own airspeed, pressure and temperature (the band's rows at
      length CABLE, the V_min rows at their own), one row every 1/RATE_HZ s.
  plan_check.py replay TABLE VMIN REPLAY.csv FRAMES.log
      towplan's values equal towreplay's: s_min, s_max and V_min as the
      frames' IEEE singles, bit for bit; the separate limits as the replay
      CSV prints them (%.7g of the same single); the command NO_SAFE_RANGE
      exactly where the table says so, INVALID where it has no limits.
  plan_check.py exact EXACT.csv SUMMARY.txt
      the float core within 1e-3 of the exact path for (51), 2e-3 for the
      exact limit, 1e-3 lateral, 2e-3 V_min, everywhere a limit exists on
      both sides, and existing on both sides alike; the summary's largest
      differences are the ones found here.
"""
import csv
import math
import re
import struct
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "target"))
import flight_io  # noqa: E402 (tests/target/: the one candump-line reader of the Python checks)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    return float(s) if s != "" else math.nan


def single(s):
    """the IEEE single a nine-digit decimal stands for (exact round trip)"""
    return struct.unpack(">f", struct.pack(">f", num(s)))[0] if s != "" else math.nan


def bits(x):
    return struct.pack(">f", x)


def g7(x):
    return "" if math.isnan(x) else "%.7g" % x


def make_log(table, vmin, rate, cable, out):
    band, vm = rows(table), rows(vmin)
    with open(out, "w") as f:
        f.write("t_s,cable_m,tas_mps,p_static_hpa,sat_k\n")
        k = 0
        for r in band:
            f.write("%.3f,%s,%s,%s,%s\n" % (k / rate, cable, r["tas_mps"], r["p_static_hpa"], r["sat_k"]))
            k += 1
        for r in vm:
            f.write("%.3f,%s,%s,%s,%s\n" % (k / rate, r["cable_m"], r["tas_mps"], r["p_static_hpa"], r["sat_k"]))
            k += 1
    print("%d rows (%d band, %d V_min)" % (k, len(band), len(vm)))


def frames(path):
    """the advisory sets of a candump log: one dict id -> data bytes per set
    (the lines parsed by tests/target/flight_io.py's reader)"""
    sets, cur = [], {}
    for _, i, d in flight_io.frames(path):
        if len(d) != 8:
            raise SystemExit("%s: frame %03X has %d data bytes, not 8" % (path, i, len(d)))
        if i in cur:
            sets.append(cur)
            cur = {}
        cur[i] = d
    if cur:
        sets.append(cur)
    return sets


def check_replay(table, vmin, replay, flog):
    band, vm, rep, fr = rows(table), rows(vmin), rows(replay), frames(flog)
    pts = band + vm
    bad = 0
    if len(rep) != len(pts) or len(fr) != len(pts):
        raise SystemExit("%d points, %d replay rows, %d frame sets" % (len(pts), len(rep), len(fr)))
    nosafe = nbits = 0
    for k, (p, r, s) in enumerate(zip(pts, rep, fr)):
        isband = k < len(band)
        fields = [("s_min_m", 200), ("s_max_m", 201)] if isband else [("v_min_mps", 204)]
        for name, fid in fields:
            want = bits(single(p[name])) if p[name] != "" else None
            got = s[fid][4:8]
            if want is not None and got != want:
                print("row %d: %s towplan %s (%s) frame %s" % (k, name, p[name], want.hex(), got.hex()))
                bad += 1
            elif want is None and not math.isnan(struct.unpack(">f", got)[0]):
                print("row %d: %s empty in towplan, frame %s" % (k, name, got.hex()))
                bad += 1
            nbits += 1
        if isband:
            for name in ("s_min51_m", "s_min_exact_m", "s_min_lateral_m", "s_max_lateral_m"):
                if g7(single(p[name])) != r[name]:
                    print("row %d: %s towplan %s -> %s, replay %s" % (k, name, p[name], g7(single(p[name])), r[name]))
                    bad += 1
            b = p["binding"]
            want_cmd = {"NO_SAFE_RANGE": "NO_SAFE_RANGE", "OUT_OF_ENVELOPE": "INVALID"}.get(b)
            if want_cmd is not None and r["command"] != want_cmd:
                print("row %d: binding %s, replay command %s" % (k, b, r["command"]))
                bad += 1
            if want_cmd is None and r["command"] in ("NO_SAFE_RANGE", "INVALID"):
                print("row %d: binding %s, replay command %s" % (k, b, r["command"]))
                bad += 1
            nosafe += b == "NO_SAFE_RANGE"
    print("%d points: %d frame values bit for bit, separate limits as printed, %d NO_SAFE_RANGE; %d differences"
          % (len(pts), nbits, nosafe, bad))
    return bad == 0


def check_exact(exact, summary):
    lim = {"s_min51_m": 1e-3, "s_min_exact_m": 2e-3, "s_min_lateral_m": 1e-3, "s_max_lateral_m": 1e-3,
           "v_min_mps": 2e-3}
    worst = dict((k, 0.0) for k in lim)
    bad = 0
    n = 0
    for r in rows(exact):
        keys = ["v_min_mps"] if r["table"] == "vmin" else [k for k in lim if k != "v_min_mps"]
        n += 1
        for k in keys:
            x, a = num(r[k]), num(r["core_" + k])
            if math.isfinite(x) != math.isfinite(a) or (not math.isfinite(x) and math.isnan(x) != math.isnan(a)):
                print("%s %s m V %s s %s: %s core %s exact %s" % (r["table"], r["altitude_m"], r["tas_mps"],
                                                                  r["cable_m"], k, r["core_" + k], r[k]))
                bad += 1
            elif math.isfinite(x):
                d = abs(a / x - 1.0)
                worst[k] = max(worst[k], d)
                if d > lim[k]:
                    print("%s V %s s %s: %s core %s exact %s (%.2g)" % (r["table"], r["tas_mps"], r["cable_m"], k,
                                                                       r["core_" + k], r[k], d))
                    bad += 1
    print("%d points; largest relative differences: %s; %d outside the bounds"
          % (n, ", ".join("%s %.2g" % kv for kv in worst.items()), bad))
    # the summary prints the same figures (two digits)
    s = open(summary).read()
    m = re.search(r"\(51\) (\S+), exact (\S+), lateral (\S+), V_min (\S+); (\d+) where", s)
    if not m:
        print("summary line not found")
        return False
    rep = [float(v.rstrip(",;")) for v in m.groups()[:4]]
    lat = max(worst["s_min_lateral_m"], worst["s_max_lateral_m"])
    for got, want, name in zip(rep, [worst["s_min51_m"], worst["s_min_exact_m"], lat, worst["v_min_mps"]],
                               ["51", "exact", "lateral", "V_min"]):
        if abs(got - want) > 0.06 * want + 1e-12:
            print("summary says %s %.2g, the exact file %.2g" % (name, got, want))
            bad += 1
    if int(m.group(5)) != 0:
        print("summary counts %s points where only one side has a limit" % m.group(5))
        bad += 1
    return bad == 0


if __name__ == "__main__":
    a = sys.argv[1:]
    if a[0] == "log":
        make_log(a[1], a[2], float(a[3]), a[4], a[5])
        ok = True
    elif a[0] == "replay":
        ok = check_replay(*a[1:5])
    else:
        ok = check_exact(*a[1:3])
    sys.exit(0 if ok else 1)
