#!/bin/sh
# The replay writes a PNG plot of the example sortie.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
"$B/bin/towreplay" --config examples/sortie.ini -o "$t/a.csv" --plot "$t/p.png" examples/sortie.log 2> "$t/err" || { cat "$t/err"; exit 1; }
head -c 8 "$t/p.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || { echo "not a PNG"; exit 1; }
sz=$(wc -c < "$t/p.png"); [ "$sz" -gt 20000 ] || { echo "PNG only $sz bytes"; exit 1; }
grep -q "time in command" "$t/err" || { echo "no summary"; exit 1; }
echo "plot $sz bytes; $(grep 'time in command' "$t/err" | sed 's/^ *//')"
