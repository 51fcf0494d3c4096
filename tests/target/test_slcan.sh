#!/bin/sh
# test_slcan.sh BUILD - the Cortex-M4F image behind an SLCAN line
# (hal/cortex_m/slcan_app.c: tow_app on the daemon's loop, SLCAN on the
# CMSDK UART0) in qemu-system-arm -M mps2-an386, its UART0 on a
# pseudo-terminal; the host python-can's slcan bus (tests/target/slcan_host.py)
# playing the vcan scenario's inputs (tests/vm/main.scn, 34 s) in real time;
# then the same with the UART joined by a Unix socket to the x86-64 test
# VM's second serial port, where slcand attaches it as slcan0 and canplayer
# plays the scenario (tests/vm/slcan_scenario.sh player).
# Checked as the daemon on vcan is (tests/vm/check_vcan.py's rule): every
# advisory set the target sent equals towreplay's for the inputs in effect,
# value for value, away from the inputs' steps (tests/target/check_slcan.py); the sets at the configured
# 10 Hz; message codes without a gap; then 2 s of malformed lines as fast as
# the line takes them: each answered BEL, and the sets go on through them
# (python's writes leave gaps: the image with its receive loop unbounded
# passed this too, so the loop's bound, RX_BURST, stands by construction);
# the target's counters (semihosting)
# after the host's C: every line taken, none refused but python-can's C
# before its S6 and its second O, no byte lost, no set dropped once the host
# opened the channel (the sets before it fail whole, as the daemon's with
# its link down). Then, in the VM, the overload (tests/target/check_overload.py):
# cangen offers more frames than the line carries, the kernel refuses
# some (counted), every frame it took reaches the image, the airspeed and
# the cable starve and the sets say so, and the sets go on at their rate.
B=${1:-build}
t=$(mktemp -d); q=
trap '[ -n "$q" ] && kill $q 2>/dev/null; rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
make -s "$B/target/slcan.elf" || fail "the image did not build"
sh tests/vm/vm_data.sh "$B" || exit 1
qemu-system-arm -M mps2-an386 -display none -monitor none -semihosting -kernel "$B/target/slcan.elf" -serial pty \
    > "$t/q.out" 2> "$t/q.err" &
q=$!
for i in $(seq 50); do grep -q "waiting for the host" "$t/q.err" 2>/dev/null && break; sleep 0.1; done
pty=$(grep -o "/dev/pts/[0-9]*" "$t/q.out" "$t/q.err" | head -1 | cut -d: -f2)
[ -c "$pty" ] || { cat "$t/q.out" "$t/q.err"; fail "no pty from QEMU"; }
/usr/bin/python3 tests/target/slcan_host.py "$pty" "$B/vm/main.log" "$t/line.log" "$t/flood" || fail "the host side failed"
for i in $(seq 30); do grep -q "^slcan: lines" "$t/q.err" && break; sleep 0.1; done
kill $q; q=
grep "^slcan: lines" "$t/q.err" || { cat "$t/q.err"; fail "no counters from the target after the host's C"; }
read -r fl_sent fl_sets fl_bel < "$t/flood"
/usr/bin/python3 tests/target/check_slcan.py "$t/line.log" "$t/q.err" "$B/bin/towreplay" "$B/vm/test.ini" 2 \
    "python-can's slcan bus on a pty" "$fl_sent" || exit 1
# the flood of malformed lines: every one answered BEL, and the sets went on at their rate through it
[ "$fl_bel" -eq "$fl_sent" ] && [ "$fl_sets" -ge 18 ] ||
    fail "a flood of $fl_sent malformed lines: $fl_bel BEL, $fl_sets sets in its 2.3 s (want every BEL, 18 sets or more)"
echo "a flood of $fl_sent malformed lines in 2 s: every one answered BEL and counted, $fl_sets sets through it"

# ---- the same over the VM: Linux's slcan (slcand) on the x86-64 VM's second
# serial port, joined to the image's UART0 by a Unix socket; canplayer plays
# the scenario onto slcan0 and candump records it ----
sh tests/vm/build_initramfs.sh "$B" amd64 > /dev/null || fail "the VM's initramfs"
qemu-system-arm -M mps2-an386 -display none -monitor none -semihosting -kernel "$B/target/slcan.elf" \
    -chardev socket,id=u0,path="$t/u0.sock",server=on,wait=off -serial chardev:u0 > "$t/q2.out" 2> "$t/q2.err" &
q=$!
for i in $(seq 50); do [ -S "$t/u0.sock" ] && break; sleep 0.1; done
[ -S "$t/u0.sock" ] || { cat "$t/q2.err"; fail "QEMU's socket for UART0"; }
V=$B/vm; O=$V/slcan-target; rm -rf "$O"; mkdir -p "$O"
timeout 300 qemu-system-x86_64 -m 512 -smp 1 -display none -no-reboot -monitor none \
    -kernel "$V/vmlinuz" -initrd "$V/initrd.cpio.gz" -serial stdio \
    -chardev socket,id=sl,path="$t/u0.sock" -serial chardev:sl \
    -append "console=ttyS0 quiet panic=-1 loglevel=3 tow.mode=slcan-player" > "$V/slcan-target-console.log" 2>&1
for i in $(seq 30); do grep -q "^slcan: lines" "$t/q2.err" && break; sleep 0.1; done
kill $q; q=
sh tests/vm/vm_files.sh "$V/slcan-target-console.log" "$O"
grep -q "^DONE" "$O/results.txt" 2>/dev/null || { tail -20 "$V/slcan-target-console.log"; fail "the VM did not finish"; }
grep "^slcan: lines" "$t/q2.err" || { cat "$t/q2.err"; fail "no counters from the target after slcand's C"; }
/usr/bin/python3 tests/target/check_slcan.py "$O/slcan.log" "$t/q2.err" "$B/bin/towreplay" "$B/vm/test.ini" 1 \
    "Linux's slcan (slcand, canplayer, candump) in the VM" 0 || exit 1
/usr/bin/python3 tests/target/check_overload.py "$O/overload.log" "$t/q2.err" "$O/results.txt" "$O/cangen.txt" || exit 1
