#!/usr/bin/python3
"""towid_check.py TRUTH JSON... - towid's answers against the truth of
imu_log's logs (text: t0 t1 name f zeta per line) or of towsim --fly's
(JSON: each segment's "modes"): per log the verdict, and per segment whether each
identified named mode's 90 % interval holds the true damping of that mode.
Prints one line per log ("verdict KEY bowing HIT/N ...") and, last, the
totals: "logs N verdicts {key: count} drag_laws {law: count} bowing
found F of N covered H ..." over the ambient segments (the ones the
verdict weighs; drag_laws: the verdict's drag law, "quasi-static" or
"full", where it names a model; "none" where it does not), then "decays:
bowing found F covered H ..." for the free decays' modes."""
import json
import sys


def read_truth(path):
    """{(t0, t1): {name: (f_hz, zeta)}} from either truth format"""
    truth = {}
    text = open(path).read()
    if text.lstrip().startswith("{"):
        for seg in json.loads(text)["segments"]:
            truth[(seg["t0_s"], seg["t1_s"])] = {m["name"]: (m["f_hz"], m["zeta"]) for m in seg["modes"]}
        return truth
    for line in text.splitlines():
        t0, t1, name, f, z = line.split()
        truth.setdefault((float(t0), float(t1)), {})[name] = (float(f), float(z))
    return truth


def main():
    pairs = sys.argv[1:]
    if len(pairs) % 2:
        sys.exit("usage: towid_check.py TRUTH JSON [TRUTH JSON ...]")
    verdicts, laws, hit, found, segs = {}, {}, {}, {}, {}
    dhit, dfound = {}, {}
    for k in range(0, len(pairs), 2):
        truth = read_truth(pairs[k])
        doc = json.load(open(pairs[k + 1]))
        v = doc["verdict"]["model"]
        verdicts[v] = verdicts.get(v, 0) + 1
        law = doc["verdict"]["drag_law"] or "none"
        laws[law] = laws.get(law, 0) + 1
        for seg in doc["segments"]:
            # the truth segment this one lies in
            span = [key for key in truth if key[0] - 1 <= seg["t0_s"] and seg["t1_s"] <= key[1] + 1]
            if not span:
                continue
            modes = truth[span[0]]
            decay = seg["kind"] == "decay"
            for name in modes:
                segs[name] = segs.get(name, 0) + (not decay)
            f, h = (dfound, dhit) if decay else (found, hit)
            for m in seg["modes"]:
                if m["name"] not in modes or m["status"] == "not enough data" or m["zeta_lo"] is None:
                    continue
                z = modes[m["name"]][1]
                f[m["name"]] = f.get(m["name"], 0) + 1
                h[m["name"]] = h.get(m["name"], 0) + (m["zeta_lo"] <= z <= m["zeta_hi"])
        print("%s: verdict %s" % (pairs[k + 1], v))
    names = sorted(segs)
    print("logs %d verdicts %s drag_laws %s %s" % (len(pairs) // 2, json.dumps(verdicts, sort_keys=True),
          json.dumps(laws, sort_keys=True),
          " ".join("%s found %d of %d covered %d" % (n, found.get(n, 0), segs[n], hit.get(n, 0)) for n in names)))
    print("decays: " + (" ".join("%s found %d covered %d" % (n, dfound[n], dhit.get(n, 0)) for n in sorted(dfound))
                        or "no mode measured"))


main()
