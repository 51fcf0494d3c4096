#!/bin/sh
# The candump log and the CSV of one flight (towsim writes both from the
# example scenario) replay to identical advisories. The scenario sends every
# input at 5 Hz, so the config's rate is set to 5 Hz: one evaluation per row
# in both formats.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
sed 's/^rate_hz = .*/rate_hz = 5/' examples/sortie.ini > "$t/c.ini"
"$B/bin/towsim" examples/sortie.scn --config examples/sortie.ini --candump "$t/f.log" --csv "$t/f.csv" || exit 1
"$B/bin/towreplay" --config "$t/c.ini" -o "$t/a.csv" "$t/f.log" 2>/dev/null || exit 1
"$B/bin/towreplay" --config "$t/c.ini" -o "$t/b.csv" "$t/f.csv" 2>/dev/null || exit 1
rows=$(($(wc -l < "$t/a.csv") - 1))
[ "$rows" -gt 7000 ] || { echo "only $rows rows"; exit 1; }
if ! cmp -s "$t/a.csv" "$t/b.csv"; then
    echo "candump and CSV replays differ:"; diff "$t/a.csv" "$t/b.csv" | head; exit 1
fi
n=$(tail -n +2 "$t/a.csv" | cut -d, -f11 | sort | uniq -c | tr -s ' ' | tr '\n' ' ')
echo "$rows advisories identical from candump and CSV; commands: $n"
