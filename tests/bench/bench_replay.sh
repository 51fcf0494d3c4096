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
mk() { sh tests/bench/bench_log.sh "$B" "$1" "$2"; }
mk 2000000 "$D/big.log"
mk 1000000 "$D/half.log"
L=$(wc -l < "$D/big.log")
sync # the logs just written: no page flushing during the timed runs
rss() { /usr/bin/time -f "%M" "$@" 2>&1 >/dev/null | tail -1; }
# ROUNDS rounds, each: towreplay TR_RUNS times (its best: a 0.2 s run is
# moved by a third by one disturbance) and python-can once, back to back,
# so that both see the same state of this shared machine; the ratio is
# taken per round and the median reported with the range.
ROUNDS=${ROUNDS:-5}
TR_RUNS=${TR_RUNS:-3}
PY=/usr/bin/python3
: > "$D/rounds.txt"
for r in $(seq "$ROUNDS"); do
    best=
    for i in $(seq "$TR_RUNS"); do
        t0=$(date +%s.%N)
        "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$D/big.log" 2> "$D/sum.txt"
        t1=$(date +%s.%N)
        best=$(awk -v a="$best" -v t0="$t0" -v t1="$t1" 'BEGIN { b = t1 - t0; print (a == "" || b < a) ? b : a }')
    done
    py=$($PY -c "
import can, sys, time
t = time.time(); n = sum(1 for _ in can.CanutilsLogReader(sys.argv[1])); d = time.time() - t
print(n, d)" "$D/big.log")
    echo "$best $py" >> "$D/rounds.txt"
done
r1=$(rss "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$D/half.log")
r2=$(rss "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$D/big.log")
{
awk -v L="$L" -v r1="$r1" -v r2="$r2" -v rounds="$ROUNDS" -v trruns="$TR_RUNS" '
{ tr[NR] = $1; n = $2; tp[NR] = $3; q[NR] = $3 / $1 }
END {
    # median and range of the per-round ratios (insertion sort: a handful)
    for (i = 2; i <= NR; ++i) for (j = i; j > 1 && q[j - 1] > q[j]; --j) { t = q[j]; q[j] = q[j - 1]; q[j - 1] = t }
    med = (NR % 2) ? q[(NR + 1) / 2] : (q[NR / 2] + q[NR / 2 + 1]) / 2;
    btr = tr[1]; btp = tp[1];
    for (i = 2; i <= NR; ++i) { if (tr[i] < btr) btr = tr[i]; if (tp[i] < btp) btp = tp[i] }
    printf "log: %d lines (towsim, inputs at 50 Hz); %d rounds of %d towreplay runs (best) and one python-can run\n", L, rounds, trruns;
    printf "  towreplay (parse, decode, advise at 10 Hz, write CSV): %.2f-%.2f s over the rounds, best %.2f M lines/s\n", btr, max(tr), L / btr / 1e6;
    printf "  python-can CanutilsLogReader (parse only):             %.2f-%.2f s over the rounds, best %.2f M lines/s (%d messages)\n", btp, max(tp), L / btp / 1e6, n;
    printf "  ratio per round: median %.1fx, range %.1f-%.1fx\n", med, q[1], q[NR];
    printf "  towreplay peak RSS: %d KiB at 1 M lines, %d KiB at 2 M lines\n", r1, r2 }
function max(a,   i, m) { m = a[1]; for (i = 2; i <= NR; ++i) if (a[i] > m) m = a[i]; return m }' "$D/rounds.txt"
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
} 2>&1 | tee "$D/bench_replay.txt"
sh tests/bench/record.sh bench-replay "$D/bench_replay.txt"
