#!/bin/sh
# test_watch.sh BUILD - the damping watch on a real kernel's vcan (make
# vm-watch): Debian's stock kernel in QEMU (tests/vm/build_initramfs.sh,
# tow.mode=watch), towadvd on vcan0 with the watch on, and canplayer
# playing towsim's low-damping flight: examples/sortie.ini with cd 1.0 and
# 10 kg at 32 m and 50 m/s (true bowing damping 0.002, inside the
# advisory's own limit), light Dryden turbulence, seed 1, 240 s; [watch]
# window_s 120 (a fast mode, 0.72 Hz: 86 cycles a window). Judged by
# tests/vm/check_watch.py against towreplay on the inputs the bus carried
# and on the flight's own log.
set -u
B=${1:-build}
V=$B/vm
O=$V/out-watch
sh tests/vm/vm_data.sh "$B" || exit 1
{ sed -f tests/host/low_damping.sed examples/sortie.ini
  printf '\n[watch]\nwindow_s = 120\n'; } > "$V/watch.ini"
"$B/bin/towsim" --fly --config "$V/watch.ini" --drag quasi-static --wire-mass-per-m 0 --turbulence light --seed 1 \
    --candump "$V/watch.log" --truth "$V/watch.json" 32:50:240 || exit 1
sh tests/vm/build_initramfs.sh "$B" amd64 || exit 1
rm -rf "$O"; mkdir -p "$O"
start=$(date +%s)
echo "booting $(cat "$V/kernel.txt") in QEMU (no KVM)"
timeout 900 qemu-system-x86_64 -m 512 -smp 1 -nographic -no-reboot -kernel "$V/vmlinuz" -initrd "$V/initrd.cpio.gz" \
    -append "console=ttyS0 quiet panic=-1 loglevel=3 tow.mode=watch" > "$V/console-watch.log" 2>&1
echo "VM ran $(( $(date +%s) - start )) s"
sh tests/vm/vm_files.sh "$V/console-watch.log" "$O"
grep -q "^DONE" "$O/results.txt" 2>/dev/null || { tail -30 "$V/console-watch.log"; rm -f "$V/watch.log" "$V/watch.ini"
    echo "FAIL: the VM did not finish"; exit 1; }
rc=0
python3 tests/vm/check_watch.py "$O" "$B/bin/towreplay" "$V/watch.ini" "$V/watch.log" || rc=1
rm -f "$V/watch.log" "$V/watch.ini" # the other VMs' initramfs are not to carry them
exit $rc
