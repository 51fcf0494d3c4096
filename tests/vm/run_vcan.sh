#!/bin/sh
# run_vcan.sh BUILD - the vcan integration tests in a real kernel.
# Where this host can create a vcan interface the scenario runs here;
# otherwise (no SocketCAN, as on the CI machines) Debian's stock kernel boots
# in QEMU with a small initramfs (busybox, the can/can-raw/can-dev/vcan
# modules, can-utils, towadvd) and the scenario runs there; the files it
# writes come back over the console. Then tests/vm/check_vcan.py judges.
set -u
B=${1:-build}
V=$B/vm
mkdir -p "$V"
rm -rf "$V/out" && mkdir -p "$V/out"
"$B/bin/towsim" tests/vm/main.scn --config examples/sortie.ini --candump "$V/main.log" || exit 1
"$B/bin/towsim" tests/vm/parted.scn --config examples/sortie.ini --candump "$V/parted.log" || exit 1
cp examples/sortie.ini "$V/test.ini"

if ip link add dev towvcan0 type vcan 2>/dev/null; then
    ip link set towvcan0 up
    echo "host has vcan: running the scenario directly on towvcan0"
    PATH="$PATH:/usr/bin" sh tests/vm/scenario.sh towvcan0 "$V/out" "$B/bin" "$V"
    ip link del towvcan0
    IFACE=towvcan0
else
    IFACE=vcan0
    sh tests/vm/build_initramfs.sh "$B" || exit 1
    echo "no vcan on this host: booting $(cat "$V/kernel.txt") in QEMU (no KVM)"
    start=$(date +%s)
    timeout 600 qemu-system-x86_64 -m 512 -smp 1 -nographic -no-reboot \
        -kernel "$V/vmlinuz" -initrd "$V/initrd.cpio.gz" \
        -append "console=ttyS0 quiet panic=-1 loglevel=3" > "$V/console.log" 2>&1
    echo "VM ran $(( $(date +%s) - start )) s"
    # the files come back between @@FILE name / @@END lines
    awk -v dir="$V/out" '
        { sub(/\r$/, "") }
        /^@@FILE / { f = dir "/" $2; printf "" > f; next }
        /^@@END/ { close(f); f = ""; next }
        f != "" { print >> f }' "$V/console.log"
    [ -s "$V/out/results.txt" ] || { echo "no results from the VM:"; tail -30 "$V/console.log"; exit 1; }
fi
python3 tests/vm/check_vcan.py --iface "$IFACE" --out "$V/out" --replay "$B/bin/towreplay" --config "$V/test.ini"
