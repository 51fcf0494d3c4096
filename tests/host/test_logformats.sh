#!/bin/sh
# test_logformats.sh BUILD - every log reader against independent writers
# (issue 17): the same frames written by python-can 4.1 (TRC 2.1, BLF at
# four compression levels and with small containers, SQLite, candump with
# its " R" suffix), by can-utils' log2asc (ASC), by gzip and xz, TRC 1.1
# and relative ASC time stamps from tests/host/logfmt_write.py and a conversion
# here, and every PEAK TRC version from tests/host/trc_write.py (python-can
# 4.1 the second reader of 1.0, 1.1 and 2.1); each replays to exactly the
# candump replay's CSV. Then bad input
# for each reader: a clear FILE:LINE / FILE@OFFSET message, skipped and
# counted or (a broken header) exit 1, never a crash; --summary-json.
set -u
B=${1:-build}
R=$B/bin/towreplay
CFG=examples/sortie.ini
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
n=0; bad=0
ok() { n=$((n + 1)); }
no() { echo "FAIL: $*"; bad=$((bad + 1)); }

# the sortie with frames that are not ours among its own (29-bit, remote,
# error, CAN FD), every time stamp moved by 0-999 us so that microseconds count
/usr/bin/python3 - examples/sortie.log "$t/mixed.log" <<'PY' || exit 1
import sys
out = []
last = 0
for i, l in enumerate(open(sys.argv[1])):
    ts, rest = l[1:].split(")", 1)
    s, us = ts.split(".")
    t = last = max(int(s) * 1000000 + int(us) + i * 37 % 1000, last)
    out.append("(%d.%06d)%s" % (t // 1000000, t % 1000000, rest))
    if i % 50 == 7:
        for extra in ("1234ABCD#0102", "123#R", "20000080#0000000000000000", "123##1AABBCC"):
            out.append("(%d.%06d) can0 %s\n" % (t // 1000000, t % 1000000, extra))
open(sys.argv[2], "w").writelines(out)
PY
"$R" -c "$CFG" -o "$t/mixed.csv" "$t/mixed.log" 2>"$t/mixed.err" || { cat "$t/mixed.err"; exit 1; }
"$R" -c "$CFG" -o "$t/plain.csv" examples/sortie.log 2>/dev/null || exit 1
grep -q "not ours (29-bit/RTR/FD/error) 4200" "$t/mixed.err" || no "the mixed log's not-ours count: $(sed -n 2p "$t/mixed.err")"

mkdir "$t/w" "$t/p"
/usr/bin/python3 tests/host/logfmt_write.py "$t/mixed.log" "$t/w" >/dev/null || exit 1
/usr/bin/python3 tests/host/logfmt_write.py examples/sortie.log "$t/p" >/dev/null || exit 1
log2asc -I "$t/mixed.log" -O "$t/w/log2asc.asc" can0 || exit 1
log2asc -4 -n -I examples/sortie.log -O "$t/p/log2asc-4-crlf.asc" can0 || exit 1
# relative time stamps: each event's time from the one before (Vector's "timestamps relative")
/usr/bin/python3 - "$t/w/log2asc.asc" "$t/w/relative.asc" <<'PY' || exit 1
import sys
last = 0
out = []
for l in open(sys.argv[1]):
    w = l.split()
    if l.startswith("base"):
        l = "base hex  timestamps relative\n"
    elif w and w[0][0].isdigit():
        s, f = w[0].split(".")
        t = int(s) * 1000000 + int(f)
        l = l.replace(w[0], "%d.%06d" % ((t - last) // 1000000, (t - last) % 1000000), 1)
        last = t
    out.append(l)
open(sys.argv[2], "w").writelines(out)
PY
gzip -c "$t/mixed.log" > "$t/w/mixed.log.gz"; xz -c "$t/mixed.log" > "$t/w/mixed.log.xz"
gzip -c "$t/w/blf-default.blf" > "$t/w/blf.blf.gz"; xz -9 -c "$t/w/trc21.trc" > "$t/w/trc.trc.xz"
for f in "$t"/w/* "$t"/p/*; do
    case $f in "$t/p/"*) ref=$t/plain.csv ;; *) ref=$t/mixed.csv ;; esac
    if "$R" -c "$CFG" -o "$t/o.csv" "$f" 2>"$t/o.err" && cmp -s "$t/o.csv" "$ref"; then
        ok; echo "  $(basename "$f"): $(sed -n 1p "$t/o.err" | sed 's/.*(\(.*\))$/\1/'), CSV identical"
    else
        no "$(basename "$f"): $(head -3 "$t/o.err")"
    fi
done
# PEAK TRC, every version its document defines (tests/host/trc_write.py): each
# replays to exactly the candump replay of the same frames at the times the
# version encodes, with nothing malformed and every line that is not ours
# (a remote, a 29-bit, an error frame and the version's bus events; 2.x
# also CAN FD, error counters, 2.1 a user event) counted as such; python-can
# 4.1 reads 1.0, 1.1 and 2.1, and its reading replays the same
mkdir "$t/trc"
/usr/bin/python3 tests/host/trc_write.py examples/sortie.log "$t/trc" >/dev/null || exit 1
for v in 10 11 12 13 20 21; do
    case $v in 1?) per=4 ;; 20) per=6 ;; *) per=7 ;; esac
    "$R" -c "$CFG" -o "$t/trc/r$v.csv" "$t/trc/ref$v.log" 2>/dev/null || exit 1
    "$R" -c "$CFG" -o "$t/trc/o$v.csv" "$t/trc/trc$v.trc" 2>"$t/trc/e$v" || { no "TRC $v: $(head -3 "$t/trc/e$v")"; continue; }
    inserts=$(grep -c '' "$t/trc/ref$v.log" | awk '{ print int(($1 - 18 + 39) / 40) }')
    if cmp -s "$t/trc/o$v.csv" "$t/trc/r$v.csv" && grep -q "malformed and skipped 0, not ours (29-bit/RTR/FD/error) $((inserts * per))" "$t/trc/e$v"; then
        ok; echo "  TRC $(echo $v | sed 's/./&./'): CSV identical to its frames' candump replay, $((inserts * per)) lines not ours"
    else
        no "TRC $v: $(sed -n 2p "$t/trc/e$v")"
    fi
done
for v in 10 11 21; do
    "$R" -c "$CFG" -o "$t/trc/p$v.csv" "$t/trc/pc$v.trc" 2>/dev/null && "$R" -c "$CFG" -o "$t/trc/q$v.csv" "$t/trc/pc$v.log" 2>/dev/null &&
        cmp -s "$t/trc/p$v.csv" "$t/trc/q$v.csv" && cmp -s "$t/trc/p$v.csv" "$t/trc/r$v.csv" &&
        { ok; echo "  TRC $(echo $v | sed 's/./&./'): python-can 4.1's reading replays the same"; } || no "TRC $v against python-can"
done
# a pipe: the compressed stream on stdin
if gzip -c "$t/mixed.log" | "$R" -c "$CFG" -o "$t/o.csv" - 2>/dev/null && cmp -s "$t/o.csv" "$t/mixed.csv"; then ok; else no "gzip on stdin"; fi
# --format overrides the detection; a wrong one is refused for what it is
"$R" -c "$CFG" --format blf -o /dev/null "$t/mixed.log" 2>"$t/o.err"; rc=$?
[ $rc -eq 1 ] && grep -q "mixed.log@0: not a BLF file header" "$t/o.err" && ok || no "--format blf on a candump log: rc $rc $(cat "$t/o.err")"

# ---- bad input ----
# expect NAME RC PATTERN -- ARGS: towreplay's exit code and a line of stderr
expect() {
    name=$1 want=$2 pat=$3; shift 4
    "$R" -c "$CFG" -o "$t/o.csv" "$@" 2>"$t/o.err"; rc=$?
    if [ $rc -eq "$want" ] && grep -q -- "$pat" "$t/o.err"; then
        ok; echo "  $name: exit $rc, $(grep -m1 -- "$pat" "$t/o.err")"
    else
        no "$name: exit $rc (want $want), no '$pat' in: $(head -5 "$t/o.err")"
    fi
}
W=$t/w
head -c 200000 "$W/blf-default.blf" > "$t/trunc.blf"
expect "BLF truncated" 0 "trunc.blf@[0-9]*: object of [0-9]* bytes (type 10) runs past the end of the file" -- "$t/trunc.blf"
expect "BLF truncated, --strict" 1 "runs past the end of the file.*--strict" -- --strict "$t/trunc.blf"
/usr/bin/python3 - "$W/blf-default.blf" "$t" <<'PY' || exit 1
import struct, sys
d = bytearray(open(sys.argv[1], "rb").read())
t = sys.argv[2]
hs = struct.unpack_from("<I", d, 4)[0]
first = hs                                   # the first container
size1 = struct.unpack_from("<I", d, first + 8)[0]
last = first
while last + size1 + size1 % 4 < len(d):
    last += size1 + size1 % 4
    size1 = struct.unpack_from("<I", d, last + 8)[0]
# the last container's size pointing past the end of the file
e = bytearray(d); struct.pack_into("<I", e, last + 8, len(d) - last + 100); open(t + "/past.blf", "wb").write(e)
# a bad zlib stream in the first container (its data from byte 32 on)
z = bytearray(d); z[first + 40:first + 48] = b"\xff" * 8; open(t + "/badzlib.blf", "wb").write(z)
# a wrong magic
m = bytearray(d); m[0:4] = b"LOGX"; open(t + "/magic.blf", "wb").write(m)
# an unknown compression method
c = bytearray(d); struct.pack_into("<H", c, first + 16, 7); open(t + "/method.blf", "wb").write(c)
PY
expect "BLF object size past the end" 0 "past.blf@[0-9]*: object of [0-9]* bytes (type 10) runs past the end" -- "$t/past.blf"
expect "BLF bad zlib stream" 0 "badzlib.blf@144: container's zlib data" -- "$t/badzlib.blf"
grep -q "malformed and skipped 1," "$t/o.err" && ok || no "bad zlib: one container skipped, counted: $(sed -n 2p "$t/o.err")"
expect "BLF unknown compression" 0 "method.blf@144: container compressed neither with zlib" -- "$t/method.blf"
expect "BLF wrong magic" 1 "not a log format towreplay reads" -- "$t/magic.blf"
expect "BLF wrong magic, --format blf" 1 "magic.blf@0: not a BLF file header" -- --format blf "$t/magic.blf"
sed 's/^;\$COLUMNS=N,O,T,B,I,d,R,L,D/;$COLUMNS=N,O,T,B,Q,I,d,R,L,D/' "$W/trc21.trc" > "$t/cols.trc"
expect "TRC unknown column" 1 "cols.trc:3: unknown column 'Q' in \$COLUMNS" -- "$t/cols.trc"
sed 's/^;\$FILEVERSION=2.1/;$FILEVERSION=3.0/' "$W/trc21.trc" > "$t/ver.trc"
expect "TRC unknown version" 1 "ver.trc:1: TRC version '3.0' is not one PEAK defines" -- "$t/ver.trc"
# each version's own refusals
T=$t/trc
sed '20s/^\(  *[0-9]*)  *[0-9.]*\)  *[0-9]*  /\1  17  /' "$T/trc12.trc" > "$t/bus.trc"
expect "TRC 1.2 bus out of range" 0 "bus.trc:20: bus is not a number 1 to 16 (skipped)" -- "$t/bus.trc"
sed '20s/  -  /  x  /' "$T/trc13.trc" > "$t/res.trc"
expect "TRC 1.3 reserved column" 0 "res.trc:20: the reserved column is not '-' (skipped)" -- "$t/res.trc"
sed '20s/  Rx   /  Rq   /; 20s/  Tx   /  Rq   /' "$T/trc11.trc" > "$t/type11.trc"
expect "TRC 1.1 unknown type" 0 "type11.trc:20: unknown message type (Rx, Tx, Warng, Error are) (skipped)" -- "$t/type11.trc"
sed '20s/ Rx / Rq /; 20s/ Tx / Rq /' "$T/trc20.trc" > "$t/dir20.trc"
expect "TRC 2.0 direction" 0 "dir20.trc:20: direction is not Rx or Tx (skipped)" -- "$t/dir20.trc"
sed 's/^;\$COLUMNS=N,O,T,I,d,l,D/;$COLUMNS=N,O,T,I,d,D/' "$T/trc20.trc" > "$t/nolen.trc"
expect "TRC 2.0 columns without a length" 1 "nolen.trc:3: \$COLUMNS needs O, T, I, L (or l) and D last" -- "$t/nolen.trc"
sed '/^;\$COLUMNS/d' "$T/trc20.trc" > "$t/nocols.trc"
expect "TRC 2.0 without its columns" 1 "nocols.trc:[0-9]*: a TRC 2.x message before ;\$COLUMNS" -- "$t/nocols.trc"
sed '12s/^\(  *[0-9]*)\)  *[0-9]*/\1  12x4/' "$T/trc10.trc" > "$t/off10.trc"
expect "TRC 1.0 offset" 0 "off10.trc:12: time offset is not milliseconds (skipped)" -- "$t/off10.trc"
head -c 1000000 "$W/trc21.trc" > "$t/trunc.trc"
expect "TRC truncated" 0 "trunc.trc:[0-9]*: fewer data bytes than the DLC says (skipped)" -- "$t/trunc.trc"
head -c 1000000 "$W/log2asc.asc" > "$t/trunc.asc"
expect "ASC truncated" 0 "trunc.asc:[0-9]*: .* (skipped)" -- "$t/trunc.asc"
awk 'NR == 1000 { $1 = "0.100000" } { print }' "$W/log2asc.asc" > "$t/back.asc"
expect "ASC time goes backwards" 0 "back.asc:1000: time stamp goes backwards (skipped)" -- "$t/back.asc"
sed '2s/base hex/base oct/' "$W/log2asc.asc" > "$t/base.asc"
expect "ASC unknown base" 1 "base.asc:2: base is neither 'hex' nor 'dec': oct" -- "$t/base.asc"
awk 'NR >= 500 && !done && / d 8 / { sub(/ d 8 /, " d 9 "); done = 1 } { print }' "$W/log2asc.asc" > "$t/dlc.asc"
expect "ASC DLC 9" 0 "dlc.asc:50[0-9]: DLC not 0 to 8: 9 (skipped)" -- "$t/dlc.asc"
cp "$W/sqlite.db" "$t/notable.db"; sqlite3 "$t/notable.db" "ALTER TABLE messages RENAME TO frames"
expect "SQLite without the table" 1 "notable.db:row 0: not python-can's table messages.*no such table: messages" -- "$t/notable.db"
cp "$W/sqlite.db" "$t/badrow.db"; sqlite3 "$t/badrow.db" "UPDATE messages SET dlc = 9 WHERE rowid = 77; UPDATE messages SET ts = NULL WHERE rowid = 99"
expect "SQLite bad rows" 0 "badrow.db:row 77: dlc 9 with 8 data bytes (skipped)" -- "$t/badrow.db"
grep -q "badrow.db:row 99: ts is not seconds since 1970 (skipped)" "$t/o.err" && ok || no "SQLite NULL ts: $(cat "$t/o.err")"
head -c 100000 "$t/notable.db" > "$t/trunc.db"
expect "SQLite truncated" 1 "trunc.db:row 0: not python-can's table\|trunc.db:row [0-9]*: reading the database" -- "$t/trunc.db"
expect "SQLite on stdin" 1 "an SQLite log is read from its file" -- - < "$W/sqlite.db"
head -c 50000 "$W/mixed.log.gz" > "$t/trunc.gz"
expect "gzip truncated" 1 "trunc.gz: gzip stream: ends early (truncated file) (at compressed byte 50000)" -- "$t/trunc.gz"
/usr/bin/python3 -c "
import sys; d = bytearray(open(sys.argv[1], 'rb').read()); d[30000:30010] = b'\x00' * 10; open(sys.argv[2], 'wb').write(d)" "$W/mixed.log.gz" "$t/bad.gz"
expect "gzip bad data" 1 "bad.gz: gzip stream: .* (at compressed byte [0-9]*)" -- "$t/bad.gz"
head -c 50000 "$W/mixed.log.xz" > "$t/trunc.xz"
expect "xz truncated" 1 "trunc.xz: xz stream: ends early (truncated file)" -- "$t/trunc.xz"

# ---- --summary-json ----
"$R" -c "$CFG" -o /dev/null --summary-json "$t/s.json" "$W/blf-default.blf" 2>"$t/s.err" || no "summary-json run"
/usr/bin/python3 - "$t/s.json" "$t/s.err" "$CFG" <<'PY' && ok || no "summary JSON"
import hashlib, json, re, sys
j = json.load(open(sys.argv[1]))
txt = open(sys.argv[2]).read()
assert j["config_sha256"] == hashlib.sha256(open(sys.argv[3], "rb").read()).hexdigest()
assert j["format"] == "Vector BLF"
assert abs(sum(j["time_in_s"].values()) - j["duration_s"]) < 1e-6, j
for cmd, secs in re.findall(r"(INVALID|PAY_OUT|HOLD|REEL_IN|NO_SAFE_RANGE) ([0-9.]+) s", txt):
    assert abs(j["time_in_s"][cmd] - float(secs)) < 0.05, (cmd, secs)
m = re.search(r"worst margin (-?[0-9.]+) at t = ([0-9.]+) s", txt)
assert abs(j["worst_margin"] - float(m.group(1))) < 5e-4 and abs(j["worst_margin_t_s"] - float(m.group(2))) < 0.05
m = re.search(r"first outside the band at t = ([0-9.]+) s; ([0-9.]+) s outside", txt)
assert abs(j["first_outside_t_s"] - float(m.group(1))) < 0.05 and abs(j["time_outside_s"] - float(m.group(2))) < 0.05
assert j["counters"]["records"] == int(re.search(r"records (\d+)", txt).group(1))
assert j["counters"]["not_ours"] == int(re.search(r"not ours \(29-bit/RTR/FD/error\) (\d+)", txt).group(1)) == 4200
assert j["counters"]["advisory_sets"] == j["evaluations"] and j["exit_code"] == 0 and not j["bit_failed"]
assert j["last_time_s"] - j["first_time_s"] >= j["duration_s"] - 0.001
print("  summary JSON: %d keys, agrees with the text summary" % len(j))
PY

echo "log formats: $n passed, $bad failed"
[ $bad -eq 0 ]
