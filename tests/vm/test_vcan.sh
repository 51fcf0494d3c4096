#!/bin/sh
# test_vcan.sh BUILD [ARCH [BUS]] - the vcan integration tests in a real kernel.
# BUS kvaser (amd64): the same scenario and checks on a real controller's
# driver: two Kvaser PCI cards (SJA1000, kvaser_pci) QEMU emulates on one
# can-bus, both set up with ip link ... bitrate 500000 restart-ms 100,
# towadvd on can0, canplayer and the recorder on can1.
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
BUS=${3:-vcan}
sh tests/vm/vm_data.sh "$B" || exit 1
if [ "$ARCH" = amd64 ]; then V=$B/vm; else V=$B/vm-$ARCH; fi
QARGS=; MODE=
[ "$BUS" = kvaser ] && QARGS="-object can-bus,id=cb0 -device kvaser_pci,canbus=cb0 -device kvaser_pci,canbus=cb0" &&
    MODE=" tow.mode=kvaser"
SUF=; [ "$BUS" = kvaser ] && SUF=-kvaser
mkdir -p "$V"
rm -rf "$V/out$SUF" && mkdir -p "$V/out$SUF"

if [ "$ARCH" = amd64 ] && [ "$BUS" = vcan ] && ip link add dev towvcan0 type vcan 2>/dev/null; then
    ip link set towvcan0 up
    echo "host has vcan: running the scenario directly on towvcan0"
    PATH="$PATH:/usr/bin" sh tests/vm/scenario.sh towvcan0 "$V/out$SUF" "$B/bin" "$B/vm"
    ip link del towvcan0
    IFACE=towvcan0
else
    IFACE=vcan0; [ "$BUS" = kvaser ] && IFACE=can1
    sh tests/vm/build_initramfs.sh "$B" "$ARCH" || exit 1
    start=$(date +%s)
    if [ "$ARCH" = amd64 ]; then
        echo "no vcan on this host: booting $(cat "$V/kernel.txt") in QEMU (no KVM)"
        # shellcheck disable=SC2086
        timeout 600 qemu-system-x86_64 -m 512 -smp 1 -nographic -no-reboot $QARGS \
            -kernel "$V/vmlinuz" -initrd "$V/initrd.cpio.gz" \
            -append "console=ttyS0 quiet panic=-1 loglevel=3$MODE" > "$V/console$SUF.log" 2>&1
    else
        echo "booting $(cat "$V/kernel.txt") in qemu-system-aarch64 -M virt (emulated)"
        timeout 900 qemu-system-aarch64 -M virt -cpu cortex-a57 -m 512 -smp 1 -nographic -no-reboot \
            -kernel "$V/vmlinuz" -initrd "$V/initrd.cpio.gz" \
            -append "console=ttyAMA0 quiet panic=-1 loglevel=3" > "$V/console$SUF.log" 2>&1
    fi
    echo "VM ran $(( $(date +%s) - start )) s"
    sh tests/vm/vm_files.sh "$V/console$SUF.log" "$V/out$SUF"
    [ -s "$V/out$SUF/results.txt" ] || { echo "no results from the VM:"; tail -30 "$V/console$SUF.log"; exit 1; }
    grep -m1 "@@VM up" "$V/console$SUF.log"
fi
python3 tests/vm/check_vcan.py --iface "$IFACE" --out "$V/out$SUF" --replay "$B/bin/towreplay" --config "$B/vm/test.ini"
