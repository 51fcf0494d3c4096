# suite_reliability.sh - sourced by run_all.sh: static analysis, short fuzz
# runs, the suite again under ASan + UBSan (skipped inside that run itself).
if [ -z "${SKIP_RELIABILITY:-}" ]; then
    check lint-clang-tidy-cppcheck sh tests/lint.sh
    check fuzz-short sh -c "make -s $B/fuzz/fuzz_frames $B/fuzz/fuzz_candump $B/fuzz/fuzz_csv $B/fuzz/fuzz_ini BUILD=$B >/dev/null && sh tests/fuzz/run.sh $B ${FUZZ_TEST_SECONDS:-15}"
    check asan-ubsan-suite sh -c "make -s asan 2>&1 | tail -4"
fi
