#!/usr/bin/python3
"""trc_write.py SRC.log OUTDIR - the frames of a candump log as PEAK TRC files
of every version PEAK's "TRC file format" document defines (1.0, 1.1, 1.2,
1.3, 2.0, 2.1), each in the layout the document shows for it, as the oracle
of towreplay's TRC reader (tests/host/test_logformats.sh). For version VV:

  trcVV.trc  the frames on two buses (1.2, 1.3, 2.1 have the column),
             Rx and Tx, the time offsets past an hour (the trace starts an
             hour before the first frame; 1.0, which has no start time,
             counts from 0), and among them, every 40th frame, lines that
             are not ours: a remote frame, a 29-bit data frame, an error
             frame, the version's bus events (1.x BUSLIGHT, 2.x status,
             error counters, CAN FD, 2.1 a user event)
  refVV.log  the same frames as candump, at the times that version encodes
             (1.0 whole ms from 0; 1.1 0.1 ms; the rest to the microsecond,
             from $STARTTIME as a reader computes it): the reference
  pcVV.trc   1.0, 1.1, 2.1 only (what python-can 4.1's reader takes): the
             frames, the 29-bit ones and the lines it skips
  pcVV.log   pcVV.trc as python-can's TRCReader reads it (its 11-bit data
             frames), as candump: python-can as an independent reader

Prints one line per version."""
import os
import sys

import can

VERSIONS = ["1.0", "1.1", "1.2", "1.3", "2.0", "2.1"]
HOUR_MS = 3600000.0


def days_of(t_s):
    """$STARTTIME's text for epoch seconds t_s, and the start a reader computes
    from it (microseconds, as tow_trc.c: (days - 25569) * 86400, rounded)"""
    txt = "%.10f" % (25569.0 + t_s / 86400.0)
    d = float(txt)
    return txt, int((d - 25569.0) * 86400.0 * 1e6 + 0.5)


