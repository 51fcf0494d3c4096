#!/bin/sh
# The DBC (hal/towadvisor.dbc) is towdbc's output byte for byte (make dbc),
# and Debian's python3-canmatrix, an independent DBC library, loads it and
# decodes every frame of the example sortie to the values of the CSVs the
# programs wrote: the advisory sets towreplay encodes and the input frames
# towsim encodes. Also: no two signals of a frame share a bit, and the
# inputs' cycle times are those the example log sends them at.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
"$B/bin/towdbc" > "$t/gen.dbc" || exit 1
[ -n "${DBC:-}" ] || cmp -s "$t/gen.dbc" hal/towadvisor.dbc || { echo "hal/towadvisor.dbc is not towdbc's output (make dbc):"; diff hal/towadvisor.dbc "$t/gen.dbc" | head; exit 1; }
"$B/bin/towsim" examples/sortie.scn --config examples/sortie.ini --candump "$t/in.log" --csv "$t/in.csv" || exit 1
"$B/bin/towreplay" --config examples/sortie.ini -o "$t/adv.csv" --candump-out "$t/sets.log" "$t/in.log" 2>/dev/null || exit 1
DBC=${DBC:-hal/towadvisor.dbc}
/usr/bin/python3 -W ignore - "$t" "$DBC" examples/sortie.log > "$t/out" 2>&1 <<'PY'; rc=$?
import collections, csv, math, struct, sys
import canmatrix, canmatrix.formats
t, dbc, example = sys.argv[1:4]
db = canmatrix.formats.loadp_flat(dbc)
bad = 0

def motorola_bits(sig):
    """the bits (byte * 8 + bit) a big-endian DBC signal covers: from its start (MSB) down"""
    b, out = sig.get_startbit(bit_numbering=1), set()
    for _ in range(sig.size):
        out.add(b)
        b = b - 1 if b % 8 else b + 15
    return out

for fr in db.frames:  # no overlapping signals
    seen = {}
    for s in fr.signals:
        assert not s.is_little_endian, (fr.name, s.name)
        for b in motorola_bits(s):
            if b in seen:
                print("overlap in %s: %s and %s at bit %d" % (fr.name, seen[b], s.name, b)); bad += 1
            seen[b] = s.name

def frames(path):
    for line in open(path):
        ts, _, fd = line.split()
        cid, data = fd.split("#")
        yield float(ts.strip("()")), int(cid, 16), bytes.fromhex(data)

def decode(cid, data):
    return {k: v for k, v in db.frame_by_id(canmatrix.ArbitrationId(cid)).decode(data).items()}

def f32(x):
    return struct.unpack(">f", struct.pack(">f", float(x)))[0]

def same(value, cell):  # a decoded float against a CSV cell (%.7g, empty for NaN)
    if cell in ("", "nan"):
        return math.isnan(value)
    return "%.7g" % value == cell

def same9(value, cell):  # towsim's CSV: %.9g of the float sent, empty when not sent
    return "%.9g" % value == "%.9g" % f32(cell)

# outputs: every set against the advisory CSV, row by row
rows = list(csv.DictReader(open(t + "/adv.csv")))
# the set's frames, as the DBC names them (ADV_*): the set ends with the highest id
adv_ids = sorted(f.arbitration_id.id for f in db.frames if f.name.startswith("ADV_"))
sets, cur = [], {}
for _, cid, data in frames(t + "/sets.log"):
    cur[cid] = decode(cid, data)
    if cid == adv_ids[-1]:
        sets.append(cur); cur = {}
assert len(sets) == len(rows), (len(sets), len(rows))
flag_sigs = sorted((s for s in db.frame_by_id(canmatrix.ArbitrationId(203)).signals if s.name.startswith("flag_")),
                   key=lambda s: int(s.comment.split()[2].rstrip(":")))
col = {200: ("s_min", "s_min_m"), 201: ("s_max", "s_max_m"), 202: ("margin", "margin"), 204: ("v_min", "v_min_mps"),
       205: ("p_bowing", "p_b_s"), 206: ("p_pendulum", "p_a_s"), 207: ("zeta_bowing", "zeta_bowing"),
       208: ("zeta_bowing_lo", "zeta_bowing_lo"), 209: ("f_bowing", "f_bowing_hz")}
assert sorted(list(col) + [203]) == adv_ids, adv_ids
for s, r in zip(sets, rows):
    ok = all(same(s[cid][sig].raw_value, r[c]) for cid, (sig, c) in col.items())
    st = s[203]
    flags = sum(int(st[x.name].raw_value) << k for k, x in enumerate(flag_sigs))
    ok = ok and st["command"].named_value == r["command"] and "0x%06x" % flags == r["flags"]
    ok = ok and len({s[c]["message_code"].raw_value for c in s}) == 1 and len(s) == len(adv_ids)
    if not ok:
        bad += 1
        if bad < 4: print("set differs:", {c: {k: v.raw_value for k, v in s[c].items()} for c in s}, r)
# inputs: decoded against towsim's CSV, row k = the k-th time stamp
rows = list(csv.DictReader(open(t + "/in.csv")))
sig_col = {316: ("tas", "tas_mps"), 1800: ("cable_length", "cable_m"), 326: ("p_static", "p_static_hpa"),
           324: ("sat", "sat_k"), 1070: ("radio_height", "radio_height_m"), 1801: ("cable_tension", "tension_n"),
           1802: ("payout_rate", "payout_rate_mps")}
n, k, last = 0, -1, None
for ts, cid, data in frames(t + "/in.log"):
    if ts != last:
        k += 1; last = ts
    d = decode(cid, data)
    sig, c = sig_col[cid]
    if not same9(d[sig].raw_value, rows[k][c]) or d["data_type"].named_value != "FLOAT":
        bad += 1
        if bad < 8: print("input differs:", cid, d[sig].raw_value, rows[k][c])
    n += 1
# cycle times: the DBC's against the example log's median interval per input
times = collections.defaultdict(list)
for ts, cid, _ in frames(example):
    times[cid].append(ts)
for cid, ts in times.items():
    dt = sorted(b - a for a, b in zip(ts, ts[1:]))[len(ts) // 2]
    want = db.frame_by_id(canmatrix.ArbitrationId(cid)).cycle_time
    if round(dt * 1000) != want:
        print("frame %d: the example log sends every %.0f ms, the DBC says %d" % (cid, dt * 1000, want)); bad += 1
print("canmatrix%s: %d advisory sets (%d frames) and %d input frames decoded; %d frames, no overlapping "
      "signals, input cycles as the example log; %d differ"
      % ("", len(sets), len(adv_ids) * len(sets), n, len(db.frames), bad))
sys.exit(1 if bad else 0)
PY
# canmatrix says which of its optional formats it lacks: not ours
grep -v "is not supported$" "$t/out"
exit $rc
