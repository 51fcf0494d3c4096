"""slcan_peer.py PTY JSON_OUT - python-can's slcan bus (its own SLCAN
parser and writer, over pyserial) as the host of tests/host/slcan_node.c:
500 kbit/s (C, S6, O, O as python-can sends them), 3,000 frames of every
kind (11- and 29-bit, data and remote, DLC 0-8, random data) each answered
by the node's bus with the same frame one id higher; then raw malformed
lines and an overlong one, each answered by BEL; the counts into JSON_OUT."""
import json
import random
import sys
import time

import can

path, out = sys.argv[1], sys.argv[2]
bus = can.interface.Bus(interface="slcan", channel=path, bitrate=500000, sleep_after_open=0)
rng = random.Random(1)
sent = echoed = 0
bad = []
for i in range(3000):
    ext, rtr = bool(i & 1), bool(i & 2)
    dlc = i % 9
    cid = rng.randrange(0x20000000 if ext else 0x800)
    data = [] if rtr else [rng.randrange(256) for _ in range(dlc)]
    bus.send(can.Message(arbitration_id=cid, is_extended_id=ext, is_remote_frame=rtr, dlc=dlc, data=data))
    sent += 1
    want = (cid + 1) % (0x20000000 if ext else 0x800)
    end = time.time() + 5
    got = None
    while time.time() < end and got is None:
        got = bus.recv(timeout=1)  # None for the node's "z"/"Z" and BEL replies
    if (got is None or got.arbitration_id != want or got.is_extended_id != ext or got.is_remote_frame != rtr
            or got.dlc != dlc or list(got.data) != data):
        bad.append((i, cid, str(got)))
    else:
        echoed += 1
ser = bus.serialPortOrig
time.sleep(0.2)
ser.reset_input_buffer()
replies = []
for line in (b"t12G0\r", b"t1239\r", b"T200000000\r", b"t1231\x010\r", b"A" * 100 + b"\r", b"X\r"):
    ser.write(line)
    ser.flush()
    ser.timeout = 2
    replies.append(ser.read(1).decode("latin-1"))
bus.shutdown()
json.dump({"sent": sent, "echoed": echoed, "bad": bad[:5], "replies": replies}, open(out, "w"))
