#!/bin/sh
# The built-in test (issue 15, flag 20, docs/interface.md) on the host: programs built
# with one bit of the wire table flipped (tests/host/flip_table.py, `make
# bit-builds`) refuse to advise. towreplay finishes the log with every
# advisory INVALID and flag 20, says why, and exits 4; towplan exits 4 at
# start. The same programs with the table as generated exit 0. (A flipped
# configuration bit is caught by the continuous check: test_frames
# test_bit_config; on the target, tests/target/test_selftest.sh.)
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$B/bit/towreplay" --config examples/sortie.ini -o "$t/a.csv" examples/sortie.log 2> "$t/e"; rc=$?
[ $rc -eq 4 ] || fail "towreplay with a flipped table bit exited $rc, want 4"
grep -q "built-in test failed: the wire table's CRC-32 is [0-9a-f]*, towgen recorded 76f01645" "$t/e" ||
    fail "no message: $(head -3 "$t/e")"
set -- $(python3 -c '
import csv, sys
r = list(csv.DictReader(open(sys.argv[1])))
print(len(r), sum(1 for x in r if x["command"] != "INVALID" or not int(x["flags"], 16) & (1 << 20)))' "$t/a.csv") ||
    fail "reading the CSV"
rows=$1 bad=$2
[ "$rows" -gt 7000 ] && [ "$bad" -eq 0 ] || fail "$rows rows, $bad not INVALID with flag 20"
"$B/bin/towreplay" --config examples/sortie.ini -o /dev/null examples/sortie.log 2>/dev/null ||
    fail "towreplay with the generated table did not exit 0"
"$B/bit/towplan" --config examples/sortie.ini -o /dev/null 2> "$t/e"; rc=$?
[ $rc -eq 4 ] && grep -q "towplan: built-in test failed" "$t/e" || fail "towplan with a flipped table: exit $rc"
echo "flipped table bit: towreplay $rows rows all INVALID with flag 20, exit 4; towplan exit 4"
