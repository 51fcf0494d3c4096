#!/bin/sh
# test_arm64.sh BUILD - the arm64 build (issue 18): make cross-arm64 (Debian's
# gcc-aarch64-linux-gnu, the :arm64 libraries), then under qemu-user
# (qemu-aarch64-static): towreplay's CSV, advisory frames and summary on
# the example sortie byte for byte the x86-64 build's, the same for the
# sortie as a BLF and an SQLite log (the readers), and towplan's tables
# at one altitude (the float core at 12 airspeeds and V_min at 20 lengths,
# and the double exact path; all three altitudes take a minute emulated).
set -u
B=${1:-build}
A=build-arm64
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
start=$(date +%s)
make -s cross-arm64 > "$t/log" 2>&1 || { tail -20 "$t/log"; fail "make cross-arm64"; }
file "$A/bin/towadvd" | grep -q "ARM aarch64" || fail "towadvd is not an arm64 program"
file "$A/bin/towreplay" | grep -q "ARM aarch64" || fail "towreplay is not an arm64 program"
Q=qemu-aarch64-static
/usr/bin/python3 tests/host/logfmt_write.py examples/sortie.log "$t" > /dev/null || fail "logfmt_write"
for log in examples/sortie.log "$t/blf-default.blf" "$t/sqlite.db"; do
    $Q "$A/bin/towreplay" --config examples/sortie.ini -o "$t/a.csv" --candump-out "$t/a.frames" "$log" 2> "$t/a.err" \
        || fail "arm64 towreplay on $log"
    "$B/bin/towreplay" --config examples/sortie.ini -o "$t/x.csv" --candump-out "$t/x.frames" "$log" 2> "$t/x.err" \
        || fail "towreplay on $log"
    cmp -s "$t/a.csv" "$t/x.csv" && cmp -s "$t/a.frames" "$t/x.frames" && cmp -s "$t/a.err" "$t/x.err" \
        || fail "arm64 and x86-64 differ on $(basename "$log")"
    echo "  $(basename "$log"): CSV ($(wc -l < "$t/a.csv") lines), advisory frames and summary byte for byte the x86-64 build's"
done
args="--config examples/sortie.ini --altitude-m 1500"
$Q "$A/bin/towplan" $args -o "$t/ap.csv" --vmin-out "$t/av.csv" --exact-out "$t/ae.csv" 2>/dev/null || fail "arm64 towplan"
"$B/bin/towplan" $args -o "$t/xp.csv" --vmin-out "$t/xv.csv" --exact-out "$t/xe.csv" 2>/dev/null || fail "towplan"
cmp -s "$t/ap.csv" "$t/xp.csv" && cmp -s "$t/av.csv" "$t/xv.csv" && cmp -s "$t/ae.csv" "$t/xe.csv" || fail "towplan's tables differ"
echo "  towplan: the band, V_min and the exact path's tables byte for byte the x86-64 build's"
echo "  cross build and these runs: $(( $(date +%s) - start )) s"
