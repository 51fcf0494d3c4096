#!/bin/sh
# test_deb.sh BUILD - the Debian package (issue 18): make deb from the
# committed tree (dpkg-buildpackage, debhelper), lintian with no error and
# no warning, and the package unpacked into a scratch root running its
# towreplay on its own example to the build's CSV.
set -u
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
make -s deb BUILD="$B" > "$t/log" 2>&1 || { tail -30 "$t/log"; fail "make deb"; }
deb=$(ls "$B"/deb/towadvisor_*_*.deb | grep -v dbgsym | head -1)
[ -f "$deb" ] || fail "no .deb"
! grep -q "^[EW]:" "$B/deb/lintian.txt" || { cat "$B/deb/lintian.txt"; fail "lintian"; }
echo "  $(basename "$deb"): $(stat -c %s "$deb") bytes; lintian: $(grep -c '^[EW]:' "$B/deb/lintian.txt") errors or warnings"
dpkg-deb -I "$deb" | sed -n 's/^ Depends: /  depends: /p'
dpkg-deb -x "$deb" "$t/root" || fail "dpkg-deb -x"
"$t/root/usr/bin/towreplay" --config "$t/root/etc/towadvisor/sortie.ini" -o "$t/pkg.csv" \
    "$t/root/usr/share/towadvisor/examples/sortie.log" 2>/dev/null || fail "the package's towreplay"
"$B/bin/towreplay" --config examples/sortie.ini -o "$t/build.csv" examples/sortie.log 2>/dev/null || fail "towreplay"
cmp -s "$t/pkg.csv" "$t/build.csv" || fail "the package's CSV differs from the build's"
"$t/root/usr/sbin/towadvd" --version > /dev/null || fail "the package's towadvd"
echo "  unpacked into a scratch root: its towreplay on its example gives the build's CSV byte for byte"
