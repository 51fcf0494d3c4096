#!/bin/sh
# Malformed log lines: file:line and what is wrong; counted and skipped, or
# the first stops the replay under --strict (exit 1); nothing silently lost.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
R="$B/bin/towreplay"
good='(1700000000.000000) can0 13C#0A02000042200000'
cat > "$t/bad.log" <<LOG
$good
1700000000.100000 can0 13C#0A02000042200000
(1700000000.200000) can0 13C0A02000042200000
(1700000000.300000) can0 13C#0A0200004220000
(1700000000.400000) can0 13C#0A02000042200000AABB
(1700000000.500000) can0 8AB#0A02000042200000
(1700000000.600000) can0 13C#0A02000042200000 extra
(1700000000.600000) can0 13C#0A02010142200000
(1700000000.050000) can0 13C#0A02000242200000
(1700000000.700000) can0 1FFFFFFF#0A02000042200000
(1700000000.800000) can0 123#R
(1700000000.900000) can0 13C##10A02000042200000
(1700000001.000000) can0 7FF#0A02000042200000
LOG
"$R" --config examples/sortie.ini -o "$t/o.csv" "$t/bad.log" 2> "$t/err"; rc=$?
[ $rc -eq 0 ] || { echo "non-strict replay exited $rc"; cat "$t/err"; exit 1; }
for want in "bad.log:2: expected '(' and a time stamp" "bad.log:3: frame has no '#'" \
            "bad.log:4: data is not pairs of hex digits" "bad.log:5: more than 8 data bytes" \
            "bad.log:6: 11-bit identifier above 7FF" "bad.log:7: unexpected text after the frame" \
            "bad.log:9: time stamp goes backwards" \
            "malformed and skipped 7" "not ours (29-bit/RTR/FD/error) 3" "unknown id 1" "service code 1"; do
    grep -qF "$want" "$t/err" || { echo "missing: $want"; cat "$t/err"; exit 1; }
done
"$R" --strict --config examples/sortie.ini -o "$t/o.csv" "$t/bad.log" 2> "$t/err2"; rc=$?
[ $rc -eq 1 ] || { echo "--strict exited $rc, want 1"; exit 1; }
grep -qF "bad.log:2: expected '(' and a time stamp at the start (--strict: stopping)" "$t/err2" || { cat "$t/err2"; exit 1; }
# line lengths and ends: over-long lines (in the middle, and last without a
# '\n') are reported, a line of exactly 4094 characters is not "too long",
# CRLF ends are read
{
    printf '%s\r\n' "$good"
    printf '(%04094d\n' 0 | cut -c1-4094
    python3 -c "print('x' * 5000)"
    printf '(1700000000.100000) can0 13C#0A02000142200000\n'
    python3 -c "import sys; sys.stdout.write('y' * 6000)"
} > "$t/long.log"
"$R" --config examples/sortie.ini -o "$t/o3.csv" "$t/long.log" 2> "$t/e7"; rc=$?
[ $rc -eq 0 ] || { echo "long lines: exit $rc"; cat "$t/e7"; exit 1; }
for want in "long.log:3: line longer than 4094 characters" "long.log:5: line longer than 4094 characters" \
            "lines 5, records 2, malformed and skipped 3"; do
    grep -qF "$want" "$t/e7" || { echo "missing: $want"; cat "$t/e7"; exit 1; }
done
if grep -qF "long.log:2: line longer" "$t/e7"; then echo "a 4094-character line counted as too long"; exit 1; fi
# CSV: bad header, bad cells
printf 't_s,cable_m,speed\n' > "$t/h.csv"
"$R" --config examples/sortie.ini "$t/h.csv" >/dev/null 2> "$t/e3"; [ $? -eq 1 ] && grep -qF "h.csv:1: unknown column 'speed'" "$t/e3" || { cat "$t/e3"; exit 1; }
printf 't_s,cable_m\n' > "$t/h2.csv"
"$R" --config examples/sortie.ini "$t/h2.csv" >/dev/null 2> "$t/e4"; grep -qF "required column 'tas_mps' missing" "$t/e4" || { cat "$t/e4"; exit 1; }
printf 't_s,cable_m,tas_mps\n0,10,40\n0.1,abc,40\n0.2,10\n0.3,10,nan\n0.4,10,40\n0.05,10,40\n' > "$t/c.csv"
"$R" --config examples/sortie.ini -o "$t/o2.csv" "$t/c.csv" 2> "$t/e5" || { cat "$t/e5"; exit 1; }
for want in "c.csv:3: cable_m: 'abc' is not a number" "c.csv:4: 2 cells, the header has 3" \
            "c.csv:5: tas_mps: 'nan' is not finite" "c.csv:7: t_s goes backwards" "malformed and skipped 4"; do
    grep -qF "$want" "$t/e5" || { echo "missing: $want"; cat "$t/e5"; exit 1; }
done
[ "$(wc -l < "$t/o2.csv")" -eq 3 ] || { echo "want 2 advisory rows"; cat "$t/o2.csv"; exit 1; }
# usage and configuration errors
"$R" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "no arguments: want exit 2"; exit 1; }
"$R" --config /nonexistent "$t/c.csv" 2> "$t/e6"; [ $? -eq 3 ] && grep -qF "/nonexistent:0: cannot open" "$t/e6" || { cat "$t/e6"; exit 1; }
"$R" --config examples/sortie.ini "$t/missing.log" 2>/dev/null; [ $? -eq 1 ] || { echo "missing log: want exit 1"; exit 1; }
echo "malformed candump and CSV lines reported with file:line, counted; --strict stops with exit 1"
