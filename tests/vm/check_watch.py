#!/usr/bin/env python3
"""check_watch.py OUT REPLAY CONFIG FLIGHT_LOG - judge the damping watch's
run on vcan (tests/vm/test_watch.sh): OUT/all.log is candump -L of the
bus (the flight's frames as canplayer sent them, towadvd's sets). Checks,
printing what it measured:
 1. every set whole, message codes without a gap;
 2. flag 22 (WATCH_ALARM) on the bus, the first at the time towreplay
    gives on the inputs the bus carried (within 0.5 s: the daemon's clock
    against the log's) and on the flight's own log (within 1 s: canplayer's
    timing), that time being the measured one;
 3. the watch's estimates on the bus (frames 207-209, each distinct
    triple in order) are towreplay's on the same inputs, as many, each
    within 1 % (zeta), 3 % (its bound) and 2e-4 (the frequency). Not bit
    for bit: the watch is tuned at the first evaluation that has a model,
    and the daemon evaluates on its own clock (at a frame's arrival or on
    its schedule), towreplay on the log's; an IMU sample more or less
    before the tune shifts the window by a sample. The tolerances are two
    samples' shift, measured on this flight with towreplay (the first one,
    two or three watched samples taken out: zeta 0.32, 0.67, 0.98 %; its
    bound 1.2, 2.5, 3.6 %; f 5.5e-5, 1.2e-4, 2.1e-4);
 4. the daemon exited 0 on SIGTERM."""
import csv
import struct
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_vcan as cv  # noqa: E402

ALARM = 1 << 22  # TOW_F_WATCH_ALARM (tow_signals.h's flag list)
fails = []


def check(ok, what):
    print(("  ok    " if ok else "  FAIL  ") + what)
    if not ok:
        fails.append(what)


def replay(tool, config, log_lines):
    with tempfile.TemporaryDirectory() as td:
        lp, cp = os.path.join(td, "in.log"), os.path.join(td, "rep.csv")
        open(lp, "w").write("".join(l + "\n" for l in log_lines))
        subprocess.run([tool, "--config", config, "-o", cp, lp], check=True, stderr=subprocess.DEVNULL)
        return list(csv.DictReader(open(cp)))


def first_alarm(rows):
    hit = [float(r["t_s"]) for r in rows if int(r["flags"], 16) & ALARM]
    return hit[0] if hit else None


def triples(seq):
    """the distinct estimates in order, NaN (none) left out"""
    out = []
    for t in seq:
        if "" not in t and (not out or out[-1] != t):
            out.append(t)
    return out


def main():
    out, tool, config, flight = sys.argv[1:5]
    ev = cv.parse(os.path.join(out, "all.log"))
    res = open(os.path.join(out, "results.txt")).read()
    inp = [e for e in ev if e[1] not in cv.OUTS]
    outs = [e for e in ev if e[1] in cv.OUTS]
    sets = cv.sets_of(outs)
    print("recorded %d frames: %d inputs, %d advisory sets" % (len(ev), len(inp), len(sets)))
    codes = [s[0][2][3] for s in sets]
    gaps = sum(1 for a, b in zip(codes, codes[1:]) if (a + 1) % 256 != b)
    ends = cv.cut_at_ends(outs, sets)
    check(len(sets) > 2000 and ends is not None and not gaps,
          "%d sets, frames outside a whole set %s (at the recording's ends), %d gaps in the message codes"
          % (len(sets), ends, gaps))
    t0 = inp[0][0]
    bus = [s for s in sets if struct.unpack(">I", s[3][2][4:8])[0] >> 8 & ALARM]
    t_bus = bus[0][0][0] - t0 if bus else None
    rows = replay(tool, config, [l for _, _, _, l in inp])
    rows0 = replay(tool, config, [l.rstrip("\n") for l in open(flight)])
    t_rep, t_own = first_alarm(rows), first_alarm(rows0)
    f_hz = [float(r["f_bowing_hz"]) for r in rows0 if r["f_bowing_hz"]]
    f_hz = f_hz[0] if f_hz else float("nan")
    if t_bus is None or t_rep is None or t_own is None:
        check(False, "flag 22: on the bus %s, towreplay on the bus's inputs %s, on the flight's log %s"
              % (t_bus, t_rep, t_own))
    else:
        check(abs(t_bus - t_rep) <= 0.5 and abs(t_bus - t_own) <= 1.0,
              "flag 22 on the bus %.2f s after the flight's first frame (%.0f bowing periods at %.3f Hz); "
              "towreplay: %.2f s on the inputs the bus carried, %.2f s on the flight's log; in %d of the %d "
              "sets after it" % (t_bus, t_bus * f_hz, f_hz, t_rep, t_own,
                                 sum(1 for s in sets if s[0][0] - t0 >= t_bus and
                                     struct.unpack(">I", s[3][2][4:8])[0] >> 8 & ALARM),
                                 sum(1 for s in sets if s[0][0] - t0 >= t_bus)))
    on_bus = triples(tuple(cv.fmt(cv.f32(s[k][2])) for k in (7, 8, 9)) for s in sets)
    want = triples(tuple(cv.fmt(float(r[c])) if r[c] else "" for c in ("zeta_bowing", "zeta_bowing_lo", "f_bowing_hz"))
                   for r in rows)
    n = min(len(on_bus), len(want))
    worst = [0.0, 0.0, 0.0]
    for a, b in zip(on_bus, want):
        for k in range(3):
            worst[k] = max(worst[k], abs(float(a[k]) / float(b[k]) - 1))
    same = worst[0] <= 0.01 and worst[1] <= 0.03 and worst[2] <= 2e-4 and len(want) - len(on_bus) in (0, 1) and n >= 5
    check(same, "the watch's estimates on the bus: %d distinct, towreplay's on the same inputs %d; the first %d within "
          "%.2g (zeta), %.2g (its bound), %.2g (f) of towreplay's%s"
          % (len(on_bus), len(want), n, worst[0], worst[1], worst[2],
             "" if same else ": %s against %s" % (on_bus[:3], want[:3])))
    check("TOWADVD EXIT 0" in res, "towadvd exit status 0 on SIGTERM")
    print("%d passed, %d failed" % (4 - len(fails), len(fails)))
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
