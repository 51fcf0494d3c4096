#!/bin/sh
# The MCU target: the self-test under its emulator (exit status is the
# verdict), the memory budgets, and the proof that a stray malloc does not
# link. The MCU's compiler, flags and emulator come from linker/$(MCU).mk
# through the environment make exports.
B=${1:-build}
T=$B/target
: "${MCU_CC:?not set: run through make (make test)}" "${MCU_QEMU:?}" "${MCU_ARCH:?}" "${MCU_LDFLAGS_STRAY:?}" "${MCU_FW_OBJ:?}"
# shellcheck disable=SC2086
out=$(timeout 300 $MCU_QEMU "$T/selftest.elf" 2>&1); rc=$?
printf '%s\n' "$out" | sed 's/^/  qemu: /'
[ $rc -eq 0 ] || { echo "self-test exit status $rc"; exit 1; }
printf '%s\n' "$out" | grep -q "^[0-9]* passed, 0 failed" || { echo "no clean verdict line"; exit 1; }
printf '%s\n' "$out" | grep -q "largest difference 0 ulp" || { echo "not bit-exact"; exit 1; }
printf '%s\n' "$out" | grep -q "^built-in test at start: wire table CRC-32 0x76f01645, recorded 0x76f01645: ok$" ||
    { echo "the built-in test at start did not pass"; exit 1; }
printf '%s\n' "$out" | grep -q "a flipped configuration bit caught after [0-9]* sets, then INVALID with flag 20" ||
    { echo "the continuous built-in test did not catch the flipped configuration bit"; exit 1; }
# the same image with one bit of the wire table flipped: the built-in test says so
# shellcheck disable=SC2086
fout=$(timeout 300 $MCU_QEMU "$T/selftest_flip.elf" 2>&1); frc=$?
printf '%s\n' "$fout" | grep -q "^built-in test at start: wire table CRC-32 0x[0-9a-f]*, recorded 0x76f01645: FAILED$" &&
    [ $frc -ne 0 ] || { echo "flipped table: exit $frc"; printf '%s\n' "$fout" | head -5; exit 1; }
echo "  qemu, a wire table bit flipped: $(printf '%s\n' "$fout" | grep '^built-in test at start') (exit $frc)"
python3 tests/target/size_report.py "$T" --check > "$T/size.txt" || { cat "$T/size.txt"; exit 1; }
grep -E "code \+ tables|data \+ .bss|deepest" "$T/size.txt" | sed 's/^/  /'
# a stray malloc must fail the link
# shellcheck disable=SC2086
$MCU_CC $MCU_ARCH -O2 -c tests/target/stray_malloc.c -o "$T/stray.o" || exit 1
# shellcheck disable=SC2086
if $MCU_CC $MCU_LDFLAGS_STRAY \
        "$T/stray.o" $MCU_FW_OBJ "$T/hal/startup.o" "$T/hal/semihost.o" "$T/hal/libc_min.o" -lgcc \
        -o "$T/stray.elf" 2> "$T/stray.err"; then
    echo "a translation unit calling malloc linked against the target script"; exit 1
fi
grep -q "undefined reference to .malloc'" "$T/stray.err" || { cat "$T/stray.err"; exit 1; }
echo "  stray malloc: link fails with: $(grep -o "undefined reference to .malloc'" "$T/stray.err" | head -1)"
