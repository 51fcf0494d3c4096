#!/bin/sh
# fleet.sh - fleet analysis with existing tools (docs/fleet.md):
# towreplay over many flight logs, run by GNU parallel (its -S spreads the
# same run over several machines by ssh), every --summary-json loaded into
# one SQLite database (one row per sortie) by the sqlite3 shell, then plain
# SQL (tools/fleet.sql holds the chief pilot's questions, tools/fleet_id.sql the
# pooled identification).
#
#   tools/fleet.sh [-j JOBS] [-S HOSTS] [-d DB] [-o DIR] MANIFEST
#
# MANIFEST: one sortie a line, "LOG CONFIG" (a log in any format towreplay
# reads, the body's configuration); '#' comments. DB (default fleet.db)
# gains or replaces a row per log, keyed by the LOG the manifest gives;
# DIR (default fleet-summaries) keeps the JSON summaries (N.json, N the
# sortie's line among the manifest's sorties), towreplay's messages (N.err)
# and parallel's job log (DIR/joblog: when each ran, on which host, its
# exit code). A log towreplay cannot read is reported and has no row (exit
# 1 after all are done); one with malformed records has its row
# (malformed counts them).
# -S HOSTS: parallel's sshlogins ("2/user@host,host2"; ":" is this
# machine). Each job runs in a work dir of its own on its host
# (~/.towfleet-HOST-PID-N, removed after): the log and the config are copied
# there by rsync, the summary and messages copied back. Each host needs
# towreplay (the package) and rsync; the ssh command is $PARALLEL_SSH's
# (parallel's own variable: a config file, keys).
# Each sortie is also identified by towid (docs/identification.md): its
# JSON is DIR/N.id.json, its messages DIR/N.id.err, and the database gains
# table identified (one row per sortie: the verdict) and table modes (one
# row per measured mode); tools/fleet_id.sql pools them per body and
# airspeed band. -n: no identification.
# Environment: TOWREPLAY (default build/bin/towreplay, else towreplay on
# PATH; with -S, towreplay on each host's PATH unless this is set); TOWID
# the same for towid.
set -eu
jobs=0; hosts=""; db=fleet.db; dir=fleet-summaries; ident=1
usage="usage: tools/fleet.sh [-j JOBS] [-S HOSTS] [-d DB] [-o DIR] [-n] MANIFEST"
while getopts j:S:d:o:nh o; do
    case $o in
    j) jobs=$OPTARG ;; S) hosts=$OPTARG ;; d) db=$OPTARG ;; o) dir=$OPTARG ;; n) ident= ;;
    h) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
    *) echo "$usage" >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "$usage" >&2; exit 2; }
manifest=$1
[ "$dir" = / ] || dir=${dir%/}
if [ -n "$hosts" ]; then
    tr=${TOWREPLAY:-towreplay}; ti=${TOWID:-towid}
else
    tr=${TOWREPLAY:-build/bin/towreplay}
    [ -x "$tr" ] || tr=$(command -v towreplay) || { echo "fleet.sh: no towreplay (make, or set TOWREPLAY)" >&2; exit 2; }
    ti=${TOWID:-build/bin/towid}
    [ -z "$ident" ] || [ -x "$ti" ] || ti=$(command -v towid) ||
        { echo "fleet.sh: no towid (make, or set TOWID; -n: no identification)" >&2; exit 2; }
fi
command -v parallel >/dev/null || { echo "fleet.sh: GNU parallel is not installed (apt-get install parallel)" >&2; exit 2; }
command -v sqlite3 >/dev/null || { echo "fleet.sh: sqlite3 is not installed (apt-get install sqlite3)" >&2; exit 2; }
[ -z "$hosts" ] || command -v rsync >/dev/null || { echo "fleet.sh: -S needs rsync (apt-get install rsync)" >&2; exit 2; }
mkdir -p "$dir"
# the manifest's sorties, numbered as parallel numbers its jobs ({#}); this
# run's summaries replace any of the same numbers from an earlier run
grep -v '^[[:space:]]*\(#\|$\)' "$manifest" > "$dir/manifest"
n=0
while read -r log cfg rest; do
    n=$((n + 1))
    rm -f "$dir/$n.json" "$dir/$n.err" "$dir/$n.id.json" "$dir/$n.id.err"
    if [ -n "$hosts" ] && [ "$(basename -- "$log")" = "$(basename -- "$cfg")" ]; then
        echo "fleet.sh: $manifest: sortie $n: with -S the log and the config need different file names" >&2; exit 2
    fi
