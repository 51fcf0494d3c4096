#!/bin/sh
# build_initramfs.sh BUILD - the test VM: Debian's stock kernel (fetched with
# apt-get download, unpacked with dpkg-deb -x, never installed) and an
# initramfs with busybox-static, the CAN modules, can-utils, towadvd, towview,
# curl and the
# shared libraries they need (from ldd), the scenario and its data.
set -eu
B=${1:-build}
V=$B/vm
pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/^ *Depends: \(linux-image-[0-9].*-amd64\)$/\1/p' | head -1)
[ -n "$pkg" ] || { apt-get update -q >/dev/null && pkg=$(apt-cache depends linux-image-amd64 | sed -n 's/^ *Depends: \(linux-image-[0-9].*-amd64\)$/\1/p' | head -1); }
[ -n "$pkg" ] || { echo "cannot find Debian's linux-image package"; exit 1; }
if [ ! -f "$V/kroot/.done-$pkg" ]; then
    rm -rf "$V/kroot" "$V"/linux-image-*.deb
    (cd "$V" && apt-get download "$pkg" >/dev/null)
    dpkg-deb -x "$V"/linux-image-*.deb "$V/kroot"
    touch "$V/kroot/.done-$pkg"
fi
echo "$pkg" > "$V/kernel.txt"
cp "$V"/kroot/boot/vmlinuz-* "$V/vmlinuz"
kmod=$(ls -d "$V"/kroot/lib/modules/*)/kernel
R=$V/initrd
rm -rf "$R"; mkdir -p "$R/bin" "$R/mod" "$R/proc" "$R/sys" "$R/dev" "$R/tmp" "$R/data" "$R/lib64" "$R/out"
cp /bin/busybox "$R/bin/busybox"
for a in $("$R/bin/busybox" --list); do [ "$a" = busybox ] || ln -sf busybox "$R/bin/$a"; done
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do
    cp "$kmod/$m" "$R/mod/"
done
for p in candump canplayer cansend cangen; do cp "$(command -v $p)" "$R/bin/"; done
cp "$B/bin/towadvd" "$B/bin/towview" "$(command -v curl)" "$R/bin/"
cp "$B/bit/towadvd" "$R/bin/towadvd_flip" # one wire-table bit flipped (make bit-builds)
cp "$B/tests/notify_listen" "$R/bin/"      # systemd's notify socket, stood in for
# shared libraries of the dynamically linked programs, at their own paths
for p in "$R/bin/candump" "$R/bin/canplayer" "$R/bin/cansend" "$R/bin/cangen" "$R/bin/towadvd" "$R/bin/towview" \
         "$R/bin/towadvd_flip" "$R/bin/notify_listen" \
         "$R/bin/curl"; do
    ldd "$p" | awk '/=> \// { print $3 } /^\t\/lib/ { print $1 }'
done | sort -u | while read -r lib; do
    mkdir -p "$R$(dirname "$lib")"; cp -L "$lib" "$R$lib"
done
cp "$V/main.log" "$V/parted.log" "$V/test.ini" "$R/data/"
cp -r web "$R/data/web"
cp /usr/share/javascript/chart.js/chart.min.js "$R/data/chart.min.js"
cp tests/vm/scenario.sh "$R/scenario.sh"
cat > "$R/init" <<'INIT'
#!/bin/sh
mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev
for m in can can-raw can-dev vcan; do insmod /mod/$m.ko || echo "insmod $m failed"; done
ip link set lo up
ip link add dev vcan0 type vcan && ip link set vcan0 up
echo "@@VM up: $(uname -r)"
sh /scenario.sh vcan0 /out /bin /data
for f in /out/*; do echo "@@FILE $(basename $f)"; cat "$f"; echo "@@END"; done
poweroff -f
INIT
chmod +x "$R/init"
(cd "$R" && find . | cpio -o -H newc 2>/dev/null | gzip -1 > ../initrd.cpio.gz)
echo "initramfs: $(du -h "$V/initrd.cpio.gz" | cut -f1), kernel $pkg"
