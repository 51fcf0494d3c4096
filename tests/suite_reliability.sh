# suite_reliability.sh - sourced by run_all.sh: static analysis, short fuzz
# runs, the suite again under ASan + UBSan (skipped inside that run itself).
if [ -z "${SKIP_RELIABILITY:-}" ]; then
    check lint-clang-tidy-cppcheck sh tests/host/test_lint.sh
    check fuzz-short sh -c "make -s -j\$(nproc) fuzz-bins BUILD=$B >/dev/null && sh tests/fuzz/test_fuzz.sh $B ${FUZZ_TEST_SECONDS:-10}"
    # the suite's verdict is make's exit status (a pipe into tail would hide it)
    check asan-ubsan-suite sh -c "make -s asan > $B/asan.log 2>&1; rc=\$?; tail -4 $B/asan.log; exit \$rc"
fi
