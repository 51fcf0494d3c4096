#!/bin/sh
# build_initramfs.sh BUILD [ARCH] - the test VM for ARCH (amd64, the
# default, or arm64): Debian's stock kernel (fetched with apt-get download,
# unpacked with dpkg-deb -x, never installed) and an initramfs with
# busybox-static, the CAN modules, can-utils, towadvd, towview, curl (amd64;
# the arm64 VM uses busybox's wget) and the shared libraries they need, the
# scenario and its data. amd64 takes the host's programs and BUILD's; arm64
# takes Debian's arm64 packages (unpacked the same way) and build-arm64's
# (make cross-arm64), their libraries found by the arm64 loader under
# qemu-user. Into BUILD/vm (amd64) or BUILD/vm-arm64.
set -eu
B=${1:-build}
ARCH=${2:-amd64}
if [ "$ARCH" = amd64 ]; then V=$B/vm; P=$B; else V=$B/vm-$ARCH; P=build-$ARCH; fi
mkdir -p "$V"
kpkg() { apt-cache depends "linux-image-$ARCH:$ARCH" 2>/dev/null | sed -n "s/^ *Depends: \\(linux-image-[0-9].*-$ARCH\\)\\(:$ARCH\\)\\{0,1\\}\$/\\1/p" | head -1; }
pkg=$(kpkg)
[ -n "$pkg" ] || { apt-get update -q >/dev/null && pkg=$(kpkg); }
[ -n "$pkg" ] || { echo "cannot find Debian's linux-image package for $ARCH"; exit 1; }
if [ ! -f "$V/kroot/.done-$pkg" ]; then
    rm -rf "$V/kroot" "$V"/linux-image-*.deb
    (cd "$V" && apt-get download "$pkg:$ARCH" >/dev/null 2>&1)
    dpkg-deb -x "$V"/linux-image-*.deb "$V/kroot"
    touch "$V/kroot/.done-$pkg"
