#!/bin/sh
# t_fleet.sh BUILD - the fleet recipe (tools/fleet.sh) on 200 generated
# sorties: GNU parallel runs towreplay over them with both cores, sqlite3
# loads the 200 summaries, and tools/fleet.sql's first query lists exactly
# the sorties whose scenario took the cable outside the band; the other
# two agree with the scenarios (body, month, NO_SAFE_RANGE).
set -u
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# sortie i: month 1 + i % 12 of 2026; every 7th (i % 7 == 3) reels in to
# 20 m for a minute (outside the band); every 10th (i % 10 == 5) flies low
# over high ground (no safe range, so outside too); odd ones with the
# load-cell config, even ones with the example's
: > "$t/manifest"; : > "$t/outside"
for i in $(seq 0 199); do
    m=$((i % 12)); start=$(date -u -d "2026-$(printf %02d $((m + 1)))-10 08:00:00" +%s)
    cable="0 150 300 150"; alt="0 900 300 900"
    [ $((i % 7)) -eq 3 ] && { cable="0 150 100 150 120 20 160 20 180 150"; echo "$t/s$i.log" >> "$t/outside"; }
    # no safe range is outside the band too: no length is inside an empty one
    [ $((i % 10)) -eq 5 ] && { alt="0 900 100 900 130 320 200 320 230 900"; echo "$t/s$i.log" >> "$t/outside"; }
    printf 'duration_s 300\nframe_rate_hz 5\nstart_epoch_s %s\ntas_mps 0 45 300 45\ncable_m %s\naltitude_m %s\nterrain_m 0 100 100 100 130 250 200 250 230 100\n' \
        "$start" "$cable" "$alt" > "$t/s$i.scn"
    "$B/bin/towsim" "$t/s$i.scn" --config examples/sortie.ini --candump "$t/s$i.log" 2>/dev/null || fail "towsim $i"
    cfg=examples/sortie.ini; [ $((i % 2)) -eq 1 ] && cfg=examples/loadcell.ini
    echo "$t/s$i.log $cfg" >> "$t/manifest"
done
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
