#!/bin/sh
# test_install.sh BUILD - make install (issue 18): the tree under DESTDIR with
# PREFIX=/usr, every man page rendering without a warning (man --warnings)
# and naming every option its program's --help has, the systemd units clean
# under systemd-analyze verify (installed with every path absolute into a
# scratch directory, so verify finds the programs and the pages), and the
# installed towreplay replaying the installed example to the build's CSV.
set -u
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
make -s install BUILD="$B" DESTDIR="$t/root" PREFIX=/usr > "$t/log" 2>&1 || { cat "$t/log"; fail "make install"; }
(cd "$t/root" && find . -type f | sort) > "$t/tree"
cat > "$t/want" <<'TREE'
./etc/default/towview
./etc/towadvisor/lateral.ini
./etc/towadvisor/loadcell.ini
./etc/towadvisor/sortie.ini
./lib/systemd/system/towadvd@.service
./lib/systemd/system/towview.service
./usr/bin/towdbc
./usr/bin/towgen
./usr/bin/towid
./usr/bin/towplan
./usr/bin/towreplay
./usr/bin/towsim
./usr/bin/towview
./usr/sbin/towadvd
./usr/share/man/man1/towdbc.1
./usr/share/man/man1/towgen.1
./usr/share/man/man1/towid.1
./usr/share/man/man1/towplan.1
./usr/share/man/man1/towreplay.1
./usr/share/man/man1/towsim.1
./usr/share/man/man1/towview.1
./usr/share/man/man5/towadvisor.ini.5
./usr/share/man/man8/towadvd.8
./usr/share/towadvisor/80-can0.network
./usr/share/towadvisor/examples/icing.scn
./usr/share/towadvisor/examples/parted.scn
./usr/share/towadvisor/examples/snag.scn
./usr/share/towadvisor/examples/sortie.log
./usr/share/towadvisor/examples/sortie.scn
./usr/share/towadvisor/examples/turbulence.scn
./usr/share/towadvisor/towadvisor.dbc
./usr/share/towadvisor/web/index.html
./usr/share/towadvisor/web/towview.css
./usr/share/towadvisor/web/towview.js
TREE
cmp -s "$t/tree" "$t/want" || { diff "$t/want" "$t/tree"; fail "the install tree"; }
echo "  install tree: $(wc -l < "$t/tree") files under DESTDIR with PREFIX=/usr"
R=$t/root/usr/share/man
for m in "$R"/man1/*.1 "$R"/man5/*.5 "$R"/man8/*.8; do
    w=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l "$m" 2>&1 >/dev/null)
    [ -z "$w" ] || fail "$(basename "$m"): $w"
    p=$(basename "$m" | sed 's/\.[158]$//')
    if [ -x "$B/bin/$p" ]; then
        for o in $("$B/bin/$p" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
            LC_ALL=C.UTF-8 MANWIDTH=200 man -l "$m" 2>/dev/null | sed 's/‐/-/g' | grep -q -- "$o" || fail "$(basename "$m") lacks $o"
        done
    fi
done
grep -q "^\.B mass_kg" "$R/man5/towadvisor.ini.5" && grep -q "tension\\\\_low\\\\_fraction\|tension_low_fraction" "$R/man5/towadvisor.ini.5" \
    || fail "towadvisor.ini(5) lacks docs/configuration.md's keys"
echo "  man pages: 8, none with a warning, each with every option of its --help"
# the units, every path absolute into the scratch tree: verify checks the programs and pages exist
make -s install BUILD="$B" PREFIX="$t/v/usr" SYSCONFDIR="$t/v/etc" UNITDIR="$t/v/units" > "$t/log" 2>&1 || { cat "$t/log"; fail "install for verify"; }
cp "$t/v/units/towadvd@.service" "$t/v/units/towadvd@can0.service"
MANPATH="$t/v/usr/share/man:" systemd-analyze verify "$t/v/units/towadvd@can0.service" "$t/v/units/towview.service" > "$t/verify" 2>&1 \
    || { cat "$t/verify"; fail "systemd-analyze verify"; }
[ ! -s "$t/verify" ] || { cat "$t/verify"; fail "systemd-analyze verify said something"; }
for k in Type=notify WatchdogSec= Restart=on-failure DynamicUser=yes NoNewPrivileges=yes ProtectSystem=strict \
         'RestrictAddressFamilies=AF_CAN AF_UNIX$' 'CapabilityBoundingSet=$' MemoryDenyWriteExecute=yes; do
    grep -q "^$k" "$t/root/lib/systemd/system/towadvd@.service" || fail "towadvd@.service lacks $k"
done
grep -q "^RestrictAddressFamilies=AF_CAN AF_UNIX AF_INET AF_INET6$" "$t/root/lib/systemd/system/towview.service" || fail "towview.service's families"
echo "  systemd-analyze verify: towadvd@can0.service and towview.service clean; hardening keys present"
# the installed programs work from the installed files
"$t/root/usr/bin/towreplay" --config "$t/root/etc/towadvisor/sortie.ini" -o "$t/inst.csv" \
    "$t/root/usr/share/towadvisor/examples/sortie.log" 2>/dev/null || fail "installed towreplay"
"$B/bin/towreplay" --config examples/sortie.ini -o "$t/build.csv" examples/sortie.log 2>/dev/null || fail "towreplay"
cmp -s "$t/inst.csv" "$t/build.csv" || fail "the installed towreplay's CSV differs"
echo "  the installed towreplay on the installed example: the build's CSV byte for byte"
