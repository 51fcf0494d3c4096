#!/bin/sh
# run_all.sh BUILD - every test; prints each suite's result and, last,
# "N passed, N failed" (cmocka tests counted one by one, each shell check
# as one). Exit status non-zero when anything failed.
B=${1:-build}
passed=0
failed=0
failures=""

# T=NAME (make check T=NAME, make test T=NAME): only the tests whose name
# is NAME (a unit test binary or a check's name)
want() { [ -z "${T:-}" ] || [ "$T" = "$1" ]; }

# seconds since the epoch, to a millisecond
now() { date +%s.%N | cut -c1-14; }
took() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f s", b - a }'; }

# a cmocka binary: count its [ PASSED ] / [ FAILED ] lines
cmocka() {
    name=$1; shift
    want "$name" || return 0
    t0=$(now)
    out=$("$@" 2>&1); rc=$?
    echo "[ TIME ] $name $(took "$t0")"
    printf '%s\n' "$out"
    p=$(printf '%s\n' "$out" | sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' | tail -1)
    f=$(printf '%s\n' "$out" | sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' | tail -1)
    p=${p:-0}; f=${f:-0}
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi  # crashed before its summary
    passed=$((passed + p)); failed=$((failed + f))
    [ "$f" -eq 0 ] || failures="$failures $name"
}

# a shell check: one test
check() {
    name=$1; shift
    want "$name" || return 0
    t0=$(now)
    if out=$("$@" 2>&1); then
        printf '[ CHECK OK ] %s (%s)\n' "$name" "$(took "$t0")"
        [ -z "$out" ] || printf '%s\n' "$out" | sed 's/^/    /'
        passed=$((passed + 1))
    else
        printf '[ CHECK FAILED ] %s (%s)\n' "$name" "$(took "$t0")"
        printf '%s\n' "$out" | sed 's/^/    /'
        failed=$((failed + 1)); failures="$failures $name"
    fi
}

# the unit tests: the Makefile's TEST_NAMES, handed over in the environment
# (make exports it), so that a test the Makefile builds is a test this runs
[ -n "${TEST_NAMES:-}" ] || { echo "run_all.sh: TEST_NAMES not set (run it through make: make test / make check)"; exit 2; }
for t in $TEST_NAMES; do
    cmocka "$t" "$B/tests/$t"
done
check tables-regenerate sh tests/host/test_tables.sh "$B"
[ -n "${SKIP_PURITY:-}" ] || check firmware-purity sh tests/host/test_purity.sh "$B"
check include-floors python3 tests/host/test_layers.py
for extra in tests/suite_*.sh; do
    [ -f "$extra" ] || continue
    . "$extra"
done

if [ -n "${T:-}" ] && [ $((passed + failed)) -eq 0 ]; then
    echo "run_all.sh: no test named '$T' in this run"
    exit 2
fi
[ -z "$failures" ] || echo "failed:$failures"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
