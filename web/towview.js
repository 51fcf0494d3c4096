// towview.js - the winch operator's page (docs/interface.md). Every shown value sits in
// an element with data-field="<api key>" whose text is the value in the
// chosen units; <body data-state data-command>; each active alarm is an
// element with data-flag="<flag name>". Data that stops coming looks dead:
// a set's age is the server's (age_ms with each event, the page's clock only
// counting on from its receipt), so a page opened or reloaded after the bus
// went quiet, or reconnected to a restarted towview, is NO DATA at once.
"use strict";
(function () {
  const q = new URLSearchParams(location.search);
  const tv = (window.__tv = { last: null, lastRx: 0, setAt: 0, states: [], latencies: [], changes: [], staleAt: null, flagsSeen: {} });
  let cfg = { units: "si", stale_ms: 2000, drum_length_m: 1000, speed: 1 };
  let units = "si";
  let sound = false, audio = null;
  const M_TO_FT = 3.28084, MPS_TO_KT = 1.943844;
  // flag name -> [level, text]; warning: the advice is not to be trusted or a hazard is present
  const FLAGS = {
    stale_tas: ["warning", "AIRSPEED LOST"], stale_cable: ["warning", "CABLE LENGTH LOST"],
    stale_air: ["caution", "AIR DATA LOST"], isa_density: ["caution", "ISA DENSITY"],
    implausible_input: ["warning", "INPUT REFUSED"], out_of_envelope: ["caution", "OUTSIDE TABLES"],
    tension_over_load: ["warning", "TENSION OVER LOAD"], disagree_51_exact: ["caution", "(51) / EXACT DISAGREE"],
    exact_unstable: ["warning", "LENGTH UNSTABLE"], no_radio_height: ["caution", "NO RADIO HEIGHT"],
    light_wire_exceeded: ["caution", "WIRE TOO HEAVY"], min_by_exact: ["caution", "MIN BY EXACT"],
    min_by_lateral: ["caution", "MIN BY LATERAL"], vmin_none: ["caution", "NO V MIN"],
    stale_tension: ["caution", "NO TENSION"], length_frozen: ["warning", "LENGTH FROZEN"],
    length_jump: ["warning", "LENGTH JUMP"], tension_low: ["warning", "CABLE PARTED?"],
    tension_disagrees: ["caution", "TENSION OFF MODEL"], min_by_tolerance: ["caution", "MIN BY TOLERANCE"],
    foreign_source: ["warning", "FOREIGN NODE"], bit_failed: ["warning", "BUILT-IN TEST FAILED"],
    watch_alarm: ["warning", "BOWING DAMPING LOW"],
  };
  // api key -> [kind, decimals SI, decimals aviation]
  const FIELDS = {
    s_min_m: ["len", 1, 0], s_max_m: ["len", 1, 0], cable_m: ["len", 1, 0], radio_height_m: ["len", 0, 0],
    tas_mps: ["speed", 1, 1], v_min_mps: ["speed", 1, 1], margin: ["plain", 3, 3],
    tension_n: ["force", 0, 0], p_b_s: ["time", 1, 1], p_a_s: ["time", 1, 1],
    zeta_bowing: ["plain", 3, 3], zeta_bowing_lo: ["plain", 3, 3], f_bowing_hz: ["freq", 3, 3],
  };
  const unitOf = (kind) => ({ len: units === "si" ? "m" : "ft", speed: units === "si" ? "m/s" : "kt",
                              force: "N", time: "s", freq: "Hz", plain: "" })[kind];
  function fmt(key, v) {
    if (v === null || v === undefined || !isFinite(v)) return v === Infinity ? "none" : "-";
    const [kind, dsi, dav] = FIELDS[key];
    let x = v;
    if (units === "aviation" && kind === "len") x = v * M_TO_FT;
    if (units === "aviation" && kind === "speed") x = v * MPS_TO_KT;
    return x.toFixed(units === "si" ? dsi : dav);
  }
  const $ = (s) => document.querySelector(s);
  function show(e) {
    document.querySelectorAll("[data-field]").forEach((el) => {
      const k = el.dataset.field;
      if (k === "command") { el.textContent = e.command || "NO DATA"; return; }
      if (!(k in FIELDS)) return;
      el.textContent = fmt(k, e[k]);
      el.dataset.unit = unitOf(FIELDS[k][0]);
    });
    document.body.dataset.command = e.command || "";
    // the gauge: 0 .. drum, the band s_min .. s_max, the present length
    const drum = cfg.drum_length_m, frac = (v) => Math.max(0, Math.min(1, v / drum));
    const band = $("#band"), ok = isFinite(e.s_min_m) && isFinite(e.s_max_m) && e.s_min_m !== null &&
                 e.s_max_m !== null && e.s_min_m <= e.s_max_m;
    band.style.display = ok ? "block" : "none";
    if (ok) { band.style.bottom = 100 * frac(e.s_min_m) + "%"; band.style.top = 100 * (1 - frac(e.s_max_m)) + "%"; }
    const mk = $("#marker");
    mk.style.display = e.cable_m === null ? "none" : "block";
    if (e.cable_m !== null) mk.style.top = 100 * (1 - frac(e.cable_m)) + "%";
    $("#g-top").textContent = fmt("s_max_m", drum) + " " + unitOf("len");
    // alarms
    const box = $("#alarms"), want = new Set(e.flags || []);
    box.querySelectorAll("[data-flag]").forEach((el) => { if (!want.has(el.dataset.flag)) el.remove(); });
    let newWarning = false;
    for (const f of want) {
      tv.flagsSeen[f] = true;
      if (box.querySelector('[data-flag="' + f + '"]')) continue;
      const [lvl, txt] = FLAGS[f] || ["caution", f.toUpperCase()];
      const el = document.createElement("span");
      el.className = "alarm " + lvl;
      el.dataset.flag = f;
      el.textContent = txt;
      box.appendChild(el);
      newWarning = newWarning || lvl === "warning";
    }
    if (newWarning && sound) beep();
  }
  function beep() {
    try {
      audio = audio || new AudioContext();
      const o = audio.createOscillator(), g = audio.createGain();
      o.frequency.value = 880; g.gain.value = 0.2; o.connect(g); g.connect(audio.destination);
      o.start(); o.stop(audio.currentTime + 0.4);
    } catch (err) { /* no audio device: the alarm is still shown */ }
  }
  // ---- the trend: the last 10 minutes ----
  let chart = null, trend = [], dirty = false;
  function chartInit() {
    if (typeof Chart === "undefined") return;
    const css = getComputedStyle(document.body);
    chart = new Chart($("#trend"), {
      type: "line",
      data: { datasets: [
        { label: "s_max", data: [], borderColor: css.getPropertyValue("--reel"), pointRadius: 0, borderWidth: 2, fill: false },
        { label: "s_min", data: [], borderColor: css.getPropertyValue("--pay"), backgroundColor: css.getPropertyValue("--band"),
          pointRadius: 0, borderWidth: 2, fill: "-1" },
        { label: "cable", data: [], borderColor: css.getPropertyValue("--fg"), pointRadius: 0, borderWidth: 3 },
        { label: "airspeed", data: [], borderColor: css.getPropertyValue("--muted"), pointRadius: 0, borderWidth: 1,
          borderDash: [6, 4], yAxisID: "y2" } ] },
      options: { animation: false, responsive: true, maintainAspectRatio: false, parsing: false, normalized: true,
        scales: { x: { type: "linear", min: -600, max: 0, title: { display: true, text: "seconds ago (flight time)" } },
                  y: { min: 0, title: { display: true, text: "length" } },
                  y2: { position: "right", grid: { drawOnChartArea: false }, title: { display: true, text: "airspeed" } } },
        plugins: { legend: { labels: { boxWidth: 14 } } } } });
  }
  function chartDraw() {
    if (!chart || !dirty) return;
    dirty = false;
    // flight time: a log played at X shows the flight's last 10 minutes
    const now = Date.now(), L = units === "si" ? 1 : M_TO_FT, S = units === "si" ? 1 : MPS_TO_KT, X = cfg.speed || 1;
    trend = trend.filter((p) => (now - p.t) * X <= 600000);
    const pts = (f, k) => trend.map((p) => ({ x: (p.t - now) * X / 1000, y: isFinite(p[f]) && p[f] !== null ? p[f] * k : null }));
    chart.data.datasets[0].data = pts("s_max", L);
    chart.data.datasets[1].data = pts("s_min", L);
    chart.data.datasets[2].data = pts("cable", L);
    chart.data.datasets[3].data = pts("tas", S);
    chart.options.scales.y.title.text = "length (" + unitOf("len") + ")";
    chart.options.scales.y2.title.text = "airspeed (" + unitOf("speed") + ")";
    chart.update("none");
  }
  function addTrend(t, e) {
    trend.push({ t: t, s_min: e.s_min_m, s_max: e.s_max_m, cable: e.cable_m, tas: e.tas_mps });
    dirty = true;
  }
  // ---- data ----
  function onEvent(msg) {
    const e = JSON.parse(msg.data), now = Date.now();
    const prev = tv.last;
    tv.lastRx = now;
    if (e.command === null) { // the server has heard no set (a restarted towview, a quiet bus)
      tv.last = null;
      show(e);
      tick();
      return;
    }
    // when the set was heard, on this page's clock: the server's age of it (a set the server
    // already calls stale stays stale here whatever the rounding, its age counting on)
    tv.setAt = isFinite(e.age_ms) ? now - e.age_ms : -Infinity;
    if (e.state !== "live") tv.setAt = Math.min(tv.setAt, now - cfg.stale_ms - 1);
    tv.last = e;
    show(e);
    if (e.state === "live") addTrend(tv.setAt, e);
    const rendered = Date.now();
    if (e.t_frame_ms) {
      tv.latencies.push(rendered - e.t_frame_ms);
      if (prev && prev.command !== e.command) tv.changes.push({ command: e.command, latency_ms: rendered - e.t_frame_ms });
    }
    tick();
  }
  function tick() {
    const now = Date.now();
    let st = "nodata";
    if (tv.last) st = now - tv.setAt <= cfg.stale_ms ? "live" : "stale";
    if (st !== "live" && document.body.dataset.state === "live") tv.staleAt = now;
    if (st !== document.body.dataset.state) { // kept for the tests, the last 100 changes
      tv.states.push({ t: performance.now(), state: st });
      if (tv.states.length > 100) tv.states.shift();
    }
    document.body.dataset.state = st;
    const ageMs = tv.last && isFinite(tv.setAt) ? now - tv.setAt : null;
    const age = ageMs !== null && isFinite(ageMs) ? (ageMs / 1000).toFixed(1) + " s" : "";
    $("#state-word").textContent = st === "live" ? "LIVE" : "NO DATA";
    $("#age").textContent = st === "live" ? "" : age;
    $("#nodata-age").textContent = age;
  }
  function setUnits(u) {
    units = u;
    $("#units").textContent = u === "si" ? "SI" : "KT / FT";
    if (tv.last) show(tv.last);
    dirty = true;
    chartDraw();
  }
  function setTheme(t) {
    document.body.dataset.theme = t;
    $("#theme").textContent = t === "dark" ? "LIGHT" : "DARK";
    if (chart) { chart.destroy(); chart = null; chartInit(); dirty = true; chartDraw(); }
  }
  async function start() {
    try { cfg = await (await fetch("/api/config")).json(); } catch (err) { /* defaults */ }
    setTheme(q.get("theme") || (matchMedia("(prefers-color-scheme: dark)").matches ? "dark" : "light"));
    // ?units= as the page's first units: si or aviation; anything else is the server's choice
    setUnits(["si", "aviation"].includes(q.get("units")) ? q.get("units") : cfg.units);
    $("#units").onclick = () => setUnits(units === "si" ? "aviation" : "si");
    $("#theme").onclick = () => setTheme(document.body.dataset.theme === "dark" ? "light" : "dark");
    $("#sound").onclick = () => { sound = !sound; $("#sound").textContent = sound ? "SOUND ON" : "SOUND OFF"; if (sound) beep(); };
    chartInit();
    try {
      const X = cfg.speed || 1, h = await (await fetch("/api/history?seconds=" + Math.min(900, 600 / X))).json(),
            now = Date.now();
      for (const p of h.sets) trend.push({ t: now - p[0] * 1000, cable: p[1], s_min: p[2], s_max: p[3], tas: p[4] });
      dirty = true;
    } catch (err) { /* no history yet */ }
    new EventSource("/events").onmessage = onEvent;
    setInterval(tick, 100);
    setInterval(chartDraw, 500);
  }
  start();
})();
