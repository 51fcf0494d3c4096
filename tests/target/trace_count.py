"""trace_count.py TRACE PAIR... - instructions between marker functions in a
qemu-system-arm -singlestep -d exec,nochain trace (one line per instruction
executed, its function's name last): for each PAIR "begin:end" (the
markers' names), the instructions from the begin marker's return to the end
marker's call, each time (the markers' own call and return, 2-3
instructions, are in the count). Prints per pair: times, min, median, mean,
max; as JSON with --json."""
import json
import statistics
import sys

path, pairs = sys.argv[1], [p.split(":") for p in sys.argv[2:] if not p.startswith("--")]
begins = {b: e for b, e in pairs}
ends = {e for _, e in pairs}
counts = {b: [] for b, _ in pairs}
cur = None  # the begin marker whose interval is open
n = 0
prev = None
with open(path, errors="replace") as f:
    for line in f:
        if not line.startswith("Trace "):
            continue
        sym = line.rsplit(" ", 1)[-1].strip()
        if sym in begins and prev != sym:
            cur, n = sym, 0
        elif cur and sym == begins[cur] and prev != sym:
            counts[cur].append(n)
            cur = None
        elif cur and sym != cur:
            n += 1
        prev = sym
out = {}
for b, e in pairs:
    c = counts[b]
    out[b] = {"times": len(c), "min": min(c), "median": statistics.median(c), "mean": round(statistics.mean(c), 1),
              "max": max(c)} if c else {"times": 0}
if "--json" in sys.argv:
    print(json.dumps(out))
else:
    for b, e in pairs:
        print("%s .. %s: %s" % (b, e, out[b]))
