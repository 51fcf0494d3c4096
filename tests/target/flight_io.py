#!/usr/bin/env python3
"""The target flight's files (hal/cortex_m/flight.c), independent of the C
code that reads and writes candump logs:

  flight_io.py in LOG.log IN.bin      candump log -> timed frame records
  flight_io.py out OUT.bin LOG.log    the target's sets -> candump lines,
                                      time stamps from the log's first frame
                                      (as towreplay --candump-out writes them)
"""
import os
import re
import struct
import sys

# frames a set: the DBC's advisory messages (ADV_*, towdbc writes them from tow_signals.h)
SET = sum(1 for l in open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "hal", "towadvisor.dbc"))
          if l.startswith("BO_ ") and " ADV_" in l)

LINE = re.compile(r"^\((\d+)\.(\d{6})\) (\S+) ([0-9A-Fa-f]{3})#([0-9A-Fa-f]*)$")


def frames(path):
    for n, line in enumerate(open(path), 1):
        line = line.strip()
        if not line:
            continue
        m = LINE.match(line)
        if not m or len(m.group(5)) % 2 or len(m.group(5)) > 16:
            raise SystemExit("%s:%d: not a plain 11-bit candump frame: %s" % (path, n, line))
        yield int(m.group(1)) * 1000000 + int(m.group(2)), int(m.group(4), 16), bytes.fromhex(m.group(5))


def to_bin(log, out):
    t0 = None
    with open(out, "wb") as f:
        k = 0
        for t, i, d in frames(log):
            t0 = t if t0 is None else t0
            f.write(struct.pack("<QIBB8s", t - t0, i, len(d), 0, d.ljust(8, b"\0")))
            k += 1
    print("%d frames" % k)


def to_candump(binf, log):
    t0 = next(frames(log))[0]
    raw = open(binf, "rb").read()
    rec = 4 + SET * 13
    if len(raw) % rec:
        raise SystemExit("%s: %d bytes, not whole sets" % (binf, len(raw)))
    out = []
    for k in range(0, len(raw), rec):
        (t_ms,) = struct.unpack_from("<I", raw, k)
        us = t0 + t_ms * 1000
        for j in range(SET):
            i, dlc = struct.unpack_from("<IB", raw, k + 4 + 13 * j)
            d = raw[k + 9 + 13 * j:k + 9 + 13 * j + dlc]
            out.append("(%010d.%06d) can0 %03X#%s" % (us // 1000000, us % 1000000, i, d.hex().upper()))
    sys.stdout.write("\n".join(out) + ("\n" if out else ""))


if __name__ == "__main__":
    if sys.argv[1] == "in":
        to_bin(sys.argv[2], sys.argv[3])
    else:
        to_candump(sys.argv[2], sys.argv[3])
