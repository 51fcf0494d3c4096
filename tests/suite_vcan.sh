# suite_vcan.sh - sourced by run_all.sh: towadvd on a real kernel's vcan
# (directly where the host has vcan, else in a QEMU VM with Debian's kernel).
[ -n "${SKIP_VCAN:-}" ] || check vcan-integration sh tests/vm/test_vcan.sh "$B"
[ -n "${SKIP_VCAN:-}" ] || check vcan-integration-arm64 sh -c "make -s cross-arm64 > /dev/null && sh tests/vm/test_vcan.sh $B arm64"
[ -n "${SKIP_VCAN:-}" ] || check slcan-linux-driver-peer sh tests/vm/test_slcan.sh "$B"
[ -n "${SKIP_VCAN:-}" ] || check kvaser-pci-sja1000-integration sh tests/vm/test_vcan.sh "$B" amd64 kvaser
