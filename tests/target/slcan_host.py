"""slcan_host.py PTY LOG OUT - the host of the target's SLCAN line (the
M4F image's UART0 on a pseudo-terminal): python-can's slcan bus, 500
kbit/s; LOG's frames (candump -L) sent in real time from its first, each
advisory frame the target sends received as it comes; everything, sent
and received, into OUT as candump -L lines with this machine's times
(the inputs as "slcan0", what came back as "target"). Then, with FLOOD
(a fourth argument, the file for its count), 2 s of malformed lines as fast
as the line takes them, the image's answers read meanwhile: how many sets
came through them and how many lines were sent, into FLOOD. Then C
(python-can's shutdown). Prints the line's load each way."""
import sys
import threading
import time

import can

pty, log, out = sys.argv[1], sys.argv[2], sys.argv[3]
flood = sys.argv[4] if len(sys.argv) > 4 else None
frames = []
for line in open(log):
    ts, _, f = line.split()
    i, d = f.split("#")
    frames.append((float(ts.strip("()")), int(i, 16), bytes.fromhex(d)))
bus = can.interface.Bus(interface="slcan", channel=pty, bitrate=500000, sleep_after_open=0)
rec = []
bytes_in = bytes_out = 0
t0 = time.time() + 0.5
k = 0
end = t0 + (frames[-1][0] - frames[0][0]) + 1.0
while True:
    now = time.time()
    while k < len(frames) and t0 + frames[k][0] - frames[0][0] <= now:
        _, i, d = frames[k]
        bus.send(can.Message(arbitration_id=i, is_extended_id=False, data=d))
        rec.append("(%.6f) slcan0 %03X#%s" % (time.time(), i, d.hex().upper()))
        bytes_in += 6 + 2 * len(d)
        k += 1
    if now >= end:
        break
    nxt = t0 + frames[k][0] - frames[0][0] if k < len(frames) else end
    m = bus.recv(timeout=max(0.0, min(nxt, end) - time.time()))
    if m is not None and not m.is_extended_id:
        rec.append("(%.6f) target %03X#%s" % (time.time(), m.arbitration_id, bytes(m.data).hex().upper()))
        bytes_out += 6 + 2 * m.dlc
if flood:
    ser, got, done = bus.serialPortOrig, bytearray(), threading.Event()
    ser.timeout = 0.05
    def reader():
        while not done.is_set():
            got.extend(ser.read(4096))
    th = threading.Thread(target=reader)
    th.start()
    t1, sent = time.time(), 0
    while time.time() - t1 < 2.0:
        ser.write(b"t12G0\r" * 50)  # a non-hex id: malformed, BEL each
        sent += 50
    time.sleep(0.3)
    done.set()
    th.join()
    open(flood, "w").write("%d %d %d\n" % (sent, got.count(b"t0C8"), got.count(b"\a")))
bus.shutdown()
open(out, "w").write("\n".join(rec) + "\n")
span = end - t0
print("line load at 115200 bit/s (10 bits a byte): host to target %.0f B/s (%.1f %%), target to host %.0f B/s (%.1f %%)"
      % (bytes_in / span, 100 * bytes_in / span / 11520, bytes_out / span, 100 * bytes_out / span / 11520))
