#!/usr/bin/env python3
"""check_vcan.py - judge the vcan integration run (tests/vm/scenario.sh).

Reads OUT/all.log (candump -L of everything on the bus), OUT/towadvd.log
and OUT/results.txt; replays the recorded input frames with towreplay (the
offline path: same core) and checks, printing what it measured:
 1. every advisory set recorded in the main replay equals, value for value,
    towreplay's for the inputs in effect at that time (sets near an input
    step are skipped: there the two clocks may see different inputs);
 2. sets on schedule match the configured rate over the replay within one;
 3. message codes run without gaps over the whole run;
 4. airspeed stopping gives INVALID within stale_ms (plus one period);
 5. link down/up: sets resume within 1 s of the link coming back;
 6. a flood of unrelated frames: the rate holds;
 7. malformed frames: counted by reason, flagged in the advisory;
 8. a parted cable: HOLD before, then INVALID with flag 17 from within
    tension_low_ms plus one period of the first low tension frame, never
    before, to the end of the step;
 9. the display (towview on the same bus): every event curl read from
    /events and every /api/state equals, value for value, the set candump
    recorded with its message code and the inputs heard before it; towview
    killed (SIGKILL) and restarted mid-flight: towadvd's sets run on at the
    rate, without a gap, and the new towview answers;
10. interop, the daemon alive at the end, exit status 0 on SIGTERM;
11. a flipped wire-table bit: every set INVALID with flag 20, logged once;
12. SIGHUP (a daemon on a bus of its own): a good config (rate 10 -> 20 Hz)
    in force within one period, a bad one refused with its FILE:LINE and
    the old one kept, the message codes without a gap throughout;
13. systemd's notify socket, stood in for: READY=1, WATCHDOG=1 pings
    at least every half WatchdogSec, none while the daemon is stopped
    (SIGSTOP) for longer than WatchdogSec, so systemd's watchdog would kill
    and, Restart=on-failure, restart it; pings again after SIGCONT.
"""
import argparse
import math
import os
import re
import struct
import subprocess
import sys
import tempfile

INPUTS = {0x13C: "tas", 0x146: "p", 0x144: "sat", 0x42E: "radio", 0x708: "cable", 0x709: "tension", 0x70A: "rate"}
# the advisory set's frames, in order: the DBC's ADV_* messages (towdbc writes them from tow_signals.h)
OUTS = sorted(int(l.split()[1]) for l in open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "hal",
                                                          "towadvisor.dbc")) if l.startswith("BO_ ") and " ADV_" in l)
RATE, STALE = 10.0, 0.5
fails = []


def check(ok, what):
    print(("  ok    " if ok else "  FAIL  ") + what)
    if not ok:
        fails.append(what)


def parse(path):
    ev = []
    pat = re.compile(r"^\((\d+\.\d{6})\) (\S+) ([0-9A-Fa-f]{3})#([0-9A-Fa-f]*)$")
    for line in open(path):
        m = pat.match(line.strip())
        if m:
            ev.append((float(m.group(1)), int(m.group(3), 16), bytes.fromhex(m.group(4)), line.strip()))
    return ev


def f32(b):
    return struct.unpack(">f", b[4:8])[0]


def fmt(v):
    return "" if math.isnan(v) else "%.7g" % v


def sets_of(ev, keep=lambda d: True):
    """advisory sets: the frames OUTS in order with one message code, from (t, id, data, line) events"""
    sets, cur = [], []
    for t, i, d, _ in ev:
        if i in OUTS and keep(d):
            if cur and (d[3] != cur[0][2][3] or i != OUTS[len(cur)]):
                cur = []
            cur.append((t, i, d))
            if len(cur) == len(OUTS):
                sets.append(cur)
                cur = []
    return sets


def cut_at_ends(out, sets):
    """the advisory frames out (events) outside the whole sets sets_of found in them: (at the start, at
    the end), or None when one stands between two whole sets. A recorder started or stopped while the
    sender sends (candump started after slcand opened the channel, or stopped while sets go out) cuts a
    set at the log's ends: fewer than a set's frames may stand alone at each end."""
    n = len(OUTS)
    lo, hi = 0, len(out)
    while lo < min(n, hi) and not sets_of(out[lo:lo + n]):
        lo += 1
    while hi > lo and len(out) - hi < n and not sets_of(out[hi - n:hi]):
        hi -= 1
    if hi - lo != n * len(sets) or lo >= n or len(out) - hi >= n:
        return None
    return lo, len(out) - hi


