#!/usr/bin/python3
"""logfmt_write.py SRC.log OUTDIR - the frames of a candump log written by
independent writers, as the oracle of towreplay's readers (tests/host/test_logformats.sh):
python-can 4.1 from Debian (TRCWriter, BLFWriter at several compression
levels and container sizes, SqliteWriter, CanutilsLogWriter), and TRC 1.1,
which no Debian tool writes, from PEAK's layout here, checked by reading it
back with python-can's TRCReader. Prints one line per file written.

The writers' quirks handled here:
- SqliteWriter.stop() drops what its thread has not yet written: wait for
  num_frames to reach the count first.
- TRCWriter skips remote and error frames (with a warning): they are not
  ours, so the replay is the same.
"""
import logging
import os
import sys
import time

import can

logging.getLogger("can").setLevel(logging.ERROR)


def write(writer, msgs):
    for m in msgs:
        writer.on_message_received(m)
    if isinstance(writer, can.SqliteWriter):
        while writer.num_frames < len(msgs):
            time.sleep(0.02)
    writer.stop()


def trc11(path, msgs):
    """TRC 1.1 (PEAK's "PCAN-Trace file format", version 1.1): time offsets in
    ms with one decimal, so only logs whose times are whole 100 us fit"""
    t0 = msgs[0].timestamp
    with open(path, "w", newline="\r\n") as f:
        f.write(";$FILEVERSION=1.1\n;$STARTTIME=%.10f\n;\n;   written by tests/host/logfmt_write.py\n"
                ";   Message Number\n;   |         Time Offset (ms)\n;   |         |        Type\n"
                ";---+--   ----+----  --+--  ----+---  +  -+ -- -- -- -- -- -- --\n"
                % (25569.0 + t0 / 86400.0))
        n = 0
        for m in msgs:
            if m.is_error_frame:
                continue
            n += 1
            ident = ("%08X" if m.is_extended_id else "%04X") % m.arbitration_id
            data = "RTR" if m.is_remote_frame else " ".join("%02X" % b for b in m.data)
            f.write("%6d) %11.1f  %-4s %8s  %d  %s\n" % (n, (m.timestamp - t0) * 1000.0,
                                                        "Rx" if m.is_rx else "Tx", ident, m.dlc, data))
    back = list(can.TRCReader(path))
    mine = [m for m in msgs if not m.is_error_frame]
    assert len(back) == len(mine), (len(back), len(mine))
    for a, b in zip(back, mine):
        assert a.arbitration_id == b.arbitration_id and bytes(a.data) == bytes(b.data), (a, b)
        assert abs((a.timestamp - back[0].timestamp) - (b.timestamp - mine[0].timestamp)) < 1e-6, (a, b)


def main():
    src, out = sys.argv[1], sys.argv[2]
    msgs = list(can.CanutilsLogReader(src))
    jobs = [
        ("trc21.trc", lambda p: can.TRCWriter(p)),
        ("blf-default.blf", lambda p: can.BLFWriter(p)),
        ("blf-level0.blf", lambda p: can.BLFWriter(p, compression_level=0)),
        ("blf-level1.blf", lambda p: can.BLFWriter(p, compression_level=1)),
        ("blf-level9.blf", lambda p: can.BLFWriter(p, compression_level=9)),
        ("sqlite.db", lambda p: can.SqliteWriter(p)),
        ("canutils.log", lambda p: can.CanutilsLogWriter(p)),
    ]
    for name, make in jobs:
        path = os.path.join(out, name)
        if os.path.exists(path):
            os.remove(path)
        write(make(path), msgs)
        print(path)
    # small containers: many of them, objects running on from one into the next
    path = os.path.join(out, "blf-small-containers.blf")
    w = can.BLFWriter(path, compression_level=6)
    w.max_container_size = 1000
    write(w, msgs)
    print(path)
    if all(abs(m.timestamp * 1e4 - round(m.timestamp * 1e4)) < 1e-3 for m in msgs):  # whole 100 us
        path = os.path.join(out, "trc11.trc")
        trc11(path, msgs)
        print(path)


if __name__ == "__main__":
    main()
