#!/bin/sh
# coverage.sh BUILD - run the unit tests of a --coverage build, then gcov
# line and branch coverage of every firmware/ file, and the total.
B=${1:-build-cov}
[ -n "${TEST_NAMES:-}" ] || { echo "coverage.sh: TEST_NAMES not set (run it through make coverage)"; exit 2; }
for t in $TEST_NAMES; do "$B/tests/$t" > /dev/null 2>&1 || { echo "$t failed"; exit 1; }; done
# the host programs exercise firmware/ too (replay, sim): count them as well
sh tests/host/test_replay_errors.sh "$B" > /dev/null 2>&1
sh tests/host/test_replay_equiv.sh "$B" > /dev/null 2>&1
cd "$B/firmware" || exit 1
printf '%-22s %8s %8s %10s %10s\n' file lines covered branches taken
tl=0; tc=0; tb=0; tt=0
for src in ../../firmware/*.c; do
    f=$(basename "$src")
    [ "$f" = tow_wire_table.c ] && continue
    out=$(gcov -b -n -o . "$src" 2>/dev/null | sed -n "/File '.*firmware\/$f'/,/^$/p")
    lp=$(printf '%s\n' "$out" | sed -n 's/Lines executed:\([0-9.]*\)% of \([0-9]*\)/\1 \2/p' | head -1)
    bp=$(printf '%s\n' "$out" | sed -n 's/Taken at least once:\([0-9.]*\)% of \([0-9]*\)/\1 \2/p' | head -1)
    set -- $lp $bp
    printf '%-22s %8s %7s%% %10s %9s%%\n' "$f" "$2" "$1" "${4:-0}" "${3:-0}"
    tl=$(awk -v a="$tl" -v b="$2" 'BEGIN{print a+b}'); tc=$(awk -v a="$tc" -v p="$1" -v n="$2" 'BEGIN{print a+p*n/100}')
    tb=$(awk -v a="$tb" -v b="${4:-0}" 'BEGIN{print a+b}'); tt=$(awk -v a="$tt" -v p="${3:-0}" -v n="${4:-0}" 'BEGIN{print a+p*n/100}')
done
awk -v tl="$tl" -v tc="$tc" -v tb="$tb" -v tt="$tt" 'BEGIN{printf "%-22s %8d %7.1f%% %10d %9.1f%%\n", "total", tl, 100*tc/tl, tb, 100*tt/tb}'
# what is not covered: every line with an untaken branch (lcov's branch data)
if command -v lcov >/dev/null 2>&1; then
    lcov --capture --rc lcov_branch_coverage=1 -d . -o cov.info -q 2>/dev/null
    python3 - cov.info <<'PY'
import collections, sys
cur = None; miss = collections.defaultdict(set)
for l in open(sys.argv[1]):
    if l.startswith("SF:"): cur = l[3:].strip()
    elif l.startswith("BRDA:"):
        ln, _, _, taken = l[5:].strip().split(",")
        if taken in ("-", "0") and "/firmware/" in cur and not cur.endswith(".h"): miss[cur].add(int(ln))
print("lines with an untaken branch (reasons: docs/development.md, docs/measurements.md):")
for f in sorted(miss):
    src = open(f).read().split("\n")
    for ln in sorted(miss[f]): print("  %s:%d  %s" % (f.split("/")[-1], ln, src[ln - 1].strip()[:90]))
PY
fi
