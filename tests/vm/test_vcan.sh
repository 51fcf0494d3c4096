#!/bin/sh
# test_vcan.sh BUILD [ARCH] - the vcan integration tests in a real kernel.
# amd64 (the default): where this host can create a vcan interface the
# scenario runs here; otherwise (no SocketCAN, as on the CI machines)
# Debian's stock kernel boots in QEMU with a small initramfs (busybox, the
# can/can-raw/can-dev/vcan modules, can-utils, towadvd) and the scenario
# runs there. arm64: Debian's arm64 kernel in qemu-system-aarch64 -M virt
# (emulated), the arm64 programs of make cross-arm64. The files the
# scenario writes come back over the console; tests/vm/check_vcan.py judges
# them against the x86-64 towreplay.
set -u
B=${1:-build}
ARCH=${2:-amd64}
sh tests/vm/vm_data.sh "$B" || exit 1
if [ "$ARCH" = amd64 ]; then V=$B/vm; else V=$B/vm-$ARCH; fi
mkdir -p "$V"
rm -rf "$V/out" && mkdir -p "$V/out"

if [ "$ARCH" = amd64 ] && ip link add dev towvcan0 type vcan 2>/dev/null; then
    ip link set towvcan0 up
    echo "host has vcan: running the scenario directly on towvcan0"
    PATH="$PATH:/usr/bin" sh tests/vm/scenario.sh towvcan0 "$V/out" "$B/bin" "$B/vm"
    ip link del towvcan0
    IFACE=towvcan0
else
    IFACE=vcan0
    sh tests/vm/build_initramfs.sh "$B" "$ARCH" || exit 1
    start=$(date +%s)
    if [ "$ARCH" = amd64 ]; then
        echo "no vcan on this host: booting $(cat "$V/kernel.txt") in QEMU (no KVM)"
        timeout 600 qemu-system-x86_64 -m 512 -smp 1 -nographic -no-reboot \
            -kernel "$V/vmlinuz" -initrd "$V/initrd.cpio.gz" \
            -append "console=ttyS0 quiet panic=-1 loglevel=3" > "$V/console.log" 2>&1
    else
        echo "booting $(cat "$V/kernel.txt") in qemu-system-aarch64 -M virt (emulated)"
        timeout 900 qemu-system-aarch64 -M virt -cpu cortex-a57 -m 512 -smp 1 -nographic -no-reboot \
            -kernel "$V/vmlinuz" -initrd "$V/initrd.cpio.gz" \
            -append "console=ttyAMA0 quiet panic=-1 loglevel=3" > "$V/console.log" 2>&1
    fi
    echo "VM ran $(( $(date +%s) - start )) s"
    sh tests/vm/vm_files.sh "$V/console.log" "$V/out"
    [ -s "$V/out/results.txt" ] || { echo "no results from the VM:"; tail -30 "$V/console.log"; exit 1; }
    grep -m1 "@@VM up" "$V/console.log"
fi
python3 tests/vm/check_vcan.py --iface "$IFACE" --out "$V/out" --replay "$B/bin/towreplay" --config "$B/vm/test.ini"
