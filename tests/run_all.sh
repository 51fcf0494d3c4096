#!/bin/sh
# run_all.sh BUILD - every test; prints each suite's result and, last,
# "N passed, N failed" (cmocka tests counted one by one, each shell check
# as one). Exit status non-zero when anything failed.
B=${1:-build}
passed=0
failed=0
failures=""

# T=NAME (make check T=NAME, make test T=NAME): only the tests whose name
# is NAME (a unit test binary or a check's name). SHARD=K/N: only the K-th
# of every N tests, in the order they are listed here (SHARDS below)
nth=0
want() {
    [ -z "${T:-}" ] || [ "$T" = "$1" ] || return 1
    [ -n "${SHARD:-}" ] || return 0
    nth=$((nth + 1))
    [ $(((nth - 1) % ${SHARD#*/})) -eq $((${SHARD%/*} - 1)) ]
}

# SHARDS=N: the run as N shards at once (SHARD=1/N .. N/N), for a suite
# whose tests mostly keep to one core and to their own temporary files
# (make asan: no VM, emulator, browser or deployment); their outputs one
# after the other, the counts summed
if [ -n "${SHARDS:-}" ] && [ -z "${SHARD:-}" ]; then
    d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
    k=1
    while [ "$k" -le "$SHARDS" ]; do
        SHARD=$k/$SHARDS sh "$0" "$B" > "$d/$k" 2>&1 &
        echo $! > "$d/$k.pid"
        k=$((k + 1))
    done
    k=1; p=0; f=0; names=""
    while [ "$k" -le "$SHARDS" ]; do
        wait "$(cat "$d/$k.pid")"
        sed '/^failed:/d; /^[0-9]* passed, [0-9]* failed$/d' "$d/$k"
        c=$(sed -n 's/^\([0-9]*\) passed, \([0-9]*\) failed$/\1 \2/p' "$d/$k")
        [ -n "$c" ] || c="0 1"  # a shard that did not finish
        p=$((p + ${c% *})); f=$((f + ${c#* }))
        names="$names$(sed -n 's/^failed://p' "$d/$k")"
        k=$((k + 1))
    done
    if [ -n "${T:-}" ] && [ $((p + f)) -eq 0 ]; then
        echo "run_all.sh: no test named '$T' in this run"
        exit 2
    fi
    [ -z "$names" ] || echo "failed:$names"
    echo "$p passed, $f failed"
    [ "$f" -eq 0 ]
    exit
fi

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

if [ -n "${T:-}" ] && [ $((passed + failed)) -eq 0 ] && [ -z "${SHARD:-}" ]; then
    echo "run_all.sh: no test named '$T' in this run"
    exit 2
fi
[ -z "$failures" ] || echo "failed:$failures"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
