#!/bin/sh
# make bench-replay: lines per second reading and advising a large candump
# log (towsim makes it) against python-can's candump reader
# (can.CanutilsLogReader, Debian's python3-can) on the same file, in one
# run; and towreplay's peak memory at two log lengths (it must not grow).
# The scenario sends every input at 50 Hz (air-data rates), so 2 million
# lines are ~1.6 h of flight and 57,000 evaluations at 10 Hz.
set -e
B=${1:-build}
D=$B/bench
mkdir -p "$D"
mk() { # lines -> scenario duration at 7 frames per 1/50 s
    dur=$(( $1 / 350 ))
    cat > "$D/big.scn" <<SCN
duration_s $dur
frame_rate_hz 50
tas_mps 0 40 $((dur / 3)) 60 $((2 * dur / 3)) 35 $dur 50
cable_m 0 0 300 150 $((dur / 3)) 300 $((2 * dur / 3)) 120 $dur 200
altitude_m 0 900
terrain_m 0 100
SCN
    "$B/bin/towsim" "$D/big.scn" --config examples/sortie.ini --candump "$2"
}
mk 2000000 "$D/big.log"
mk 1000000 "$D/half.log"
L=$(wc -l < "$D/big.log")
sync # the logs just written: no page flushing during the timed runs
rss() { /usr/bin/time -f "%M" "$@" 2>&1 >/dev/null | tail -1; }
# best of several runs each (the machine is shared: the least time is the
# least disturbed one, for both programs alike). A towreplay run is short
# (0.2 s), so one disturbance moves it by a third: TR_RUNS of them; the
# 5 s python-can runs RUNS times.
RUNS=${RUNS:-5}
TR_RUNS=${TR_RUNS:-11}
best=
for i in $(seq "$TR_RUNS"); do
    t0=$(date +%s.%N)
    "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$D/big.log" 2> "$D/sum.txt"
    t1=$(date +%s.%N)
    best=$(awk -v a="$best" -v t0="$t0" -v t1="$t1" 'BEGIN { b = t1 - t0; print (a == "" || b < a) ? b : a }')
done
PY=/usr/bin/python3
n=$($PY -c "
import can, sys, time
best = None
for _ in range(int(sys.argv[2])):
    t = time.time(); n = sum(1 for _ in can.CanutilsLogReader(sys.argv[1])); d = time.time() - t
    best = d if best is None or d < best else best
print(n, best)" "$D/big.log" "$RUNS")
r1=$(rss "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$D/half.log")
r2=$(rss "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$D/big.log")
awk -v L="$L" -v tr="$best" -v py="$n" -v r1="$r1" -v r2="$r2" -v runs="$RUNS" -v trruns="$TR_RUNS" 'BEGIN {
    split(py, p, " "); tp = p[2];
    printf "log: %d lines (towsim, inputs at 50 Hz); best of %d towreplay runs and %d python-can runs\n", L, trruns, runs;
    printf "  towreplay (parse, decode, advise at 10 Hz, write CSV): %.2f s, %.2f M lines/s\n", tr, L / tr / 1e6;
    printf "  python-can CanutilsLogReader (parse only):             %.2f s, %.2f M lines/s (%d messages)\n", tp, L / tp / 1e6, p[1];
    printf "  ratio: %.1fx\n", tp / tr;
    printf "  towreplay peak RSS: %d KiB at 1 M lines, %d KiB at 2 M lines\n", r1, r2 }'
grep "evaluations" "$D/sum.txt"
# the same work in instructions, which the machine's load does not move:
# each thread's count per line over the first 200,000 lines (callgrind)
if command -v valgrind > /dev/null; then
    head -200000 "$D/big.log" > "$D/cg.log"
    rm -f "$D"/cg.out*
    valgrind --tool=callgrind --separate-threads=yes --callgrind-out-file="$D/cg.out" \
        "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$D/cg.log" > /dev/null 2>&1
    # thread 1 reads the log's records and advises; thread 2 reads and parses the file
    for t in 1 2; do
        n=$(sed -n 's/^summary: //p' "$D/cg.out-0$t")
        [ "$t" = 1 ] && what="advisor thread (decoded frames in, CSV out)" || what="reader thread (lines, parse, decode)"
        awk -v n="$n" -v w="$what" 'BEGIN { printf "  instructions per line, %s: %.0f\n", w, n / 200000 }'
    done
fi
