#!/usr/bin/python3
"""watch_check.py WINDOW_S TRUTH TOWID_JSON REPLAY_CSV [...] - the damping
watch (towreplay's zeta_bowing columns) against towid and the truth of
towsim --fly's flights.

For each true steady segment long enough to hold a full window after its
start (WINDOW_S plus two blocks and the settling, so that the window has
filled inside it), the watch's estimate at the segment's last evaluation:
  - against towid: covered when it lies within towid's 90 % interval of the
    bowing mode for that segment (segments where towid named no bowing
    mode have nothing to compare with: counted apart);
  - against the truth: its relative error, and whether its lower bound is
    at or below the true damping;
  - flag 22 at any evaluation inside a segment whose true bowing damping is
    0.05 or more: a false alarm.
Prints one line per flight and, last, the totals:
  "segments N given G; towid named bowing in T, watch inside its interval
   in C; lower bound <= truth in L of G; median |error| E; false alarms A"."""
import csv
import json
import statistics
import sys


def segments(truth_path):
    return json.load(open(truth_path))["segments"]


def towid_bowing(id_path):
    """[(t0, t1, zeta_lo, zeta_hi)] of towid's measured bowing modes (ambient and forced segments: the
    verdict's)"""
    out = []
    for seg in json.load(open(id_path))["segments"]:
        for m in seg["modes"] if seg["kind"] in ("ambient", "forced") else []:
            if m["name"] == "bowing" and m["status"] == "ok" and m.get("zeta_lo") is not None:
                out.append((seg["t0_s"], seg["t1_s"], m["zeta_lo"], m["zeta_hi"]))
    return out


def main():
    if len(sys.argv) < 5 or (len(sys.argv) - 2) % 3:
        sys.exit("usage: watch_check.py WINDOW_S TRUTH TOWID_JSON REPLAY_CSV [...]")
    window = float(sys.argv[1])
    block = window / 8.0
    tot = dict(segs=0, given=0, named=0, inside=0, lo_ok=0, false_alarms=0)
    errors = []
    for k in range(2, len(sys.argv), 3):
        segs, tid = segments(sys.argv[k]), towid_bowing(sys.argv[k + 1])
        rows = list(csv.DictReader(open(sys.argv[k + 2])))
        t_first = min(s["t0_s"] for s in segs)  # the log's first record: the CSV's t_s 0
        line = []
        for s in segs:
            t0, t1 = s["t0_s"] - t_first, s["t1_s"] - t_first
            bow = [m for m in s["modes"] if m["name"] == "bowing"]
            if not bow or t1 - t0 < window + 2 * block + 60:
                continue
            z_true = bow[0]["zeta"]
            inside = [r for r in rows if t0 <= float(r["t_s"]) <= t1]
            if z_true >= 0.05:
                tot["false_alarms"] += sum(1 for r in inside if int(r["flags"], 16) >> 22 & 1)
            tot["segs"] += 1
            last = inside[-1] if inside else None
            if last is None or last["zeta_bowing"] == "":
                line.append("%.0f m: none" % s["cable_m"])
                continue
            z, lo = float(last["zeta_bowing"]), float(last["zeta_bowing_lo"])
            tot["given"] += 1
            errors.append(abs(z / z_true - 1.0))
            tot["lo_ok"] += lo <= z_true
            mark = ""
            near = [b for b in tid if b[0] - 1 <= s["t0_s"] + 30 and s["t1_s"] - 30 <= b[1] + 1]
            if near:
                tot["named"] += 1
                ok = near[0][2] <= z <= near[0][3]
                tot["inside"] += ok
                mark = " towid [%.3f, %.3f] %s" % (near[0][2], near[0][3], "in" if ok else "OUT")
            line.append("%.0f m %.0f m/s: watch %.3f (lo %.3f) true %.3f%s"
                        % (s["cable_m"], s["tas_mps"], z, lo, z_true, mark))
        print("%s: %s" % (sys.argv[k + 2], "; ".join(line)))
    med = statistics.median(errors) if errors else float("nan")
    print("segments %d given %d; towid named bowing in %d, watch inside its interval in %d; "
          "lower bound <= truth in %d of %d; median |error| %.1f %%; false alarms %d"
          % (tot["segs"], tot["given"], tot["named"], tot["inside"], tot["lo_ok"], tot["given"],
             100 * med, tot["false_alarms"]))


if __name__ == "__main__":
    main()
