#!/usr/bin/python3
"""test_towview_http.py BUILD - towview's HTTP side against bad clients: an
unknown path 404; POST 405; a 20,000-byte URL refused; 200 idle connections
and 8 slowloris clients from one address; a client that never reads its
event stream; garbage bytes. Through all of it another address (127.0.0.2)
is answered and its event stream keeps its rate, and towview's memory stays
flat (VmRSS before and after)."""
import http.client
import os
import signal
import socket
import subprocess
import sys
import threading
import time

B = sys.argv[1] if len(sys.argv) > 1 else "build"
fails = []


def check(ok, what):
    print(("  ok    " if ok else "  FAIL  ") + what)
    if not ok:
        fails.append(what)


def rss_kb(pid):
    for l in open("/proc/%d/status" % pid):
        if l.startswith("VmRSS:"):
            return int(l.split()[1])
    return -1


def status(path, method="GET", src="127.0.0.2"):
    c = http.client.HTTPConnection("127.0.0.1", PORT, timeout=5, source_address=(src, 0))
    try:
        c.request(method, path)
        return c.getresponse().status
    except (OSError, http.client.HTTPException) as e:
        return "error " + type(e).__name__
    finally:
        c.close()


def count_events(seconds, src="127.0.0.2"):
    """events received on /events in `seconds` from address src"""
    s = socket.create_connection(("127.0.0.1", PORT), timeout=2, source_address=(src, 0))
    s.sendall(b"GET /events HTTP/1.1\r\nHost: x\r\n\r\n")
    n, buf, end = 0, b"", time.time() + seconds
    while time.time() < end:
        try:
            b = s.recv(65536)
        except socket.timeout:
            continue
        if not b:
            break
        buf += b
        n += buf.count(b"\ndata: ") + (1 if buf.startswith(b"data: ") else 0)
        buf = buf[buf.rfind(b"\n"):]
    s.close()
    return n


s0 = socket.socket()
s0.bind(("127.0.0.1", 0))
PORT = s0.getsockname()[1]
s0.close()
p = subprocess.Popen([B + "/bin/towview", "--http", "127.0.0.1:%d" % PORT, "--log", "examples/sortie.log",
                      "--config", "examples/sortie.ini", "--loop", "--share", "web"], stderr=subprocess.DEVNULL)
try:
    for _ in range(50):
        if status("/api/config") == 200:
            break
        time.sleep(0.1)
    time.sleep(1)
    rss0 = rss_kb(p.pid)
    check(status("/nope") == 404, "unknown path: 404")
    check(status("/", "POST") == 405 and status("/api/state", "PUT") == 405, "POST, PUT: 405")
    check(status("/api/state?x=" + "a" * 20000) in (414, 431, 400), "a 20,000-byte URL: %s" %
          status("/api/state?x=" + "a" * 20000))
    check(status("/api/history?seconds=abc") == 400 and status("/api/history?seconds=1e9") == 400,
          "history with a bad 'seconds': 400")
    rate0 = count_events(3)
    # 200 idle connections and 8 slowloris clients from 127.0.0.1
    idle = []
    for _ in range(200):
        try:
            idle.append(socket.create_connection(("127.0.0.1", PORT), timeout=1))
        except OSError:
            pass
    slow = []
    for _ in range(8):
        try:
            c = socket.create_connection(("127.0.0.1", PORT), timeout=1)
            c.sendall(b"GET / HTTP/1.1\r\nHost: x\r\n")
            slow.append(c)
        except OSError:
            pass
    stop = False

    def drip():
        while not stop:
            for c in slow:
                try:
                    c.sendall(b"X-a: b\r\n")
                except OSError:
                    pass
            time.sleep(2)
    th = threading.Thread(target=drip)
    th.start()
    # a client that never reads its event stream
    nr = socket.create_connection(("127.0.0.1", PORT), timeout=1, source_address=("127.0.0.3", 0))
    nr.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    nr.sendall(b"GET /events HTTP/1.1\r\nHost: x\r\n\r\n")
    # garbage
    g = socket.create_connection(("127.0.0.1", PORT), timeout=2, source_address=("127.0.0.4", 0))
    g.sendall(bytes(range(256)) * 8 + b"\r\n\r\n")
    try:
        gr = g.recv(100)
    except OSError:
        gr = b""
    g.close()
    check(gr == b"" or gr.startswith(b"HTTP/1.1 400"), "garbage bytes: %s" % (gr[:20] or b"closed"))
    time.sleep(1)
    answered = status("/api/state") == 200
    rate1 = count_events(3)
    check(answered and rate1 >= 0.8 * rate0,
          "200 idle connections, 8 slowloris clients and a reader that never reads: another address is answered "
          "and its event stream runs at %.1f sets/s (%.1f before)" % (rate1 / 3, rate0 / 3))
    stop = True
    th.join()
    for c in idle + slow + [nr]:
        c.close()
    time.sleep(12)  # the idle timeout (10 s) closes what is left
    st1 = status("/api/state", src="127.0.0.1")
    check(st1 == 200, "after the flood, 127.0.0.1 is answered again: %s" % st1)
    rss1 = rss_kb(p.pid)
    check(rss1 <= rss0 + 4096, "memory flat: VmRSS %d KiB before, %d KiB after" % (rss0, rss1))
finally:
    p.send_signal(signal.SIGTERM)
    p.wait()
print("%d passed, %d failed" % (8 - len(fails), len(fails)))
sys.exit(1 if fails else 0)
