#!/bin/sh
# make bench-formats: frames a second for each log format against python-
# can's reader of the same file (Debian's python3-can 4.1: iterate its
# messages, nothing more), paired in rounds as bench-replay does. Each
# round, back to back: the best of TR_RUNS runs of our reader alone
# (build/bench/bench_logrd: read, parse, decode, one thread, its own
# clock), the best of TR_RUNS whole towreplay runs (read on one thread,
# advise and write the CSV on the other), one python-can run; the ratios
# per round, their median and range reported. The log: FRAMES frames
# (default 1,000,000) from towsim at 50 Hz, written in each format by
# tests/host/logfmt_write.py, log2asc, gzip and xz, and in every TRC version
# by tests/host/trc_write.py (python-can 4.1 reads 1.0, 1.1 and 2.1: its
# column for the others is "-"; for those three the files are the ones
# it reads, without remote frames and 1.0's error lines).
set -e
B=${1:-build}
D=$B/bench/formats
FRAMES=${FRAMES:-1000000}
ROUNDS=${ROUNDS:-3}
TR_RUNS=${TR_RUNS:-3}
PY=/usr/bin/python3
mkdir -p "$D/w"
sh tests/bench/bench_log.sh "$B" "$FRAMES" "$D/big.log"
$PY tests/host/logfmt_write.py "$D/big.log" "$D/w" > /dev/null
log2asc -I "$D/big.log" -O "$D/w/log2asc.asc" can0
gzip -c "$D/big.log" > "$D/w/candump.log.gz"
xz -T1 -c "$D/big.log" > "$D/w/candump.log.xz"
mkdir -p "$D/trc"
$PY tests/host/trc_write.py "$D/big.log" "$D/trc" > /dev/null
sync
# python-can's reader of each file, timed in the same process
pyread() {
    $PY - "$1" <<'PY'
import can, gzip, lzma, sys, time
p = sys.argv[1]
t = time.time()
if p.endswith(".gz"):
    r = can.CanutilsLogReader(gzip.open(p, "rt"))
elif p.endswith(".xz"):
    r = can.CanutilsLogReader(lzma.open(p, "rt"))
elif p.endswith(".asc"):
    r = can.ASCReader(p)
elif p.endswith(".trc"):
    r = can.TRCReader(p)
elif p.endswith(".blf"):
    r = can.BLFReader(p)
elif p.endswith(".db"):
    r = can.SqliteReader(p)
else:
    r = can.CanutilsLogReader(p)
n = sum(1 for _ in r)
print(n, time.time() - t)
PY
}
# the TRC versions python-can 4.1 cannot read
pyreads() { case $1 in *trc12.trc|*trc13.trc|*trc20.trc) return 1 ;; esac; }
printf '%-22s %8s %12s %12s %12s %16s %16s\n' format frames "python f/s" "reader f/s" "replay f/s" "reader x (range)" "replay x (range)"
for f in "$D/big.log" "$D"/w/log2asc.asc "$D"/w/trc21.trc "$D"/trc/pc10.trc "$D"/trc/pc11.trc "$D"/trc/trc12.trc \
         "$D"/trc/trc13.trc "$D"/trc/trc20.trc "$D"/trc/pc21.trc "$D"/w/blf-default.blf "$D"/w/blf-level0.blf \
         "$D"/w/sqlite.db "$D"/w/candump.log.gz "$D"/w/candump.log.xz; do
    : > "$D/rounds.txt"
    for r in $(seq "$ROUNDS"); do
        best=; rd=
        for i in $(seq "$TR_RUNS"); do
            rd=$("$B/bench/bench_logrd" "$f" | awk -v a="$rd" '{ print (a == "" || $3 < a) ? $3 : a }')
            t0=$(date +%s.%N)
            "$B/bin/towreplay" --config examples/sortie.ini -o /dev/null "$f" 2> "$D/sum.txt"
            t1=$(date +%s.%N)
            best=$(awk -v a="$best" -v t0="$t0" -v t1="$t1" 'BEGIN { b = t1 - t0; print (a == "" || b < a) ? b : a }')
        done
        if pyreads "$f"; then py=$(pyread "$f"); else py="0 0"; fi
        echo "$rd $best $py" >> "$D/rounds.txt"
    done
    recs=$(sed -n 's/.* records \([0-9]*\),.*/\1/p' "$D/sum.txt")
    awk -v name="$(basename "$f")" -v recs="$recs" '
    function med(a, k,   i, j, t) {
        for (i = 2; i <= k; ++i) for (j = i; j > 1 && a[j - 1] > a[j]; --j) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
        return (k % 2) ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2
    }
    { rd[NR] = $1; tr[NR] = $2; n = $3; tp[NR] = $4; qa[NR] = $4 / $1; qb[NR] = $4 / $2 }
    END {
        brd = rd[1]; btr = tr[1]; btp = tp[1]
        for (i = 2; i <= NR; ++i) { if (rd[i] < brd) brd = rd[i]; if (tr[i] < btr) btr = tr[i]; if (tp[i] < btp) btp = tp[i] }
        if (tp[1] == 0) { # a file python-can does not read: our columns only
            printf "%-22s %8d %12s %12.0f %12.0f %16s %16s\n", name, recs, "-", recs / brd, recs / btr, "-", "-"
            exit
        }
        ma = med(qa, NR); mb = med(qb, NR)
        printf "%-22s %8d %12.0f %12.0f %12.0f %5.1fx %4.1f-%4.1f %5.1fx %4.1f-%4.1f%s\n", name, recs, n / btp, recs / brd,
            recs / btr, ma, qa[1], qa[NR], mb, qb[1], qb[NR], (n == recs) ? "" : sprintf(" (python-can read %d)", n)
    }' "$D/rounds.txt"
done
