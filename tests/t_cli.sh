#!/bin/sh
# Every program's command line (tow_cli.h): --help exits 0 with a usage
# line and one line per long option the program accepts; --version exits 0
# with the one project version and the wire table's CRC-32, which must
# equal zlib's crc32 of the table's floats as the C source spells them
# (an independent computation of the bytes and of the CRC); an unknown
# option exits 2; a configuration that does not load exits 3.
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
want=$(/usr/bin/python3 - <<'PY'
import re, struct, zlib
src = open("firmware/tow_wire_table.c").read()
body = src[src.index("tow_wire_tbl"):]
vals = [float(x) for x in re.findall(r"(-?[0-9][0-9.e+-]*)f\b", body)]
assert len(vals) == 33 * 5 * 40, len(vals)
print("%08x" % zlib.crc32(struct.pack("<%df" % len(vals), *vals)))
PY
) || exit 1
version=$(sed -n 's/^#define TOW_VERSION "\(.*\)"/\1/p' host_sim/tow_cli.h)
for p in towgen towreplay towsim towadvd towdbc towview towplan; do
    "$B/bin/$p" --help > "$t/help" || { echo "$p --help failed"; exit 1; }
    head -1 "$t/help" | grep -q "^Usage: $p" || { echo "$p --help: no usage line"; exit 1; }
    # every long option in the source's option table has a line in --help
    for o in $(grep -ho '{"[a-z-]*", [a-z_]*_argument' host_sim/$p.c hal/linux/$p.c 2>/dev/null | sed 's/{"\([a-z-]*\)".*/\1/'); do
        grep -q -- "--$o\b" "$t/help" || { echo "$p --help does not describe --$o"; exit 1; }
    done
    v=$("$B/bin/$p" --version) || { echo "$p --version failed"; exit 1; }
    [ "$v" = "$p (towadvisor $version) wire table crc32 $want" ] || { echo "$p --version: '$v', want crc $want"; exit 1; }
    "$B/bin/$p" --no-such-option >/dev/null 2>&1; rc=$?
    [ $rc -eq 2 ] || { echo "$p: unknown option exited $rc, want 2"; exit 1; }
done
printf '[body]\nmass_kg = -1\n' > "$t/bad.ini"
"$B/bin/towreplay" --config "$t/bad.ini" examples/sortie.log >/dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "towreplay: bad config exited $rc, want 3"; exit 1; }
"$B/bin/towadvd" --iface vcan0 --config "$t/bad.ini" >/dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "towadvd: bad config exited $rc, want 3"; exit 1; }
"$B/bin/towview" --http 127.0.0.1:1 --log examples/sortie.log --config "$t/bad.ini" >/dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "towview: bad config exited $rc, want 3"; exit 1; }
"$B/bin/towplan" --config "$t/bad.ini" >/dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "towplan: bad config exited $rc, want 3"; exit 1; }
"$B/bin/towsim" --integrate --config "$t/bad.ini" --tas 40 --cable 80 >/dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "towsim: bad config exited $rc, want 3"; exit 1; }
"$B/bin/towsim" --integrate --config examples/sortie.ini --tas 4O --cable 80 >/dev/null 2> "$t/e"; rc=$?
[ $rc -eq 2 ] && grep -qF "towsim: --tas: '4O' is not a number" "$t/e" || { echo "towsim --tas 4O: exit $rc"; cat "$t/e"; exit 1; }
"$B/bin/towreplay" --config examples/sortie.ini --format nosuch examples/sortie.log >/dev/null 2> "$t/e"; rc=$?
[ $rc -eq 2 ] && grep -qF "unknown log format 'nosuch' (known: blf, sqlite, candump, asc, trc, csv)" "$t/e" || { echo "--format nosuch: exit $rc"; cat "$t/e"; exit 1; }
# the README's list of targets is make help's
make -s help > "$t/help.txt"
awk '/`make help` lists every target:/ { f = 1; next } f && /^```$/ { if (n++) exit; next } f && n' README.md > "$t/readme.txt"
cmp -s "$t/help.txt" "$t/readme.txt" || { echo "README's target list is not make help's:"; diff "$t/readme.txt" "$t/help.txt"; exit 1; }
echo "7 programs: --help describes every option, --version '$version' crc32 $want (= zlib over the table's source), exit 2 usage, 3 configuration; README lists make help's $(wc -l < "$t/help.txt") targets"