def offset_text(v, off_us):
    """the offset column, ms, in the version's precision"""
    if v == "1.0":
        return "%d" % (off_us // 1000)
    if v == "1.1":
        return "%.1f" % (off_us / 1000.0)
    return "%d.%03d" % (off_us // 1000, off_us % 1000)


def encoded_us(v, off_us):
    """the offset as the version keeps it, microseconds"""
    if v == "1.0":
        return off_us // 1000 * 1000
    if v == "1.1":
        return off_us // 100 * 100
    return off_us


def frames(src):
    """(t_us, id, data) of the candump log's 11-bit data frames"""
    out = []
    for line in open(src):
        ts, rest = line[1:].split(")", 1)
        s, us = ts.split(".")
        ident, data = rest.split()[1].split("#")
        out.append((int(s) * 1000000 + int(us), int(ident, 16), bytes.fromhex(data)))
    return out


def header(v, start_txt):
    """the header PEAK's document shows for version v"""
    if v == "1.0":
        return [";##########################################################################",
                ";   written by tests/host/trc_write.py", ";", ";    Columns description:",
                ";    +-current number in actual sample", ";    |       +time offset of message (ms)",
                ";    |       |         +ID of message (hex)", ";    |       |         |     +data length code",
                ";    |       |         |     |   +data bytes (hex) ...",
                ";----+-   ---+---  ----+---  +  -+ -- -- ..."]
    h = [";$FILEVERSION=%s" % v, ";$STARTTIME=%s%s" % (start_txt, ";" if v == "1.2" else "")]
    if v == "2.0":
        h.append(";$COLUMNS=N,O,T,I,d,l,D")
    if v == "2.1":
        h.append(";$COLUMNS=N,O,T,B,I,d,R,L,D")
    h += [";", ";   written by tests/host/trc_write.py",
          ";-------------------------------------------------------------------------------"]
    return h


def line(v, n, off, bus, rx, ident, data, kind="DT"):
    """one message line of version v: kind DT (a data frame), RR, X29 (a
    29-bit data frame), ER (an error frame), EV (a bus event)"""
    d = " ".join("%02X" % b for b in data)
    tx = "Rx" if rx else "Tx"
    idw = ("%08X" if kind == "X29" else "%04X") % ident
    if v.startswith("1."):
        num = "%6d)" % n
        typ = {"DT": tx, "RR": tx, "X29": tx, "ER": "Error", "EV": "Warng"}[kind]
        if kind == "EV":
            idw, d = "FFFFFFFF", "00 00 00 04 -- -- -- --  BUSLIGHT" if v == "1.0" else "00 00 00 04  BUSLIGHT"
        if kind == "RR":
            d = "RTR"
        if kind == "ER" and v == "1.0":
            d = "ERROR " + d
        cols = [num, off]
        if v in ("1.2", "1.3"):
            cols.append("%d" % bus)
        if v != "1.0":
            cols.append("%-5s" % typ)
        cols.append("%8s" % idw)
        if v == "1.3":
            cols.append("-")
        cols += ["%d" % (len(data) if kind != "RR" else 3), d]
        return "  ".join(cols).rstrip()
    # 2.x
    typ = {"DT": "DT", "RR": "RR", "X29": "DT", "ER": "ER", "EV": "ST"}[kind]
    if v == "2.0":
        if kind in ("ER", "EV"):
            return "%7d %13s %s %8s %s    %s" % (n, off, typ, "", tx, d)
        if kind == "RR":
            return "%7d %13s RR %8s %s 3" % (n, off, idw, tx)
        return "%7d %13s %s %8s %s %-2d %s" % (n, off, typ, idw, tx, len(data), d)
    if kind in ("ER", "EV"):
        return "%7d %13s %s %d %8s %s - %-4d %s" % (n, off, typ, bus, "-", tx, len(data), d)
    if kind == "RR":
        return "%7d %13s RR %d %8s %s - 3" % (n, off, bus, idw, tx)
    return "%7d %13s %s %d %8s %s - %-4d %s" % (n, off, typ, bus, idw, tx, len(data), d)


def extras(v, off, bus, n):
    """the lines that are not ours, after the nth frame"""
    out = [line(v, n + 1, off, bus, True, 0x123, b"", "RR"),
           line(v, n + 2, off, bus, False, 0x1234ABCD, b"\x01\x02", "X29"),
           line(v, n + 3, off, bus, True, 0x008, b"\x00\x19\x08\x08", "ER"),
           line(v, n + 4, off, bus, True, 0, b"\x00\x00\x00\x08", "EV")]
    if v.startswith("2."):
        idw = "    0500"
        fd = " ".join("%02X" % k for k in range(1, 13))
        if v == "2.0":
            out.append("%7d %13s FD %s Tx 12 %s" % (n + 5, off, idw, fd))
            out.append("%7d %13s EC %8s Rx    02 02" % (n + 6, off, ""))
        else:
            out.append("%7d %13s FD %d %s Tx - 9    %s" % (n + 5, off, bus, idw, fd))
            out.append("%7d %13s EC %d %8s Rx - 2    02 02" % (n + 6, off, bus, "-"))
            out.append("%7d %13s EV %d  User-defined event for bus %d" % (n + 7, off, bus, bus))
    return out


def write(v, fr, out, plain=False):
    """trcVV.trc (pcVV.trc: plain) and refVV.log"""
    vv = v.replace(".", "")
    t0 = fr[0][0]
    start_s = t0 / 1e6 - 3600.0
    start_txt, start_us = days_of(start_s) if v != "1.0" else ("", 0)
    base_us = start_us if v != "1.0" else 0
    lines, ref, n = header(v, start_txt), [], 0
    for i, (t, ident, data) in enumerate(fr):
        off_us = (t - start_us) if v != "1.0" else (t - t0) + int(HOUR_MS * 1000)
        off = offset_text(v, off_us)
        bus = 1 + i % 2
        n += 1
        lines.append(line(v, n, off, bus, i % 3 != 0, ident, data))
        ref.append("(%d.%06d) can%d %03X#%s\n" % ((base_us + encoded_us(v, off_us)) // 1000000,
                                                  (base_us + encoded_us(v, off_us)) % 1000000, bus - 1, ident,
                                                  data.hex().upper()))
        if i % 40 == 17:
            ex = extras(v, off, bus, n)
            if plain:  # what python-can 4.1 reads past: no remote or 1.0 error lines
                ex = [e for e in ex if " RTR" not in e and "ERROR" not in e and " RR " not in e]
            lines += ex
            n += len(ex)
    name = ("pc" if plain else "trc") + vv + ".trc"
    with open(os.path.join(out, name), "w", newline="\r\n") as f:
        f.write("\n".join(lines) + "\n")
    if not plain:
        with open(os.path.join(out, "ref%s.log" % vv), "w") as f:
            f.writelines(ref)
    return os.path.join(out, name), base_us


def python_can(path, base_us, out):
    """pcVV.trc read by python-can 4.1's TRCReader into pcVV.log: its 11-bit
    data frames at base + its (relative) time stamps"""
    msgs = [m for m in can.TRCReader(path) if not m.is_extended_id and not m.is_remote_frame]
    lines = []
    for m in msgs:
        t = base_us + int(round(m.timestamp * 1e6))
        lines.append("(%d.%06d) can0 %03X#%s\n" % (t // 1000000, t % 1000000, m.arbitration_id,
                                                    bytes(m.data).hex().upper()))
    log = path[:-4] + ".log"
    with open(log, "w") as f:
        f.writelines(lines)
    return len(msgs)


def main():
    src, out = sys.argv[1], sys.argv[2]
    fr = frames(src)
    for v in VERSIONS:
        path, _ = write(v, fr, out)
        msg = "%s: %d frames" % (path, len(fr))
        if v in ("1.0", "1.1", "2.1"):
            p, base = write(v, fr, out, plain=True)
            msg += "; %s: python-can read %d" % (p, python_can(p, base, out))
        print(msg)


if __name__ == "__main__":
    main()