done < "$dir/manifest"
[ "$n" -gt 0 ] || { echo "fleet.sh: $manifest: no sorties" >&2; exit 2; }
# parallel's arguments; with -S each job runs in a work dir of its own: the
# log and the config go there by their file names (rsync's /./), the
# outputs come back to DIR/N.*, --cleanup removes them and the emptied dir.
# The dir sits directly in the login dir, not under parallel's own "--wd
# ..." (~/.parallel/tmp/...): there one job's cleanup removes the emptied
# ~/.parallel while the next job's mkdir -p creates its dir under it, and
# that job fails ("mkdir: cannot create directory './.parallel/tmp'")
set -- --colsep '[[:space:]]+' --joblog "$dir/joblog" --halt never
[ "$jobs" -gt 0 ] && set -- "$@" -j "$jobs"
if [ -n "$hosts" ]; then
    set -- "$@" -S "$hosts" --wd ".towfleet-$(hostname)-$$-{#}" --cleanup --transferfile '{1//}/./{1/}' --transferfile '{2//}/./{2/}' \
        --return "$dir/./{#}.json" --return "$dir/./{#}.err"
    [ -z "$ident" ] || set -- "$@" --return "$dir/./{#}.id.json" --return "$dir/./{#}.id.err"
    out=; log_arg='{1/}'; cfg_arg='{2/}'
else
    out=$dir/; log_arg='{1}'; cfg_arg='{2}'
fi
rc=0
# one job a sortie: towreplay, then towid; the job fails when either does,
# and leaves every file -S returns (an empty N.id.json is not loaded)
if [ -n "$ident" ]; then
    set -- "$@" "$tr" --config "$cfg_arg" -o /dev/null --summary-json "$out{#}.json" "$log_arg" '2>' "$out{#}.err" \
        ';' 'r=$?;' "$ti" --config "$cfg_arg" --json "$out{#}.id.json" "$log_arg" '>' /dev/null '2>' "$out{#}.id.err" \
        '||' 'r=1;' '[' -f "$out{#}.id.json" ']' '||' ':' '>' "$out{#}.id.json;" 'exit' '$r'
else
    set -- "$@" "$tr" --config "$cfg_arg" -o /dev/null --summary-json "$out{#}.json" "$log_arg" '2>' "$out{#}.err"
fi
parallel "$@" < "$dir/manifest" || rc=1
# every summary into the database, one row per log (the JSON keys: docs/interface.md)
# the manifest as SQL rows (n, log, config); quotes doubled
man_sql=$(awk '{ gsub(/\047/, "\047\047"); printf "(%d, \047%s\047, \047%s\047),", NR, $1, $2 }' "$dir/manifest" | sed 's/,$//')
# the identifications (unless -n), loaded in the same sqlite3 run: a row per
# sortie (the verdict) and a row per measured mode (docs/fleet.md)
id_sql=
[ -z "$ident" ] || id_sql=$(cat <<SQL
CREATE TEMP TABLE f AS SELECT m.log AS log, CAST(data AS TEXT) AS j FROM manifest m
    JOIN fsdir('$dir') ON name = '$dir/' || m.n || '.id.json' WHERE json_valid(data);
CREATE TABLE IF NOT EXISTS identified (log TEXT PRIMARY KEY, verdict TEXT, segments INTEGER, modes INTEGER,
    chi2 TEXT, result TEXT);
CREATE TABLE IF NOT EXISTS modes (log TEXT, segment INTEGER, t0_s REAL, t1_s REAL, kind TEXT, cable_m REAL,
    tas_mps REAL, rho_kgm3 REAL, segment_status TEXT, name TEXT, f_hz REAL, f_lo_hz REAL, f_hi_hz REAL, zeta REAL,
    zeta_lo REAL, zeta_hi REAL, zeta_floor_cov REAL, cycles REAL, status TEXT, paper_zeta REAL,
    lumped_quasi_static_zeta REAL, lumped_full_drag_zeta REAL, heavy_wire_zeta REAL, heavy_wire_full_drag_zeta REAL);
DELETE FROM modes WHERE log IN (SELECT log FROM f);
INSERT OR REPLACE INTO identified
SELECT log, j->>'\$.verdict.model', json_array_length(j, '\$.segments'),
       (SELECT count(*) FROM json_each(j, '\$.segments') s, json_each(s.value, '\$.modes')), j->'\$.verdict.chi2', j
FROM f;
INSERT INTO modes
SELECT f.log, s.key + 1, s.value->>'t0_s', s.value->>'t1_s', s.value->>'kind', s.value->>'cable_m',
       s.value->>'tas_mps', s.value->>'rho_kgm3', s.value->>'status', md.value->>'name', md.value->>'f_hz',
       md.value->>'f_lo_hz', md.value->>'f_hi_hz', md.value->>'zeta', md.value->>'zeta_lo', md.value->>'zeta_hi',
       md.value->>'zeta_floor_cov', md.value->>'cycles', md.value->>'status',
       md.value->>'\$.predicted.paper.zeta', md.value->>'\$.predicted.lumped_quasi_static.zeta',
       md.value->>'\$.predicted.lumped_full_drag.zeta', md.value->>'\$.predicted.heavy_wire.zeta',
       md.value->>'\$.predicted.heavy_wire_full_drag.zeta'
FROM f, json_each(f.j, '\$.segments') s, json_each(s.value, '\$.modes') md;
SQL
)
# a database whose table modes predates the full-drag heavy wire gains its column
if [ -n "$ident" ] && [ -f "$db" ] && [ "$(sqlite3 "$db" "SELECT count(*) > 0 AND sum(name = 'heavy_wire_full_drag_zeta') = 0
        FROM pragma_table_info('modes')")" = 1 ]; then
    sqlite3 "$db" "ALTER TABLE modes ADD COLUMN heavy_wire_full_drag_zeta REAL"
