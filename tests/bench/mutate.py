#!/usr/bin/env python3
"""Mutation testing of firmware/ (issue 15; `make mutate`, not in make test).

Debian has no mutation tool for C, so this is a small one. For each file it
makes mutants, one change each, outside comments, strings and preprocessor
lines:
  ROR  a comparison changed: < <= > >= == != into a neighbour
  LCR  && <-> ||
  AOR  binary + <-> -, * <-> /
  CRP  a constant changed: an integer n -> n + 1, a float x -> 1.5 x (0 -> 1)
  SDL  a statement deleted: a line that is one assignment or call
A sample of at most --per-file mutants a file (seeded, so the same run gives
the same mutants). Each mutant is built in a private copy of the source tree
(the unit tests relinked against it) and the unit tests run, fastest first;
the first failing test kills it. A mutant that does not compile is not
counted. Survivors are listed with their place, for review: an equivalent
mutant (one no test can tell apart) is explained in docs/measurements.md.

  tests/bench/mutate.py [--per-file N] [--jobs J] [--seed S] [--files a.c,b.c] [--out REPORT]
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

FILES = ["tow_advisor.c", "tow_frames.c", "tow_criteria.c", "tow_search.c", "tow_table.c"]
# the killers, fastest first (tests/run_all.sh runs the same binaries)
TESTS = ["test_paper", "test_config", "test_frames", "test_contracts", "test_candump", "test_advisor_edges", "test_criteria_edges", "test_logfmt",
         "test_advisor", "test_box", "test_table"]
TIMEOUT_S = 120

TOKEN = re.compile(r"(<=|>=|==|!=|&&|\|\||<<|>>|\+\+|--|\+=|-=|\*=|/=|->|[-+*/<>]|"
                   r"\b\d+\.\d*(?:[eE][-+]?\d+)?f\b|\b\d+(?:[eE][-+]?\d+)f\b|\b\d+u?\b)")
ROR = {"<": ["<=", ">"], "<=": ["<", ">"], ">": [">=", "<"], ">=": [">", "<"], "==": ["!="], "!=": ["=="]}


def mask(src):
    """the source with comments, strings, chars and preprocessor lines blanked (same length)"""
    out = list(src)
    i, n = 0, len(src)
    line_start = True
    while i < n:
        c = src[i]
        if line_start and src[i:].lstrip(" \t").startswith("#"):
            j = i
            while j < n and not (src[j] == "\n" and src[j - 1] != "\\"):
                out[j] = " "
                j += 1
            i = j
            continue
        line_start = c == "\n"
        if src.startswith("/*", i):
            j = src.index("*/", i) + 2
            for k in range(i, j):
                if out[k] != "\n":
                    out[k] = " "
            i = j
        elif src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
            for k in range(i, j):
                out[k] = " "
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and src[j] != c:
                j += 2 if src[j] == "\\" else 1
            for k in range(i, min(j + 1, n)):
                out[k] = " "
            i = j + 1
        else:
            i += 1
    return "".join(out)


def mutants(src):
    m = mask(src)
    found = []
    for t in TOKEN.finditer(m):
        tok, a, b = t.group(0), t.start(), t.end()
        prev = m[:a].rstrip()[-1:] if m[:a].rstrip() else ""
        if tok in ROR:
            # a template's or an #include's angle brackets never reach here (masked)
            for r in ROR[tok]:
                found.append(("ROR", a, b, r))
        elif tok == "&&":
            found.append(("LCR", a, b, "||"))
        elif tok == "||":
            found.append(("LCR", a, b, "&&"))
        elif tok in "+-*/" and len(tok) == 1:
            if not (prev.isalnum() or prev in ")]_"):
                continue  # unary
            pw = re.search(r"(\w+)\s*$", m[:a])
            if tok == "*" and pw and (pw.group(1).endswith("_t") or pw.group(1) in (
                    "float", "double", "char", "void", "bool", "int", "const", "unsigned")):
                continue  # a pointer declarator, not a product
            found.append(("AOR", a, b, {"+": "-", "-": "+", "*": "/", "/": "*"}[tok]))
        elif tok[0].isdigit():
            if m[max(0, a - 1)] in "[" or re.match(r"\s*\]", m[b:]):
                continue  # array sizes: a compile error or a buffer overrun, not a test of the tests
            if tok.endswith("f"):
                v = float(tok[:-1])
                nv = "1.0f" if v == 0.0 else "%.9gf" % (v * 1.5)
                if "." not in nv and "e" not in nv:
                    nv = nv[:-1] + ".0f"
                found.append(("CRP", a, b, nv))
            else:
                u = tok.endswith("u")
                v = int(tok.rstrip("u"))
                found.append(("CRP", a, b, str(v + 1) + ("u" if u else "")))
    # statement deletion: one assignment or call on its own line, not a declaration
    pos = 0
    for line in m.split("\n"):
        s = line.strip()
        if (re.match(r"^[\w\->.\[\]]+\s*(=|\+=|-=|\|=|&=|\*=)\s*[^=].*;$", s) or re.match(r"^\w+\(.*\);$", s)) \
                and not re.match(r"^(const\s+)?(float|int32_t|uint32_t|uint8_t|bool|tow_\w+_t)\b", s) \
                and not s.startswith("return"):
            a = pos + line.index(s)
            found.append(("SDL", a, a + len(s), "/* deleted */;"))
        pos += len(line) + 1
    return found


def line_of(src, a):
    return src.count("\n", 0, a) + 1


def run(cmd, cwd, timeout):
    try:
        r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=timeout)
        return r.returncode
    except subprocess.TimeoutExpired:
        return "timeout"


def worker_tree(root, k):
    d = tempfile.mkdtemp(prefix="tow-mutate-%d-" % k)
    subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True, capture_output=True)
    files = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True, capture_output=True).stdout
    for f in files.decode().split("\0"):
        if not f:
            continue
        os.makedirs(os.path.join(d, os.path.dirname(f)), exist_ok=True)
        shutil.copy2(os.path.join(root, f), os.path.join(d, f))
    targets = ["build/tests/" + t for t in TESTS]
    if run(["make", "-s", "-j1"] + targets, d, 1800) != 0:
        raise SystemExit("mutate: the unmutated tree does not build in " + d)
    for t in TESTS:
        if run(["build/tests/" + t], d, TIMEOUT_S) != 0:
            raise SystemExit("mutate: %s fails without a mutant" % t)
    return d


def try_mutant(tree, rel, src, mu):
    kind, a, b, rep = mu
    path = os.path.join(tree, "firmware", rel)
    with open(path, "w") as f:
        f.write(src[:a] + rep + src[b:])
    try:
        targets = ["build/tests/" + t for t in TESTS]
        if run(["make", "-s", "-j1"] + targets, tree, 600) != 0:
            return "invalid", None
        for t in TESTS:
            rc = run(["build/tests/" + t], tree, TIMEOUT_S)
            if rc != 0:
                return "killed", t if rc != "timeout" else t + " (timeout)"
        return "survived", None
    finally:
        with open(path, "w") as f:
            f.write(src)
        os.utime(path, None)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--per-file", type=int, default=60)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=15)
    ap.add_argument("--files", default=",".join(FILES))
    ap.add_argument("--out", default="build/mutate.txt")
    ap.add_argument("--tests", default=",".join(TESTS), help="the killers, in order (default: all unit tests)")
    a = ap.parse_args()
    TESTS[:] = a.tests.split(",")
    root = subprocess.run(["git", "rev-parse", "--show-toplevel"], capture_output=True, check=True,
                          text=True).stdout.strip()
    rng = random.Random(a.seed)
    work = []
    for rel in a.files.split(","):
        src = open(os.path.join(root, "firmware", rel)).read()
        ms = mutants(src)
        pick = ms if len(ms) <= a.per_file else rng.sample(ms, a.per_file)
        pick.sort(key=lambda x: x[1])
        work += [(rel, src, mu) for mu in pick]
        print("%s: %d mutants possible, %d taken" % (rel, len(ms), len(pick)), flush=True)
    t0 = time.time()
    trees = [worker_tree(root, k) for k in range(a.jobs)]
    print("trees built in %.0f s; %d mutants on %d workers" % (time.time() - t0, len(work), a.jobs), flush=True)
    results = []
    chunks = [work[k::a.jobs] for k in range(a.jobs)]

    def go(k):
        out = []
        for rel, src, mu in chunks[k]:
            st, by = try_mutant(trees[k], rel, src, mu)
            out.append((rel, src, mu, st, by))
            print("  %-14s %4d %s %-9s %s" % (rel, line_of(src, mu[1]), mu[0], st, by or ""), flush=True)
        return out

    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for r in ex.map(go, range(a.jobs)):
            results += r
    for d in trees:
        shutil.rmtree(d, ignore_errors=True)
    lines = ["mutation testing of firmware/ (tests/bench/mutate.py --per-file %d --seed %d), %s; killers: %s" %
             (a.per_file, a.seed, time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), " ".join(TESTS)),
             "%-16s %7s %7s %8s %7s %7s" % ("file", "mutants", "killed", "survived", "invalid", "score")]
    tot = [0, 0, 0]
    for rel in a.files.split(","):
        rs = [r for r in results if r[0] == rel]
        k = sum(1 for r in rs if r[3] == "killed")
        s = sum(1 for r in rs if r[3] == "survived")
        i = sum(1 for r in rs if r[3] == "invalid")
        tot[0] += k
        tot[1] += s
        tot[2] += i
        lines.append("%-16s %7d %7d %8d %7d %6.1f%%" % (rel, k + s, k, s, i, 100.0 * k / max(1, k + s)))
    lines.append("%-16s %7d %7d %8d %7d %6.1f%%" % ("all", tot[0] + tot[1], tot[0], tot[1], tot[2],
                                                   100.0 * tot[0] / max(1, tot[0] + tot[1])))
    lines.append("survivors:")
    for rel, src, mu, st, by in sorted(results, key=lambda r: (r[0], r[2][1])):
        if st == "survived":
            a0, b0 = mu[1], mu[2]
            ln = line_of(src, a0)
            text = src.split("\n")[ln - 1].strip()
            lines.append("  %s:%d %s '%s' -> '%s'   %s" % (rel, ln, mu[0], src[a0:b0][:40], mu[3], text[:90]))
    rep = "\n".join(lines) + "\n"
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    open(a.out, "w").write(rep)
    sys.stdout.write(rep)


if __name__ == "__main__":
    main()
