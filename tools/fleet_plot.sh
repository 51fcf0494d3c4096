#!/bin/sh
# fleet_plot.sh - one damping-against-cable-length plot per body, pooled
# over every sortie of the body in a fleet database (tools/fleet.sh's
# tables modes and sorties; docs/fleet.md): the body's measured modes go
# to towid --plot-modes, which keeps those its own --plot keeps (named,
# with an interval, not "not enough data") and draws them over the
# models' curves for the body's configuration, a row of panels per
# airspeed.
#
#   tools/fleet_plot.sh [-d DB] [-o DIR]
#
# DB: default fleet.db. DIR (default fleet-plots) gains BODY.png for each
# body with identified sorties (BODY with every character but letters,
# digits, '.', '-' and '_' as '_'). The configuration is the file the
# sorties' manifest named, read from where this runs (run it where
# fleet.sh ran). A body whose sorties name configurations of different
# contents (config_sha256) is not plotted: one chart would mix two
# bodies' curves; it is reported, and the exit is 1, as for a body towid
# cannot plot (its message is passed on). Environment: TOWID (default
# build/bin/towid, else towid on PATH).
set -eu
db=fleet.db; dir=fleet-plots
usage="usage: tools/fleet_plot.sh [-d DB] [-o DIR]"
while getopts d:o:h o; do
    case $o in
    d) db=$OPTARG ;; o) dir=$OPTARG ;;
    h) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
    *) echo "$usage" >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ $# -eq 0 ] || { echo "$usage" >&2; exit 2; }
command -v sqlite3 >/dev/null || { echo "fleet_plot.sh: sqlite3 is not installed (apt-get install sqlite3)" >&2; exit 2; }
ti=${TOWID:-build/bin/towid}
[ -x "$ti" ] || ti=$(command -v towid) || { echo "fleet_plot.sh: no towid (make, or set TOWID)" >&2; exit 2; }
[ -f "$db" ] || { echo "fleet_plot.sh: $db: no such database" >&2; exit 2; }
sqlite3 "$db" "SELECT 1 FROM modes LIMIT 1" >/dev/null 2>&1 ||
    { echo "fleet_plot.sh: $db: no table modes (fleet.sh without -n makes it)" >&2; exit 2; }
mkdir -p "$dir"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# one line per body: its configurations' count, one configuration's path, the body (tab-separated; the body last, as it may hold anything but a tab)
sqlite3 -separator '	' "$db" "SELECT count(DISTINCT s.config_sha256), min(s.config), s.body FROM sorties s
    WHERE s.log IN (SELECT log FROM identified) GROUP BY s.body ORDER BY s.body" > "$tmp/bodies"
[ -s "$tmp/bodies" ] || { echo "fleet_plot.sh: $db: no identified sortie" >&2; exit 1; }
rc=0; n=0
while IFS='	' read -r ncfg cfg body; do
    name=$(printf '%s' "$body" | tr -c 'A-Za-z0-9._-' '_')
    if [ "$ncfg" -ne 1 ]; then
        echo "fleet_plot.sh: body '$body': its sorties name $ncfg configurations of different contents; not plotted" >&2
        rc=1; continue
    fi
    q=$(printf '%s' "$body" | sed "s/'/''/g")
    sqlite3 -csv -header "$db" "SELECT m.name AS mode, m.cable_m, m.tas_mps, m.rho_kgm3, m.zeta, m.zeta_lo, m.zeta_hi,
        m.status AS mode_status FROM modes m JOIN sorties s USING (log) WHERE s.body = '$q'" > "$tmp/modes.csv"
    if "$ti" --config "$cfg" --plot "$dir/$name.png" --plot-modes "$tmp/modes.csv" 2> "$tmp/err"; then
        n=$((n + 1))
        echo "fleet_plot.sh: body '$body': $(sed -n 's/^towid: //p' "$tmp/err")"
    else
        sed 's/^/fleet_plot.sh: /' "$tmp/err" >&2
        echo "fleet_plot.sh: body '$body': not plotted" >&2
        rc=1
    fi
done < "$tmp/bodies"
echo "fleet_plot.sh: $n plots in $dir"
exit $rc
