#!/bin/sh
# The replay's progress bar: on a terminal (script(1) gives one) and a log
# over 4 MB it counts up to 100 % on stderr, never backwards; without a
# terminal there is none; the CSV is the same either way.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/s.scn" <<SCN
duration_s 1200
frame_rate_hz 50
tas_mps 0 40 1200 60
cable_m 0 0 100 150 1200 150
altitude_m 0 900
terrain_m 0 100
SCN
"$B/bin/towsim" "$t/s.scn" --config examples/sortie.ini --candump "$t/s.log" > /dev/null
sz=$(wc -c < "$t/s.log"); [ "$sz" -gt 4194304 ] || { echo "log only $sz bytes"; exit 1; }
script -qec "$B/bin/towreplay --config examples/sortie.ini -o $t/tty.csv $t/s.log" /dev/null > "$t/tty.txt" 2>&1 ||
    { cat "$t/tty.txt"; exit 1; }
"$B/bin/towreplay" --config examples/sortie.ini -o "$t/plain.csv" "$t/s.log" 2> "$t/plain.err" || exit 1
cmp -s "$t/tty.csv" "$t/plain.csv" || { echo "CSV differs with a terminal"; exit 1; }
grep -q '^\[[# ]*\]' "$t/plain.err" && { echo "progress bar without a terminal"; exit 1; }
tr '\r' '\n' < "$t/tty.txt" | sed -n 's/^\[[# ]*\] *\([0-9]*\)%.*/\1/p' > "$t/pct"
awk 'NR == 1 { first = $1 } { if ($1 < last) bad = 1; last = $1; n++ }
     END { if (n < 20 || first > 10 || last != 100 || bad) { printf "bar: %d steps, first %d, last %d, backwards %d\n", n, first, last, bad; exit 1 }
           printf "progress bar: %d steps from %d %% to %d %% on a terminal, none without; CSV the same\n", n, first, last }' "$t/pct"
