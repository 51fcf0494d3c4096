# suite_target.sh - sourced by run_all.sh: the Cortex-M4F checks.
[ -n "${SKIP_TARGET:-}" ] || check target-selftest-qemu sh tests/check_target.sh "$B"
[ -n "${SKIP_TARGET:-}" ] || check target-flight-equals-host-replay sh tests/t_flight_target.sh "$B"
