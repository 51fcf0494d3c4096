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
version=$(sed -n 's/^#define TOW_VERSION "\(.*\)"/\1/p' host_sim/support/tow_cli.h)
for p in $(sed -n "s/^PROGRAMS := //p" Makefile); do  # the Makefile's list
    "$B/bin/$p" --help > "$t/help" || { echo "$p --help failed"; exit 1; }
    head -1 "$t/help" | grep -q "^Usage: $p" || { echo "$p --help: no usage line"; exit 1; }
    # every long option in the source's option table has a line in --help (one file per program)
    src=host_sim/programs/$p.c
    [ -f "$src" ] || { echo "$p: no $src (a program is one file named like its binary)"; exit 1; }
    # an option table, or only --help and --version (tow_cli_simple)
    grep -q '{"[a-z-]*", [a-z_]*_argument\|tow_cli_simple(' "$src" || { echo "$src: no option table found"; exit 1; }
    for o in $(grep -ho '{"[a-z-]*", [a-z_]*_argument' "$src" | sed 's/{"\([a-z-]*\)".*/\1/'); do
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
"$B/bin/towid" --config "$t/bad.ini" examples/sortie.log >/dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "towid: bad config exited $rc, want 3"; exit 1; }
"$B/bin/towplan" --config "$t/bad.ini" >/dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "towplan: bad config exited $rc, want 3"; exit 1; }
"$B/bin/towsim" --integrate --config "$t/bad.ini" --tas 40 --cable 80 >/dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "towsim: bad config exited $rc, want 3"; exit 1; }
"$B/bin/towsim" --integrate --config examples/sortie.ini --tas 4O --cable 80 >/dev/null 2> "$t/e"; rc=$?
[ $rc -eq 2 ] && grep -qF "towsim: --tas: '4O' is not a number" "$t/e" || { echo "towsim --tas 4O: exit $rc"; cat "$t/e"; exit 1; }
"$B/bin/towreplay" --config examples/sortie.ini --format nosuch examples/sortie.log >/dev/null 2> "$t/e"; rc=$?
[ $rc -eq 2 ] && grep -qF "unknown log format 'nosuch' (known: blf, sqlite, candump, asc, trc, csv)" "$t/e" || { echo "--format nosuch: exit $rc"; cat "$t/e"; exit 1; }
# make help lists every phony target but the internal ones (a target without its `## ` line is
# invisible to a new engineer)
make -s help > "$t/help.txt"
for tg in $(sed -n 's/^\.PHONY: *//p; s/^        \(deps .*\)/\1/p' Makefile | tr -d '\\'); do
    case $tg in programs|bit-builds|fuzz-bins|stack) continue ;; esac
    grep -q "^  make $tg " "$t/help.txt" || { echo "make help does not list '$tg' (no ## comment beside it)"; exit 1; }
done
echo "$(sed -n "s/^PROGRAMS := //p" Makefile | wc -w) programs: --help describes every option, --version '$version' crc32 $want (= zlib over the table's source), exit 2 usage, 3 configuration; make help lists all $(wc -l < "$t/help.txt") targets"
