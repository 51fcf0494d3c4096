#!/bin/sh
# test_fuzz.sh BUILD SECONDS - each fuzz harness for SECONDS on a copy of its seed
# corpus; prints the executions each ran; any finding fails.
B=$1; S=$2
rc=0
for n in ${FUZZ_NAMES:-frames candump csv ini asc trc blf sqlite zlog slcan}; do
    w=$B/fuzz/work-$n; rm -rf "$w"; mkdir -p "$w"; cp tests/fuzz/corpus/$n/* "$w/"
    out=$("$B/fuzz/fuzz_$n" -max_total_time="$S" -print_final_stats=1 -artifact_prefix="$B/fuzz/crash-$n-" "$w" 2>&1); r=$?
    execs=$(printf '%s\n' "$out" | sed -n 's/^stat::number_of_executed_units: *//p')
    echo "fuzz_$n: $execs executions in $S s, exit $r"
    [ $r -eq 0 ] || { printf '%s\n' "$out" | tail -30; rc=1; }
done
exit $rc
