#!/bin/sh
# test_fuzz.sh BUILD SECONDS - each fuzz harness for SECONDS on a copy of its seed
# corpus, JOBS (default: the machine's cores) at a time, each on a core of its own;
# prints the executions each ran, in the list's order; any finding fails.
B=$1; S=$2
J=${JOBS:-$(nproc)}
one() { # name: runs the harness, its report into $B/fuzz/result-NAME
    n=$1; w=$B/fuzz/work-$n; rm -rf "$w"; mkdir -p "$w"; cp tests/fuzz/corpus/$n/* "$w/"
    out=$("$B/fuzz/fuzz_$n" -max_total_time="$S" -print_final_stats=1 -artifact_prefix="$B/fuzz/crash-$n-" "$w" 2>&1); r=$?
    execs=$(printf '%s\n' "$out" | sed -n 's/^stat::number_of_executed_units: *//p')
    { echo "fuzz_$n: $execs executions in $S s, exit $r"; [ $r -eq 0 ] || printf '%s\n' "$out" | tail -30; } \
        > "$B/fuzz/result-$n"
    return $r
}
NAMES=${FUZZ_NAMES:-frames candump csv ini asc trc blf sqlite zlog slcan}
rc=0
set -- $NAMES
while [ $# -gt 0 ]; do
    pids=""
    k=0
    while [ $# -gt 0 ] && [ $k -lt "$J" ]; do
        one "$1" & pids="$pids $!"; shift; k=$((k + 1))
    done
    for p in $pids; do wait "$p" || rc=1; done
done
for n in $NAMES; do cat "$B/fuzz/result-$n"; done
exit $rc