def against_replay(sets, inp, replay, config, who):
    """each set against towreplay's row for the inputs inp (the (t, id, data, candump line) events heard)
    in effect at its time, value for value; sets within 1 s before to 0.15 s after an input's change,
    around the airspeed's end, or in the first 0.7 s are skipped (there the two clocks may see different
    inputs). Returns (compared, mismatched, skipped); prints the first mismatches."""
    changes, last = [], {}
    for t, i, d, _ in inp:
        v = f32(d)
        if i in last and v != last[i]:
            changes.append(t)
        last[i] = v
    tas_times = [t for t, i, d, _ in inp if i == 0x13C]
    with tempfile.TemporaryDirectory() as td:
        lp, cp = os.path.join(td, "in.log"), os.path.join(td, "rep.csv")
        open(lp, "w").write("".join(l + "\n" for _, _, _, l in inp))
        subprocess.run([replay, "--config", config, "-o", cp, lp], check=True, stderr=subprocess.DEVNULL)
        rows = [r.rstrip("\n").split(",") for r in open(cp)][1:]
    t0 = inp[0][0]
    rt = [float(r[0]) for r in rows]
    compared = skipped = mism = 0
    shown = 0
    for s in sets:
        ts = s[0][0]
        near = any(ts - 1.0 <= c <= ts + 0.15 for c in changes)
        near = near or (tas_times and tas_times[-1] + 0.3 <= ts <= tas_times[-1] + 0.8)
        if near or ts < inp[0][0] + 0.7:
            skipped += 1
            continue
        k = max(j for j in range(len(rt)) if rt[j] <= ts - t0 + 1e-6)
        r = rows[k]
        status = struct.unpack(">I", s[3][2][4:8])[0]
        got = [fmt(f32(s[0][2])), fmt(f32(s[1][2])), fmt(f32(s[2][2])), ["INVALID", "PAY_OUT", "HOLD", "REEL_IN", "NO_SAFE_RANGE"][status & 0xFF],
               "0x%06x" % (status >> 8), fmt(f32(s[4][2])), fmt(f32(s[5][2])), fmt(f32(s[6][2]))]
        want = [r[7], r[8], r[9], r[10], r[11], r[12], r[13], r[14]]
        compared += 1
        if got != want:
            mism += 1
            if shown < 5:
                print("    set at %.3f: %s %s, towreplay (row %.3f) %s" % (ts - t0, who, got, rt[k], want))
                shown += 1
    return compared, mism, skipped


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out"), ap.add_argument("--replay"), ap.add_argument("--config"), ap.add_argument("--iface")
    a = ap.parse_args()
    ev = parse(os.path.join(a.out, "all.log"))
    log = open(os.path.join(a.out, "towadvd.log")).read()
    res = open(os.path.join(a.out, "results.txt")).read()
    marks = {}
    for t, i, d, _ in ev:
        if 0x7E0 <= i <= 0x7EB:
            marks.setdefault(i, t)
    print("recorded %d frames; markers %s" % (len(ev), " ".join("%X" % k for k in sorted(marks))))
    need = [0x7E5, 0x7E6, 0x7E0, 0x7E1, 0x7E2, 0x7E3, 0x7E4, 0x7E7, 0x7E8, 0x7E9, 0x7EA, 0x7EB]
    check(all(k in marks for k in need), "every phase marker recorded")
    if fails:
        return 1
    sets = sets_of(ev, lambda d: d[0] != 0x51)  # 0x51: the flipped-table daemon at the end (check 11)
    print("advisory sets recorded: %d" % len(sets))

    # 1. value for value against towreplay, main phase
    t5, t6 = marks[0x7E5], marks[0x7E6]
    inp = [(t, i, d, l) for t, i, d, l in ev if i in INPUTS and t5 < t < t6]
    main_sets = [s for s in sets if t5 < s[0][0] < t6 + 0.05]
    compared, mism, skipped = against_replay(main_sets, inp, a.replay, a.config, "daemon")
    check(compared >= 200 and mism == 0,
          "advisories equal towreplay's value for value: %d compared, %d mismatched, %d near input steps skipped"
          % (compared, mism, skipped))
    # 2. rate over the replay
    sched = [s for s in main_sets]
    span = sched[-1][0][0] - sched[0][0][0]
    nchange = int(re.findall(r"on change (\d+)", log)[-1]) if re.findall(r"on change (\d+)", log) else 0
    expect = span * RATE + 1
    n = len(sched)
    check(abs(n - expect) <= 1 + nchange,
          "sets in the replay: %d over %.2f s at %.0f Hz (expected %.1f, +%d on a change of command)" % (n, span, RATE, expect, nchange))
    # 3. message codes
    # candump of this can-utils exits on ENETDOWN and is restarted after the
    # link is up: pairs of sets around that outage are not both on record
    td, tu = marks[0x7E0], marks[0x7E1]
    pairs = [(p, q) for p, q in zip(sets, sets[1:]) if not (p[0][0] < tu and q[0][0] > td)]
    gl = [(p[0][0], p[0][2][3], q[0][2][3]) for p, q in pairs if q[0][2][3] != (p[0][2][3] + 1) & 0xFF]
    for t, c1, c2 in gl[:5]:
        print("    gap at %.3f s: code %d then %d" % (t - marks[0x7E5], c1, c2))
    check(not gl, "message codes run without gaps: %d consecutive pairs of sets (the recorder's own outage at "
          "link down excluded)" % len(pairs))
    # 4. airspeed stops
    tl = [t for t, i, d, _ in inp if i == 0x13C][-1]  # the airspeed's last frame
    inv = [s[0][0] for s in main_sets if s[0][0] > tl and (struct.unpack(">I", s[3][2][4:8])[0] & 0xFF) == 0]
    d = inv[0] - tl if inv else float("inf")
    check(d <= STALE + 1.0 / RATE + 0.02, "airspeed stops: INVALID %.3f s after the last airspeed frame (stale_ms 500)" % d)
    # 5. link down / up
    t0d, t1 = marks[0x7E0], marks[0x7E1]
    after = [s[0][0] for s in sets if s[0][0] > t1]
    dd = after[0] - t1 if after else float("inf")
    check("is down" in log and "is up again" in log and dd <= 1.0,
          "link down then up: daemon reported both, sets resumed %.3f s after the link came back" % dd)
    # 6. flood
    t2, t3 = marks[0x7E2], marks[0x7E3]
    nf = len([s for s in sets if t2 <= s[0][0] <= t3])
    m = re.search(r"FLOOD (\d+)", res)
    ovf = re.findall(r"overflows (\d+)", log)
    check(m is not None and abs(nf - (t3 - t2) * RATE) <= 1.0,
          "flood of %s frames of id 555 over %.2f s: %d sets (%.2f Hz); daemon socket overflows %s"
          % (m.group(1) if m else "?", t3 - t2, nf, nf / max(t3 - t2, 1e-9), ovf[-1] if ovf else "?"))
    # 7. malformed frames
    cnt = dict(re.findall(r"(bad_dlc|bad_type|bad_service|repeat|nan) (\d+)", log.strip().splitlines()[-1]))
    check(all(int(cnt.get(k, 0)) >= 1 for k in ("bad_dlc", "bad_type", "bad_service", "repeat", "nan")),
          "malformed frames counted: " + ", ".join("%s %s" % kv for kv in sorted(cnt.items())))
    t4, t7 = marks[0x7E4], marks[0x7E7]
    flagged = [s for s in sets if t4 < s[0][0] < t7 and (struct.unpack(">I", s[3][2][4:8])[0] >> 8) & 0x10]
    check(len(flagged) > 0, "the NaN airspeed flagged IMPLAUSIBLE in %d sets" % len(flagged))
    # 8. the cable parts: the first tension frame below half the body's
    # weight (20 kg) starts the run; flag 17 and INVALID from 1 s after it
    t8, t9 = marks[0x7E8], marks[0x7E9]
    low = [t for t, i, d, _ in ev if i == 0x709 and t8 < t < t9 and f32(d) < 0.5 * 20 * 9.80665]
    step = [(s[0][0], struct.unpack(">I", s[3][2][4:8])[0]) for s in sets if t8 < s[0][0] < t9]
    f17 = [t for t, st in step if (st >> 8) & (1 << 17)]
    tl17 = low[0] if low else float("inf")
    d17 = (f17[0] - tl17) if f17 else float("inf")
    holds = [t for t, st in step if (st & 0xFF) == 2 and t < tl17]
    after = [st for t, st in step if t >= (f17[0] if f17 else float("inf"))]
    check(len(holds) > 0 and 1.0 - 0.02 <= d17 <= 1.0 + 1.0 / RATE + 0.05 and
          all((st & 0xFF) == 0 and (st >> 8) & (1 << 17) for st in after),
          "parted cable: HOLD in %d sets before, INVALID with flag 17 %.3f s after the first low tension frame "
          "(tension_low_ms 1 s), and in all %d sets after" % (len(holds), d17, len(after)))
    # 9. the display: its events and states against the recorded frames
    import json
    def objs(name):
        path = os.path.join(a.out, name)
        if not os.path.exists(path):
            return []
        out = []
        for l in open(path):
            l = l.strip()
            if l.startswith("data: "):
                l = l[6:]
            if l.startswith("{"):
                out.append(json.loads(l))
        return out
    evs, sts = objs("events.txt"), objs("state.txt") + objs("state_after.txt")
    def matches(o):
        ts = o["t_frame_ms"] / 1000.0
        cands = [s for s in sets if s[0][2][3] == o["message_code"] and abs(s[6][0] - ts) < 1.5]
        if not cands:
            return False
        s = min(cands, key=lambda s: abs(s[6][0] - ts))
        status = struct.unpack(">I", s[3][2][4:8])[0]
        cell = lambda v: "" if v is None else "%.7g" % v
        got = [cell(o[k]) for k in ("s_min_m", "s_max_m", "margin", "v_min_mps", "p_b_s", "p_a_s")]
        want = [fmt(f32(s[k][2])) for k in (0, 1, 2, 4, 5, 6)]
        # the inputs towview shows are the latest frames heard before the set's last frame
        before = {}
        for t, i, d, _ in ev:
            if t > s[6][0]:
                break
            if i in (0x13C, 0x708):
                before[i] = f32(d)
        ins = [cell(o["tas_mps"]), cell(o["cable_m"])] == ["%.7g" % before.get(0x13C, float("nan")),
                                                          "%.7g" % before.get(0x708, float("nan"))]
        return got == want and o["command"] == ["INVALID", "PAY_OUT", "HOLD", "REEL_IN", "NO_SAFE_RANGE"][status & 0xFF] \
            and o["flags_hex"] == "0x%06x" % (status >> 8) and ins
    bad = [o["message_code"] for o in evs + sts if not matches(o)]
    check(len(evs) >= 30 and len(sts) >= 6 and not bad,
          "towview on the bus: %d events (curl /events) and %d states (/api/state) equal the recorded sets value "
          "for value%s" % (len(evs), len(sts), "" if not bad else "; differ: %s" % bad[:5]))
    ta, tb = marks[0x7EA], marks[0x7EB]
    during = [s for s in sets if ta <= s[0][0] <= tb]
    check(abs(len(during) - (tb - ta) * RATE) <= 1.5 and objs("state_after.txt"),
          "towview killed and restarted mid-flight: towadvd sent %d sets in those %.2f s (%.1f Hz), and the new "
          "towview answered" % (len(during), tb - ta, len(during) / max(tb - ta, 1e-9)))
    # 10. a second node sending airspeed: logged once, counted
    n11 = log.count("node 11 also sends tas_mps (id 316), taken from node 10: a conflict")
    check(n11 == 1 and re.search(r"conflict [1-9]\d*", log) is not None,
          "a second node (11) sending airspeed: towadvd logged it %d time(s) for 5 frames, and counted the conflict"
          % n11)
    # 11. the daemon with a flipped table bit: every set INVALID with flag 20, logged once
    flip = [struct.unpack(">I", d[4:8])[0] for t, i, d, _ in ev if i == 0xCB and d[0] == 0x51]
    flog = open(os.path.join(a.out, "towadvd_flip.log")).read()
    nlog = flog.count("built-in test FAILED")
    check(len(flip) >= 10 and all((st & 0xFF) == 0 and (st >> 8) & (1 << 20) for st in flip) and nlog == 1
          and "FLIP EXIT 0" in res,
          "a wire-table bit flipped: towadvd broadcast %d sets, all INVALID with flag 20, logged it %d time(s), "
          "exit 0 on SIGTERM" % (len(flip), nlog))
    # 12. SIGHUP on the daemon's own bus (hup.log): rate 10 -> 20 Hz, then a bad file refused
    hev = parse(os.path.join(a.out, "hup.log"))
    hm = {i: t for t, i, d, _ in hev if 0x7E0 <= i <= 0x7EF}
    c8 = [(t, d[3]) for t, i, d, _ in hev if i == 0xC8]
    hlog = open(os.path.join(a.out, "towadvd_hup.log")).read()
    if 0x7E8 in hm and 0x7E9 in hm and len(c8) > 20:
        t8, t9 = hm[0x7E8], hm[0x7E9]
        before = [q[0] - p[0] for p, q in zip(c8, c8[1:]) if q[0] < t8]
        after8 = [t for t, _ in c8 if t > t8]
        mid = [q[0] - p[0] for p, q in zip(c8, c8[1:]) if p[0] > after8[1] and q[0] < t9]
        late = [q[0] - p[0] for p, q in zip(c8, c8[1:]) if p[0] > t9 + 0.2 and q[0] < t9 + 2.9]
        gaps = [(p[1], q[1]) for p, q in zip(c8, c8[1:]) if q[1] != (p[1] + 1) & 0xFF]
        med = lambda v: sorted(v)[len(v) // 2] if v else float("nan")
        first_fast = next((q[0] for p, q in zip(c8, c8[1:]) if p[0] > t8 and q[0] - p[0] < 0.075), float("nan"))
        ref = re.search(r"reload refused: (/tmp/hup.ini:\d+): \[\w+\] margin: [^\n]*", hlog)
        check(abs(med(before) - 0.1) < 0.01 and abs(med(mid) - 0.05) < 0.006 and first_fast - t8 <= 0.1 + 0.05 + 0.02
              and abs(med(late) - 0.05) < 0.006 and not gaps and "reloaded /tmp/hup.ini: 20.0 Hz" in hlog
              and ref is not None and "HUP EXIT 0" in res,
              "SIGHUP: the rate went from %.0f ms to %.0f ms a set, the first set at the new rate %.0f ms after the "
              "signal; the bad file refused (%s), the rate kept (%.0f ms); %d sets, %d code gaps"
              % (1000 * med(before), 1000 * med(mid), 1000 * (first_fast - t8), ref.group(0) if ref else "no message",
                 1000 * med(late), len(c8), len(gaps)))
    else:
        check(False, "SIGHUP step: markers or sets missing from hup.log (%d sets)" % len(c8))
    # 13. the notify socket: READY, watchdog pings, none while stopped
    nt = []
    for line in open(os.path.join(a.out, "notify.txt")):
        tt, _, msg = line.strip().partition(" ")
        nt.append((float(tt), msg))
    ready = [t for t, m in nt if "READY=1" in m]
    stop = next((t for t, m in nt if m == "MARK STOP"), None)
    cont = next((t for t, m in nt if m == "MARK CONT"), None)
    pings = [t for t, m in nt if m == "WATCHDOG=1"]
    if ready and stop and cont and pings:
        run = [p for p in pings if p < stop]
        gap_run = max(q - p for p, q in zip(run, run[1:]))
        during = [p for p in pings if stop + 0.05 < p < cont]
        stopped_gap = min([p for p in pings if p > cont], default=float("inf")) - max(run)
        resumed = min([p for p in pings if p > cont], default=float("inf")) - cont
        reloads = sum(1 for t, m in nt if m == "RELOADING=1")
        check(ready[0] <= run[0] and gap_run <= 0.6 and not during and stopped_gap > 1.0 and resumed <= 0.6
              and reloads == 2 and any(m == "STOPPING=1" for t, m in nt),
              "notify socket: READY=1, %d watchdog pings at most %.0f ms apart (WatchdogSec 1 s), none for %.1f s "
              "while stopped (more than WatchdogSec: systemd would kill and restart it), again %.0f ms after "
              "SIGCONT; RELOADING=1 twice, STOPPING=1" % (len(run), 1000 * gap_run, stopped_gap, 1000 * resumed))
    else:
        check(False, "notify socket: READY, marks or pings missing (%d messages)" % len(nt))
    # 14. interop and the end
    check("INTEROP OK" in res, "cansend -> candump with id 13C: " + ("same frame" if "INTEROP OK" in res else res))
    check("DAEMON ALIVE" in res and "DAEMON EXIT 0" in res, "daemon running at the end, exit status 0 on SIGTERM")
    print("%d passed, %d failed" % (16 - len(fails), len(fails)))
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
