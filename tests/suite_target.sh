# suite_target.sh - sourced by run_all.sh: the Cortex-M4F checks.
[ -n "${SKIP_TARGET:-}" ] || check target-selftest-qemu sh tests/target/test_selftest.sh "$B"
[ -n "${SKIP_TARGET:-}" ] || check target-flight-equals-host-replay sh tests/target/test_flight.sh "$B"
[ -n "${SKIP_TARGET:-}" ] || check target-over-slcan-python-can sh tests/target/test_slcan.sh "$B"