fi
echo "$pkg" > "$V/kernel.txt"
cp "$V"/kroot/boot/vmlinuz-* "$V/vmlinuz"
kmod=$(ls -d "$V"/kroot/lib/modules/*)/kernel
R=$V/initrd
rm -rf "$R"; mkdir -p "$R/bin" "$R/mod" "$R/proc" "$R/sys" "$R/dev" "$R/tmp" "$R/data" "$R/lib64" "$R/out"
if [ "$ARCH" = amd64 ]; then
    cp /bin/busybox "$R/bin/busybox"
    for p in candump canplayer cansend cangen slcand; do cp "$(command -v $p)" "$R/bin/"; done
    cp "$(command -v curl)" "$R/bin/"
    libs() { ldd "$1" | awk '/=> \// { print $3 } /^\t\/lib/ { print $1 }'; }
    run=""
else
    # Debian's own arm64 busybox and can-utils, unpacked (not installed)
    if [ ! -f "$V/pk/.done" ]; then
        rm -rf "$V/pk"; mkdir -p "$V/pk"
        (cd "$V/pk" && apt-get download "busybox-static:$ARCH" "can-utils:$ARCH" >/dev/null 2>&1)
        for d in "$V"/pk/*.deb; do dpkg-deb -x "$d" "$V/pk/root"; done
        touch "$V/pk/.done"
    fi
    cp "$V/pk/root/bin/busybox" "$R/bin/busybox"
    for p in candump canplayer cansend cangen slcand; do cp "$V/pk/root/usr/bin/$p" "$R/bin/"; done
    # the arm64 loader (from the :arm64 libc the cross build installed) lists what a program needs
    ld=/lib/ld-linux-aarch64.so.1
    libs() { qemu-aarch64-static "$ld" --list "$1" | awk '/=> \// { print $3 } /^\t\/lib/ { print $1 }'; echo "$ld"; }
fi
for a in $("$R/bin/busybox" --list 2>/dev/null || qemu-aarch64-static "$R/bin/busybox" --list); do
    [ "$a" = busybox ] || ln -sf busybox "$R/bin/$a"
done
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko \
         drivers/net/can/slcan/slcan.ko drivers/net/can/sja1000/sja1000.ko drivers/net/can/sja1000/kvaser_pci.ko; do
    cp "$kmod/$m" "$R/mod/"
done
cp "$P/bin/towadvd" "$P/bin/towview" "$R/bin/"
# iproute2's ip as ip2 (busybox's cannot set a CAN controller's bit rate)
[ "$ARCH" != amd64 ] || cp /bin/ip "$R/bin/ip2"
cp "$P/bit/towadvd" "$R/bin/towadvd_flip" # one wire-table bit flipped (make bit-builds)
cp "$P/tests/notify_listen" "$R/bin/"      # systemd's notify socket, stood in for
# shared libraries of the dynamically linked programs, at their own paths
for p in "$R/bin/candump" "$R/bin/canplayer" "$R/bin/cansend" "$R/bin/cangen" "$R/bin/slcand" "$R/bin/towadvd" "$R/bin/towview" \
         "$R/bin/towadvd_flip" "$R/bin/notify_listen" $( [ -f "$R/bin/curl" ] && echo "$R/bin/curl") \
         $( [ -f "$R/bin/ip2" ] && echo "$R/bin/ip2"); do
    libs "$p"
done | sort -u | while read -r lib; do
    mkdir -p "$R$(dirname "$lib")"; cp -L "$lib" "$R$lib"
done
cp "$B/vm/main.log" "$B/vm/parted.log" "$B/vm/test.ini" "$R/data/"
for f in watch.log watch.ini; do [ ! -f "$B/vm/$f" ] || cp "$B/vm/$f" "$R/data/"; done # tests/vm/test_watch.sh's
cp -r web "$R/data/web"
cp /usr/share/javascript/chart.js/chart.min.js "$R/data/chart.min.js"
cp tests/vm/scenario.sh "$R/scenario.sh"
cp tests/vm/slcan_scenario.sh "$R/slcan_scenario.sh"
cp tests/vm/watch_scenario.sh "$R/watch_scenario.sh"
# the kernel's command line picks the scenario: tow.mode=slcan (tests/vm/test_slcan.sh)
# or slcan-player (tests/target/test_slcan.sh), an SLCAN adapter on the second serial
# port; kvaser (test_vcan.sh BUILD amd64 kvaser), the vcan scenario on two Kvaser PCI
# controllers (SJA1000) on one QEMU can-bus, towadvd on can0, the rest on can1; watch
# (tests/vm/test_watch.sh), a low-damping flight for the damping watch on vcan0; else
# vcan's (test_vcan.sh)
cat > "$R/init" <<'INIT'
#!/bin/sh
mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev
for m in can can-raw can-dev vcan slcan; do insmod /mod/$m.ko || echo "insmod $m failed"; done
ip link set lo up
echo "@@VM up: $(uname -r) $(uname -m)"
case " $(cat /proc/cmdline) " in
*" tow.mode=slcan "*) sh /slcan_scenario.sh /dev/ttyS1 /out echo ;;
*" tow.mode=slcan-player "*) sh /slcan_scenario.sh /dev/ttyS1 /out player ;;
*" tow.mode=watch "*) sh /watch_scenario.sh /out ;;
*" tow.mode=kvaser "*)
    insmod /mod/sja1000.ko && insmod /mod/kvaser_pci.ko || echo "insmod kvaser_pci failed"
    for c in can0 can1; do ip2 link set $c type can bitrate 500000 restart-ms 100 && ip2 link set $c up; done
    sh /scenario.sh can1 /out /bin /data can0 ;;
*) ip link add dev vcan0 type vcan && ip link set vcan0 up && sh /scenario.sh vcan0 /out /bin /data ;;
esac
for f in /out/*; do echo "@@FILE $(basename $f)"; cat "$f"; echo "@@END"; done
poweroff -f
INIT
chmod +x "$R/init"
(cd "$R" && find . | cpio -o -H newc 2>/dev/null | gzip -1 > ../initrd.cpio.gz)
echo "initramfs: $(du -h "$V/initrd.cpio.gz" | cut -f1), kernel $pkg"
