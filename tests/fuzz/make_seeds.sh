#!/bin/sh
# make_seeds.sh - the seed corpora of the log readers' fuzz harnesses
# (tests/fuzz/corpus/{asc,trc,blf,sqlite,zlog}), from the first 40 frames of
# examples/sortie.log and one of each frame that is not ours, written by the
# same independent writers as tests/host/test_logformats.sh: log2asc, python-can
# 4.1, tests/host/logfmt_write.py (TRC 1.1), tests/host/trc_write.py (every TRC
# version PEAK defines), gzip -n and xz. Re-run after a
# change of format; the files regenerate byte for byte (python-can's TRC
# header lines that carry its path and the clock are dropped).
set -eu
C=tests/fuzz/corpus
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
head -40 examples/sortie.log > "$t/s.log"
printf '(1765620008.000100) can0 1234ABCD#0102\n(1765620008.000200) can0 123#R\n(1765620008.000300) can0 20000080#0000000000000000\n(1765620008.000400) can0 123##1AABBCC\n' >> "$t/s.log"
mkdir -p "$C/asc" "$C/trc" "$C/blf" "$C/sqlite" "$C/zlog" "$t/w"
log2asc -I "$t/s.log" -O "$C/asc/log2asc.asc" can0
log2asc -4 -n -I "$t/s.log" -O "$C/asc/log2asc-4-crlf.asc" can0
sed 's/^base hex  timestamps absolute/base dec  timestamps relative/' "$C/asc/log2asc.asc" | head -12 > "$C/asc/relative-dec-header.asc"
/usr/bin/python3 tests/host/logfmt_write.py "$t/s.log" "$t/w" >/dev/null
grep -v '^;$STARTTIME\|^;   /\|^;   Start time' "$t/w/trc21.trc" > "$C/trc/trc21.trc"
head -40 examples/sortie.log > "$t/ms.log"
/usr/bin/python3 tests/host/logfmt_write.py "$t/ms.log" "$t/w" >/dev/null
cp "$t/w/trc11.trc" "$C/trc/trc11.trc"
# every TRC version PEAK defines (tests/host/trc_write.py), its layouts with the lines not ours
mkdir "$t/v"
/usr/bin/python3 tests/host/trc_write.py "$t/ms.log" "$t/v" >/dev/null
for v in 10 12 13 20; do cp "$t/v/trc$v.trc" "$C/trc/peak$v.trc"; done
cp "$t/v/trc11.trc" "$C/trc/peak11.trc"; cp "$t/v/trc21.trc" "$C/trc/peak21.trc"
cp "$t/w/blf-default.blf" "$C/blf/default.blf"
cp "$t/w/blf-level0.blf" "$C/blf/level0.blf"
cp "$t/w/blf-small-containers.blf" "$C/blf/small-containers.blf"
cp "$t/w/sqlite.db" "$C/sqlite/python-can.db"
gzip -n -c "$t/s.log" > "$C/zlog/candump.log.gz"
xz -c "$t/s.log" > "$C/zlog/candump.log.xz"
gzip -n -c "$C/blf/level0.blf" > "$C/zlog/blf.blf.gz"
ls -l "$C/asc" "$C/trc" "$C/blf" "$C/sqlite" "$C/zlog" | grep -c '^-' | sed 's/$/ seed files/'
