#!/bin/sh
# The whole application on the target (issue 15): the example sortie's
# frames read by the Cortex-M4F image under its emulator through
# semihosting, fed to tow_app on the daemon's schedule, every advisory set
# written back; turned into candump lines by tests/target/flight_io.py, they must
# be towreplay --candump-out's byte for byte: the same flight, not only the
# same vectors.
B=${1:-build}
T=$B/target
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
: "${MCU_QEMU:?not set: run through make (make test)}"
fail() { echo "FAIL: $*"; exit 1; }
LOG=examples/sortie.log
python3 tests/target/flight_io.py in "$LOG" "$T/flight_in.bin" > /dev/null || fail "flight_io in"
rm -f "$T/flight_out.bin"
# the image opens build/target/flight_*.bin relative to the working directory
[ "$B" = build ] || fail "the flight image reads build/target/ (BUILD=$B)"
# shellcheck disable=SC2086
out=$(timeout 600 $MCU_QEMU "$T/flight.elf" 2>&1); rc=$?
printf '%s\n' "$out" | sed 's/^/  qemu: /'
[ $rc -eq 0 ] || fail "flight image exit status $rc"
python3 tests/target/flight_io.py out "$T/flight_out.bin" "$LOG" > "$t/target.log" || fail "flight_io out"
"$B/bin/towreplay" --config examples/sortie.ini -o /dev/null --candump-out "$t/host.log" "$LOG" 2>/dev/null ||
    fail towreplay
n=$(wc -l < "$t/host.log")
[ "$n" -gt 100000 ] || fail "only $n host frames"
cmp "$t/host.log" "$t/target.log" || { diff "$t/host.log" "$t/target.log" | head -5; fail "target and host differ"; }
per=$(grep -c '^BO_ .* ADV_' hal/towadvisor.dbc)
echo "  the target's flight: $n advisory frames ($((n / per)) sets), byte for byte towreplay --candump-out's"
