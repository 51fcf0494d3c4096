#!/bin/sh
# test_fleet.sh BUILD - the fleet recipe (tools/fleet.sh) on 200 generated
# sorties: GNU parallel runs towreplay over them with both cores, sqlite3
# loads the 200 summaries, and tools/fleet.sql's first query lists exactly
# the sorties whose scenario took the cable outside the band; the other
# two agree with the scenarios (body, month, NO_SAFE_RANGE).
set -u
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
sh tests/host/fleet_sorties.sh "$B" "$t" 200 || exit 1
# both cores: parallel's job log shows jobs running at the same time
TOWREPLAY=$B/bin/towreplay sh tools/fleet.sh -j 2 -d "$t/fleet.db" -o "$t/sum" "$t/manifest" > "$t/out" 2>&1 || { cat "$t/out"; fail "fleet.sh"; }
cat "$t/out"
rows=$(sqlite3 "$t/fleet.db" "SELECT count(*) FROM sorties")
[ "$rows" -eq 200 ] || fail "$rows rows, not 200"
sqlite3 "$t/fleet.db" < tools/fleet.sql > /dev/null || fail "fleet.sql"
sqlite3 "$t/fleet.db" "SELECT log FROM sorties WHERE time_outside_s > 0 ORDER BY log" > "$t/got"
sort -u "$t/outside" > "$t/want"
cmp -s "$t/got" "$t/want" || { diff "$t/want" "$t/got" | head; fail "query 1 is not the scenarios' outside sorties"; }
echo "  query 1: $(wc -l < "$t/got") sorties outside the band, exactly the $(wc -l < "$t/want") the scenarios put there"
nsr=$(sqlite3 "$t/fleet.db" "SELECT count(*) FROM sorties WHERE no_safe_range_s > 0")
[ "$nsr" -eq 20 ] || fail "$nsr sorties with NO_SAFE_RANGE, the scenarios have 20"
months=$(sqlite3 "$t/fleet.db" "SELECT count(DISTINCT month) FROM sorties")
[ "$months" -eq 12 ] || fail "$months months"
bodies=$(sqlite3 "$t/fleet.db" "SELECT count(DISTINCT config_sha256) FROM sorties")
[ "$bodies" -eq 2 ] || fail "$bodies configurations"
echo "  query 3: $nsr sorties with NO_SAFE_RANGE over $months months; query 2 over $bodies configurations"
# concurrency from the job log: the most jobs whose [start, start + runtime) overlap
/usr/bin/python3 - "$t/sum/joblog" <<'PY' || exit 1
import sys
ev = []
for l in open(sys.argv[1]).readlines()[1:]:
    f = l.split("\t")
    s, d = float(f[2]), float(f[3])
    ev += [(s, 1), (s + d, -1)]
cur = most = 0
for _, k in sorted(ev, key=lambda e: (e[0], e[1])):
    cur += k
    most = max(most, cur)
print("  parallel ran up to %d jobs at once (of %d)" % (most, len(ev) // 2))
sys.exit(0 if most >= 2 else 1)
PY
