#!/usr/bin/python3
"""test_towview.py BUILD [SHOTS_DIR] - towview in a real browser (Debian's
chromium + chromium-driver through python3-selenium, headless):
 1. the page fed by the example sortie (towview advising: the log holds no
    advisory frames) shows, value for value, the set it last received, which
    is /api/state's (same message code) and towreplay's for that log time;
 2. every command change reaches the DOM within 250 ms of its set's frame
    (the frame's time in the event, the render time in the page);
 3. after the bus goes quiet the page is NO DATA within stale_ms + 250 ms of
    the last set's time (the server's, t_frame_ms); and by the set's age as
    the server knows it: a page opened after the bus went quiet is NO DATA
    within 250 ms of its load and never LIVE; a page reloaded while the last
    set is still fresh is LIVE and goes NO DATA at the set's time + stale_ms;
    a page that stays open while towview is restarted with no set heard is
    NO DATA within 250 ms of its reconnection;
 4. an alarm (data-flag) for each flag a scripted log (a parted cable)
    sets, and only those;
 5. the gauge's labels (the present length, the drum, max and min) inside
    their panel from 800 x 480 to 1920 x 1080, with and without the
    browser's bars, in SI and aviation units, each with the widest text it
    can show; screenshots at 1024x600 and 1920x1080, light and dark, and at
    800x480 and 1024x457 (a 1024 x 600 screen less the browser's bars)
    (into SHOTS_DIR).
Prints what it measured; exit 1 on any failure."""
import csv
import decimal
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service

B = sys.argv[1] if len(sys.argv) > 1 else "build"
SHOTS = sys.argv[2] if len(sys.argv) > 2 else None
fails = []
M_TO_FT = 3.28084


def check(ok, what):
    print(("  ok    " if ok else "  FAIL  ") + what)
    if not ok:
        fails.append(what)


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


def towview(log, speed, extra=(), port=None, config=True):
    port = port or free_port()
    p = subprocess.Popen([B + "/bin/towview", "--http", "127.0.0.1:%d" % port, "--log", log, "--speed", str(speed),
                          "--share", "web"] + (["--config", "examples/sortie.ini"] if config else []) + list(extra),
                         stderr=subprocess.PIPE, stdout=subprocess.DEVNULL)
    url = "http://127.0.0.1:%d" % port
    for _ in range(50):
        try:
            urllib.request.urlopen(url + "/api/config", timeout=1).read()
            return p, url
        except OSError:
            time.sleep(0.1)
    raise SystemExit("towview did not start: " + p.stderr.read().decode())


