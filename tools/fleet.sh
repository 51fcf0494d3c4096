#!/bin/sh
# fleet.sh - fleet analysis with existing tools (README: Fleet analysis):
# towreplay over many flight logs, run by GNU parallel (its -S spreads the
# same run over several machines by ssh), every --summary-json loaded into
# one SQLite database (one row per sortie) by the sqlite3 shell, then plain
# SQL (tools/fleet.sql holds the chief pilot's questions).
#
#   tools/fleet.sh [-j JOBS] [-S HOSTS] [-d DB] [-o DIR] MANIFEST
#
# MANIFEST: one sortie a line, "LOG CONFIG" (a log in any format towreplay
# reads, the body's configuration); '#' comments. DB (default fleet.db)
# gains or replaces a row per log; DIR (default fleet-summaries) keeps the
# JSON summaries and parallel's job log (DIR/joblog: when each ran, where,
# its exit code). A log towreplay cannot read is reported and has no row
# (exit 1 after all are done); one with malformed records has its row
# (malformed counts them).
# Environment: TOWREPLAY (default build/bin/towreplay, else towreplay on PATH).
set -eu
jobs=0; hosts=""; db=fleet.db; dir=fleet-summaries
while getopts j:S:d:o:h o; do
    case $o in
    j) jobs=$OPTARG ;; S) hosts=$OPTARG ;; d) db=$OPTARG ;; o) dir=$OPTARG ;;
    h) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "usage: tools/fleet.sh [-j JOBS] [-S HOSTS] [-d DB] [-o DIR] MANIFEST" >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "usage: tools/fleet.sh [-j JOBS] [-S HOSTS] [-d DB] [-o DIR] MANIFEST" >&2; exit 2; }
manifest=$1
tr=${TOWREPLAY:-build/bin/towreplay}
[ -x "$tr" ] || tr=$(command -v towreplay) || { echo "fleet.sh: no towreplay (make, or set TOWREPLAY)" >&2; exit 2; }
command -v parallel >/dev/null || { echo "fleet.sh: GNU parallel is not installed (apt-get install parallel)" >&2; exit 2; }
command -v sqlite3 >/dev/null || { echo "fleet.sh: sqlite3 is not installed (apt-get install sqlite3)" >&2; exit 2; }
mkdir -p "$dir"
# one job a sortie: its summary as DIR/N.json (N the manifest's sortie number)
jflag=""; [ "$jobs" -gt 0 ] && jflag="-j $jobs"
sflag=""; [ -n "$hosts" ] && sflag="-S $hosts --transferfile {1} --transferfile {2} --return $dir/{#}.json --cleanup"
rc=0
# shellcheck disable=SC2086
grep -v '^[[:space:]]*\(#\|$\)' "$manifest" |
    parallel --colsep '[[:space:]]+' $jflag $sflag --joblog "$dir/joblog" --halt never \
        "$tr" --config {2} -o /dev/null --summary-json "$dir/{#}.json" {1} '2>' "$dir/{#}.err" || rc=1
# every summary into the database, one row per log (the JSON keys: README)
sqlite3 "$db" <<SQL
CREATE TABLE IF NOT EXISTS sorties (
    log TEXT PRIMARY KEY, body TEXT, format TEXT, config TEXT, config_sha256 TEXT, exit_code INTEGER,
    first_time_s REAL, last_time_s REAL, month TEXT, duration_s REAL, evaluations INTEGER,
    invalid_s REAL, pay_out_s REAL, hold_s REAL, reel_in_s REAL, no_safe_range_s REAL,
    worst_margin REAL, worst_margin_t_s REAL, time_outside_s REAL, first_outside_t_s REAL,
    records INTEGER, malformed INTEGER, not_ours INTEGER, message_codes_lost INTEGER,
    foreign_nodes INTEGER, bit_failed INTEGER, summary TEXT);
INSERT OR REPLACE INTO sorties
SELECT j->>'log', j->>'body', j->>'format', j->>'config', j->>'config_sha256', j->>'exit_code',
       j->>'first_time_s', j->>'last_time_s', strftime('%Y-%m', j->>'first_time_s', 'unixepoch'),
       j->>'duration_s', j->>'evaluations',
       j->>'\$.time_in_s.INVALID', j->>'\$.time_in_s.PAY_OUT', j->>'\$.time_in_s.HOLD',
       j->>'\$.time_in_s.REEL_IN', j->>'\$.time_in_s.NO_SAFE_RANGE',
       j->>'worst_margin', j->>'worst_margin_t_s', j->>'time_outside_s', j->>'first_outside_t_s',
       j->>'\$.counters.records', j->>'\$.counters.malformed', j->>'\$.counters.not_ours',
       j->>'\$.counters.message_codes_lost', json_array_length(j, '\$.foreign_nodes'),
       j->>'bit_failed', j
FROM (SELECT CAST(data AS TEXT) AS j FROM fsdir('$dir') WHERE name GLOB '*.json' AND json_valid(data));
SQL
n=$(sqlite3 "$db" "SELECT count(*) FROM sorties")
failed=$(awk 'NR > 1 && $7 != 0' "$dir/joblog" | wc -l)
echo "fleet.sh: $(grep -vc '^[[:space:]]*\(#\|$\)' "$manifest") sorties, $failed failed; $n rows in $db"
[ "$failed" -eq 0 ] || awk 'NR > 1 && $7 != 0 { print "  failed: " $0 }' "$dir/joblog" >&2
exit $rc
