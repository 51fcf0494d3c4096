#!/usr/bin/python3
"""watch_detect.py ZETA_ALARM TRUTH REPLAY_CSV [...] - the damping watch's
alarm (flag 22 in towreplay's flags) against the true bowing damping of
towsim --fly's reeled flights (the truth's "reel": the flown model's
modes at the lengths the reel passes).

Per flight: the time the true damping first falls below ZETA_ALARM
(linear between the reel's points), the first flag 22 after it, the delay
in seconds and in periods of the true bowing frequency there; a flag 22
before the crossing is counted as early (with the true damping then).
Prints one line a flight and, last, the totals:
  "flights N flagged F; delay in periods max M mean A (s max S); early E"."""
import csv
import json
import sys


def crossing(seg, zeta_alarm):
    """(t, f_hz) where the reel's true bowing damping falls below zeta_alarm, or None"""
    prev = None
    for p in seg["reel"]:
        bow = [m for m in p["modes"] if m["name"] == "bowing"]
        if not bow:
            continue
        cur = (p["t_s"], bow[0]["zeta"], bow[0]["f_hz"])
        if prev and prev[1] >= zeta_alarm > cur[1]:
            f = (prev[1] - zeta_alarm) / (prev[1] - cur[1])
            return prev[0] + f * (cur[0] - prev[0]), prev[2] + f * (cur[2] - prev[2])
        prev = cur
    return None


def true_zeta_at(seg, t):
    pts = [(p["t_s"], m["zeta"]) for p in seg["reel"] for m in p["modes"] if m["name"] == "bowing"]
    before = [z for ts, z in pts if ts <= t]
    return before[-1] if before else pts[0][1]


def main():
    if len(sys.argv) < 4 or len(sys.argv) % 2:
        sys.exit("usage: watch_detect.py ZETA_ALARM TRUTH REPLAY_CSV [...]")
    zeta_alarm = float(sys.argv[1])
    flights = flagged = early = 0
    delays = []
    for k in range(2, len(sys.argv), 2):
        seg = json.load(open(sys.argv[k]))["segments"][0]
        rows = list(csv.DictReader(open(sys.argv[k + 1])))
        t_first = seg["t0_s"]  # the log's first record: the CSV's t_s 0
        cross = crossing(seg, zeta_alarm)
        if cross is None:
            sys.exit("%s: the true damping never crosses %g" % (sys.argv[k], zeta_alarm))
        flights += 1
        tc, fc = cross[0] - t_first, cross[1]
        flags = [(float(r["t_s"]), r) for r in rows if int(r["flags"], 16) >> 22 & 1]
        pre = [t for t, _ in flags if t < tc]
        if pre:
            early += 1
        after = [(t, r) for t, r in flags if t >= tc]
        line = "%s: true damping below %g at %.0f s (%.3f Hz)" % (sys.argv[k + 1], zeta_alarm, tc, fc)
        if pre:
            line += "; EARLY flag 22 at %.0f s (true %.4f)" % (pre[0], true_zeta_at(seg, pre[0] + t_first))
        if after:
            flagged += 1
            d = after[0][0] - tc
            delays.append((d * fc, d))
            line += "; flag 22 at %.0f s: %.0f s, %.0f periods later (watch %s, lo %s)" % (
                after[0][0], d, d * fc, after[0][1]["zeta_bowing"], after[0][1]["zeta_bowing_lo"])
        else:
            z = [r["zeta_bowing"] for r in rows if r["zeta_bowing"]]
            line += "; NO flag 22 (the watch's last estimate %s)" % (z[-1] if z else "none")
        print(line)
    if delays:
        print("flights %d flagged %d; delay in periods max %.0f mean %.0f (s max %.0f); early %d"
              % (flights, flagged, max(p for p, _ in delays), sum(p for p, _ in delays) / len(delays),
                 max(s for _, s in delays), early))
    else:
        print("flights %d flagged 0; early %d" % (flights, early))


if __name__ == "__main__":
    main()