def watch_log(path, seconds):
    """a candump log: airspeed 50 m/s, air data, radio height and cable 150 m at 5 Hz, and the body IMU's normal acceleration at
    50 Hz, 9.81 plus a 0.1657 Hz mode damped 0.005 driven by white noise (the AR(2) of its poles)"""
    import math
    import random
    import struct
    rnd = random.Random(5)
    w, z, dt = 2 * math.pi * 0.1657, 0.005, 0.02
    r = math.exp(-z * w * dt)
    a1, a2 = 2 * r * math.cos(w * math.sqrt(1 - z * z) * dt), -r * r
    x1 = x2 = 0.0
    frame = lambda cid, node, code, v: "%03X#%02X0200%02X%s" % (cid, node, code & 255, struct.pack(">f", v).hex().upper())
    with open(path, "w") as f:
        for k in range(int(seconds / dt)):
            t = 1766000000.0 + k * dt
            if k % 10 == 0:
                f.write("(%.6f) can0 %s\n" % (t, frame(316, 10, k // 10, 50.0)))
                f.write("(%.6f) can0 %s\n" % (t, frame(326, 10, k // 10, 1013.0)))
                f.write("(%.6f) can0 %s\n" % (t, frame(324, 10, k // 10, 288.0)))
                f.write("(%.6f) can0 %s\n" % (t, frame(1070, 13, k // 10, 900.0)))
                f.write("(%.6f) can0 %s\n" % (t, frame(1800, 11, k // 10, 150.0)))
            x = a1 * x1 + a2 * x2 + rnd.gauss(0.0, 1.0)
            x2, x1 = x1, x
            f.write("(%.6f) can0 %s\n" % (t + 0.001, frame(1803, 12, k, 9.81 + 0.002 * x)))


def browser(w, h):
    o = Options()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=%d,%d" % (w, h), "--hide-scrollbars", "--force-device-scale-factor=1"):
        o.add_argument(a)
    o.binary_location = "/usr/bin/chromium"
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)


def fmt(key, v, units="si"):
    if units == "aviation" and v is not None:
        if key in ("s_min_m", "s_max_m", "cable_m", "radio_height_m"):
            v, key = v * M_TO_FT, "radio_height_m"  # feet, whole
        elif key in ("tas_mps", "v_min_mps"):
            v = v * 1.943844                          # knots, one decimal
    return fmt_si(key, v)


def fmt_si(key, v):
    """the page's text for an api value (towview.js FIELDS): JavaScript's
    toFixed, which rounds the exact binary value half away from zero (Python's
    %f rounds half to even: 39.25 is 39.3 on the page, 39.2 in %.1f)"""
    dec = {"s_min_m": 1, "s_max_m": 1, "cable_m": 1, "radio_height_m": 0, "tas_mps": 1, "v_min_mps": 1,
           "margin": 3, "tension_n": 0, "p_b_s": 1, "p_a_s": 1, "zeta_bowing": 3, "zeta_bowing_lo": 3,
           "f_bowing_hz": 3}[key]
    if v is None:
        return "-"
    return str(decimal.Decimal(v).quantize(decimal.Decimal(1).scaleb(-dec), rounding=decimal.ROUND_HALF_UP))


def dom(d):
    return d.execute_script(
        "const o = {}; document.querySelectorAll('[data-field]').forEach(e => { o[e.dataset.field] = e.textContent; });"
        "return {fields: o, last: window.__tv.last, state: document.body.dataset.state,"
        " command: document.body.dataset.command,"
        " flags: [...document.querySelectorAll('[data-flag]')].map(e => e.dataset.flag).sort()};")


# the viewports: 800 x 480 up to full HD, each also less 143 px of a browser's bars
VIEWPORTS = [(800, 480), (800, 337), (1024, 600), (1024, 457), (1280, 800), (1366, 768), (1920, 1080), (1920, 937)]
# what each gauge label shows at its widest (a drum below 10 km: 8888.8 m, 88888 ft), then how far each lies
# inside the panel (px: left, right, top, bottom; negative: cut)
GAUGE_JS = """
const wide = arguments[0] === 'si' ? '8888.8' : '88888', unit = arguments[0] === 'si' ? ' m' : ' ft';
document.querySelectorAll('.gauge-box .marker span, .gauge-box .limits .v').forEach(e => { e.textContent = wide; });
document.getElementById('g-top').textContent = wide + unit;
const box = document.querySelector('.gauge-box').getBoundingClientRect();
return [...document.querySelectorAll('.gauge-box .marker span, .gauge-box .tick, .gauge-box .limits > div')].map(e => {
  const r = e.getBoundingClientRect();
  return [e.textContent, r.left - box.left, box.right - r.right, r.top - box.top, box.bottom - r.bottom]; });
"""


def gauge_labels(url):
    d = browser(1024, 600)
    cut = []
    try:
        for units in ("si", "aviation"):
            d.get(url + "/?units=" + units)
            wait_state(d, "live", 10)
            for (w, h) in VIEWPORTS:
                d.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                                  {"width": w, "height": h, "deviceScaleFactor": 1, "mobile": False})
                time.sleep(0.3)
                for lab in d.execute_script(GAUGE_JS, units):
                    if min(lab[1:]) < 0:
                        cut.append("%dx%d %s '%s' %.0f px" % (w, h, units, lab[0], min(lab[1:])))
    finally:
        d.quit()
    check(not cut, "the gauge's labels inside their panel at %d viewports (800x480 .. 1920x1080, with and without "
          "bars), SI and aviation, at their widest%s" % (len(VIEWPORTS), ": " + "; ".join(cut[:6]) if cut else ""))


def states(d):
    """the page's state changes since its load: [(ms after the load event, state)]"""
    return d.execute_script(
        "const l = performance.getEntriesByType('navigation')[0].loadEventEnd;"
        "return (window.__tv.states || []).map(s => [s.t - l, s.state]);")


def api_state(url):
    return json.loads(urllib.request.urlopen(url + "/api/state", timeout=2).read())


def wait_state(d, want, seconds):
    """polls the page every 20 ms until its state is want: the wall time (ms) it was seen, or None"""
    end = time.time() + seconds
    while time.time() < end:
        if d.execute_script("return document.body.dataset.state") == want:
            return time.time() * 1000
        time.sleep(0.02)
    return None


def stale_checks(t, lines):
    stale_ms = 5000
    open(t + "/s10.log", "w").writelines(lines[:350])  # 10 s of the sortie
    # b. opened 6 s after the last set
    p, url = towview(t + "/s10.log", 4, ["--stale-ms", str(stale_ms)])
    d = browser(1024, 600)
    try:
        for _ in range(200):
            st = api_state(url)
            if st["state"] == "stale" and st["age_ms"] >= 6000:
                break
            time.sleep(0.1)
        d.get(url + "/")
        seen = wait_state(d, "stale", 2)
        ch = states(d)
        first = next((x for x in ch if x[1] == "stale"), None)
        text = d.execute_script("return document.getElementById('nodata').textContent")
        check(st["state"] == "stale" and seen and first is not None and first[0] <= 250 and
              not any(x[1] == "live" for x in ch) and "NO DATA" in text,
              "opened %.1f s after the bus went quiet: the page says '%s' %s ms after its load, never LIVE "
              "(changes %s)" % (st["age_ms"] / 1000, text.strip(), "%.0f" % first[0] if first else "-",
                                 [(round(a), b) for a, b in ch]))
    finally:
        d.quit()
        p.send_signal(signal.SIGTERM)
        p.wait()
    # c. reloaded 2 s after the last set, while it is still fresh: LIVE, then NO DATA at its time + stale_ms
    p, url = towview(t + "/s10.log", 4, ["--stale-ms", str(stale_ms)])
    d = browser(1024, 600)
    try:
        d.get(url + "/")
        for _ in range(200):
            st = api_state(url)
            if st["state"] == "live" and st["age_ms"] >= 2000:
                break
            time.sleep(0.05)
        d.refresh()
        live = wait_state(d, "live", 1)
        stale = wait_state(d, "stale", stale_ms / 1000 + 2)
        staleAt = d.execute_script("return window.__tv.staleAt")
        late = staleAt - st["t_frame_ms"] if staleAt else float("inf")
        check(live is not None and stale is not None and stale_ms <= late <= stale_ms + 250,
              "reloaded %.1f s after the last set: LIVE, then NO DATA %.0f ms after the set (stale_ms %d)" %
              (st["age_ms"] / 1000, late, stale_ms))
    finally:
        d.quit()
        p.send_signal(signal.SIGTERM)
        p.wait()
    # d. towview restarted while the page stays open, with no set heard since (a log of inputs only, no config:
    # nothing to advise): the page must not keep its last set LIVE (stale_ms 30 s here, so only the server's
    # word can make it NO DATA)
    open(t + "/inputs.log", "w").writelines(l for l in lines[:200] if " 13C#" in l)  # airspeed frames only
    port = free_port()
    p, url = towview(t + "/s10.log", 4, ["--stale-ms", "30000"], port=port)
    d = browser(1024, 600)
    p2 = None
    try:
        d.get(url + "/")
        live = wait_state(d, "live", 10)
        p.send_signal(signal.SIGTERM)
        p.wait()
        time.sleep(1.0)
        p2, _ = towview(t + "/inputs.log", 1, ["--stale-ms", "30000"], port=port, config=False)
        up = time.time() * 1000
        gone = wait_state(d, "nodata", 5)
        text = d.execute_script("return document.getElementById('nodata').textContent")
        # the page reconnects within EventSource's retry (500 ms, which the server sets) of the restart
        check(live is not None and gone is not None and gone - up <= 500 + 250 and "NO DATA" in text,
              "towview restarted with no set: the page says '%s' %s ms after the new towview is up (retry 500 ms)" %
              (text.strip(), "%.0f" % (gone - up) if gone else "never"))
    finally:
        d.quit()
        for q in (p, p2):
            if q and q.poll() is None:
                q.send_signal(signal.SIGTERM)
                q.wait()


def main():
    t = tempfile.mkdtemp()
    # the offline truth: towreplay on the same log and config
    subprocess.run([B + "/bin/towreplay", "--config", "examples/sortie.ini", "-o", t + "/rep.csv",
                    "examples/sortie.log"], check=True, stderr=subprocess.DEVNULL)
    rep = {round(float(r["t_s"]), 3): r for r in csv.DictReader(open(t + "/rep.csv"))}

    # 1 + 2: the sortie at 10x
    p, url = towview("examples/sortie.log", 10)
    d = browser(1280, 800)
    try:
        d.get(url + "/")
        for _ in range(100):
            if dom(d)["state"] == "live":
                break
            time.sleep(0.1)
        n_cmp = bad = 0
        for k in range(40):
            s = dom(d)
            e = s["last"]
            if e is None:
                continue
            got = s["fields"]
            want = {key: fmt(key, e[key]) for key in got if key != "command"}
            want["command"] = e["command"]
            diff = {key: (got[key], want[key]) for key in want if got[key] != want[key]}
            r = rep.get(round(e["t_log_s"], 3))
            cell = lambda v: "" if v is None else "%.7g" % v
            off = [] if r is None else [(x, cell(e[x]), r[x]) for x in ("s_min_m", "s_max_m", "margin", "v_min_mps",
                                                                        "p_b_s", "p_a_s") if cell(e[x]) != r[x]]
            if r is not None and (e["command"] != r["command"] or e["flags_hex"] != r["flags"]):
                off.append(("command/flags", e["command"] + e["flags_hex"], r["command"] + r["flags"]))
            st = json.loads(urllib.request.urlopen(url + "/api/state", timeout=2).read())
            later = (st["message_code"] - e["message_code"]) % 256 < 128
            if diff or off or r is None or not later or s["command"] != e["command"]:
                bad += 1
                if bad < 4:
                    print("    at log %.1f s: DOM vs event %s; event vs towreplay %s; state code %s, event %s" %
                          (e["t_log_s"], diff, off if r else "no row", st["message_code"], e["message_code"]))
            n_cmp += 1
            if st["message_code"] == e["message_code"]:
                same = all(st[x] == e[x] for x in ("command", "flags_hex", "s_min_m", "s_max_m", "margin"))
                if not same:
                    bad += 1
            time.sleep(0.25)
        check(n_cmp >= 30 and bad == 0,
              "the page shows, value for value, its last set, /api/state's and towreplay's at that log time: %d "
              "comparisons, %d differ" % (n_cmp, bad))
        # the units switch: lengths in ft, speeds in kt, the same set
        d.execute_script("document.getElementById('units').click()")
        n_av = bad_av = 0
        for k in range(8):
            s = dom(d)
            e = s["last"]
            want = {key: fmt(key, e[key], "aviation") for key in s["fields"] if key != "command"}
            off = {key: (s["fields"][key], want[key]) for key in want if s["fields"][key] != want[key]}
            units = d.execute_script("return [...document.querySelectorAll('[data-field=cable_m],[data-field=tas_mps]')]"
                                     ".map(e => e.dataset.unit)")
            if off or units != ["ft", "ft", "kt"][:len(units)]:
                bad_av += 1
                if bad_av < 3:
                    print("    aviation: %s, units %s" % (off, units))
            n_av += 1
            time.sleep(0.2)
        check(n_av == 8 and bad_av == 0, "aviation units: lengths in ft, speeds in kt, %d samples, %d differ" %
              (n_av, bad_av))
        d.execute_script("document.getElementById('units').click()")
    finally:
        d.quit()
        p.send_signal(signal.SIGTERM)
        p.wait()

    # 5. the gauge's labels; screenshots of the live page, the sortie 400 s in (the trend full: 20x)
    p, url = towview("examples/sortie.log", 20)
    try:
        gauge_labels(url)
    finally:
        p.send_signal(signal.SIGTERM)
        p.wait()
    if SHOTS:
        p, url = towview("examples/sortie.log", 20)
        d = browser(1024, 600)
        try:
            d.get(url + "/")
            time.sleep(22)
            for (w, h, themes) in ((1024, 600, ("light", "dark")), (1920, 1080, ("light", "dark")),
                                   (800, 480, ("light",)), (1024, 457, ("dark",))):
                for theme in themes:
                    d.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                                      {"width": w, "height": h, "deviceScaleFactor": 1, "mobile": False})
                    d.execute_script("document.getElementById('theme').click()"
                                     if d.execute_script("return document.body.dataset.theme") != theme else "")
                    time.sleep(1.2)
                    d.save_screenshot(os.path.join(SHOTS, "towview-%dx%d-%s.png" % (w, h, theme)))
            print("  screenshots in %s" % SHOTS)
        finally:
            d.quit()
            p.send_signal(signal.SIGTERM)
            p.wait()

    # 2: command changes: the cable swings across s_min (70 m at 40 m/s) every 2 s
    open(t + "/swing.scn", "w").write(
        "duration_s 40\nframe_rate_hz 10\ntas_mps 0 40 40 40\naltitude_m 0 600\nterrain_m 0 100\ncable_m 0 60 " +
        " ".join("%d %d" % (k, 60 if k % 4 == 0 else 95) for k in range(2, 41, 2)) + "\n")
    subprocess.run([B + "/bin/towsim", t + "/swing.scn", "--config", "examples/sortie.ini", "--candump",
                    t + "/swing.log"], check=True)
    p, url = towview(t + "/swing.log", 2)
    d = browser(1024, 600)
    try:
        d.get(url + "/")
        time.sleep(19)
        ch = d.execute_script("return window.__tv.changes")
        lat = sorted(c["latency_ms"] for c in ch)
        lall = sorted(d.execute_script("return window.__tv.latencies"))
        check(len(lat) >= 3 and lat[-1] < 250,
              "command changes reach the DOM within 250 ms of their frame: %d changes, %s ms (min / median / max); "
              "all %d sets: median %d ms, 99th %d ms" % (len(lat), "/".join("%d" % x for x in
                                                          (lat[0], lat[len(lat) // 2], lat[-1])) if lat else "-",
                                                         len(lall), lall[len(lall) // 2], lall[int(0.99 * len(lall))]))
    finally:
        d.quit()
        p.send_signal(signal.SIGTERM)
        p.wait()

    # 3: the bus goes quiet (a short log ends): NO DATA within stale_ms + 250 ms
    lines = open("examples/sortie.log").readlines()[:1400]  # 40 s of the sortie
    open(t + "/short.log", "w").writelines(lines)
    p, url = towview(t + "/short.log", 4)
    d = browser(1024, 600)
    try:
        d.get(url + "/")
        for _ in range(200):
            s = d.execute_script("return [document.body.dataset.state, window.__tv.staleAt, window.__tv.lastRx]")
            if s[1]:
                break
            time.sleep(0.05)
        stale_ms = json.loads(urllib.request.urlopen(url + "/api/config").read())["stale_ms"]
        t_set = d.execute_script("return window.__tv.last.t_frame_ms")
        late = s[1] - t_set if s[1] else float("inf")
        text = d.execute_script("return document.getElementById('nodata').textContent")
        check(s[0] == "stale" and stale_ms <= late <= stale_ms + 250 and "NO DATA" in text,
              "bus quiet: the page says '%s' %d ms after the last set (stale_ms %d)" % (text.strip(), late, stale_ms))
    finally:
        d.quit()
        p.send_signal(signal.SIGTERM)
        p.wait()

    # 3b-d: staleness from the set's age as the server knows it (a 5 s stale_ms, as an operator's config)
    stale_checks(t, lines)

    # 4: alarms for the flags a scripted log sets: a parted cable
    subprocess.run([B + "/bin/towsim", "examples/parted.scn", "--config", "examples/sortie.ini", "--candump",
                    t + "/parted.log"], check=True)
    p, url = towview(t + "/parted.log", 4)
    d = browser(1024, 600)
    seen_dom, seen_ev, bad = set(), set(), 0
    try:
        d.get(url + "/")
        for _ in range(140):
            s = dom(d)
            if s["last"]:
                want = sorted(s["last"]["flags"])
                if s["flags"] != want:
                    bad += 1
                seen_dom |= set(s["flags"])
                seen_ev |= set(want)
            time.sleep(0.2)
    finally:
        d.quit()
        p.send_signal(signal.SIGTERM)
        p.wait()
    check(bad <= 1 and "tension_low" in seen_dom and seen_dom == seen_ev,
          "alarms: the page shows an alarm for each flag of the parted-cable log (%s), and only those (%d samples "
          "off, a set arriving between the two reads)" % (", ".join(sorted(seen_dom)), bad))
    # 5: the damping watch's alarm: a steady tow (150 m, 50 m/s) whose body IMU shows a bowing mode at
    # the model's frequency damped 0.005 (an AR(2) of those poles), 1,250 s played at 50x (the default
    # 900 s window and two estimates in a row)
    watch_log(t + "/watch.log", 1250.0)
    p, url = towview(t + "/watch.log", 50)
    d = browser(1024, 600)
    alarm_dom = alarm_ev = False
    shown = None
    try:
        d.get(url + "/")
        for _ in range(200):
            s = dom(d)
            e = s["last"]
            if e and "watch_alarm" in e["flags"]:
                alarm_ev = True
                alarm_dom = alarm_dom or "watch_alarm" in s["flags"]
                shown = (s["fields"]["zeta_bowing"], fmt("zeta_bowing", e["zeta_bowing"]),
                         e["zeta_bowing"], e["zeta_bowing_lo"], e["f_bowing_hz"])
                text = d.execute_script("const a = document.querySelector('[data-flag=watch_alarm]');"
                                        " return a ? a.textContent : '';")
                if alarm_dom:
                    break
            time.sleep(0.2)
    finally:
        d.quit()
        p.send_signal(signal.SIGTERM)
        p.wait()
    check(alarm_dom and shown is not None and shown[0] == shown[1] and shown[2] < 0.02 and text == "BOWING DAMPING LOW",
          "the damping watch: flag 22 on the page (%r) with the bowing damping shown as the set has it (%s)"
          % (text if alarm_dom else None, shown))
    print("%d passed, %d failed" % (10 - len(fails), len(fails)))
    return 1 if fails else 0


sys.exit(main())