fi
sqlite3 "$db" <<SQL
CREATE TEMP TABLE manifest (n INTEGER PRIMARY KEY, log TEXT, config TEXT);
INSERT INTO manifest VALUES $man_sql;
CREATE TABLE IF NOT EXISTS sorties (
    log TEXT PRIMARY KEY, body TEXT, format TEXT, config TEXT, config_sha256 TEXT, exit_code INTEGER,
    first_time_s REAL, last_time_s REAL, month TEXT, duration_s REAL, evaluations INTEGER,
    invalid_s REAL, pay_out_s REAL, hold_s REAL, reel_in_s REAL, no_safe_range_s REAL,
    worst_margin REAL, worst_margin_t_s REAL, time_outside_s REAL, first_outside_t_s REAL,
    records INTEGER, malformed INTEGER, not_ours INTEGER, message_codes_lost INTEGER,
    foreign_nodes INTEGER, bit_failed INTEGER, summary TEXT);
INSERT OR REPLACE INTO sorties
SELECT m.log, j->>'body', j->>'format', m.config, j->>'config_sha256', j->>'exit_code',
       j->>'first_time_s', j->>'last_time_s', strftime('%Y-%m', j->>'first_time_s', 'unixepoch'),
       j->>'duration_s', j->>'evaluations',
       j->>'\$.time_in_s.INVALID', j->>'\$.time_in_s.PAY_OUT', j->>'\$.time_in_s.HOLD',
       j->>'\$.time_in_s.REEL_IN', j->>'\$.time_in_s.NO_SAFE_RANGE',
       j->>'worst_margin', j->>'worst_margin_t_s', j->>'time_outside_s', j->>'first_outside_t_s',
       j->>'\$.counters.records', j->>'\$.counters.malformed', j->>'\$.counters.not_ours',
       j->>'\$.counters.message_codes_lost', json_array_length(j, '\$.foreign_nodes'),
       j->>'bit_failed', j
FROM manifest m JOIN (SELECT CAST(data AS TEXT) AS j, name FROM fsdir('$dir') WHERE name GLOB '*.json' AND json_valid(data)) f
     ON f.name = '$dir/' || m.n || '.json';
$id_sql
SQL
failed=$(awk 'NR > 1 && $7 != 0' "$dir/joblog" | wc -l)
echo "fleet.sh: $n sorties, $failed failed; $(sqlite3 "$db" "SELECT count(*) FROM sorties") rows in $db"
[ "$failed" -eq 0 ] || awk 'NR > 1 && $7 != 0 { print "  failed: " $0 }' "$dir/joblog" >&2
exit $rc
